"""The goalkeeper on the kinematic toy world (a test double): guards, blocks, clears, gets up."""

from __future__ import annotations

import math

from robotstadium.behavior.goalkeeper import GoalkeeperBehavior
from robotstadium.behavior.goalkeeper_config import (DEFAULT_GOALKEEPER, guard_spot, in_goal_area,
                                                     predict_crossing)
from robotstadium.behavior.geometry import goal_centre
from robotstadium.field import DEFAULT_FIELD
from robotstadium.representations import RobotPose

from .toy_world import ToyConfig, ToyWorld, run

OWN_CENTRE = goal_centre(DEFAULT_FIELD, "blue")  # attacking yellow, the keeper defends blue


def _off_line_m(robot: RobotPose, ball: tuple[float, float]) -> float:
    """Distance of the robot from the line through its goal centre and the ball."""
    (gx, gy), (bx, by) = OWN_CENTRE, ball
    length = math.hypot(bx - gx, by - gy)
    return abs((bx - gx) * (robot.y_m - gy) - (by - gy) * (robot.x_m - gx)) / length


def _assert_in_area(world: ToyWorld, margin_m: float = 0.05) -> None:
    assert in_goal_area((world.robot.x_m, world.robot.y_m), DEFAULT_FIELD, "blue", margin_m), world.robot


def test_stands_between_ball_and_goal_centre_and_follows_the_ball():
    world = ToyWorld(RobotPose(-2.6, 0.0, 0.0), (-1.0, 1.0))
    keeper = GoalkeeperBehavior()
    for ball in [(-1.0, 1.0), (-1.5, -1.2), (0.5, 0.2)]:
        world.ball = ball
        run(world, keeper, lambda w, b: False, max_time_s=world.time_s + 15.0)
        assert keeper.state == "G2"
        assert _off_line_m(world.robot, ball) < 0.06
        assert math.dist((world.robot.x_m, world.robot.y_m), guard_spot(ball, DEFAULT_FIELD, "blue", keeper.config)) < 0.08
        _assert_in_area(world)
    assert [r.event for r in keeper.log][:1] == ["K2"]


def test_never_leaves_its_area_for_a_ball_far_away():
    world = ToyWorld(RobotPose(-2.6, 0.0, 0.0), (2.0, 1.8))
    keeper = GoalkeeperBehavior()
    trace = run(world, keeper, lambda w, b: False, max_time_s=20.0)
    assert trace and keeper.counts["K6"] == 0
    _assert_in_area(world)


def test_blocks_a_fast_shot():
    world = ToyWorld(RobotPose(-2.6, 0.0, 0.0), (-1.0, 0.3))
    keeper = GoalkeeperBehavior()
    run(world, keeper, lambda w, b: b.state == "G2" and w.time_s > 3.0, max_time_s=15.0)
    world.ball_velocity = (-2.0, -0.45)  # will cross the goal line at y of about -0.15
    run(world, keeper, lambda w, b: b.counts["K5"] > 0 or w.goal is not None, max_time_s=world.time_s + 10.0)
    shot = next(r for r in keeper.log if r.event == "K4")
    assert shot.from_state == "G2" and abs(shot.cause["cross_y_m"]) < 0.75
    assert world.goal is None and world.blocks == 1


def test_a_slow_ball_is_no_shot():
    c = DEFAULT_GOALKEEPER
    assert predict_crossing((-1.0, 0.0), (-0.5, 0.0), -3.0, c) is None  # stops after 0.2 m
    y, t = predict_crossing((-1.0, 0.0), (-2.0, 0.5), -3.0, c)
    assert math.isclose(t, 1.0) and math.isclose(y, 0.5)
    assert predict_crossing((-1.0, 0.0), (2.0, 0.0), -3.0, c) is None  # rolling away


def test_clears_a_ball_lying_in_its_area():
    world = ToyWorld(RobotPose(-2.6, 0.0, 0.0), (-1.0, 0.0))
    keeper = GoalkeeperBehavior()
    run(world, keeper, lambda w, b: b.state == "G2" and w.time_s > 3.0, max_time_s=15.0)
    world.ball = (-2.55, 0.5)
    run(world, keeper, lambda w, b: b.counts["K7"] > 0, max_time_s=world.time_s + 30.0)
    assert keeper.counts["K6"] == 1 and world.kicks and world.kicks[0].hit
    assert world.ball[0] > -2.0  # kicked out towards the opponents' goal
    assert keeper.log[-1].event == "K7" and keeper.state == "G2"


def test_fall_get_up_then_search():
    world = ToyWorld(RobotPose(-2.6, 0.0, 0.0), (-1.0, 0.5))
    keeper = GoalkeeperBehavior()
    run(world, keeper, lambda w, b: b.state == "G2", max_time_s=10.0)
    world.knock_down("fallen_front")
    run(world, keeper, lambda w, b: b.state == "G1" and b.counts["K9"] > 0, max_time_s=world.time_s + 10.0)
    assert [r.event for r in keeper.log][-2:] == ["K8", "K9"]


def test_without_a_pose_it_assumes_its_guard_spot():
    world = ToyWorld(RobotPose(-2.6, 0.0, 0.0), (-1.0, -0.8), ToyConfig(pose_valid=False))
    keeper = GoalkeeperBehavior()
    run(world, keeper, lambda w, b: False, max_time_s=10.0)
    assert keeper.memory.located_source == "assumed_start" and keeper.state == "G2"
    assert _off_line_m(world.robot, world.ball) < 0.1
