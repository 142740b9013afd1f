"""The behavior's pure pieces: frames, kick stance, detours, walk velocities, keeper geometry."""

from __future__ import annotations

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from robotstadium.behavior.field_player_config import DEFAULT_FIELD_PLAYER
from robotstadium.behavior.geometry import (AIM_POST_CLEARANCE_M, KICK_SPREAD_RAD, carry_point, carry_pose, detour_waypoint, field_to_robot,
                                            goal_centre, kick_aim, kick_direction_rad,
                                            kick_stance, post_heading_correction_rad, robot_to_field, wrap_rad)
from robotstadium.behavior.goalkeeper_config import DEFAULT_GOALKEEPER, guard_spot, in_goal_area
from robotstadium.behavior.walk_control import WalkControlConfig, walk_velocities
from robotstadium.field import DEFAULT_FIELD
from robotstadium.motion.kicks import kick_geometry
from robotstadium.representations import Odometry, RobotPose

coords = st.floats(-3.0, 3.0)
angles = st.floats(-math.pi, math.pi)


@settings(max_examples=200, deadline=None)
@given(coords, coords, angles, coords, coords)
def test_field_and_robot_frames_are_inverse(x, y, theta, px, py):
    pose = RobotPose(x, y, theta)
    back = robot_to_field(pose, *field_to_robot(pose, px, py))
    assert back == pytest.approx((px, py), abs=1e-9)


def test_carry_by_odometry():
    # Walked 1 m forward and turned left by 90 deg: a point 2 m ahead is now 1 m ahead, on the right.
    then, now = Odometry(0.0, 0.0, 0.0), Odometry(1.0, 0.0, math.pi / 2)
    assert carry_point((2.0, 0.0), then, now) == pytest.approx((0.0, -1.0), abs=1e-9)
    pose = carry_pose(RobotPose(-1.0, 0.0, math.pi, valid=True), then, now)
    assert (pose.x_m, pose.y_m, wrap_rad(pose.theta_rad)) == pytest.approx((-2.0, 0.0, -math.pi / 2), abs=1e-9)


@settings(max_examples=200, deadline=None)
@given(coords, coords, angles, st.sampled_from([(0.17, 0.05), (0.17, -0.05), (0.10, 0.0)]), st.sampled_from([0.0, -math.pi / 2, math.pi / 2]))
def test_kick_stance_puts_the_ball_where_wanted(bx, by, direction, ball_in_robot, offset):
    stance = kick_stance((bx, by), direction, ball_in_robot, offset)
    assert field_to_robot(stance, bx, by) == pytest.approx(ball_in_robot, abs=1e-9)
    assert wrap_rad(stance.theta_rad - direction - offset) == pytest.approx(0.0, abs=1e-9)


def test_detour_only_from_the_goal_side_and_on_the_robot_side():
    ball, direction = (0.0, 0.0), 0.0  # kick towards +x
    assert detour_waypoint((-1.0, 0.2), ball, direction, 0.25, 0.35) is None  # already behind
    left = detour_waypoint((1.0, 0.3), ball, direction, 0.25, 0.35)
    right = detour_waypoint((1.0, -0.3), ball, direction, 0.25, 0.35)
    assert left == pytest.approx((-0.25, 0.35)) and right == pytest.approx((-0.25, -0.35))
    # the waypoint itself counts as behind: no hovering there
    assert detour_waypoint(left, ball, direction, 0.25, 0.35) is None


def test_post_correction_recovers_the_heading_error():
    true_pose, believed = RobotPose(0.0, 0.0, 0.3), RobotPose(0.0, 0.0, 0.2)
    post = DEFAULT_FIELD.goal_posts("yellow")["left"]
    observed = math.atan2(post[1], post[0]) - true_pose.theta_rad
    assert post_heading_correction_rad(believed, post, observed) == pytest.approx(0.1, abs=1e-9)


def test_walk_velocities_face_far_targets_and_fine_tune_near_ones():
    c = WalkControlConfig()
    vx, vy, vth = walk_velocities((2.0, 0.0), None, c)
    assert vx == pytest.approx(c.max_vx_mps) and vy == 0.0 and vth == 0.0
    vx, _, vth = walk_velocities((-2.0, 0.1), None, c)  # behind: turn first, as fast as the walk turns
    assert vx == 0.0 and vth == pytest.approx(c.max_vtheta_radps)
    vx, _, vth = walk_velocities((0.0, 2.0), None, c)  # behind the shoulder: turn first
    assert vx == 0.0 and vth > 0
    vx, vy, vth = walk_velocities((0.03, -0.02), math.radians(-5.0), c)
    assert vx > 0 and vy < 0 and vth < 0 and abs(vx) < c.max_vx_mps


def test_goal_centre_is_between_the_posts():
    assert goal_centre(DEFAULT_FIELD, "yellow")[1] == 0.0
    assert goal_centre(DEFAULT_FIELD, "blue")[0] < -DEFAULT_FIELD.half_length_m + 0.1


def test_the_kick_aims_at_the_goal_centre_from_afar_and_straight_in_from_the_goal_line():
    gx, gy = goal_centre(DEFAULT_FIELD, "yellow")
    far = kick_aim((-1.0, 1.0), DEFAULT_FIELD, "yellow")
    assert far[1] == pytest.approx(gy) and far[0] > gx  # the centre, behind the line
    on_line = (gx + 0.01, -0.57)  # seed 100019: the ball stopped on the line beside the centre
    assert abs(kick_direction_rad(on_line, DEFAULT_FIELD, "yellow")) < math.radians(10.0)  # straight in


@settings(max_examples=200, deadline=None)
@given(st.floats(-2.9, 2.9), st.floats(-1.9, 1.9))
def test_the_aim_leaves_the_centre_only_as_far_as_the_kick_spread_keeps_it_between_the_posts(bx, by):
    gx, gy = goal_centre(DEFAULT_FIELD, "yellow")
    half_width = abs(DEFAULT_FIELD.goal_posts("yellow")["left"][1])
    ax, ay = kick_aim((bx, by), DEFAULT_FIELD, "yellow")
    assert ax > gx  # behind the goal line, inside the goal
    if abs(ay - gy) > 1e-9:
        assert (ay - gy) * (by - gy) > 0  # towards the ball's side
        spread_m = math.hypot(gx - bx, gy - by) * math.tan(KICK_SPREAD_RAD)
        assert abs(ay - gy) + spread_m <= half_width - AIM_POST_CLEARANCE_M + 1e-9


@settings(max_examples=200, deadline=None)
@given(st.floats(-2.9, 2.9), st.floats(-1.9, 1.9))
def test_guard_spot_is_in_the_area_and_on_the_ball_line(bx, by):
    spot = guard_spot((bx, by), DEFAULT_FIELD, "blue", DEFAULT_GOALKEEPER)
    assert in_goal_area(spot, DEFAULT_FIELD, "blue", 0.0)
    assert abs(spot[1]) <= DEFAULT_FIELD.post_centre_y_m + 1e-9
    gx, gy = goal_centre(DEFAULT_FIELD, "blue")
    if bx > gx + 0.7 and abs(by) < 0.6:  # in front of the goal, not clipped: exactly on the line
        cross = (bx - gx) * (spot[1] - gy) - (by - gy) * (spot[0] - gx)
        assert abs(cross) < 1e-6


def test_config_thresholds_are_consistent():
    c = DEFAULT_FIELD_PLAYER
    assert c.approach_behind_m < c.ball_at_feet_m  # reaching the approach point means T9
    for foot in ("left", "right"):  # the motion's kick spots lie 0.15-0.2 m ahead, clear of the body
        for style in ("forward", "side"):
            g = kick_geometry(foot, style)
            assert 0.14 <= g.ball_x_m <= 0.2 and g.ball_x_m - g.tolerance_x_m >= 0.12
