"""The oracle percept provider: what is in view, with which side, and its noise."""

from __future__ import annotations

import math

import pytest

from robotstadium.localization import camera_geometry as cg
from robotstadium.localization.oracle import OracleConfig, OraclePerceptProvider, head_joint_angles

EXACT = OracleConfig(bearing_std_rad=0.0, distance_std_rel=0.0, ball_distance_std_rel=0.0)


def test_facing_the_yellow_goal_sees_both_posts_with_their_sides():
    oracle = OraclePerceptProvider(EXACT)
    robot = (0.5, 0.0, 0.0)
    percepts = oracle.percepts(1.0, robot, head_joint_angles(0.0, 0.0))
    posts = {p.side: p for p in percepts.posts}
    assert set(posts) == {"left", "right"} and all(p.colour == "yellow" for p in percepts.posts)
    cam_x = cg.camera_ground_offset_m(0.0, 0.0)[0]
    x_post = 3.0 + 0.05
    assert posts["left"].bearing_rad == pytest.approx(math.atan2(0.8, x_post - 0.5 - cam_x), abs=1e-6)
    assert posts["left"].image_x_px < posts["right"].image_x_px
    # a level head sees the ground from about 1.6 m on: the feet 2.6 m away are in view
    assert posts["left"].distance_m == pytest.approx(math.hypot(x_post - 0.5, 0.8))
    assert percepts.beacons == () and percepts.ball is None


def test_post_foot_in_view_gives_its_distance():
    oracle = OraclePerceptProvider(EXACT)
    percepts = oracle.percepts(0.0, (0.0, 0.0, 0.0), head_joint_angles(0.0, 0.0))
    assert len(percepts.posts) == 2
    for post in percepts.posts:
        assert post.distance_m == pytest.approx(math.hypot(3.05, 0.8))


def test_ball_at_the_feet_with_the_head_down():
    oracle = OraclePerceptProvider(EXACT)
    percepts = oracle.percepts(0.0, (1.0, 1.0, math.pi / 2), head_joint_angles(-0.3, 0.45), ball_xy_m=(1.2, 1.6))
    ball = percepts.ball
    assert ball is not None
    assert (ball.x_m, ball.y_m) == pytest.approx((0.6, -0.2), abs=1e-9)  # robot frame
    assert ball.radius_px > 3
    pose = cg.camera_pose(head_joint_angles(-0.3, 0.45))
    assert cg.pixel_to_ground(pose, ball.image_x_px, ball.image_y_px, 0.0325)[:2] == pytest.approx((0.6, -0.2), abs=1e-9)
    assert percepts.posts == ()  # looking at the floor


def test_beacon_seen_to_the_side_and_named():
    oracle = OraclePerceptProvider(EXACT)
    percepts = oracle.percepts(0.0, (0.0, 0.0, 0.0), head_joint_angles(math.pi / 2, 0.0))
    assert [b.name for b in percepts.beacons] == ["beacon_left"]
    assert percepts.beacons[0].bearing_rad == pytest.approx(math.pi / 2, abs=0.03)
    assert percepts.head_yaw_rad == pytest.approx(math.pi / 2)


def test_noise_is_seeded_and_the_side_can_be_withheld():
    noisy = OracleConfig(side_known_probability=0.0)
    a = OraclePerceptProvider(noisy, seed=5).percepts(0.0, (0.5, 0.2, 0.1), head_joint_angles(0.0, 0.0))
    b = OraclePerceptProvider(noisy, seed=5).percepts(0.0, (0.5, 0.2, 0.1), head_joint_angles(0.0, 0.0))
    assert a == b
    assert a.posts and all(p.side == "unknown" for p in a.posts)
    c = OraclePerceptProvider(noisy, seed=6).percepts(0.0, (0.5, 0.2, 0.1), head_joint_angles(0.0, 0.0))
    assert c.posts[0].bearing_rad != a.posts[0].bearing_rad
