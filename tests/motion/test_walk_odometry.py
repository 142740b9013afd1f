"""Odometry pieces: the levelling rotation and the support-foot chain on a still robot."""

from __future__ import annotations

import math

import numpy as np

from robotstadium import kinematics
from robotstadium.motion.odometry import OdometryEstimator, _level
from robotstadium.motion.poses import STAND_POSE_RAD
from robotstadium.representations import SensorFrame


def _frame(t_s: float, roll: float = 0.0, pitch: float = 0.0, gyro=(0.0, 0.0, 0.0)) -> SensorFrame:
    return SensorFrame(t_s, STAND_POSE_RAD.copy(), np.array([0, 0, 9.81]), np.asarray(gyro, float), roll, pitch, np.full(8, 10.0))


def test_levelling_is_pitch_after_roll():
    for roll, pitch in ((0.1, -0.2), (-0.3, 0.25), (0.0, 0.4)):
        expected = kinematics.rotation_about((0, 1, 0), pitch) @ kinematics.rotation_about((1, 0, 0), roll)
        assert np.allclose(_level(_frame(0.0, roll, pitch)), expected, atol=1e-12)


def test_a_robot_standing_still_does_not_move_and_a_yaw_rate_turns_the_heading():
    odo = OdometryEstimator()
    odo.reset(_frame(0.0))
    for k in range(100):
        odo.update(_frame(0.01 * (k + 1)), "left" if k < 50 else "right")
    assert math.hypot(odo.pose.x_m, odo.pose.y_m) < 1e-9  # switching support changes nothing
    for k in range(100):
        odo.update(_frame(1.0 + 0.01 * (k + 1), gyro=(0.0, 0.0, 0.5)))
    assert abs(odo.pose.theta_rad - 0.5) < 1e-9  # 0.5 rad/s for 1 s
