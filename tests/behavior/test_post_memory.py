"""E1's post memory: sides from labels, from a goal percept, or from the order of two posts."""

from __future__ import annotations

import math

from robotstadium.behavior.field_player_config import DEFAULT_FIELD_PLAYER
from robotstadium.behavior.field_player_guards import posts_classification
from robotstadium.behavior.inputs import BehaviorInputs
from robotstadium.behavior.situation import BehaviorMemory, observe
from robotstadium.representations import (BallEstimate, GoalPercept, GoalPostPercept, MotionStatus, Odometry,
                                          Percepts, RobotPose)


def _post(side: str, bearing_deg: float, colour: str = "yellow") -> GoalPostPercept:
    return GoalPostPercept(colour, side, math.radians(bearing_deg), 80.0, None, math.radians(bearing_deg), 0.0)


def _see(memory: BehaviorMemory, time_s: float, posts=(), goals=(), theta_rad: float = 0.0) -> None:
    percepts = Percepts(time_s, "CameraTop", tuple(posts), goals=tuple(goals))
    motion = MotionStatus("stand", True, odometry=Odometry(0.0, 0.0, theta_rad))
    inputs = BehaviorInputs(time_s, percepts, RobotPose(0, 0, 0), BallEstimate(0, 0), motion, "yellow")
    observe(inputs, memory, "E1", 0.0, DEFAULT_FIELD_PLAYER)


def test_labelled_posts_are_remembered_with_head_angles_and_odometry():
    memory = BehaviorMemory()
    _see(memory, 1.0, [_post("left", 30.0), _post("right", 10.0, colour="blue")])
    assert posts_classification(memory) == "left_only"
    left = memory.posts["left"]
    assert math.isclose(math.degrees(left.head_yaw_rad), 30.0) and left.time_s == 1.0 and left.colour == "yellow"
    _see(memory, 2.0, [_post("right", -20.0)], theta_rad=0.1)
    assert posts_classification(memory) == "both"
    assert memory.posts["right"].odometry.theta_rad == 0.1


def test_two_unknown_posts_are_told_apart_by_their_bearing_order():
    memory = BehaviorMemory()
    _see(memory, 1.0, [_post("unknown", -12.0), _post("unknown", 14.0)])
    assert math.isclose(math.degrees(memory.posts["left"].bearing_rad), 14.0)
    assert math.isclose(math.degrees(memory.posts["right"].bearing_rad), -12.0)


def test_an_unknown_post_beside_a_remembered_one_takes_the_other_side():
    memory = BehaviorMemory()
    _see(memory, 1.0, [_post("left", 30.0)])
    # Turned right by 20 deg since: the left post is now at 50 deg; a post at 10 deg is the right one.
    _see(memory, 2.0, [_post("unknown", 10.0)], theta_rad=math.radians(-20.0))
    assert posts_classification(memory) == "both"


def test_a_goal_percept_gives_both_sides():
    memory = BehaviorMemory()
    goal = GoalPercept("yellow", _post("unknown", 9.0), _post("unknown", -9.0))
    _see(memory, 1.0, goals=[goal])
    assert posts_classification(memory) == "both"


def test_old_posts_and_the_other_goal_are_forgotten():
    memory = BehaviorMemory()
    _see(memory, 1.0, [_post("left", 30.0)])
    _see(memory, 1.0 + DEFAULT_FIELD_PLAYER.post_memory_s + 1.0)
    assert posts_classification(memory) == "none"


def test_two_sideless_posts_seen_one_after_the_other_are_told_apart():
    # In the goal mouth each post is seen alone, neither its crossbar nor its foot in view.
    memory = BehaviorMemory()
    _see(memory, 1.0, [_post("unknown", 55.0)])
    assert posts_classification(memory) == "none" and memory.sideless_post is not None
    _see(memory, 2.0, [_post("unknown", 58.0)])  # the same post again: nothing learnt
    assert posts_classification(memory) == "none"
    _see(memory, 3.0, [_post("unknown", -30.0)], theta_rad=math.radians(40.0))  # turned left since
    assert posts_classification(memory) == "both"
    assert math.isclose(math.degrees(memory.posts["left"].bearing_rad), 58.0)
    assert math.isclose(math.degrees(memory.posts["right"].bearing_rad), -30.0)
    assert memory.sideless_post is None


def test_sideless_posts_behind_the_robot_are_ordered_the_short_way_round():
    memory = BehaviorMemory()
    _see(memory, 1.0, [_post("unknown", 125.0)])
    _see(memory, 2.0, [_post("unknown", -112.0)])  # 123 deg further left, through the back
    assert math.isclose(math.degrees(memory.posts["left"].bearing_rad), -112.0)
    assert math.isclose(math.degrees(memory.posts["right"].bearing_rad), 125.0)
