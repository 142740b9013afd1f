"""Robot frame <-> field frame for points, given the robot's pose (x, y, theta) on the field."""

from __future__ import annotations

import math

import numpy as np

from robotstadium.representations import RobotPose


def robot_to_field(pose: RobotPose, x_m: float, y_m: float) -> tuple[float, float]:
    """A robot-frame ground point in the field frame."""
    c, s = math.cos(pose.theta_rad), math.sin(pose.theta_rad)
    return pose.x_m + c * x_m - s * y_m, pose.y_m + s * x_m + c * y_m


def field_to_robot(pose: RobotPose, x_m: float, y_m: float) -> tuple[float, float]:
    """A field point in the robot frame (x forward, y left)."""
    c, s = math.cos(pose.theta_rad), math.sin(pose.theta_rad)
    dx, dy = x_m - pose.x_m, y_m - pose.y_m
    return c * dx + s * dy, -s * dx + c * dy


def rotation_2d(theta_rad: float) -> np.ndarray:
    c, s = math.cos(theta_rad), math.sin(theta_rad)
    return np.array([[c, -s], [s, c]])
