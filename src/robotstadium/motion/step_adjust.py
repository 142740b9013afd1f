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
from dataclasses import dataclass

import numpy as np

from robotstadium.motion.footsteps import Pose2D
from robotstadium.representations import SensorFrame

GRAVITY_MPS2 = 9.81


@dataclass(frozen=True)
class StepAdjustConfig:
    # On (with the kinematic estimate, the narrow sideways band and long steps only, as below)
    # motion-bench push_survival (2.0 N*s on a robot walking straight at full speed, 40 seeded
    # directions) stood 32/40 at the bench's fixed moment and 27/40 at a random moment, against
    # 23/40 and 19/40 off. It was off for a while, because 20 episodes with the paper's
    # disturbance fell 22 times against 7 off: a walk asked for during a standing recovery step
    # went on as recovery steps, every landing moved by the inertial estimate. With that mended
    # (WalkGenerator.end_recovery), eval --disturb paper: seed 1, 20 episodes, 12 falls on against
    # 14 off; seed 2, 40 episodes, 0.625 falls an episode against 0.85 (median 32.9 s against
    # 33.6 s); undisturbed, seed 1, 40 episodes: 0.075 against 0.05, 26.3 s against 25.8 s.
    # The inertial estimate with the same bands stood 34/40 and 29/40 but moved 124 landings in
    # 20 undisturbed 20 s walks of random (vx, vy, omega) where the kinematic one moved 3.
    enabled: bool = True
    # Landing shift per metre of capture-point error. Walking at 0.32 m/s, 2.0 N*s shoves from 40
    # seeded directions: 25 of 40 stood without any shift, 30 at gain 1, 31 at 1.5, 30 at 2. Two
    # other reactions measured worse and are not here: landing at once when the body falls over
    # the support foot (27 of 40), and giving the CoM plan the measured velocity (26 of 40).
    gain: float = 1.5
    # The gait's own rocking stays inside these (2 m walks at 0.3 m/s: forward p95 5 cm, the
    # heel strikes rock the pitch; sideways p95 1.3 cm, max 1.8 cm). In play it rocks more: with
    # 3 cm sideways and 8 cm forward, 20 undisturbed seeded episodes fell 12 times with
    # the landings moved and 25 times with the hips' shift as well, against 1 without either
    # (the shift drove the gait's own sway until the robot toppled); with 5 and 10 cm, 2 times.
    dead_band_forward_m: float = 0.08
    dead_band_side_m: float = 0.03
    max_forward_m: float = 0.08  # beyond the planned landing, in the walk frame
    max_backward_m: float = 0.06
    max_outward_m: float = 0.08  # away from the support foot
    # Turning and side steps rock the body more than walking straight (side p95 3.4-4.1 cm
    # at 0.5 rad/s with 3.5 cm/s sideways): the dead bands widen by this times the step's share
    # of its turn and side limits, or the adjustment chases the gait's own sway.
    turning_band_gain: float = 2.0
    # Short steps (fine positioning at the ball, starting, stopping) rock the body in ways the
    # estimate takes for a shove: walking, only steps at least this long have their landing moved.
    min_step_forward_m: float = 0.07
    min_width_m: float = 0.085  # the swing foot never comes nearer the support foot than this
    latest_phase: float = 0.95  # a later change would jerk the foot: the next step takes it
    bias_filter_s: float = 1.0  # the running mean taken off the acceleration surplus
    velocity_leak_s: float = 0.5  # the velocity error forgets at this time constant
    #: where the error comes from: "inertial" (the accelerometer's force, integrated) or
    #: "kinematic" (the joints and the tilt place the CoM over the feet: capture_kinematic)
    estimator: str = "kinematic"
    velocity_filter_s: float = 0.03  # the kinematic estimate's low-pass on the CoM's rate
    load_filter_s: float = 0.03  # and on the feet's shares of the load

    replan_change_m: float = 0.004  # a landing moved less than this keeps the current plan
    # The hips' answer, while the feet are planted: the planned centre of mass moves against the
    # capture point's error beyond the dead bands (this much per metre, at most com_shift_max_m),
    # which takes weight off the edge of the foot the body rolls over.
    # Gain 0.7 (with 3 cm and 8 cm dead bands: 34/40 of the fixed-moment shoves stood, 1.0: 33/40,
    # 2.0: 29/40; at a random moment 29/40, 1.0: 30/40).
    com_shift_gain: float = 0.7
    com_shift_max_m: float = 0.04


@dataclass(frozen=True)
class CaptureError:
    """The capture point's error against the plan, in the torso's heading frame (m), and its parts:
    the centre of mass's offset (from the tilt) and velocity (from the tilt's rate)."""

    forward_m: float = 0.0
    left_m: float = 0.0
    offset_m: tuple[float, float] = (0.0, 0.0)
    velocity_mps: tuple[float, float] = (0.0, 0.0)


class CapturePointEstimator:
    """xi error from the torso's tilt (against the commanded lean) and the body's velocity error.

    The velocity error is the accelerometer's horizontal specific force less the plan's own CoM
    acceleration, integrated with a leak: a shove shows at once as the force it is (the IMU's
    tilt only follows once the body has begun to rotate), while the gait's own accelerations,
    which the plan knows, cancel. A slow running mean takes out the sensor's and the model's bias.
    """

    def __init__(self, config: StepAdjustConfig, com_height_m: float, dt_s: float) -> None:
        self.config = config
        self.com_height_m = com_height_m
        self.omega_radps = math.sqrt(GRAVITY_MPS2 / com_height_m)
        self.dt_s = dt_s
        self.bias = np.zeros(2)
        self.velocity = np.zeros(2)
        self.offset_mean = np.zeros(2)

    def update(self, frame: SensorFrame, pitch_reference_rad: float, plan_acceleration_mps2: np.ndarray) -> CaptureError:
        cfg, dt = self.config, self.dt_s
        roll, pitch = frame.inertial_roll_rad, frame.inertial_pitch_rad
        cr, sr, cp, sp = math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch)
        f = np.asarray(frame.accelerometer_mps2, dtype=float)
        # The specific force in the yaw-free frame (torso orientation Ry(pitch) Rx(roll)).
        horizontal = np.array([cp * f[0] + sp * sr * f[1] + sp * cr * f[2], cr * f[1] - sr * f[2]])
        surplus = horizontal - np.asarray(plan_acceleration_mps2, dtype=float)
        self.bias += dt / cfg.bias_filter_s * (surplus - self.bias)
        self.velocity += dt * (surplus - self.bias) - dt / cfg.velocity_leak_s * self.velocity
        h, w = self.com_height_m, self.omega_radps
        tilt = np.array([h * math.sin(pitch - pitch_reference_rad), -h * sr])
        # the gait's mean lean is not a shove: only the tilt's departure from it counts
        self.offset_mean += dt / cfg.bias_filter_s * (tilt - self.offset_mean)
        offset = (float(tilt[0] - self.offset_mean[0]), float(tilt[1] - self.offset_mean[1]))
        v = (float(self.velocity[0]), float(self.velocity[1]))
        return CaptureError(offset[0] + v[0] / w, offset[1] + v[1] / w, offset, v)


def com_shift(error: CaptureError, yaw_rad: float, config: StepAdjustConfig) -> np.ndarray:
    """The offset (walk frame, m) added to the planned centre of mass against the capture error."""
    if config.com_shift_gain == 0.0:
        return np.zeros(2)
    fx = -config.com_shift_gain * _beyond(error.forward_m, config.dead_band_forward_m)
    fy = -config.com_shift_gain * _beyond(error.left_m, config.dead_band_side_m)
    norm = math.hypot(fx, fy)
    if norm > config.com_shift_max_m:
        fx, fy = fx * config.com_shift_max_m / norm, fy * config.com_shift_max_m / norm
    c, s = math.cos(yaw_rad), math.sin(yaw_rad)
    return np.array([c * fx - s * fy, s * fx + c * fy])


def _beyond(value: float, band: float) -> float:
    return math.copysign(max(0.0, abs(value) - band), value)


def adjusted_landing(nominal: Pose2D, support: Pose2D, swing_side: str, error: CaptureError,
                     config: StepAdjustConfig, sway_share: float = 0.0) -> Pose2D:
    """The nominal landing moved by the capture error beyond the dead band, within reach.

    sway_share: the step's turn and side motion as a share of their limits (0 walking straight).
    The support foot's axes stand for the torso's (they differ by the step's half turn at most):
    forward/backward along it, outward away from it, and never nearer than `min_width_m`
    sideways (the feet do not cross).
    """
    widen = 1.0 + config.turning_band_gain * sway_share
    dx = config.gain * _beyond(error.forward_m, config.dead_band_forward_m * widen)
    dy = config.gain * _beyond(error.left_m, config.dead_band_side_m * widen)
    if dx == 0.0 and dy == 0.0:
        return nominal
    sign = 1.0 if swing_side == "left" else -1.0
    dx = min(config.max_forward_m, max(-config.max_backward_m, dx))
    rel = nominal.relative_to(support)
    lateral = min(sign * rel.y_m + config.max_outward_m, max(config.min_width_m, sign * (rel.y_m + dy)))
    return support.compose(Pose2D(rel.x_m + dx, sign * lateral, rel.theta_rad))
