"""Goal posts, beacons and the ball on images the stadium renders, against the known geometry."""

from __future__ import annotations

import math

import pytest

from robotstadium.field import DEFAULT_FIELD
from robotstadium.perception.colour_table import load_default_table
from robotstadium.perception.perceptor import perceive

from .rendered import posed_frame, to_robot


@pytest.fixture(scope="module")
def sim():
    from robotstadium.stadium.simulation import Simulation

    return Simulation()


@pytest.fixture(scope="module")
def table():
    return load_default_table()


def _posts(sim, table, *pose, **head):
    frame, image = posed_frame(sim, *pose, **head)
    return perceive(image, frame, table)


def test_both_yellow_posts_left_and_right_with_distances(sim, table):
    p = _posts(sim, table, 0.5, 0.0, 0.0)
    assert [(q.colour, q.side) for q in p.posts] == [("yellow", "left"), ("yellow", "right")]
    for post in p.posts:
        fx, fy = DEFAULT_FIELD.goal_posts("yellow")[post.side]
        rx, ry = to_robot(fx, fy, 0.5, 0.0, 0.0)
        assert post.distance_m == pytest.approx(math.hypot(rx, ry), rel=0.03)
        assert post.position_m[1] == pytest.approx(ry, abs=0.05)
    left, right = p.posts
    assert left.bearing_rad > 0.2 and right.bearing_rad < -0.2
    assert len(p.goals) == 1 and p.goals[0].left is left and p.goals[0].right is right
    assert not p.beacons


@pytest.mark.parametrize("side, yaw_deg", [("left", 27.0), ("right", -27.0)])
def test_single_post_side_from_the_crossbar(sim, table, side, yaw_deg):
    # from 1.5 m, the other post is about 54 deg away: outside the 46 deg image
    p = _posts(sim, table, 1.5, 0.0, 0.0, head_yaw_deg=yaw_deg)
    assert [(q.colour, q.side) for q in p.posts] == [("yellow", side)]
    fx, fy = DEFAULT_FIELD.goal_posts("yellow")[side]
    cam_x = 1.5 + 0.054 * math.cos(math.radians(yaw_deg))
    cam_y = 0.054 * math.sin(math.radians(yaw_deg))
    assert p.posts[0].bearing_rad == pytest.approx(math.atan2(fy - cam_y, fx - cam_x), abs=math.radians(1.0))
    assert not p.goals


def test_blue_goal_sides_follow_the_attacker_of_that_goal(sim, table):
    p = _posts(sim, table, -0.5, 0.1, 180.0)
    sides = {q.side: q for q in p.posts if q.colour == "blue"}
    assert set(sides) == {"left", "right"}
    for side, post in sides.items():
        fx, fy = DEFAULT_FIELD.goal_posts("blue")[side]
        rx, ry = to_robot(fx, fy, -0.5, 0.1, 180.0)
        assert post.position_m == pytest.approx((rx, ry), abs=0.08)


@pytest.mark.parametrize("theta_deg, name", [(90.0, "beacon_left"), (-90.0, "beacon_right")])
def test_beacon_told_by_its_colour_order_and_not_a_post(sim, table, theta_deg, name):
    p = _posts(sim, table, 0.0, 0.0, theta_deg)
    assert [b.name for b in p.beacons] == [name]
    assert p.beacons[0].distance_m == pytest.approx(2.4, rel=0.03)
    assert abs(p.beacons[0].bearing_rad) < math.radians(1.0)
    assert not p.posts


@pytest.mark.parametrize("ball, pitch_deg", [((1.2, 0.3), 20.0), ((0.6, -0.1), 29.0), ((2.5, 0.4), 5.0)])
def test_ball_found_at_its_ground_position(sim, table, ball, pitch_deg):
    frame, image = posed_frame(sim, 0.0, 0.0, 0.0, ball_xy_m=ball, head_pitch_deg=pitch_deg)
    p = perceive(image, frame, table)
    assert p.ball is not None
    true_distance = math.hypot(*ball)
    assert math.hypot(p.ball.x_m - ball[0], p.ball.y_m - ball[1]) < 0.05 * true_distance
    assert p.ball.bearing_rad == pytest.approx(math.atan2(ball[1], ball[0]), abs=math.radians(1.5))


def test_ball_position_in_the_field_frame(sim, table):
    from robotstadium.perception.ball import ball_in_field

    frame, image = posed_frame(sim, 1.0, -0.5, 45.0, ball_xy_m=(1.8, 0.2), head_pitch_deg=15.0)
    p = perceive(image, frame, table)
    assert p.ball is not None
    fx, fy = ball_in_field(p.ball, 1.0, -0.5, math.radians(45.0))
    assert math.hypot(fx - 1.8, fy - 0.2) < 0.05


def test_a_view_of_nothing_gives_empty_percepts(sim, table):
    # looking up at the backdrop from the centre, sideways: no goal, beacon or ball in view
    p = _posts(sim, table, 0.0, 0.0, 20.0, head_pitch_deg=-38.0)
    assert (p.posts, p.beacons, p.ball, p.goals) == ((), (), None, ())


def test_oracle_provider_from_the_stadium_agrees_with_vision(sim, table):
    from robotstadium.perception.providers import PerceptionConfig, make_percept_provider
    from robotstadium.tools.oracle_percepts import SimulationOracle

    frame, image = posed_frame(sim, 0.5, 0.0, 0.0)
    oracle = make_percept_provider(PerceptionConfig(provider="oracle"), oracle=SimulationOracle(sim, seed=1))
    seen = oracle(frame)
    vision = perceive(image, frame, table)
    assert {(p.colour, p.side) for p in seen.posts} == {(p.colour, p.side) for p in vision.posts}


@pytest.mark.parametrize("y_m, theta_deg, name", [(1.2, 90.0, "beacon_left"), (-1.2, -90.0, "beacon_right")])
def test_beacon_cut_by_the_image_top_is_still_told_apart(sim, table, y_m, theta_deg, name):
    # head pitched down: the top segment is above the image, bottom and middle remain
    p = _posts(sim, table, 0.0, y_m, theta_deg, head_pitch_deg=29.0)
    assert [b.name for b in p.beacons] == [name]
    assert p.beacons[0].distance_m == pytest.approx(1.2, rel=0.05)
    assert not p.posts


def test_far_posts_range_from_foot_and_crossbar_top(sim, table):
    # 5 m away a foot row is 5 % of the range; the crossbar's top as a second row keeps it near 2 %
    p = _posts(sim, table, -2.0, 0.2, 0.0)
    assert [q.side for q in p.posts] == ["left", "right"]
    for post in p.posts:
        fx, fy = DEFAULT_FIELD.goal_posts("yellow")[post.side]
        assert post.distance_m == pytest.approx(math.hypot(fx + 2.0, fy - 0.2), rel=0.025)
