"""The field player on the kinematic toy world (a test double): it scores, gets up, replans."""

from __future__ import annotations

import dataclasses
import math

import pytest

from robotstadium.behavior.field_player import FieldPlayerBehavior
from robotstadium.behavior.field_player_config import DEFAULT_FIELD_PLAYER
from robotstadium.behavior.geometry import wrap_rad
from robotstadium.field import DEFAULT_FIELD
from robotstadium.representations import RobotPose

from .toy_world import ToyConfig, ToyWorld, run



def _events(behavior: FieldPlayerBehavior) -> list[str]:
    return [record.event for record in behavior.log]


def _assert_kicks_toward_goal(world: ToyWorld) -> None:
    hits = [k for k in world.kicks if k.hit]
    assert hits, f"no kick reached the ball: {world.kicks}"
    posts = DEFAULT_FIELD.goal_posts("yellow")
    line_x, (low_y, high_y) = posts["left"][0], sorted((posts["left"][1], posts["right"][1]))
    for kick in hits:
        heading = kick.robot.theta_rad + {"forward": 0.0, "side": math.pi / 2 if kick.foot == "right" else -math.pi / 2}[kick.style]
        # the kick line crosses the goal line between the posts
        assert math.cos(heading) > 0.2, f"kicked away from the goal line: {kick}"
        bx, by = kick.ball_before
        crossing_y = by + math.tan(heading) * (line_x - bx)
        assert low_y < crossing_y < high_y, f"the kick line crosses the goal line at y={crossing_y:.2f}: {kick}"


@pytest.mark.parametrize("robot, ball", [
    ((-1.0, 0.0, 0.0), (0.5, 0.3)),  # facing the goal, ball ahead
    ((1.5, 1.0, math.pi), (0.0, -1.0)),  # facing away from the goal: E1 must turn (T1)
    ((2.0, -1.5, 2.0), (2.2, 0.5)),  # between ball and goal: walks around the ball
    ((-2.0, 1.5, -1.0), (-2.5, -1.5)),  # far from the goal: several kicks
])
def test_reaches_the_ball_and_kicks_toward_the_goal(robot, ball):
    world = ToyWorld(RobotPose(*robot), ball)
    behavior = FieldPlayerBehavior()
    run(world, behavior, lambda w, b: w.goal is not None, max_time_s=90.0)
    assert world.goal == "yellow", behavior.log
    _assert_kicks_toward_goal(world)
    events = _events(behavior)
    # The paper's cycle, in order: goal, located, ball found, at the feet, positioned, kicked.
    cycle = [e for e in events if e in ("T2", "T3", "T5", "T10", "T11")]
    assert cycle[:5] == ["T2", "T3", "T5", "T10", "T11"]
    assert "T7" in events or "T6" in events


def test_goal_behind_the_robot_sweeps_then_turns():
    world = ToyWorld(RobotPose(1.5, 1.0, math.pi), (0.0, -1.0))
    behavior = FieldPlayerBehavior()
    run(world, behavior, lambda w, b: b.counts["T2"] > 0, max_time_s=30.0)
    first = behavior.log[0]
    assert first.event == "T1" and first.cause["posts"] in ("none", "left_only", "right_only")
    assert behavior.log[-1].cause["posts"] == "both"
    assert abs(wrap_rad(world.robot.theta_rad - math.pi)) > math.radians(30.0)  # it did turn


def test_e2_triangulates_when_the_world_model_has_no_pose():
    world = ToyWorld(RobotPose(-1.0, 0.5, 0.3), (0.8, -0.6), ToyConfig(pose_valid=False))
    behavior = FieldPlayerBehavior()
    run(world, behavior, lambda w, b: w.goal is not None, max_time_s=60.0)
    located = next(r for r in behavior.log if r.event == "T3")
    assert located.cause["source"] == "triangulation"
    assert math.hypot(located.cause["x_m"] + 1.0, located.cause["y_m"] - 0.5) < 0.15
    assert world.goal == "yellow"


def test_injected_triangulator_is_called_with_both_posts():
    calls = []

    def oracle(posts, colour, odometry):
        calls.append(({p.side for p in posts}, colour))
        return RobotPose(-1.0, 0.0, 0.0, 0.05, 0.02, True)

    world = ToyWorld(RobotPose(-1.0, 0.0, 0.0), (0.5, 0.3), ToyConfig(pose_valid=False))
    behavior = FieldPlayerBehavior(triangulator=oracle)
    run(world, behavior, lambda w, b: b.counts["T3"] > 0, max_time_s=20.0)
    assert calls and calls[0] == ({"left", "right"}, "yellow")
    assert behavior.log[-1].cause["source"] == "triangulation"


def test_fall_leads_to_e8_then_e1_and_still_scores():
    world = ToyWorld(RobotPose(-1.5, 0.0, 0.0), (0.5, 0.5))
    behavior = FieldPlayerBehavior()
    run(world, behavior, lambda w, b: b.state == "E5" and w.time_s > 5.0, max_time_s=30.0)
    assert behavior.state == "E5"
    world.knock_down("fallen_back")
    request, fired = behavior.step(world.inputs())
    assert fired == ("T12",) and behavior.state == "E8" and request.kind == "get_up"
    assert behavior.log[-1].cause == {"fallen": "fallen_back"}
    world.apply(request)
    run(world, behavior, lambda w, b: b.state != "E8", max_time_s=world.time_s + 10.0)
    assert behavior.log[-1].event == "T13" and behavior.state == "E1"
    run(world, behavior, lambda w, b: w.goal is not None, max_time_s=world.time_s + 60.0)
    assert world.goal == "yellow"


def test_ball_moved_during_the_walk_replans_and_scores():
    world = ToyWorld(RobotPose(-2.0, 0.0, 0.0), (0.0, 0.0))
    behavior = FieldPlayerBehavior()
    run(world, behavior, lambda w, b: b.state == "E5" and w.robot.x_m > -1.5, max_time_s=30.0)
    assert behavior.state == "E5" and behavior.replans == 0
    world.ball = (-0.5, 1.2)  # as the paper's experimenter did: the ball moves during the walk
    run(world, behavior, lambda w, b: b.replans > 0 or b.state != "E5", max_time_s=world.time_s + 5.0)
    assert behavior.replans >= 1 and behavior.state == "E5"
    run(world, behavior, lambda w, b: w.goal is not None, max_time_s=world.time_s + 90.0)
    assert world.goal == "yellow"
    first_hit = next(k for k in world.kicks if k.hit)
    assert math.dist(first_hit.ball_before, (-0.5, 1.2)) < 0.05  # it kicked the moved ball


def test_ball_lost_during_the_walk_goes_back_to_search():
    world = ToyWorld(RobotPose(-2.0, 0.0, 0.0), (0.5, 0.0), ToyConfig(pose_valid=True))
    behavior = FieldPlayerBehavior()
    run(world, behavior, lambda w, b: b.state == "E5", max_time_s=30.0)
    world.ball_hidden = True
    world.ball_last_seen_s = world.time_s  # the estimate says when it was last seen; no more sightings
    run(world, behavior, lambda w, b: b.state != "E5", max_time_s=world.time_s + 10.0)
    lost = behavior.log[-1]
    assert (lost.from_state, lost.event, lost.to_state) == ("E5", "T8", "E3")
    assert lost.cause["ball_age_s"] > behavior.config.ball_lost_s


def test_side_kick_when_the_goal_is_ninety_degrees_off():
    world = ToyWorld(RobotPose(1.7, 0.9, -math.pi / 2 - 0.2), (1.7, 0.6))  # close: T7, no walk first
    behavior = FieldPlayerBehavior(dataclasses.replace(DEFAULT_FIELD_PLAYER, side_kick_enabled=True))
    run(world, behavior, lambda w, b: len(w.kicks) > 0, max_time_s=30.0)
    kick = world.kicks[0]
    assert [r.event for r in behavior.log if r.event in ("T6", "T7")] == ["T7"]
    assert kick.style == "side" and kick.foot == "right" and kick.hit
    _assert_kicks_toward_goal(world)


def test_a_player_without_the_bottom_camera_falls_back_to_the_top_one():
    world = ToyWorld(RobotPose(-1.0, 0.0, 0.0), (0.5, 0.3), ToyConfig(cameras=("CameraTop",)))
    behavior = FieldPlayerBehavior()
    run(world, behavior, lambda w, b: w.goal is not None, max_time_s=60.0)
    assert behavior.memory.bottom_camera_ok is False
    assert world.goal == "yellow"


def test_kick_correction_from_the_first_post_is_forgotten_after_the_kick():
    world = ToyWorld(RobotPose(-1.0, 0.0, 0.0), (0.5, 0.3))
    behavior = FieldPlayerBehavior()
    run(world, behavior, lambda w, b: b.counts["T11"] > 0, max_time_s=60.0)
    t10 = next(r for r in behavior.log if r.event == "T10")
    assert abs(t10.cause["post_correction_deg"]) < 3.0  # the oracle pose is right: little to correct
    assert behavior.state == "E1" and behavior.memory.heading_correction_rad == 0.0


@pytest.mark.parametrize("seed", [0, 1])
def test_scores_with_noisy_percepts_and_pose(seed):
    noisy = ToyConfig(ball_noise_rel=0.05, pose_noise_m=0.05, pose_noise_rad=0.05, seed=seed)
    world = ToyWorld(RobotPose(2.0, -1.5, 2.0), (2.2, 0.5), noisy)
    behavior = FieldPlayerBehavior()
    run(world, behavior, lambda w, b: w.goal is not None, max_time_s=60.0)
    assert world.goal == "yellow"
    _assert_kicks_toward_goal(world)


@pytest.mark.parametrize("approach_walk", ["walk_to", "velocity"])
def test_no_walking_right_after_a_kick(approach_walk):
    world = ToyWorld(RobotPose(-1.0, 0.0, 0.0), (0.5, 0.3))
    behavior = FieldPlayerBehavior(dataclasses.replace(DEFAULT_FIELD_PLAYER, approach_walk=approach_walk))
    trace = run(world, behavior, lambda w, b: w.goal is not None, max_time_s=60.0)
    kicked = next(r.time_s for r in behavior.log if r.event == "T11")
    walks = [t for t, state, q in trace if q.kind in ("walk", "walk_to") and state != "E6"]
    assert walks and not any(kicked <= t < kicked + behavior.config.settle_after_motion_s for t in walks)


def test_velocity_walks_ramp_up():
    world = ToyWorld(RobotPose(-1.0, 0.0, 0.0), (0.5, 0.3))
    behavior = FieldPlayerBehavior(dataclasses.replace(DEFAULT_FIELD_PLAYER, approach_walk="velocity"))
    trace = run(world, behavior, lambda w, b: w.goal is not None, max_time_s=60.0)
    kicked = next(r.time_s for r in behavior.log if r.event == "T11")
    settle = behavior.config.settle_after_motion_s
    walks = [(t, q) for t, state, q in trace if q.kind == "walk"]
    assert walks and not any(kicked <= t < kicked + settle for t, _ in walks)
    accel = behavior.config.walk.accel_mps2
    for (t0, a), (t1, b) in zip(walks, walks[1:]):
        if a.request_id == b.request_id:
            assert abs(b.vx_mps - a.vx_mps) <= accel * (t1 - t0) + 1e-9
    firsts = [q for (_, p), (_, q) in zip(walks, walks[1:]) if p.request_id != q.request_id]
    assert all(abs(q.vx_mps) <= accel * 0.011 for q in firsts)  # a new walk starts from a standstill


def test_a_new_kind_of_motion_always_comes_with_a_new_request_id():
    world = ToyWorld(RobotPose(1.5, 1.0, math.pi), (0.0, -1.0))
    behavior = FieldPlayerBehavior()
    trace = run(world, behavior, lambda w, b: w.goal is not None, max_time_s=90.0)
    kinds: dict[int, set[str]] = {}
    for _, _, request in trace:
        kinds.setdefault(request.request_id, set()).add(request.kind)
    assert len(kinds) > 10 and all(len(k) == 1 for k in kinds.values())


def test_a_ball_estimate_made_with_a_lost_pose_does_not_mislead_it():
    # The world model has lost its pose and its ball filter, fed with that pose, is 1 m off:
    # the behavior puts the ball in the field through its own (triangulated) pose instead.
    lost = ToyConfig(pose_valid=False, ball_estimate_bias_m=(0.0, -1.0))
    world = ToyWorld(RobotPose(0.58, -0.96, -0.36), (1.62, 0.91), lost)
    behavior = FieldPlayerBehavior()
    run(world, behavior, lambda w, b: w.goal is not None, max_time_s=90.0)
    assert world.goal == "yellow"
    _assert_kicks_toward_goal(world)


def test_by_default_the_same_start_uses_a_forward_kick():
    world = ToyWorld(RobotPose(1.7, 0.9, -math.pi / 2 - 0.2), (1.7, 0.6))
    behavior = FieldPlayerBehavior()
    run(world, behavior, lambda w, b: len(w.kicks) > 0, max_time_s=40.0)
    assert world.kicks and world.kicks[0].style == "forward" and world.kicks[0].hit
    _assert_kicks_toward_goal(world)


def test_no_kick_at_a_ball_that_was_taken_away_while_positioning():
    world = ToyWorld(RobotPose(-1.0, 0.0, 0.0), (0.5, 0.3))
    behavior = FieldPlayerBehavior()
    run(world, behavior, lambda w, b: b.state == "E6", max_time_s=60.0)
    world.ball_hidden = True  # the referee's hand took it: no more sightings
    world.ball_last_seen_s = world.time_s
    run(world, behavior, lambda w, b: b.state != "E6", max_time_s=world.time_s + 15.0)
    assert not world.kicks, "kicked at a ball nobody saw"
    assert behavior.log[-1].event == "T8"


def test_a_robot_that_never_sees_the_posts_apart_steps_towards_the_middle_and_finds_them():
    # On the goal line's extension the two posts stand one behind the other: no sweep or turn
    # there ever shows both (seed 100041 swept nine times). The toy hides them within 0.3 m.
    world = ToyWorld(RobotPose(3.0, -1.55, math.pi / 2), (1.0, 0.0))
    world.post_blind_spot = (3.0, -1.55, 0.3)
    behavior = FieldPlayerBehavior()
    run(world, behavior, lambda w, b: b.state != "E1", max_time_s=90.0)
    events = _events(behavior)
    assert events[-1] == "T2", events
    assert events.count("T1") >= DEFAULT_FIELD_PLAYER.goal_search_step_out_every - 1
    assert math.hypot(world.robot.x_m - 3.0, world.robot.y_m + 1.55) >= 0.3  # it moved out
