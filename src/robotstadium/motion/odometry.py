"""Odometry: the robot's own estimate of how far it moved, from its senses, never ground truth.

Position comes from the support-foot chain: the foot the walk stands on is taken as fixed on the
ground, and the torso is placed relative to it by forward kinematics of the *measured* joint
angles, levelled with the inertial unit's roll and pitch. When the walk changes support, the new
foot is put where the kinematics see it at that instant. Heading comes from the gyro integrated
about the vertical: it sees a foot slipping round, which the joint angles cannot.

The pose is the torso's, projected on the ground, in the odometry frame fixed at `reset`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from robotstadium import nao
from robotstadium.geometry import wrap_rad
from robotstadium.motion.footsteps import Pose2D
from robotstadium.motion.leg_fk import LegKinematics
from robotstadium.representations import Odometry, SensorFrame


@dataclass(frozen=True)
class OdometryConfig:
    dt_s: float = nao.CONTROL_PERIOD_S
    use_gyro_heading: bool = True  # False: heading from the support-foot kinematics only


def _level(frame: SensorFrame) -> np.ndarray:
    """Rotation taking torso-frame vectors into a gravity-aligned frame with the torso's yaw."""
    cr, sr = math.cos(frame.inertial_roll_rad), math.sin(frame.inertial_roll_rad)
    cp, sp = math.cos(frame.inertial_pitch_rad), math.sin(frame.inertial_pitch_rad)
    # Ry(pitch) @ Rx(roll), written out: this runs every tick
    return np.array([[cp, sp * sr, sp * cr], [0.0, cr, -sr], [-sp, cp * sr, cp * cr]])


class OdometryEstimator:
    def __init__(self, config: OdometryConfig = OdometryConfig()) -> None:
        self.config = config
        self.kin = LegKinematics()
        self.pose = Pose2D()
        self.support = "left"
        self.support_world = Pose2D()
        self._last_time_s: float | None = None

    def reset(self, frame: SensorFrame, pose: Pose2D = Pose2D(), support: str = "left") -> None:
        self.pose = pose
        self._last_time_s = frame.time_s
        self.support = support
        self.support_world = pose.compose(self._sole_from_torso(frame, support))

    def _sole_from_torso(self, frame: SensorFrame, side: str) -> Pose2D:
        """The sole's ground pose seen from the torso's ground projection (torso-yaw frame)."""
        sole = self.kin.sole(frame.joint_angles_rad, side)
        level = _level(frame)
        p = level @ sole[:3, 3]
        x_axis = level @ sole[:3, 0]
        return Pose2D(float(p[0]), float(p[1]), math.atan2(x_axis[1], x_axis[0]))

    def _yaw_rate(self, frame: SensorFrame) -> float:
        # Euler-angle rate of the heading from the body rates (ZYX convention).
        g = frame.gyro_radps
        roll, pitch = frame.inertial_roll_rad, frame.inertial_pitch_rad
        return (math.sin(roll) * g[1] + math.cos(roll) * g[2]) / max(0.2, math.cos(pitch))

    def update(self, frame: SensorFrame, support: str | None = None) -> Odometry:
        """One tick. `support`: the stance foot the walk stands on now (None: keep the last)."""
        dt = self.config.dt_s if self._last_time_s is None else max(0.0, frame.time_s - self._last_time_s)
        self._last_time_s = frame.time_s
        sole = self._sole_from_torso(frame, self.support)
        if self.config.use_gyro_heading:
            theta = wrap_rad(self.pose.theta_rad + self._yaw_rate(frame) * dt)
        else:
            theta = wrap_rad(self.support_world.theta_rad - sole.theta_rad)
        c, s = math.cos(theta), math.sin(theta)
        x = self.support_world.x_m - (c * sole.x_m - s * sole.y_m)
        y = self.support_world.y_m - (s * sole.x_m + c * sole.y_m)
        self.pose = Pose2D(x, y, theta)
        if support is not None and support != self.support:
            # The torso is first placed from the old support with this tick's angles, then the
            # new foot from the torso: placing it from last tick's pose lost 2 mm per step.
            self.support_world = self.pose.compose(self._sole_from_torso(frame, support))
            self.support = support
        return self.odometry

    @property
    def odometry(self) -> Odometry:
        return Odometry(self.pose.x_m, self.pose.y_m, self.pose.theta_rad)
