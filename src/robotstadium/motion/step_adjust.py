"""Where the swing foot lands: moved by the divergent component of motion (the capture point).

The walk's pattern is planned on a nominal model; a shove, a slip or a heavier leg puts the real
centre of mass off the plan. Ankle feedback can hold small errors, not a shove of 0.4 m/s. A
linear inverted pendulum at CoM height z with omega = sqrt(g / z) comes to rest over a foot put at
its divergent component of motion  xi = c + c' / omega  (SPEC 4b). So the error of xi against the
plan, measured from the torso's tilt and its rate (the IMU: the body rotates about the stance
foot's edge when it is pushed), is added to where the swing foot lands, and the steps after it are
planned from there: the step length, width and direction change, not only the ankles.

The measured tilt is the deviation from the torso's commanded lean; a dead band keeps the normal
rocking of the gait from moving the feet at all.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from robotstadium.motion.footsteps import Pose2D
from robotstadium.motion.walk_timeline import TimedStep
from robotstadium.representations import SensorFrame

GRAVITY_MPS2 = 9.81


@dataclass(frozen=True)
class StepAdjustConfig:
    enabled: bool = True
    gain: float = 1.0  # landing shift per metre of capture-point error
    # The gait's own rocking stays inside these (2 m walks at 0.3 m/s: forward p95 5 cm, the
    # heel strikes rock the pitch; sideways p95 1.3 cm, max 1.8 cm)
    dead_band_forward_m: float = 0.05
    dead_band_side_m: float = 0.02
    max_forward_m: float = 0.08  # beyond the planned landing, in the walk frame
    max_backward_m: float = 0.06
    max_outward_m: float = 0.08  # away from the support foot
    min_width_m: float = 0.085  # the swing foot never comes nearer the support foot than this
    latest_phase: float = 0.7  # later in the swing a new landing would jerk the foot: the next step takes it
    # A body falling over the outer edge of its support foot cannot be caught by the swing foot,
    # only by the support foot stepping out: the swing then lands within `hurry_s`, and the next
    # step's double support is cut to `hurry_double_support_s`.
    hurry: bool = True
    hurry_s: float = 0.05
    hurry_double_support_s: float = 0.03
    rate_filter_s: float = 0.02
    replan_change_m: float = 0.004  # a landing moved less than this keeps the current plan


@dataclass(frozen=True)
class CaptureError:
    """The capture point's error against the plan, in the torso's heading frame (m)."""

    forward_m: float = 0.0
    left_m: float = 0.0


class CapturePointEstimator:
    """xi error from the torso's tilt (against the commanded lean) and its rate."""

    def __init__(self, config: StepAdjustConfig, com_height_m: float, dt_s: float) -> None:
        self.config = config
        self.com_height_m = com_height_m
        self.omega_radps = math.sqrt(GRAVITY_MPS2 / com_height_m)
        self.dt_s = dt_s
        self.rate = np.zeros(2)

    def update(self, frame: SensorFrame, pitch_reference_rad: float) -> CaptureError:
        a = self.dt_s / (self.config.rate_filter_s + self.dt_s)
        self.rate += a * (np.asarray(frame.gyro_radps[:2], dtype=float) - self.rate)
        h, w = self.com_height_m, self.omega_radps
        roll, pitch = frame.inertial_roll_rad, frame.inertial_pitch_rad - pitch_reference_rad
        # Torso frame: pitch forward moves the CoM +x, roll (about +x) moves it -y.
        return CaptureError(h * math.sin(pitch) + h * self.rate[1] / w, -h * math.sin(roll) - h * self.rate[0] / w)


def _beyond(value: float, band: float) -> float:
    return math.copysign(max(0.0, abs(value) - band), value)


def falls_over_support(swing_side: str, error: CaptureError, config: StepAdjustConfig) -> bool:
    """The capture point has left towards the support foot's outside (away from the swing foot)."""
    sign = 1.0 if swing_side == "left" else -1.0
    return config.hurry and sign * error.left_m < -config.dead_band_side_m


def hurried(step: TimedStep, t_s: float, config: StepAdjustConfig) -> TimedStep | None:
    """The step re-timed to land within hurry_s at the same swing phase (None: already as soon)."""
    remaining = step.end_s - t_s
    if remaining <= config.hurry_s + 1e-9:
        return None
    phase = min(0.95, max(0.0, (t_s - step.swing_start_s) / step.single_support_s))
    single = config.hurry_s / (1.0 - phase)
    double = (t_s - phase * single) - step.step.start_s
    return replace(step, double_support_s=double, single_support_s=single)


def adjusted_landing(nominal: Pose2D, support: Pose2D, swing_side: str, error: CaptureError,
                     config: StepAdjustConfig) -> Pose2D:
    """The nominal landing moved by the capture error beyond the dead band, within reach.

    The support foot's axes stand for the torso's (they differ by the step's half turn at most):
    forward/backward along it, outward away from it, and never nearer than `min_width_m`
    sideways (the feet do not cross).
    """
    dx = config.gain * _beyond(error.forward_m, config.dead_band_forward_m)
    dy = config.gain * _beyond(error.left_m, config.dead_band_side_m)
    if dx == 0.0 and dy == 0.0:
        return nominal
    sign = 1.0 if swing_side == "left" else -1.0
    dx = min(config.max_forward_m, max(-config.max_backward_m, dx))
    rel = nominal.relative_to(support)
    lateral = min(sign * rel.y_m + config.max_outward_m, max(config.min_width_m, sign * (rel.y_m + dy)))
    return support.compose(Pose2D(rel.x_m + dx, sign * lateral, rel.theta_rad))
