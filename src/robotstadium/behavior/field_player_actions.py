"""What the field player does in each state of Table I: one action per state -> MotionRequest.

`enter` prepares a state's bookkeeping when an event leads into it; the action then runs every
tick the state lasts. Internal phases (sweep, then turn; look for the post, then step) are the
actions' own business: the automaton sees only the paper's events.
"""

from __future__ import annotations

import math
from typing import Callable

from robotstadium.behavior import head, kick_plan
from robotstadium.behavior.kick_approach import kick_request, paper_walk, step_to_kick, walk, walk_to_point
from robotstadium.behavior.field_player_config import FieldPlayerConfig
from robotstadium.behavior.field_player_guards import detour_ahead, turn_done
from robotstadium.behavior.geometry import (Point, direction_rad, detour_waypoint, field_to_robot, kick_direction_rad,
                                            post_heading_correction_rad, wrap_rad)
from robotstadium.behavior.situation import BehaviorMemory, Situation
from robotstadium.behavior.walk_control import planned_turn_rad, walk_velocities
from robotstadium.field import FieldConfig
from robotstadium.representations import HeadRequest, MotionRequest

Action = Callable[[Situation, BehaviorMemory, FieldPlayerConfig, FieldConfig], MotionRequest]
LEVEL_HEAD = HeadRequest(kind="fixed", yaw_rad=0.0, pitch_rad=0.0)


def _images_per_event(c: FieldPlayerConfig) -> int:
    """How many sweep positions one T1 or T4 stands for: one image, or a whole pass."""
    return 1 if c.search_events == "per_image" else c.sweep_positions_per_pass


def _start_sweep(s: Situation, m: BehaviorMemory, c: FieldPlayerConfig) -> None:
    m.start_phase("sweep", s.time_s)
    m.sweep_target, m.pass_started_s = _images_per_event(c), s.time_s


def _next_image(s: Situation, m: BehaviorMemory, c: FieldPlayerConfig) -> bool:
    """The sweep goes on with its next position (or pass): no new request. False when a whole
    pass is over and the search's own step (a turn, a step out) comes first."""
    pass_over = m.sweep_target % c.sweep_positions_per_pass == 0
    if c.search_events == "per_image" and not pass_over:
        m.sweep_target += 1
        m.pass_started_s = s.time_s
        return True
    return False


def _continue_sweep(s: Situation, m: BehaviorMemory, c: FieldPlayerConfig) -> None:
    m.sweep_target += _images_per_event(c)
    m.pass_started_s = s.time_s


def enter(state: str, event: str | None, s: Situation, m: BehaviorMemory, c: FieldPlayerConfig,
          field: FieldConfig) -> None:
    if state not in ("E6", "E7"):
        m.heading_correction_rad = 0.0  # the first post's correction holds for one kick only
    if state in ("E1", "E3") and event in ("T1", "T4") and _next_image(s, m, c):
        return
    if state == "E7":
        m.plan_ball = None  # after a kick the walk to the ball is a new plan, not a replan
    if (state == "E1" and event == "T1" and c.goal_search_step_out
            and (m.attempts + 1) % c.goal_search_step_out_every == 0):
        # Several sweeps and turns without both posts: from where it stands the robot may never
        # see them apart (on the goal line's extension they are one behind the other, seed
        # 100041 swept 9 times). A few steps towards the field's middle give another view.
        m.attempts += 1
        m.start_phase("step_out", s.time_s)
        m.step_out_target = step_out_target(s, c)
        m.posts.clear()  # their bearings were carried for turns in place only
        m.sideless_post = None
    elif state == "E1" and event == "T1" and not c.goal_search_body_turn:
        m.attempts += 1
        _continue_sweep(s, m, c)  # the paper's E1: sweep again, and again
    elif state == "E1" and event == "T1":
        m.attempts += 1
        # Turn towards the post not yet seen: with only the left post the goal extends right.
        sign = -1.0 if set(m.posts) == {"left"} else 1.0
        m.start_phase("turn", s.time_s)
        m.turn_rad = planned_turn_rad(sign * c.goal_search_turn_rad, c.walk)
    elif state == "E1":
        if event in ("T11", "T13"):  # a kick or a get-up has just ended: settle before walking
            m.no_walk_until_s = s.time_s + c.settle_after_motion_s
        m.posts.clear()
        m.sideless_post = None
        m.located, m.attempts = None, 0
        _start_sweep(s, m, c)
    elif state == "E2":
        m.located, m.located_source = None, "none"
        m.start_phase("localize", s.time_s)
    elif state == "E3" and event == "T4":
        m.attempts += 1
        if m.attempts % c.ball_passes_before_turn == 0:
            m.start_phase("turn", s.time_s)
            m.turn_rad = planned_turn_rad(c.ball_search_turn_rad, c.walk)
        else:  # the motion's sweep goes on with its next pass, 30 deg lower: no new request
            _continue_sweep(s, m, c)
    elif state == "E3":
        m.attempts = 0
        if s.ball_rel is not None and s.ball_age_s < c.ball_recall_s:
            m.start_phase("recall", s.time_s)  # seen during E1's sweep: look there first
        else:
            _start_sweep(s, m, c)
    elif state == "E5":
        m.start_phase("walk", s.time_s)
        rest = ball_rest_point(s, c, field)
        if m.plan_ball is not None and rest is not None and math.dist(m.plan_ball, rest) > c.replan_distance_m:
            m.replans += 1  # found elsewhere than the last plan had it: a new path
        m.plan_ball = rest
    elif state == "E6":
        m.kick_style, m.kick_side_sign = kick_plan.choose_style(s, c, field)
        m.kick_foot = kick_plan.choose_foot(m.kick_style, m.kick_side_sign, s.ball_rel)
        m.heading_correction_rad, m.positioned_since_s, m.settled, m.fine_request_id = 0.0, None, False, -1
        m.start_phase("look_post" if s.pose is not None else "approach", s.time_s)
    elif state == "E7":
        m.kick_foot = kick_plan.choose_foot(m.kick_style, m.kick_side_sign, s.ball_rel)
        m.start_phase("kick", s.time_s)
    else:  # E4, E8
        m.start_phase({"E4": "decide", "E8": "get_up"}[state], s.time_s)


def _search(s: Situation, m: BehaviorMemory, c: FieldPlayerConfig, look: HeadRequest,
            turn_head: HeadRequest) -> MotionRequest:
    if m.phase == "turn":
        if not turn_done(s, m, c):
            return MotionRequest("turn", dtheta_rad=m.turn_rad, head=turn_head, request_id=m.request_id)
        _start_sweep(s, m, c)
    return MotionRequest("stand", head=look, request_id=m.request_id)


def step_out_target(s: Situation, c: FieldPlayerConfig) -> tuple[float, float, float]:
    """(dx, dy, dtheta) of a walk towards the field's centre by goal_search_step_out_m, as far
    as the robot's own pose tells where that is; straight ahead without a pose."""
    if s.pose is None:
        return c.goal_search_step_out_m, 0.0, 0.0
    cx, cy = field_to_robot(s.pose, 0.0, 0.0)
    distance = math.hypot(cx, cy)
    if distance < 1e-6:
        return c.goal_search_step_out_m, 0.0, 0.0
    step = min(c.goal_search_step_out_m, distance)
    return cx / distance * step, cy / distance * step, planned_turn_rad(math.atan2(cy, cx), c.walk)


def act_e1(s, m, c, field) -> MotionRequest:
    if m.phase == "step_out":
        if not turn_done(s, m, c):
            dx, dy, dtheta = m.step_out_target
            return MotionRequest("walk_to", dx_m=dx, dy_m=dy, dtheta_rad=dtheta, head=LEVEL_HEAD,
                                 request_id=m.request_id)
        _start_sweep(s, m, c)
    return _search(s, m, c, head.goal_sweep(c), LEVEL_HEAD)


def act_e2(s, m, c, field) -> MotionRequest:
    # The triangulation itself is FieldPlayerBehavior's call of its injected function.
    return MotionRequest("stand", head=HeadRequest(kind="keep"), request_id=m.request_id)


def act_e3(s, m, c, field) -> MotionRequest:
    # During the turn the bottom camera looks at the feet: the one place the sweeps do not see.
    feet = HeadRequest(kind="fixed", pitch_rad=c.feet_look_pitch_rad, camera="CameraBottom")
    if m.phase == "recall":
        if s.phase_time_s <= c.ball_recall_look_s and s.ball_rel is not None:
            look = head.look_at(s.ball_rel, head.ball_camera_for(math.hypot(*s.ball_rel), m, c))
            return MotionRequest("stand", head=look, request_id=m.request_id)
        _start_sweep(s, m, c)
    return _search(s, m, c, head.ball_sweep(c), feet)


def act_e4(s, m, c, field) -> MotionRequest:
    return MotionRequest("stand", head=head.follow_ball(s, m, c), request_id=m.request_id)


def _approach_target(robot, ball, c: FieldPlayerConfig, field: FieldConfig, colour: str) -> tuple[float, float]:
    """E5's goal: a point behind the ball on the kick line, or first a detour around the ball.
    The point leads the robot: farther behind the ball while the robot is far, it slides towards
    the ball as the robot comes near, so the path curves onto the kick line and ends on it facing
    the goal (E6 then has little left to turn)."""
    direction = kick_direction_rad(ball, field, colour)
    detour = detour_waypoint(robot, ball, direction, c.approach_behind_m, c.detour_radius_m)
    if detour is not None:
        return detour
    lead = min(c.approach_lead_max_m, c.approach_lead_fraction * max(0.0, math.dist(robot, ball) - c.approach_behind_m))
    behind = c.approach_behind_m + lead
    return (ball[0] - behind * math.cos(direction), ball[1] - behind * math.sin(direction))


def ball_rest_point(s: Situation, c: FieldPlayerConfig, field: FieldConfig) -> Point | None:
    """Where the ball will come to rest: a rolling ball (the ball filter's velocity) decelerates
    at the ball's rolling deceleration; a ball at rest is where it lies."""
    if s.ball_field is None:
        return None
    vx, vy = s.ball_velocity_mps
    speed = math.hypot(vx, vy)
    if speed < c.ball_rolling_mps:
        return s.ball_field
    run_m = speed / (2.0 * field.ball.rolling_deceleration_mps2)  # v^2 / 2a, per unit of v
    x, y = s.ball_field[0] + vx * run_m, s.ball_field[1] + vy * run_m
    return (min(max(x, -field.half_length_m), field.half_length_m), min(max(y, -field.half_width_m), field.half_width_m))


def act_e5(s, m, c, field) -> MotionRequest:
    look = head.follow_ball(s, m, c)
    if s.ball_rel is None:
        return MotionRequest("stand", head=look, request_id=m.request_id)
    if s.pose is None or s.ball_field is None:  # never localised: straight at the ball
        return _walk_at(s, m, c, s.ball_rel, None, look)
    robot = (s.pose.x_m, s.pose.y_m)
    target = _approach_target(robot, m.plan_ball, c, field, s.attack_colour) if m.plan_ball else None
    # The plan ends behind where the ball will rest; replan when that has moved away from the
    # plan (a moved ball, a rolling one), or when the plan's end is reached with the ball still
    # not at the feet (it crept on while the robot walked).
    rest = ball_rest_point(s, c, field)
    moved = target is not None and math.dist(m.plan_ball, rest) > c.replan_distance_m
    if target is None or moved or math.dist(robot, target) < c.replan_arrived_m:
        m.replans += moved  # counted: the ball was moved (or rolled) away from the plan
        m.plan_ball = rest
        target = _approach_target(robot, m.plan_ball, c, field, s.attack_colour)
    direction = kick_direction_rad(m.plan_ball, field, s.attack_colour)
    target_rel, heading = field_to_robot(s.pose, *target), wrap_rad(direction - s.pose.theta_rad)
    if math.hypot(*target_rel) < c.replan_arrived_m and math.hypot(*s.ball_rel) > c.ball_at_feet_m + c.inconsistent_m:
        # At the plan's end with the ball still far: pose and ball disagree; trust the ball.
        target_rel, heading = s.ball_rel, None
    elif c.walk.walk_rule == "closed_loop" and c.approach_walk == "walk_to":
        if detour_ahead(robot, m.plan_ball, c, field, s.attack_colour):
            heading = math.atan2(target_rel[1], target_rel[0])  # round the ball facing the way
        return walk_to_point(s, m, c, target, heading, look)
    return _walk_at(s, m, c, target_rel, heading, look)


def _walk_at(s, m, c, target_rel, heading: float | None, look: HeadRequest) -> MotionRequest:
    if c.walk.walk_rule == "paper":
        return paper_walk(s, m, target_rel, look, c.walk)
    vx, vy, vth = walk_velocities(target_rel, heading, c.walk)
    return walk(s, m, vx, vy, vth, look, c.walk)


def _look_for_first_post(s, m, c, field) -> MotionRequest | None:
    """E6's first step (paper IV.B): find the nearer post and correct the heading with it."""
    posts = field.goal_posts(s.attack_colour)
    bearings = {side: wrap_rad(direction_rad((s.pose.x_m, s.pose.y_m), xy) - s.pose.theta_rad)
                for side, xy in posts.items()}
    first = min(bearings, key=lambda side: abs(bearings[side]))
    # A post labelled as the other side is never taken for the first one; of the rest, the nearest
    # in bearing to where the first post should be.
    candidates = [p for p in s.posts_seen if p.side in (first, "unknown")]
    for seen in sorted(candidates, key=lambda p: abs(wrap_rad(p.bearing_rad - bearings[first]))):
        correction = post_heading_correction_rad(s.pose, posts[first], seen.bearing_rad)
        if abs(correction) < c.max_post_correction_rad:
            m.heading_correction_rad = correction
        break
    if s.posts_seen or s.phase_time_s > c.post_look_s:
        m.start_phase("approach", s.time_s)
        return None
    return MotionRequest("stand", head=HeadRequest(kind="fixed", yaw_rad=bearings[first]), request_id=m.request_id)


def act_e6(s, m, c, field) -> MotionRequest:
    if m.phase == "look_post":
        looking = _look_for_first_post(s, m, c, field)
        if looking is not None:
            return looking
    return step_to_kick(s, m, c, field)


def act_e7(s, m, c, field) -> MotionRequest:
    return kick_request(s, m, c)


def act_e8(s, m, c, field) -> MotionRequest:
    return MotionRequest("get_up", head=LEVEL_HEAD, request_id=m.request_id)


ACTIONS: dict[str, Action] = {"E1": act_e1, "E2": act_e2, "E3": act_e3, "E4": act_e4,
                              "E5": act_e5, "E6": act_e6, "E7": act_e7, "E8": act_e8}
