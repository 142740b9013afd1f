"""Walking round other robots: the walk request bent away from any robot in the way.

A robot in the corridor ahead (within `look_ahead_m`, less than `corridor_half_width_m` to either
side of the walking direction) slows the walk down to a stop at `stop_m` and steps the walker to
the side away from it. A robot beyond the target (the ball we walk to, the spot we walk
to) is not in the way. Robots that walked into each other were most of a match's falls.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Iterable

from robotstadium.representations import RobotPose


@dataclass(frozen=True)
class AvoidConfig:
    look_ahead_m: float = 0.7
    stop_m: float = 0.3  # torso to torso: two Naos touch at about 0.2 m
    corridor_half_width_m: float = 0.3
    side_step_mps: float = 0.05  # the cautious walk's sideways limit
    #: an obstacle at least this much farther than the target is not in the way
    beyond_target_m: float = 0.1


def avoid(velocity: tuple[float, float, float], pose: RobotPose, obstacles: Iterable[tuple[float, float]],
          target_xy: tuple[float, float] | None = None, config: AvoidConfig = AvoidConfig()) -> tuple[tuple[float, float, float], bool]:
    """(vx, vy, vtheta) bent round the nearest robot in the way, and whether one was."""
    vx, vy, vth = velocity
    if not pose.valid or math.hypot(vx, vy) < 1e-3:
        return velocity, False
    c, s = math.cos(pose.theta_rad), math.sin(pose.theta_rad)
    heading = math.atan2(vy, vx)  # walking direction in the robot frame
    target_d = math.inf if target_xy is None else math.hypot(target_xy[0] - pose.x_m, target_xy[1] - pose.y_m)
    worst = None
    for ox, oy in obstacles:
        dx, dy = ox - pose.x_m, oy - pose.y_m
        d = math.hypot(dx, dy)
        if d > config.look_ahead_m or d >= target_d + config.beyond_target_m:
            continue
        rx, ry = c * dx + s * dy, -s * dx + c * dy
        along = rx * math.cos(heading) + ry * math.sin(heading)
        across = -rx * math.sin(heading) + ry * math.cos(heading)
        if along <= 0.0 or abs(across) > config.corridor_half_width_m:
            continue
        if worst is None or d < worst[0]:
            worst = (d, across)
    if worst is None:
        return velocity, False
    d, across = worst
    slow = max(0.0, min(1.0, (d - config.stop_m) / (config.look_ahead_m - config.stop_m)))
    away = -1.0 if across > 0 else 1.0  # step to the side the robot is not on
    # no added turn: sideways steps while turning topple the walk
    return (vx * slow, away * config.side_step_mps, vth), True
