"""When the field player leaves a state: one guard per state of Table I, producing an event.

A guard reads the situation and the working memory and returns (event, cause) or None; the cause
holds the percept values that decided, for the transition log. Guards never choose motions: that
is the actions' part (field_player_actions.py).
"""

from __future__ import annotations

import math
from typing import Callable

from robotstadium.behavior import kick_plan
from robotstadium.behavior.field_player_config import FieldPlayerConfig
from robotstadium.behavior.fsm import CauseValue
from robotstadium.behavior.geometry import Point, detour_waypoint, kick_direction_rad
from robotstadium.behavior.situation import BehaviorMemory, Situation
from robotstadium.field import FieldConfig

Fired = tuple[str, dict[str, CauseValue]]
Guard = Callable[[Situation, BehaviorMemory, FieldPlayerConfig, FieldConfig], "Fired | None"]


def _deg(angle_rad: float) -> float:
    return round(math.degrees(angle_rad), 2)


def ball_cause(s: Situation) -> dict[str, CauseValue]:
    if s.ball_rel is None:
        return {"ball_age_s": round(s.ball_age_s, 3)}
    x, y = s.ball_rel
    return {"ball_x_m": round(x, 3), "ball_y_m": round(y, 3), "ball_distance_m": round(math.hypot(x, y), 3),
            "ball_age_s": round(s.ball_age_s, 3)}


def pass_done(s: Situation, m: BehaviorMemory, c: FieldPlayerConfig) -> bool:
    """The current head sweep pass is over (or reports no progress for too long)."""
    # The first ticks of a phase may still carry the previous sweep's index: wait for the reset.
    if s.time_s - m.pass_started_s < 0.2:
        return False
    return s.motion.sweep_index >= m.sweep_target or s.time_s - m.pass_started_s > c.sweep_pass_timeout_s


def turn_done(s: Situation, m: BehaviorMemory, c: FieldPlayerConfig) -> bool:
    return s.motion_finished(m.request_id) or s.phase_time_s > c.turn_timeout_s


def fallen_cause(s: Situation, m: BehaviorMemory, c: FieldPlayerConfig, getting_up: bool) -> dict | None:
    """The robot lies on the ground. While getting up, only once the get-up has ended with it still down."""
    if not s.fallen:
        return None
    if getting_up and not (s.motion_finished(m.request_id) or s.time_in_state_s > c.get_up_timeout_s):
        return None
    return {"fallen": s.motion.fallen}


def stood_up_cause(s: Situation, m: BehaviorMemory, c: FieldPlayerConfig) -> dict | None:
    if s.motion.fallen != "upright":
        return None
    if s.motion_finished(m.request_id) and s.phase_time_s > 0.05:
        return {"motion": s.motion.motion, "fallen": s.motion.fallen}
    if s.time_in_state_s > c.get_up_timeout_s:
        return {"motion": s.motion.motion, "fallen": s.motion.fallen, "timeout": True}
    return None


def ball_seen_in_state(s: Situation) -> bool:
    return s.ball_rel is not None and s.ball_age_s <= s.time_in_state_s


def fallen(s: Situation, m: BehaviorMemory, c: FieldPlayerConfig, field: FieldConfig) -> Fired | None:
    """T12 from any state, E8 included."""
    cause = fallen_cause(s, m, c, getting_up=s.state == "E8")
    return ("T12", cause) if cause else None


def posts_classification(m: BehaviorMemory) -> str:
    sides = set(m.posts)
    return {frozenset(): "none", frozenset({"left"}): "left_only", frozenset({"right"}): "right_only"}.get(
        frozenset(sides), "both")


def leave_e1(s, m, c, field) -> Fired | None:
    if "left" in m.posts and "right" in m.posts:
        left, right = m.posts["left"], m.posts["right"]
        return "T2", {"posts": "both", "left_bearing_deg": _deg(left.bearing_rad),
                      "left_head_yaw_deg": _deg(left.head_yaw_rad), "right_bearing_deg": _deg(right.bearing_rad),
                      "right_head_yaw_deg": _deg(right.head_yaw_rad)}
    if m.phase == "sweep" and pass_done(s, m, c):
        return "T1", {"posts": posts_classification(m), "sweep_index": s.motion.sweep_index}
    return None


def leave_e2(s, m, c, field) -> Fired | None:
    if m.located is None:
        if s.time_in_state_s > c.localize_timeout_s:
            # Nothing fixes the pose: go on all the same, the ball is seen relative to the robot.
            return "T3", {"source": "none", "posts": posts_classification(m)}
        return None
    p = m.located
    return "T3", {"source": m.located_source, "x_m": round(p.x_m, 3), "y_m": round(p.y_m, 3),
                  "theta_deg": _deg(p.theta_rad)}


def leave_e3(s, m, c, field) -> Fired | None:
    if ball_seen_in_state(s):
        return "T5", ball_cause(s)
    if m.phase == "sweep" and pass_done(s, m, c):
        return "T4", {"attempt": m.attempts, "sweep_index": s.motion.sweep_index}
    return None


def leave_e4(s, m, c, field) -> Fired | None:
    if s.ball_rel is None:
        return None
    return ("T7" if math.hypot(*s.ball_rel) < c.ball_close_m else "T6"), ball_cause(s)


def _lost(s: Situation, c: FieldPlayerConfig) -> Fired | None:
    if s.ball_rel is None:
        return "T8", ball_cause(s)
    if s.ball_missed_s > c.ball_missed_lost_s:
        return "T8", {**ball_cause(s), "missed_in_view_s": round(s.ball_missed_s, 3)}
    near = math.hypot(*s.ball_rel) < c.ball_near_feet_m
    return ("T8", ball_cause(s)) if s.ball_age_s > (c.ball_lost_near_feet_s if near else c.ball_lost_s) else None


def leave_e5(s, m, c, field) -> Fired | None:
    lost = _lost(s, c)
    if lost:
        return lost
    bx, by = s.ball_rel
    distance = math.hypot(bx, by)
    if (distance < c.ball_at_feet_m and abs(math.atan2(by, bx)) < c.ball_at_feet_bearing_rad
            and not (distance > c.detour_pass_m and _detouring(s, c, field))):
        return "T9", ball_cause(s)
    return None


def _detouring(s: Situation, c: FieldPlayerConfig, field: FieldConfig) -> bool:
    """E5 is still walking round the ball from its goal side: passing it is not arriving at it
    (E6 then turned up to 130 deg beside the ball, 4-10 s of side steps)."""
    if s.pose is None or s.ball_field is None:
        return False
    return detour_ahead((s.pose.x_m, s.pose.y_m), s.ball_field, c, field, s.attack_colour)


def detour_ahead(robot: Point, ball: Point, c: FieldPlayerConfig, field: FieldConfig, colour: str) -> bool:
    """The robot is on the ball's goal side: the approach leads round the ball first."""
    direction = kick_direction_rad(ball, field, colour)
    return detour_waypoint(robot, ball, direction, c.approach_behind_m, c.detour_radius_m) is not None


def leave_e6(s, m, c, field) -> Fired | None:
    lost = _lost(s, c)
    if lost or m.phase != "approach":
        return lost
    # positioned on a remembered ball: wait to see it (or lose it: T8). Without the bottom camera
    # a ball at the feet cannot be seen at all, and only the memory is left.
    fresh_s = c.kick_sighting_within_s if m.bottom_camera_ok is not False else c.ball_lost_near_feet_s
    if s.ball_age_s > fresh_s:
        return None
    heading_error = kick_plan.positioned(s, m, c, field)
    if heading_error is None:
        return None
    return "T10", {**ball_cause(s), "heading_error_deg": _deg(heading_error), "style": m.kick_style,
                   "post_correction_deg": _deg(m.heading_correction_rad)}


def leave_e7(s, m, c, field) -> Fired | None:
    if s.motion_finished(m.request_id) and s.phase_time_s > 0.05:
        return "T11", {"foot": m.kick_foot, "style": m.kick_style, "motion": s.motion.motion}
    if s.time_in_state_s > c.kick_timeout_s:
        return "T11", {"foot": m.kick_foot, "style": m.kick_style, "timeout": True}
    return None


def leave_e8(s, m, c, field) -> Fired | None:
    cause = stood_up_cause(s, m, c)
    return ("T13", cause) if cause else None


GUARDS: dict[str, Guard] = {"E1": leave_e1, "E2": leave_e2, "E3": leave_e3, "E4": leave_e4,
                            "E5": leave_e5, "E6": leave_e6, "E7": leave_e7, "E8": leave_e8}
