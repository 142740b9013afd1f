"""Plane geometry every stage shares: angle wrapping, robot <-> field frames, odometry increments,
and the minimum-jerk curve. Pure functions, SI units, headings counter-clockwise from +x.

A pose here is anything with x_m, y_m, theta_rad (RobotPose, Odometry, motion's Pose2D).
"""

from __future__ import annotations

import math
from typing import Protocol

import numpy as np

TWO_PI = 2.0 * math.pi


class PlanePose(Protocol):
    x_m: float
    y_m: float
    theta_rad: float


def wrap_rad(angle):
    """An angle (or an array of them) wrapped into [-pi, pi)."""
    if isinstance(angle, (float, int)):
        return (angle + math.pi) % TWO_PI - math.pi
    return (np.asarray(angle) + math.pi) % TWO_PI - math.pi


def field_to_robot(pose: PlanePose, x_m: float, y_m: float) -> tuple[float, float]:
    """A field point in the robot frame of `pose` (x forward, y left)."""
    dx, dy = x_m - pose.x_m, y_m - pose.y_m
    c, s = math.cos(pose.theta_rad), math.sin(pose.theta_rad)
    return (c * dx + s * dy, -s * dx + c * dy)


def robot_to_field(pose: PlanePose, x_m: float, y_m: float) -> tuple[float, float]:
    """A point in the robot frame of `pose` in the field frame."""
    c, s = math.cos(pose.theta_rad), math.sin(pose.theta_rad)
    return (pose.x_m + c * x_m - s * y_m, pose.y_m + s * x_m + c * y_m)


def rotation_2d(theta_rad: float) -> np.ndarray:
    c, s = math.cos(theta_rad), math.sin(theta_rad)
    return np.array([[c, -s], [s, c]])


def odometry_delta(then: PlanePose, now: PlanePose) -> tuple[float, float, float]:
    """The motion from `then` to `now` (two cumulative odometries), in the robot frame of `then`:
    (dx m, dy m, dtheta rad)."""
    c, s = math.cos(then.theta_rad), math.sin(then.theta_rad)
    dx, dy = now.x_m - then.x_m, now.y_m - then.y_m
    return (c * dx + s * dy, -s * dx + c * dy, float(wrap_rad(now.theta_rad - then.theta_rad)))


def min_jerk(fraction: float) -> float:
    """0..1 with zero velocity and acceleration at both ends (clamped outside 0..1)."""
    s = min(1.0, max(0.0, fraction))
    return s * s * s * (10.0 - 15.0 * s + 6.0 * s * s)


__all__ = ["wrap_rad", "field_to_robot", "robot_to_field", "rotation_2d", "odometry_delta", "min_jerk", "TWO_PI"]
