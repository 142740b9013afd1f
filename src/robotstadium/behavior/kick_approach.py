"""Getting to the ball and kicking it: shared by the field player (E5-E7) and the keeper (G4).

Far from the kick stance the robot walks with velocities, steered every tick towards the stance
(or a detour around the ball). Near it, it asks the motion for `walk_to` steps: a relative target
that the walk reaches to a centimetre on odometry, computed from the ball percept itself, so the
walk's own latency cannot make the last centimetres oscillate. The robot stops, judges the ball's
position once standing still, and steps from the standstill; after each step (or when the ball is
not where the step expects it) it stands and judges again.
"""

from __future__ import annotations

import math

from robotstadium.behavior import head, kick_plan
from robotstadium.behavior.field_player_config import FieldPlayerConfig
from robotstadium.behavior.geometry import Point, carry_point, detour_waypoint, field_to_robot, kick_direction_rad
from robotstadium.behavior.situation import BehaviorMemory, Situation
from robotstadium.behavior.walk_control import WalkControlConfig, paper_leg, planned_turn_rad, walk_velocities
from robotstadium.field import FieldConfig
from robotstadium.representations import HeadRequest, MotionRequest


def _ramp(value: float, previous: float, step: float) -> float:
    return min(max(value, previous - step), previous + step)


def walk(s: Situation, m: BehaviorMemory, vx: float, vy: float, vtheta: float, look: HeadRequest,
         c: WalkControlConfig) -> MotionRequest:
    """A velocity walk: not before the robot has settled after a kick or a get-up, speeding up
    gently (an abrupt start from a standstill topples it backwards), under one request id that is
    renewed when the motion reports it finished (it would ignore the same id from then on)."""
    if s.time_s < m.no_walk_until_s:
        m.walk_command = None
        return MotionRequest("stand", head=look, request_id=m.request_id)
    if m.walk_command is None or m.walk_request_id != m.request_id or s.motion_finished(m.request_id):
        m.new_request()  # a fresh walk (another request came in between), from a standstill
        m.walk_request_id = m.request_id
        m.walk_command, m.walk_command_s = (0.0, 0.0, 0.0), s.time_s
    dt = max(0.0, s.time_s - m.walk_command_s)
    px, py, pth = m.walk_command
    linear, angular = c.accel_mps2 * dt, c.angular_accel_radps2 * dt
    command = (_ramp(vx, px, linear), _ramp(vy, py, linear), _ramp(vtheta, pth, angular))
    m.walk_command, m.walk_command_s = command, s.time_s
    return MotionRequest("walk", *command, head=look, request_id=m.request_id)


def paper_walk(s: Situation, m: BehaviorMemory, target: tuple[float, float], look: HeadRequest,
               c: WalkControlConfig) -> MotionRequest:
    """The paper's gait (walk_rule "paper"): a turn in place to face `target`, or whole steps
    towards it, each leg walked to its end on odometry; then, standing, the next leg is planned
    from what the robot sees now ("stop and look again")."""
    if s.time_s < m.no_walk_until_s:
        m.paper_leg = None
        return MotionRequest("stand", head=look, request_id=m.request_id)
    if m.paper_leg is None or m.paper_leg_request_id != m.request_id or s.motion_finished(m.request_id):
        # less than half a step from the target and from the ball: stand, and look again after it
        m.paper_leg = paper_leg(target, c) or paper_leg(s.ball_rel, c) or ("stand", 0.0, 0.0)
        m.new_request()
        m.paper_leg_request_id = m.request_id
    kind, dx, dtheta = m.paper_leg
    return MotionRequest(kind, dx_m=dx, dtheta_rad=dtheta, head=look, request_id=m.request_id)


def walk_to_point(s, m, c, target: Point, heading: float, look: HeadRequest) -> MotionRequest:
    """A walk to a field point as a walk_to target (E5's approach, E6's way to the stance): the
    walk steers each step at it on odometry and turns by `heading` (relative) on the last ones;
    a new request only when the point has moved (a new id retargets the running walk without
    stopping it)."""
    if s.time_s < m.no_walk_until_s:
        m.approach_goal = None
        return MotionRequest("stand", head=look, request_id=m.request_id)
    dx, dy = field_to_robot(s.pose, *target)
    # Near the point with a large turn left: turn on the spot first. Side steps and a turn of
    # 100-150 deg at once beside the ball fell 6 times in one episode.
    turn_first = math.hypot(dx, dy) < c.turn_first_within_m and abs(heading) > c.turn_first_rad
    if (m.approach_goal is None or m.approach_request_id != m.request_id or s.motion_finished(m.request_id)
            or math.dist(m.approach_goal, target) > c.approach_retarget_m or turn_first != m.approach_turn_first):
        m.new_request()
        m.approach_request_id, m.approach_goal, m.approach_turn_first = m.request_id, target, turn_first
    if m.approach_turn_first:
        return MotionRequest("walk_to", dtheta_rad=heading, head=look, request_id=m.request_id)
    dx, dy = field_to_robot(s.pose, *m.approach_goal)
    return MotionRequest("walk_to", dx_m=dx, dy_m=dy, dtheta_rad=heading, head=look, request_id=m.request_id)


def fine_step_target(s: Situation, m: BehaviorMemory, c: FieldPlayerConfig, field: FieldConfig) -> tuple[float, float, float]:
    """(dx, dy, dtheta) that puts the ball at the kick spot: after turning by dtheta at (dx, dy)
    the ball, seen from there, sits at the target. Solved in the robot frame of now."""
    want = kick_plan.ball_target(m, c)
    dtheta = planned_turn_rad(kick_plan.heading_error_rad(s, m, c, field), c.walk)
    cos, sin = math.cos(dtheta), math.sin(dtheta)
    bx, by = s.ball_rel
    return bx - (cos * want[0] - sin * want[1]), by - (sin * want[0] + cos * want[1]), dtheta


def _stand_and_judge(s, m, look: HeadRequest) -> MotionRequest:
    m.settled, m.settled_s = True, s.time_s
    m.new_request()
    return MotionRequest("stand", head=look, request_id=m.request_id)


def _hold(m: BehaviorMemory, look: HeadRequest) -> MotionRequest:
    """Stand where the last step ended, under the step's own request: a stand request (a new
    kind is a new id) would start the motion's stand transition again, 0.65 s before T10 could fire."""
    if m.fine_request_id != m.request_id:
        return MotionRequest("stand", head=look, request_id=m.request_id)
    dx, dy, dtheta = m.fine_target
    return MotionRequest("walk_to", dx_m=dx, dy_m=dy, dtheta_rad=dtheta, head=look, request_id=m.request_id)


def _start_step(s, m, c, field) -> None:
    m.settled = False
    m.new_request()
    m.fine_request_id = m.request_id
    m.fine_plan_ball, m.fine_plan_odometry, m.fine_started_s = s.ball_rel, s.motion.odometry, s.time_s
    m.fine_target = fine_step_target(s, m, c, field)


def _fine_step(s, m, c, field, look: HeadRequest) -> MotionRequest:
    """Step, judge, step: a walk_to step (dx, dy and the turn at once, closed on odometry) from
    the ball percept, asked for at once even while walking; the ball's position is judged when
    the step has ended and the robot stands (the walk sways the torso by centimetres)."""
    if m.settled:
        if (not s.motion_finished(m.request_id) or kick_plan.tolerance_error(s, m, c, field) < 1.0
                or s.time_s - m.settled_s < c.fine_judge_after_s):
            # still settling, or on the spot: kick_plan.positioned fires T10 after the hold time
            return _hold(m, look)
        _start_step(s, m, c, field)  # off the spot: one step from here
    elif m.fine_request_id != m.request_id:
        if not c.step_while_walking:
            return _stand_and_judge(s, m, look)  # just came near, walking: stop first
        _start_step(s, m, c, field)
    expected = carry_point(m.fine_plan_ball, m.fine_plan_odometry, s.motion.odometry)
    ball_moved = math.dist(expected, s.ball_rel) > c.fine_replan_m
    if s.motion_finished(m.request_id):
        # the step has ended standing: judge from here, once the walk's last sway has died down
        m.settled, m.settled_s = True, s.time_s
        return _hold(m, look)
    if ball_moved or s.time_s - m.fine_started_s > c.fine_step_timeout_s:
        return _stand_and_judge(s, m, look)
    dx, dy, dtheta = m.fine_target
    return MotionRequest("walk_to", dx_m=dx, dy_m=dy, dtheta_rad=dtheta, head=look, request_id=m.request_id)


def step_to_kick(s, m, c, field) -> MotionRequest:
    """Turn and step until the ball sits in front of the kicking foot, on the kick line."""
    look = head.follow_ball(s, m, c)
    if s.ball_rel is None:
        return MotionRequest("stand", head=look, request_id=m.request_id)
    want = kick_plan.ball_target(m, c)
    stance = kick_plan.stance(s, m, c, field)
    # Close: the ball percept itself is the reference. Once stepping, stay so until well outside
    # (hysteresis): flapping between the two modes sent a new request every few ticks.
    stepping = m.settled or m.fine_request_id != -1
    within = c.fine_position_within_m * (c.fine_exit_factor if stepping else 1.0)
    near = math.hypot(s.ball_rel[0] - want[0], s.ball_rel[1] - want[1]) < within
    turned = stepping or abs(kick_plan.heading_error_rad(s, m, c, field)) < kick_plan.heading_tolerance_rad(s, c, field)
    if stance is None or (near and turned):
        return _fine_step(s, m, c, field, look)
    m.settled, m.fine_request_id = False, -1
    m.fine_plan_ball = None
    direction = kick_direction_rad(s.ball_field, field, s.attack_colour)
    detour = None
    if m.kick_style == "forward":
        detour = detour_waypoint((s.pose.x_m, s.pose.y_m), s.ball_field, direction, c.approach_behind_m,
                                 c.detour_radius_m)
    goal_point = detour if detour is not None else (stance.x_m, stance.y_m)
    target = field_to_robot(s.pose, *goal_point)
    if c.walk.walk_rule == "paper":
        return paper_walk(s, m, target, look, c.walk)
    if c.approach_walk == "walk_to":
        # round the ball facing the way, then to the stance's heading
        heading = math.atan2(target[1], target[0]) if detour is not None else kick_plan.heading_error_rad(s, m, c, field)
        return walk_to_point(s, m, c, goal_point, heading, look)
    vx, vy, vth = walk_velocities(target, kick_plan.heading_error_rad(s, m, c, field), c.walk)
    return walk(s, m, vx, vy, vth, look, c.walk)


def kick_request(s, m, c) -> MotionRequest:
    if s.motion.request_id == m.request_id and s.motion.refused and s.phase_time_s > c.kick_retry_s:
        m.start_phase(m.phase, s.time_s)  # refused (still stepping, say): ask again with a new id
    return MotionRequest("kick", kick_foot=m.kick_foot, kick_style=m.kick_style, head=head.follow_ball(s, m, c),
                         request_id=m.request_id)
