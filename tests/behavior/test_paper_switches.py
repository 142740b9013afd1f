"""The paper's mechanisms, each a switch: on the kinematic toy world, each does what the paper says."""

from __future__ import annotations

import dataclasses
import math

import pytest

from robotstadium import nao
from robotstadium.behavior.field_player import FieldPlayerBehavior
from robotstadium.behavior.field_player_config import DEFAULT_FIELD_PLAYER, PAPER_SETTINGS, paper_rules
from robotstadium.behavior.walk_control import WalkControlConfig, paper_leg, planned_turn_rad
from robotstadium.representations import RobotPose

from .toy_world import ToyConfig, ToyWorld, run

DEG = math.pi / 180.0
PAPER = paper_rules(DEFAULT_FIELD_PLAYER)


def test_the_default_keeps_our_side_of_every_switch():
    for key, paper_value in PAPER_SETTINGS.items():
        ours = DEFAULT_FIELD_PLAYER
        for part in key.split("."):
            ours = getattr(ours, part)
        assert ours != paper_value, key
        theirs = PAPER
        for part in key.split("."):
            theirs = getattr(theirs, part)
        assert theirs == paper_value, key


@pytest.mark.parametrize("wanted_deg", [-180.0, -47.0, -4.9, 0.0, 3.0, 5.1, 14.9, 33.0, 96.0])
def test_paper_turns_are_whole_10_degree_steps_within_5_degrees(wanted_deg):
    paper = WalkControlConfig(turn_rule="paper_10deg")
    turn = planned_turn_rad(wanted_deg * DEG, paper)
    steps = turn / (10.0 * DEG)
    assert abs(steps - round(steps)) < 1e-9
    assert abs(turn - wanted_deg * DEG) <= 5.0 * DEG + 1e-9
    assert planned_turn_rad(wanted_deg * DEG, WalkControlConfig()) == wanted_deg * DEG


def test_paper_walk_legs_face_the_target_then_walk_whole_steps_truncated():
    c = WalkControlConfig(walk_rule="paper", turn_rule="paper_10deg")
    kind, _, dtheta = paper_leg((1.0, 0.6), c)
    assert kind == "turn" and abs(dtheta - 30.0 * DEG) < 1e-9  # 31 deg off: three steps of 10
    kind, dx, dtheta = paper_leg((1.0, 0.02), c)
    assert kind == "walk_to" and dtheta == 0.0
    assert dx == pytest.approx(int(1.0 / c.step_length_m) * c.step_length_m)  # truncated, not rounded up
    assert paper_leg((0.6 * c.step_length_m, 0.0), c)[1] == pytest.approx(c.step_length_m)  # "one step or more"
    assert paper_leg((0.3 * c.step_length_m, 0.0), c) is None


def _paper_run(config, robot=(-1.0, 0.0, 0.0), ball=(0.5, 0.3), toy=ToyConfig(), max_time_s=120.0):
    world = ToyWorld(RobotPose(*robot), ball, toy)
    behavior = FieldPlayerBehavior(config)
    trace = run(world, behavior, lambda w, b: w.goal is not None, max_time_s=max_time_s)
    return world, behavior, trace


def test_paper_strict_scores_with_legs_turns_and_events_per_image():
    world, behavior, trace = _paper_run(PAPER, robot=(-1.5, 0.8, 0.5), ball=(0.6, -0.5))
    assert world.goal == "yellow", behavior.log
    e5 = [r for _, state, r in trace if state == "E5"]
    assert e5 and not [r for r in e5 if r.kind == "walk"]  # no steered velocity walk on the way
    step = PAPER.walk.step_length_m
    for r in e5:
        if r.kind == "walk_to":
            assert r.dx_m / step == pytest.approx(round(r.dx_m / step)) and r.dx_m >= step - 1e-9
        if r.kind == "turn":
            assert r.dtheta_rad / (10 * DEG) == pytest.approx(round(r.dtheta_rad / (10 * DEG)))
    # T4 after every image: a pass of the neck is 7 images
    first_search = []
    for rec in behavior.log[[r.event for r in behavior.log].index("T3") + 1:]:
        if rec.event != "T4":
            break
        first_search.append(rec.cause["sweep_index"])
    assert len(first_search) >= 2 and first_search == list(range(1, len(first_search) + 1))


def test_paper_ball_search_looks_45_degrees_down_then_30_up():
    world = ToyWorld(RobotPose(0.0, 0.0, 0.0), (-2.5, 1.9))  # behind the robot: not found for a while
    behavior = FieldPlayerBehavior(PAPER)
    trace = run(world, behavior, lambda w, b: b.state == "E3" and w.time_s > 8.0, max_time_s=30.0)
    sweeps = [r.head for _, state, r in trace if state == "E3" and r.head.kind == "sweep"]
    assert sweeps
    head = sweeps[-1]
    axis_down = head.pitch_rad + nao.CAMERA_TILT_RAD[head.camera]
    assert head.camera == "CameraBottom" and axis_down == pytest.approx(45.0 * DEG)
    assert head.sweep_elevation_step_rad == pytest.approx(-30.0 * DEG)


def test_without_body_turns_e1_only_sweeps_the_head():
    config = paper_rules(DEFAULT_FIELD_PLAYER, ("goal_search_body_turn", "goal_search_step_out"))
    world = ToyWorld(RobotPose(1.5, 1.0, math.pi), (0.0, -1.0))  # the goal behind the robot
    behavior = FieldPlayerBehavior(config)
    trace = run(world, behavior, lambda w, b: False, max_time_s=25.0)
    assert behavior.state == "E1" and behavior.counts["T1"] >= 3
    assert {r.kind for _, _, r in trace} == {"stand"}
    assert world.robot.theta_rad == pytest.approx(math.pi)


def test_pose_source_triangulation_ignores_the_filter():
    # the world model's pose is 0.4 m off; the paper's player acts on E2's fix instead
    wrong = dataclasses.replace(ToyConfig(), pose_noise_m=0.0)
    config = paper_rules(DEFAULT_FIELD_PLAYER, ("pose_source",))
    world = ToyWorld(RobotPose(-1.0, 0.5, 0.3), (0.8, -0.6), wrong)
    world_inputs = world.inputs

    def off_inputs():
        i = world_inputs()
        return dataclasses.replace(i, pose=RobotPose(i.pose.x_m + 0.4, i.pose.y_m, i.pose.theta_rad, 0.05, 0.03, True))

    world.inputs = off_inputs
    behavior = FieldPlayerBehavior(config)
    run(world, behavior, lambda w, b: b.state == "E5", max_time_s=40.0)
    s = behavior.last_situation
    assert behavior.memory.located_source == "triangulation"
    assert math.hypot(s.pose.x_m - world.robot.x_m, s.pose.y_m - world.robot.y_m) < 0.15


def test_paper_strict_is_registered_and_plays_the_paper_side_of_every_switch():
    from importlib.metadata import entry_points

    from robotstadium.player_interface import PlayerContext
    from robotstadium.player_registry import build_player

    assert "paper-strict" in {ep.name for ep in entry_points(group="robotstadium.players")}
    player = build_player("paper-strict", PlayerContext())
    assert player.behavior.config == PAPER
    assert build_player("paper", PlayerContext()).behavior.config == DEFAULT_FIELD_PLAYER
