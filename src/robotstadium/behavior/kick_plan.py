"""The kick: which style and foot, where the ball must sit, and the stance that puts it there.

The kick direction is from the ball to the goal centre (geometry.kick_direction_rad). Where the
ball must lie for each kick, and where it then goes, is the motion layer's measurement (`c.kicks`). A
forward kick faces the kick direction with the ball in front of the kicking foot; when the goal lies about
90 deg to the side as the robot arrives at the ball, the side kick with the inside of the foot
saves the turn (paper V.A.4).
"""

from __future__ import annotations

import math

from robotstadium.behavior.field_player_config import FieldPlayerConfig
from robotstadium.behavior.geometry import Point, kick_aim, kick_direction_rad, kick_stance, wrap_rad
from robotstadium.behavior.situation import BehaviorMemory, Situation
from robotstadium.field import FieldConfig
from robotstadium.motion.kicks import KickGeometry
from robotstadium.representations import RobotPose


def choose_style(s: Situation, c: FieldPlayerConfig, field: FieldConfig) -> tuple[str, float]:
    """("forward", 0) or ("side", +1 when the kick goes to the robot's left, -1 to its right)."""
    if not c.side_kick_enabled or s.pose is None or s.ball_field is None:
        return "forward", 0.0
    relative = wrap_rad(kick_direction_rad(s.ball_field, field, s.attack_colour) - s.pose.theta_rad)
    if abs(abs(relative) - math.pi / 2) < c.side_kick_window_rad:
        return "side", 1.0 if relative > 0 else -1.0
    return "forward", 0.0


def choose_foot(style: str, side_sign: float, ball_rel: Point | None) -> str:
    """Forward: the ball left of the robot's centre line is kicked with the left foot. Side: the
    inside of the right foot pushes the ball to the left, and the other way round."""
    if style == "side":
        return "right" if side_sign > 0 else "left"
    return "left" if ball_rel is not None and ball_rel[1] > 0 else "right"


def _geometry(m: BehaviorMemory, c: FieldPlayerConfig) -> KickGeometry:
    # The motion layer owns its kicks, so it says where the ball must lie for each of them
    # (c.kicks: its measurement, handed in); a left-foot kick is the mirror of the right one.
    g = getattr(c.kicks, m.kick_style)
    if m.kick_foot == "right":
        return g
    return KickGeometry(g.ball_x_m, -g.ball_y_m, -g.direction_rad, g.tolerance_x_m, g.tolerance_y_m)


def ball_target(m: BehaviorMemory, c: FieldPlayerConfig) -> Point:
    """Where the ball must be, robot frame, for the planned kick."""
    g = _geometry(m, c)
    return (g.ball_x_m, g.ball_y_m)


def heading_offset_rad(m: BehaviorMemory, c: FieldPlayerConfig) -> float:
    """Robot heading minus kick direction at the stance: the kick's own direction, negated."""
    return -_geometry(m, c).direction_rad


def stance(s: Situation, m: BehaviorMemory, c: FieldPlayerConfig, field: FieldConfig) -> RobotPose | None:
    """The field pose to stand at for the planned kick, None without a pose or a ball."""
    if s.pose is None or s.ball_field is None:
        return None
    direction = kick_direction_rad(s.ball_field, field, s.attack_colour)
    return kick_stance(s.ball_field, direction, ball_target(m, c), heading_offset_rad(m, c))


def heading_error_rad(s: Situation, m: BehaviorMemory, c: FieldPlayerConfig, field: FieldConfig) -> float:
    """How far the robot must still turn (CCW +) to face the stance heading; 0 without a pose."""
    target = stance(s, m, c, field)
    if target is None or s.pose is None:
        return 0.0
    return wrap_rad(target.theta_rad - s.pose.theta_rad)


def heading_tolerance_rad(s: Situation, c: FieldPlayerConfig, field: FieldConfig) -> float:
    """How far the kick may point off its direction: a ball farther from the goal than a kick
    reaches is kicked towards it anyway and followed, and that kick needs no precision."""
    if s.ball_field is None:
        return c.kick_heading_tolerance_rad
    aim = kick_aim(s.ball_field, field, s.attack_colour)
    far = math.dist(s.ball_field, aim) > c.kick_reach_m
    return c.far_kick_heading_tolerance_rad if far else c.kick_heading_tolerance_rad


def tolerance_error(s: Situation, m: BehaviorMemory, c: FieldPlayerConfig, field: FieldConfig) -> float:
    """The worst kick-stance error (ball along x, along y, heading), each in units of its tolerance (< 1: inside)."""
    if s.ball_rel is None:
        return math.inf
    target, g = ball_target(m, c), _geometry(m, c)
    return max(abs(s.ball_rel[0] - target[0]) / (g.tolerance_x_m * c.kick_tolerance_scale),
               abs(s.ball_rel[1] - target[1]) / (g.tolerance_y_m * c.kick_tolerance_scale),
               abs(heading_error_rad(s, m, c, field)) / heading_tolerance_rad(s, c, field))


def positioned(s: Situation, m: BehaviorMemory, c: FieldPlayerConfig, field: FieldConfig) -> float | None:
    """The heading error once the ball has sat inside the kick tolerances for the hold time,
    with the robot standing still: the last steps of a walk would move the ball off the spot."""
    if not (m.settled and s.motion_finished(m.request_id)) or tolerance_error(s, m, c, field) >= 1.0:
        m.positioned_since_s = None
        return None
    if m.positioned_since_s is None:
        m.positioned_since_s = s.time_s
    if s.time_s - m.positioned_since_s < c.positioned_hold_s:
        return None
    return heading_error_rad(s, m, c, field)
