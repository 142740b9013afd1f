"""The capture point's error from where the joints and the inertial unit put the centre of mass.

The accelerometer's estimate (step_adjust.CapturePointEstimator) integrates a specific force that
the feet's impacts, the gait's own sway and the servos' lag all pass through; in play it drifted
enough to move landings that needed no moving. Here the centre of mass is placed over the feet
the way the robot is built: the measured joint angles give the CoM and the soles in the torso's
frame, the inertial unit's roll and pitch turn that into the ground's frame, and the planned
footprints (where the soles are on the ground) anchor it, each weighted by the load its pressure
sensors read. Against the plan's CoM and velocity that is the error of xi = c + c'/omega.

A foot rolling on its edge turns with the body, so the tilt seen by the inertial unit is the
whole body's turn about that edge: the error grows as the shove tips the robot, before the body
has gone anywhere the plan would notice.
"""

from __future__ import annotations

import math

import numpy as np

from robotstadium import nao
from robotstadium.motion.footsteps import Pose2D
from robotstadium.motion.leg_fk import LegKinematics
from robotstadium.motion.step_adjust import GRAVITY_MPS2, CaptureError, StepAdjustConfig
from robotstadium.representations import SensorFrame

_FSR_PER_FOOT = len(nao.FSR_NAMES) // 2  # left foot's sensors first (nao.FSR_NAMES)
_MIN_LOAD_N = 0.1 * nao.TOTAL_MASS_KG * GRAVITY_MPS2


def _torso_rotation(yaw_rad: float, pitch_rad: float, roll_rad: float) -> np.ndarray:
    cy, sy = math.cos(yaw_rad), math.sin(yaw_rad)
    cp, sp = math.cos(pitch_rad), math.sin(pitch_rad)
    cr, sr = math.cos(roll_rad), math.sin(roll_rad)
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


def foot_loads(frame: SensorFrame) -> np.ndarray | None:
    """The left and right soles' shares of the load; None when they read almost nothing (the
    robot bounces off the ground at a heel strike, for a tick)."""
    p = np.asarray(frame.foot_pressure_n, dtype=float)
    left, right = float(p[:_FSR_PER_FOOT].sum()), float(p[_FSR_PER_FOOT:].sum())
    total = left + right
    if total < _MIN_LOAD_N:
        return None
    return np.array([left / total, right / total])


class KinematicCaptureEstimator:
    """xi error against the plan from joint angles, inertial tilt and foot loads (walk frame in,
    the torso's heading frame out)."""

    def __init__(self, config: StepAdjustConfig, com_height_m: float, dt_s: float) -> None:
        self.config = config
        self.omega_radps = math.sqrt(GRAVITY_MPS2 / com_height_m)
        self.dt_s = dt_s
        self.kin = LegKinematics()
        self._previous: dict[str, np.ndarray] | None = None
        self.velocity = np.zeros(2)
        self.bias = np.zeros(2)
        # Filtered: a single tick's reading jumps between the feet at heel strikes and toe-offs,
        # and the two feet's estimates differ by where each really stands (a slip, a step short).
        self.loads = np.array([0.5, 0.5])

    def _from_soles(self, frame: SensorFrame, feet: dict[str, Pose2D]) -> dict[str, np.ndarray]:
        """The CoM's ground offset (walk frame's axes) from each sole, as the joints and tilt put it."""
        soles, com_t = self.kin.soles_and_com(frame.joint_angles_rad)
        out = {}
        for side, sole in soles.items():
            # the torso's yaw on the ground: the plan's foot yaw less the sole's yaw in the torso
            rot = _torso_rotation(feet[side].theta_rad - math.atan2(sole[1, 0], sole[0, 0]),
                                  frame.inertial_pitch_rad, frame.inertial_roll_rad)
            out[side] = (rot @ (com_t - sole[:3, 3]))[:2]
        return out

    def update(self, frame: SensorFrame, feet: dict[str, Pose2D], yaw_rad: float,
               plan_com_m: np.ndarray, plan_velocity_mps: np.ndarray) -> CaptureError:
        """Each foot's view weighted by its load. The views differ by where a foot really landed
        against its plan: that difference is real (the body is off its new support by it), but
        its jump at the change of support is not a velocity, so each view is differentiated on
        its own and the rates are blended, not the positions."""
        cfg, dt = self.config, self.dt_s
        loads = foot_loads(frame)
        if loads is not None:
            self.loads += dt / (cfg.load_filter_s + dt) * (loads - self.loads)
        views = self._from_soles(frame, feet)
        previous = self._previous or views
        self._previous = views
        offset, rate = np.zeros(2), np.zeros(2)
        plan = np.asarray(plan_com_m, dtype=float)
        for side, weight in zip(("left", "right"), self.loads):
            offset += weight * (views[side] - (plan - feet[side].xy))
            rate += weight * (views[side] - previous[side]) / dt
        self.velocity += dt / (cfg.velocity_filter_s + dt) * (rate - self.velocity)
        # the servos' sag and the model's errors put the CoM a little off the plan for good: only
        # the departure from that running mean counts
        self.bias += dt / cfg.bias_filter_s * (offset - self.bias)
        offset = offset - self.bias
        velocity = self.velocity - np.asarray(plan_velocity_mps, dtype=float)
        c, s = math.cos(yaw_rad), math.sin(yaw_rad)
        heading = np.array([[c, s], [-s, c]])  # walk frame -> the torso's heading frame
        o, v = heading @ offset, heading @ velocity
        xi = o + v / self.omega_radps
        return CaptureError(float(xi[0]), float(xi[1]), (float(o[0]), float(o[1])), (float(v[0]), float(v[1])))
