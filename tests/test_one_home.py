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


def test_no_angle_is_wrapped_outside_the_geometry_module():
    from pathlib import Path

    import robotstadium

    root = Path(robotstadium.__file__).parent
    inline = [str(p.relative_to(root)) for p in root.rglob("*.py")
              if p.name != "geometry.py" and any(w in p.read_text() for w in ("math.remainder(", "% TWO_PI", "% (2 * math.pi)"))]
    assert inline == []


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


def test_kick_off_spots_follow_the_field():
    from robotstadium.behavior.game_state import GameStateLayerConfig, kick_off_positions

    default, big = kick_off_positions(), kick_off_positions(FieldConfig(length_m=9.0, width_m=6.0,
                                                                        centre_circle_diameter_m=1.5))
    assert GameStateLayerConfig().kick_off_positions == default
    assert default.goalkeeper == (-2.75, 0.0, 0.0) and big.goalkeeper == (-4.25, 0.0, 0.0)
    assert default.striker_their_kick_off[0] == -0.9 and big.striker_their_kick_off[0] == -1.05  # outside the circle
    assert big.striker_own_kick_off == default.striker_own_kick_off  # behind the ball, whatever the field
    for spots, circle_m in ((default, 0.6), (big, 0.75)):
        assert spots.supporter_own_kick_off[0] < -circle_m and spots.supporter_their_kick_off[0] < -circle_m


def test_the_team_player_and_the_referee_take_their_spots_from_the_field():
    from robotstadium.behavior.game_state import kick_off_positions
    from robotstadium.experiments.match import start_placements
    from robotstadium.experiments.referee import Referee, RefereeConfig
    from robotstadium.team_player import KICK_OFF_LAYOUT, TeamPlayer, TeamPlayerConfig
    from robotstadium.team_setup import reentry_point, touch_line_spots

    big = FieldConfig(length_m=9.0, width_m=6.0)
    player = TeamPlayer(TeamPlayerConfig(team_number=5, player_number=2, team_index=0), field=big)
    assert player.layer.config.kick_off_positions == kick_off_positions(big, KICK_OFF_LAYOUT)
    assert player.layer.config.reentry_pose == reentry_point(2, touch_line_spots(big))
    assert all(abs(p.y_m) == pytest.approx(3.0 - 0.15) for p in start_placements(3, big))

    class Hand:  # the referee's hand, as the stadium takes it
        def place_robot(self, r, placement, stand_up=False):
            self.placed = (r, placement)

    hand = Hand()
    Referee(RefereeConfig(field=big))._sideline(hand, 1)
    assert hand.placed[1].y_m == pytest.approx(-(3.0 + 0.15))
