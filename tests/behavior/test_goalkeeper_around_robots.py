"""The goalkeeper among robots: its guard spot moves off a robot standing on it, and once on its
spot it stays standing for small moves of the ball (every walk start risks a fall)."""

from __future__ import annotations

import math

from robotstadium.behavior.goalkeeper import GoalkeeperBehavior
from robotstadium.behavior.goalkeeper_config import DEFAULT_GOALKEEPER, guard_spot, in_goal_area, spot_clear_of_robots
from robotstadium.field import DEFAULT_FIELD
from robotstadium.representations import RobotPose

from .toy_world import ToyWorld, run

C = DEFAULT_GOALKEEPER


def test_a_free_guard_spot_stays_where_it_is():
    spot = guard_spot((-1.0, 0.5), DEFAULT_FIELD, "blue", C)
    assert spot_clear_of_robots(spot, [(0.0, 0.0, False), (spot[0] + 0.5, spot[1], True)], DEFAULT_FIELD, "blue", C) == spot


def test_a_robot_on_the_guard_spot_moves_it_back_towards_the_goal_and_clear_of_the_robot():
    spot = guard_spot((-1.0, 0.0), DEFAULT_FIELD, "blue", C)
    robot = (spot[0] + 0.25, spot[1], False)  # an opponent just in front of the keeper's spot
    moved = spot_clear_of_robots(spot, [robot], DEFAULT_FIELD, "blue", C)
    assert math.dist(moved, robot[:2]) >= C.robot_clearance_m
    assert moved[0] < spot[0]  # backed off towards its own goal line (blue: -x), not to the side
    assert in_goal_area(moved, DEFAULT_FIELD, "blue", 0.0)


def test_a_robot_the_keeper_cannot_back_away_from_moves_the_spot_sideways_inside_the_area():
    spot = guard_spot((-1.0, 0.0), DEFAULT_FIELD, "blue", C)
    robot = (spot[0] - 0.15, spot[1] + 0.05, True)  # a teammate between the spot and the goal line
    moved = spot_clear_of_robots(spot, [robot], DEFAULT_FIELD, "blue", C)
    assert math.dist(moved, robot[:2]) >= C.robot_clearance_m - 1e-9 or abs(moved[1] - robot[1]) >= C.robot_clearance_m - 1e-9
    assert moved[1] < robot[1]  # to the side the robot is not on
    assert in_goal_area(moved, DEFAULT_FIELD, "blue", 0.0)


def test_the_keeper_on_its_spot_stands_through_small_moves_of_the_ball_and_walks_for_a_large_one():
    world = ToyWorld(RobotPose(-2.6, 0.0, 0.0), (-1.0, 0.0))
    keeper = GoalkeeperBehavior()
    run(world, keeper, lambda w, b: False, max_time_s=15.0)
    assert keeper.state == "G2" and keeper.memory.settled
    world.ball = (-1.0, 0.15)  # the guard spot moves 4 cm, the ball 6 deg round: stand
    trace = run(world, keeper, lambda w, b: False, max_time_s=world.time_s + 5.0)
    assert {r.kind for _, _, r in trace} == {"stand"}
    world.ball = (-1.0, 1.2)  # now 0.25 m and 40 deg: walk there
    trace = run(world, keeper, lambda w, b: False, max_time_s=world.time_s + 20.0)
    walks = [r for _, _, r in trace if r.kind == "walk"]
    assert walks, "the keeper never walked to its new spot"
    # it steps there without turning, or turns on the spot: never sideways and round at once
    assert all(abs(r.vtheta_radps) < 1e-9 or math.hypot(r.vx_mps, r.vy_mps) < 1e-9 for r in walks)
    assert math.dist((world.robot.x_m, world.robot.y_m), guard_spot(world.ball, DEFAULT_FIELD, "blue", C)) < C.reposition_beyond_m


class _WithTeammate(ToyWorld):
    """The toy world with one teammate the keeper knows of (from its team messages)."""

    teammate: tuple[float, float] | None = None

    def inputs(self):
        from dataclasses import replace

        inputs = super().inputs()
        return inputs if self.teammate is None else replace(inputs, robots=((*self.teammate, True),))


def test_the_keeper_leaves_a_ball_in_its_area_to_a_nearer_teammate_and_clears_it_once_it_is_gone():
    world = _WithTeammate(RobotPose(-2.6, 0.0, 0.0), (-1.0, 0.0))
    keeper = GoalkeeperBehavior()
    run(world, keeper, lambda w, b: b.state == "G2" and w.time_s > 3.0, max_time_s=15.0)
    world.ball = (-2.4, 0.6)
    world.teammate = (-2.2, 0.7)  # the striker beside the ball, nearer it than the keeper
    run(world, keeper, lambda w, b: False, max_time_s=world.time_s + 8.0)
    assert keeper.counts["K6"] == 0 and keeper.state == "G2" and not world.kicks
    world.teammate = (0.5, 0.0)  # gone up the field: the ball is the keeper's
    run(world, keeper, lambda w, b: b.counts["K7"] > 0, max_time_s=world.time_s + 30.0)
    assert keeper.counts["K6"] == 1 and world.kicks and world.kicks[0].hit


def test_a_clearance_under_way_is_left_to_a_teammate_that_comes_nearer():
    world = _WithTeammate(RobotPose(-2.6, 0.0, 0.0), (-1.0, 0.0))
    keeper = GoalkeeperBehavior()
    run(world, keeper, lambda w, b: b.state == "G2" and w.time_s > 3.0, max_time_s=15.0)
    world.ball = (-2.45, 0.7)
    run(world, keeper, lambda w, b: b.state == "G4", max_time_s=world.time_s + 5.0)
    assert keeper.state == "G4"
    world.teammate = (-2.35, 0.75)  # the striker arrives at the ball first
    run(world, keeper, lambda w, b: b.state != "G4", max_time_s=world.time_s + 3.0)
    assert keeper.log[-1].event == "K7" and keeper.log[-1].cause["reason"] == "teammate_nearer" and not world.kicks
