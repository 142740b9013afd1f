"""Walking round other robots: the walk request bent away from any robot in the way.

A robot in the corridor ahead (within `look_ahead_m`, less than `corridor_half_width_m` to either
side of the walking direction) slows the walk down to a stop at `stop_m` and steps the walker to
the side away from it. A robot beyond the target (the ball we walk to, the spot we walk
to) is not in the way. Robots that walked into each other were most of a match's falls.

Before that last resort, a walk to a spot plans round them (`detour`): a robot standing or walking
near the straight line to the spot, nearer than the spot, moves the walk's aim to a point beside
it, on the side away from the line (right-hand passing when it stands on the line, so two robots
walking at each other both keep right), and the walk turns early and passes it at a distance
instead of stopping in front of it and shuffling sideways.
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
    #: the detour: robots this near the line to the spot are walked round, at this distance
    detour_look_ahead_m: float = 2.0
    detour_clearance_m: float = 0.5
    detour_past_m: float = 0.3
    #: a robot this near the spot itself is not walked round (the spot's owner moves it off)
    detour_spare_target_m: float = 0.25
    #: the side once chosen is kept while the robot stays within this of where it was
    detour_same_robot_m: float = 0.4


@dataclass(frozen=True)
class Detour:
    """Where to aim instead of the spot, the robot walked round and the side it is passed on
    (+1: it is passed with us on its left, our aim to its left seen from us)."""

    aim_xy: tuple[float, float]
    around_xy: tuple[float, float]
    side: float


def detour(start_xy: tuple[float, float], target_xy: tuple[float, float], obstacles: Iterable[tuple[float, float]],
           previous: Detour | None = None, config: AvoidConfig = AvoidConfig(),
           half_width_m: float = math.inf) -> Detour | None:
    """The aim point round the nearest robot near the straight line from `start_xy` to
    `target_xy` (field frame), or None when the way is clear. `previous` keeps the side chosen
    before for the same robot (no dithering as the line swings past it)."""
    sx, sy = start_xy
    dx, dy = target_xy[0] - sx, target_xy[1] - sy
    length = math.hypot(dx, dy)
    if length < 1e-6:
        return None
    ux, uy = dx / length, dy / length
    clear = config.detour_clearance_m
    best = None
    for ox, oy in obstacles:
        rx, ry = ox - sx, oy - sy
        along = rx * ux + ry * uy
        across = ux * ry - uy * rx  # > 0: the robot is left of the line
        if along <= 0.0 or along > min(length, config.detour_look_ahead_m) or abs(across) >= clear:
            continue
        if math.hypot(ox - target_xy[0], oy - target_xy[1]) < config.detour_spare_target_m:
            continue
        if best is None or along < best[0]:
            best = (along, across, ox, oy)
    if best is None:
        return None
    _, across, ox, oy = best
    if previous is not None and math.dist(previous.around_xy, (ox, oy)) < config.detour_same_robot_m:
        side = previous.side
    else:
        side = 1.0 if across < -0.05 else -1.0  # pass on the side away from it; on the line: keep right
    past = config.detour_past_m  # a little beyond it: the walk does not slow down beside it
    nx, ny = -uy * side, ux * side  # the line's normal towards the side we pass on
    aim = (ox + nx * clear + ux * past, oy + ny * clear + uy * past)
    if abs(aim[1]) > half_width_m:  # no room that side: the other
        side = -side
        aim = (ox - nx * clear + ux * past, oy - ny * clear + uy * past)
    return Detour(aim, (ox, oy), side)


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
