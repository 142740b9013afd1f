"""The referee's view of the ball (ground truth): goals and the ball leaving the field.

Kid-size 2010 rules, simplified where the rules need a human (written down here so that the run,
the evaluation and the match all apply the same ones):
- goal: the whole ball has crossed the goal line between the posts and under the crossbar;
- out over a touch line: throw-in, the ball placed back 0.3 m inside the touch line, 1 m behind
  the point where it left (towards the goal of the team that touched it last);
- out over a goal line without a goal: if the attackers touched it last a goal kick (ball on the
  front corner of the goal area on that side), else a corner kick (ball on the corner of the field,
  0.3 m inside both lines).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

from robotstadium.field import FieldConfig

BallEventKind = Literal["goal_yellow", "goal_blue", "throw_in", "goal_kick", "corner_kick"]
PLACE_INSIDE_M = 0.3
#: a robot whose centre is this close to the ball's touched it (the foot reaches about 0.17 m
#: ahead of the torso's centre, plus the ball's radius): who touched last decides set pieces
BALL_TOUCH_DISTANCE_M = 0.2


@dataclass(frozen=True)
class BallEvent:
    kind: BallEventKind
    time_s: float
    x_m: float  # where the ball left the field or entered the goal
    y_m: float
    replace_xy_m: tuple[float, float] | None  # where the referee puts the ball back (None for goals)


def goal_scored(cfg: FieldConfig, x_m: float, y_m: float, z_m: float) -> str | None:
    """'yellow' or 'blue' (the goal the ball is in), or None."""
    r = cfg.ball.radius_m
    inner_half = cfg.goal_inner_width_m / 2
    under_bar = z_m + r < cfg.goal_crossbar_height_m - cfg.goal_post_diameter_m
    if abs(y_m) < inner_half - r and under_bar and abs(x_m) > cfg.half_length_m + r:
        return "yellow" if x_m > 0 else "blue"
    return None


def ball_out(cfg: FieldConfig, time_s: float, x_m: float, y_m: float, z_m: float,
             last_touch_attacks: str | None) -> BallEvent | None:
    """The event when the whole ball is outside the field, or None.

    `last_touch_attacks` is the goal colour attacked by the team that touched the ball last.
    """
    goal = goal_scored(cfg, x_m, y_m, z_m)
    if goal is not None:
        return BallEvent(f"goal_{goal}", time_s, x_m, y_m, None)  # type: ignore[arg-type]
    r = cfg.ball.radius_m
    hl, hw = cfg.half_length_m, cfg.half_width_m
    if abs(x_m) > hl + r:
        end = "yellow" if x_m > 0 else "blue"
        sy = 1.0 if y_m >= 0 else -1.0
        sx = 1.0 if x_m > 0 else -1.0
        if last_touch_attacks == end or last_touch_attacks is None:
            spot = (sx * (hl - cfg.goal_area_depth_m), sy * cfg.goal_area_width_m / 2)
            return BallEvent("goal_kick", time_s, x_m, y_m, spot)
        return BallEvent("corner_kick", time_s, x_m, y_m, (sx * (hl - PLACE_INSIDE_M), sy * (hw - PLACE_INSIDE_M)))
    if abs(y_m) > hw + r:
        back = -1.0 if last_touch_attacks in (None, "yellow") else 1.0
        x_back = max(-hl + PLACE_INSIDE_M, min(hl - PLACE_INSIDE_M, x_m + back * 1.0))
        y_in = math.copysign(hw - PLACE_INSIDE_M, y_m)
        return BallEvent("throw_in", time_s, x_m, y_m, (x_back, y_in))
    return None
