"""E5 walks to its point as the walk's target, T9 waits for the way round the ball, E3 looks where
E1 saw the ball, E6 judges the ball under the step's own request."""

from __future__ import annotations

import dataclasses
import math

from robotstadium.behavior.field_player import FieldPlayerBehavior
from robotstadium.behavior.field_player_config import DEFAULT_FIELD_PLAYER as C
from robotstadium.behavior.field_player_guards import leave_e5
from robotstadium.behavior.situation import BehaviorMemory, Situation
from robotstadium.field import DEFAULT_FIELD
from robotstadium.representations import MotionStatus, RobotPose

from .toy_world import ToyWorld, run


def _at_ball(robot: RobotPose, ball_field: tuple[float, float]) -> Situation:
    dx, dy = ball_field[0] - robot.x_m, ball_field[1] - robot.y_m
    c, s = math.cos(robot.theta_rad), math.sin(robot.theta_rad)
    ball_rel = (c * dx + s * dy, -s * dx + c * dy)
    return Situation(time_s=5.0, state="E5", time_in_state_s=2.0, phase_time_s=2.0, motion=MotionStatus("walk", False),
                     attack_colour="yellow", pose=robot, ball_rel=ball_rel, ball_field=ball_field, ball_age_s=0.0,
                     ball_missed_s=0.0, ball_velocity_mps=(0.0, 0.0), ball_percept=None, ball_camera=None,
                     frame_arrived=True, frame_time_s=5.0, posts_seen=())


def test_passing_the_ball_on_the_way_round_it_is_no_t9():
    # the robot stands between the ball and the goal it attacks (+x), facing the ball 0.3 m away
    goal_side = _at_ball(RobotPose(1.0, 0.0, math.pi), (0.7, 0.0))
    assert leave_e5(goal_side, BehaviorMemory(), C, DEFAULT_FIELD) is None
    nearer = _at_ball(RobotPose(0.9, 0.0, math.pi), (0.7, 0.0))  # inside detour_pass_m: E6 takes over
    assert leave_e5(nearer, BehaviorMemory(), C, DEFAULT_FIELD)[0] == "T9"
    behind = _at_ball(RobotPose(0.4, 0.0, 0.0), (0.7, 0.0))
    assert leave_e5(behind, BehaviorMemory(), C, DEFAULT_FIELD)[0] == "T9"


def _play(config=C, robot=(-1.0, 0.0, 0.0), ball=(0.5, 0.3)):
    world = ToyWorld(RobotPose(*robot), ball)
    behavior = FieldPlayerBehavior(config)
    trace = run(world, behavior, lambda w, b: w.goal is not None, max_time_s=60.0)
    assert world.goal == "yellow", behavior.log
    return behavior, trace


def test_e5_sends_its_point_to_the_walk_and_renews_it_only_when_it_moves():
    _, trace = _play()
    e5 = [r for _, state, r in trace if state == "E5" and r.kind != "stand"]
    assert e5 and {r.kind for r in e5} == {"walk_to"}
    ids = {r.request_id for r in e5}
    assert len(ids) < len(e5) / 20  # a few targets along a lead point that slides, not one a tick
    _, velocity = _play(dataclasses.replace(C, approach_walk="velocity"))
    assert {r.kind for _, state, r in velocity if state == "E5" and r.kind != "stand"} == {"walk"}


def test_e3_looks_where_e1_saw_the_ball_first():
    # facing the goal, the ball 2 m ahead: E1's level sweep sees it
    behavior, trace = _play(robot=(-1.0, 0.0, 0.0), ball=(1.0, 0.4))
    first_e3 = next(r for _, state, r in trace if state == "E3")
    assert first_e3.head.kind == "fixed"
    found = next(rec for rec in behavior.log if rec.event == "T5")
    entered = next(rec for rec in behavior.log if rec.event == "T3")
    assert found.time_s - entered.time_s <= C.ball_recall_look_s
    swept, trace = _play(dataclasses.replace(C, ball_recall_s=0.0), robot=(-1.0, 0.0, 0.0), ball=(1.0, 0.4))
    assert next(r for _, state, r in trace if state == "E3").head.kind == "sweep"


def test_e6_judges_the_ball_under_the_steps_own_request():
    behavior, trace = _play()
    e6 = [r for _, state, r in trace if state == "E6"]
    steps = [r for r in e6 if r.kind == "walk_to"]
    assert steps
    # from the last step's start to T10 the robot is asked for nothing new: no stand request
    # restarts the motion's stand transition after the step has ended
    last = steps[-1].request_id
    after = e6[next(i for i, r in enumerate(e6) if r.request_id == last):]
    assert {(r.kind, r.request_id) for r in after} == {("walk_to", last)}
