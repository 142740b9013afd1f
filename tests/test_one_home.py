"""Facts with one home: the shared plane geometry, the ball's deceleration and touch distance, the
touch-line spots from the field, the control period, E2's triangulator."""

from __future__ import annotations

import inspect

import math

import numpy as np
import pytest

from robotstadium import geometry, nao
from robotstadium.field import DEFAULT_FIELD, FieldConfig
from robotstadium.representations import Odometry, RobotPose


def test_one_wrapping_and_one_pair_of_frame_transforms():
    from robotstadium.behavior import geometry as behavior_geometry
    from robotstadium.localization import frames, triangulation

    assert behavior_geometry.wrap_rad is triangulation.wrap_rad is geometry.wrap_rad
    assert behavior_geometry.field_to_robot is frames.field_to_robot is geometry.field_to_robot
    assert behavior_geometry.robot_to_field is frames.robot_to_field is geometry.robot_to_field
    assert geometry.wrap_rad(3 * math.pi) == pytest.approx(-math.pi)
    assert np.allclose(geometry.wrap_rad(np.array([0.5, 2 * math.pi + 0.5, -4.0])), [0.5, 0.5, 2 * math.pi - 4.0])
    pose = RobotPose(1.0, -0.5, 0.7)
    assert geometry.field_to_robot(pose, *geometry.robot_to_field(pose, 0.3, 0.2)) == pytest.approx((0.3, 0.2))


def test_one_odometry_increment_for_the_behavior_and_the_particle_filter():
    from robotstadium.behavior.geometry import odometry_delta as behavior_delta
    from robotstadium.localization.particle_models import odometry_delta as filter_delta

    then, now = Odometry(1.0, 2.0, 3.0), Odometry(1.2, 2.1, -3.0)
    expected = geometry.odometry_delta(then, now)
    assert filter_delta(then, now) == expected
    d = behavior_delta(then, now)
    assert (d.x_m, d.y_m, d.theta_rad) == expected
    assert expected[2] == pytest.approx(2 * math.pi - 6.0)
    assert filter_delta(then, now, max_step_m=0.1) == (0.0, 0.0, 0.0)


def test_one_ball_deceleration_and_one_touch_distance():
    from robotstadium.behavior.goalkeeper_config import GoalkeeperConfig
    from robotstadium.envs import scenario
    from robotstadium.experiments import episode_rules
    from robotstadium.localization.ball_filter import BallFilterConfig

    deceleration = DEFAULT_FIELD.ball.rolling_deceleration_mps2
    assert BallFilterConfig().deceleration_mps2 == GoalkeeperConfig().ball_deceleration_mps2 == deceleration
    # the match's referee takes the last touch from the physics contacts; the episode's rules and
    # the learning environments, which judge by distance, share one distance
    for module in (episode_rules, scenario):
        assert "ball_rules.BALL_TOUCH_DISTANCE_M" in inspect.getsource(module) or \
            "BALL_TOUCH_DISTANCE_M" in inspect.getsource(module)


def test_touch_line_spots_follow_the_field():
    from robotstadium.team_setup import touch_line_spots

    big = FieldConfig(length_m=9.0, width_m=6.0)
    spots = touch_line_spots(big)
    assert all(y == pytest.approx(-(3.0 - 0.15)) and -4.5 < x < 0 for x, y, _ in spots.start_with_keeper)
    assert all(y == pytest.approx(-(3.0 + 0.15)) and -4.5 < x < 0 for x, y, _ in spots.removal)
    assert spots.start_with_keeper[0][0] == pytest.approx(-4.5 + big.goal_area_depth_m)
    assert sorted(spots.start_with_keeper) == sorted(spots.start_without_keeper)


def test_the_control_period_is_the_robots():
    from robotstadium.stadium.simulation import StadiumConfig

    assert StadiumConfig().control_timestep_s == nao.CONTROL_PERIOD_S == 0.01


def test_e2_triangulates_in_one_place():
    from robotstadium.behavior.inputs import RememberedPost, localization_triangulator
    from robotstadium.localization.post_triangulator import make_triangulator

    # a robot at (1, 0.5) facing the yellow goal sees both posts
    pose = RobotPose(1.0, 0.5, 0.0)
    posts = []
    for side, (x, y) in DEFAULT_FIELD.goal_posts("yellow").items():
        rel = geometry.field_to_robot(pose, x, y)
        posts.append(RememberedPost(side, "yellow", math.atan2(rel[1], rel[0]), math.hypot(*rel), 0.0, 0.0,
                                    Odometry(), 0.0))
    a = localization_triangulator(DEFAULT_FIELD)(tuple(posts), "yellow", Odometry())
    b = make_triangulator(DEFAULT_FIELD)(tuple(posts), "yellow", Odometry())
    assert a == b and a is not None
    assert math.hypot(a.x_m - 1.0, a.y_m - 0.5) < 0.1
