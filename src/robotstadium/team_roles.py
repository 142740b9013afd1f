"""Striker and supporter, agreed over team messages so that both field players do not chase the ball.

Every field player computes the same rule from the same data (its own claim and the claims its
teammates broadcast), so they agree without a negotiation: the striker is the field player with
the smallest time to the ball, counting a bonus for whoever claims the striker role now (so the
role does not flap between two robots at nearly the same distance); ties go to the lower player
number. A fallen robot is never chosen while another one is up. With no teammate heard, a field
player is its own striker: the paper's single-player automaton.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Iterable

from robotstadium.behavior.walk_control import WalkControlConfig
from robotstadium.gamecontroller.team_message import RoleIntent, TeamMessage
from robotstadium.representations import BallEstimate, RobotPose
from robotstadium.geometry import wrap_rad

NO_BALL_TIME_S = 60.0  # the time to the ball of a robot that does not know where it is


@dataclass(frozen=True)
class RoleConfig:
    #: the current striker keeps the role unless another is this much faster to the ball
    striker_bonus_s: float = 2.0
    walk_speed_mps: float = 0.12  # what the walk does on the way to the ball (slow: no falls)
    turn_speed_radps: float = 0.4
    support_distance_m: float = 1.0  # behind the ball, towards our own goal *(choice)*
    support_side_offset_m: float = 0.6  # and to the side with more room
    support_max_abs_x_m: float = 2.0  # in front of the goal areas (2.4 m out): the keeper's
    support_max_abs_y_m: float = 1.6
    team_ball_max_age_s: float = 3.0  # a teammate's ball this fresh stands in for our own


#: slow and turn-then-walk: the walk falls at >= 0.30 m/s and in fast curves (SPEC 4a)
CAUTIOUS_WALK = replace(WalkControlConfig(), max_vx_mps=0.15, max_vy_mps=0.05, max_vtheta_radps=0.45,
                        turn_gain_per_s=0.8, walk_heading_gate_rad=math.radians(25.0))


@dataclass(frozen=True)
class TeamTuning:
    """What the match player tunes above the role automata (configuration key behavior.team)."""

    #: the role automata and the layer's own walks are this cautious in a match: a fall costs a
    #: removal while get-ups are weak
    walk: WalkControlConfig = field(default_factory=lambda: CAUTIOUS_WALK)
    roles: RoleConfig = field(default_factory=RoleConfig)
    #: forward every GameController packet heard to the teammates: with half the packets lost, a
    #: robot alone misses four in a row (2 s) about once in 16 state changes
    relay_gamecontroller_packets: bool = True
    #: a stand asked for while walking faster than this first slows the walk down at the walk's
    #: own rates: the walk's stop puts the feet together within a step, and from full speed that
    #: toppled robots
    stop_below_mps: float = 0.03
    stop_below_radps: float = 0.15


@dataclass(frozen=True)
class RoleClaim:
    player: int
    time_to_ball_s: float
    claims_striker: bool
    fallen: bool


def time_to_ball_s(pose: RobotPose, ball: BallEstimate, upright: bool, config: RoleConfig = RoleConfig()) -> float:
    """Walking time to the ball plus turning time to face it; NO_BALL_TIME_S when unknown or lying."""
    if not (ball.valid and pose.valid and upright):
        return NO_BALL_TIME_S
    dx, dy = ball.x_m - pose.x_m, ball.y_m - pose.y_m
    bearing = wrap_rad(math.atan2(dy, dx) - pose.theta_rad)
    t = math.hypot(dx, dy) / config.walk_speed_mps + abs(bearing) / config.turn_speed_radps
    return min(NO_BALL_TIME_S, t)


def choose_striker(claims: Iterable[RoleClaim], config: RoleConfig = RoleConfig()) -> int | None:
    """The player number of the striker among the field players' claims (None: no claims)."""
    claims = list(claims)
    up = [c for c in claims if not c.fallen] or claims
    if not up:
        return None
    best = min(up, key=lambda c: (c.time_to_ball_s - (config.striker_bonus_s if c.claims_striker else 0.0), c.player))
    return best.player


def claims_from_messages(messages: dict[int, TeamMessage], goalkeeper: int) -> list[RoleClaim]:
    """Teammates' claims, the goalkeeper left out (it never leaves its area to strike)."""
    return [RoleClaim(p, m.time_to_ball_s, m.role == RoleIntent.STRIKER, m.fallen)
            for p, m in messages.items() if p != goalkeeper]


def team_ball(own: BallEstimate, messages: dict[int, TeamMessage], time_s: float,
              config: RoleConfig = RoleConfig()) -> BallEstimate:
    """Our own ball if we know it, else the freshest one a teammate saw (same field frame)."""
    if own.valid:
        return own
    fresh = [m for m in messages.values() if m.ball_valid and m.ball_age_s <= config.team_ball_max_age_s]
    if not fresh:
        return own
    m = min(fresh, key=lambda m: m.ball_age_s)
    return BallEstimate(m.ball_x_m, m.ball_y_m, std_m=0.3, last_seen_s=time_s - m.ball_age_s, valid=True)


def support_target(ball_xy: tuple[float, float], own_goal_x_m: float,
                   config: RoleConfig = RoleConfig()) -> tuple[float, float, float]:
    """(x, y, heading) behind the ball towards our goal, off to the roomier side, facing the ball."""
    bx, by = ball_xy
    gx, gy = own_goal_x_m, 0.0
    d = math.hypot(gx - bx, gy - by)
    ux, uy = ((gx - bx) / d, (gy - by) / d) if d > 1e-6 else (math.copysign(1.0, gx), 0.0)
    side = -1.0 if by > 0 else 1.0  # towards the middle of the field, where there is more room
    x = bx + ux * config.support_distance_m
    y = by + uy * config.support_distance_m + side * config.support_side_offset_m
    x = max(-config.support_max_abs_x_m, min(config.support_max_abs_x_m, x))
    y = max(-config.support_max_abs_y_m, min(config.support_max_abs_y_m, y))
    return x, y, math.atan2(by - y, bx - x)
