"""Where a robot stands while a set piece is positioned (sub-mode 1, SPEC 7a).

The team that takes the piece sends its striker behind the ball, facing the goal it attacks; its
other robots stay where they are. The defending team keeps its distance: a robot nearer to the
ball than that walks out to a spot between the ball and its own goal, facing the ball; a robot
already far enough stays. Pure functions of the robot's own world model (field frame).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from robotstadium.field import DEFAULT_FIELD, FieldConfig
from robotstadium.geometry import wrap_rad

Spot = tuple[float, float, float]  # x (m), y (m), heading (rad), field frame


@dataclass(frozen=True)
class SetPieceConfig:
    #: Humanoid League Kid-size rules: opponents keep 0.75 m from the ball at a set piece
    keep_distance_m: float = 0.75
    #: a defender walks out this much further than the limit (its own estimate is not exact)
    keep_distance_margin_m: float = 0.25
    #: the taker stands this far behind the ball: the field player's automaton starts its kick
    #: approach from there once the piece is executed
    taker_behind_ball_m: float = 0.35
    #: the taker at its spot within this distance and heading tells the GameController it is ready
    ready_within_m: float = 0.15
    ready_within_rad: float = 0.35


def taker_spot(ball_xy: tuple[float, float], attack_positive_x: bool, field: FieldConfig = DEFAULT_FIELD,
               config: SetPieceConfig = SetPieceConfig()) -> Spot:
    """Behind the ball on the line from the goal we attack through the ball, facing that goal."""
    gx = field.half_length_m if attack_positive_x else -field.half_length_m
    bx, by = ball_xy
    heading = math.atan2(0.0 - by, gx - bx)
    x = bx - config.taker_behind_ball_m * math.cos(heading)
    y = by - config.taker_behind_ball_m * math.sin(heading)
    return (*_inside(x, y, field), heading)


def defender_spot(pose_xy: tuple[float, float], ball_xy: tuple[float, float], attack_positive_x: bool,
                  field: FieldConfig = DEFAULT_FIELD, config: SetPieceConfig = SetPieceConfig()) -> Spot | None:
    """Out of the ball's circle between the ball and our goal, facing the ball; None: far enough."""
    bx, by = ball_xy
    if math.dist(pose_xy, ball_xy) >= config.keep_distance_m:
        return None
    own_goal_x = -field.half_length_m if attack_positive_x else field.half_length_m
    d = math.hypot(own_goal_x - bx, by)
    ux, uy = ((own_goal_x - bx) / d, -by / d) if d > 1e-6 else (math.copysign(1.0, own_goal_x), 0.0)
    reach = config.keep_distance_m + config.keep_distance_margin_m
    x, y = _inside(bx + ux * reach, by + uy * reach, field)
    return x, y, math.atan2(by - y, bx - x)


def at_spot(pose: tuple[float, float, float], spot: Spot, config: SetPieceConfig = SetPieceConfig()) -> bool:
    turn = wrap_rad(spot[2] - pose[2])
    return math.dist(pose[:2], spot[:2]) < config.ready_within_m and abs(turn) < config.ready_within_rad


def _inside(x: float, y: float, field: FieldConfig) -> tuple[float, float]:
    # a spot beyond the lines (a corner kick's taker) is pulled back onto the field
    limit_x, limit_y = field.half_length_m - 0.1, field.half_width_m - 0.1
    return max(-limit_x, min(limit_x, x)), max(-limit_y, min(limit_y, y))
