"""Plane geometry the behavior needs: the goal centre, where to stand to kick, and poses carried
by odometry (frames and angle wrapping are robotstadium.geometry's).

Field frame per SPEC section 1; robot frame: x forward, y left, on the ground under the torso.
Every function is pure and takes the field map explicitly.
"""

from __future__ import annotations

import math

from robotstadium import geometry as plane
from robotstadium.field import FieldConfig, GoalColour
from robotstadium.geometry import field_to_robot, robot_to_field, wrap_rad  # noqa: F401  (the behavior's names)
from robotstadium.representations import Odometry, RobotPose

Point = tuple[float, float]


def odometry_delta(then: Odometry, now: Odometry) -> RobotPose:
    """The motion from `then` to `now`, written in the robot frame of `then` (as a relative pose)."""
    return RobotPose(*plane.odometry_delta(then, now))


def carry_pose(pose: RobotPose, then: Odometry, now: Odometry) -> RobotPose:
    """A field pose fixed at odometry `then`, moved by the odometry since (dead reckoning)."""
    delta = odometry_delta(then, now)
    x, y = robot_to_field(pose, delta.x_m, delta.y_m)
    return RobotPose(x, y, wrap_rad(pose.theta_rad + delta.theta_rad), pose.std_xy_m, pose.std_theta_rad, pose.valid)


def carry_point(point_then: Point, then: Odometry, now: Odometry) -> Point:
    """A robot-frame point seen at odometry `then`, written in the robot frame of `now`."""
    delta = odometry_delta(then, now)
    return field_to_robot(delta, *point_then)


def goal_centre(field: FieldConfig, colour: GoalColour) -> Point:
    posts = field.goal_posts(colour)
    (lx, ly), (rx, ry) = posts["left"], posts["right"]
    return ((lx + rx) / 2.0, (ly + ry) / 2.0)


def direction_rad(start: Point, end: Point) -> float:
    return math.atan2(end[1] - start[1], end[0] - start[0])


#: the kick's aim may move off the goal centre towards the ball's side by as much as the kick's
#: spread allows: its direction scatters about 5 deg and the stance's heading 7 deg *(choice)*
KICK_SPREAD_RAD = math.radians(12.0)
AIM_POST_CLEARANCE_M = 0.1


def kick_aim(ball: Point, field: FieldConfig, colour: GoalColour) -> Point:
    """Where the kick aims: the paper's goal centre ("first post plus the offset to the centre"),
    taken half a goal deep behind the line, and moved towards the ball's side of the goal as far
    as the kick's spread over the distance keeps it between the posts.

    From afar that is the centre. Near the goal it matters: a ball lying on the goal line beside
    the centre would otherwise be kicked along the line, from a stance the robot cannot reach
    beside the post.
    """
    gx, gy = goal_centre(field, colour)
    half_width = field.post_centre_y_m
    distance = math.hypot(gx - ball[0], gy - ball[1])
    reach = max(0.0, half_width - AIM_POST_CLEARANCE_M - distance * math.tan(KICK_SPREAD_RAD))
    behind = math.copysign(field.goal_depth_m / 2.0, gx)
    return gx + behind, gy + min(max(ball[1] - gy, -reach), reach)


def kick_direction_rad(ball: Point, field: FieldConfig, colour: GoalColour) -> float:
    """From the ball to the kick's aim (`kick_aim`): the goal centre unless the ball is near.

    The first post's field position and the offset to the goal centre both come from the map, so
    in the field frame their sum is the goal centre; the post sighting itself corrects the heading
    (see `post_heading_correction_rad`).
    """
    return direction_rad(ball, kick_aim(ball, field, colour))


def post_heading_correction_rad(pose: RobotPose, post_field: Point, observed_bearing_rad: float) -> float:
    """How much the pose's heading must turn so that the post appears where it was seen."""
    expected = direction_rad((pose.x_m, pose.y_m), post_field) - pose.theta_rad
    return wrap_rad(expected - observed_bearing_rad)


def kick_stance(ball: Point, kick_dir_rad: float, ball_in_robot: Point, heading_offset_rad: float = 0.0) -> RobotPose:
    """Where the torso stands so the ball sits at `ball_in_robot` with the kick going `kick_dir_rad`.

    heading_offset_rad is the robot heading relative to the kick: 0 for a forward kick, -pi/2 when
    the kick goes to the robot's left (side kick), +pi/2 when it goes to its right.
    """
    theta = wrap_rad(kick_dir_rad + heading_offset_rad)
    c, s = math.cos(theta), math.sin(theta)
    bx, by = ball_in_robot
    return RobotPose(ball[0] - (c * bx - s * by), ball[1] - (s * bx + c * by), theta)


def detour_waypoint(robot: Point, ball: Point, kick_dir_rad: float, behind_m: float, radius_m: float) -> Point | None:
    """A point beside the ball to walk to first when the robot is not yet behind it, else None.

    Walking straight to a stance behind the ball from its goal side would push the ball the wrong
    way; the waypoint takes the robot around it on the side it already is.
    """
    ux, uy = math.cos(kick_dir_rad), math.sin(kick_dir_rad)
    rx, ry = robot[0] - ball[0], robot[1] - ball[1]
    along = rx * ux + ry * uy  # > 0: robot on the goal side of the ball
    across = -rx * uy + ry * ux
    if along < -0.5 * behind_m:  # half: the waypoint itself counts as behind, no hovering there
        return None
    side = 1.0 if across >= 0.0 else -1.0
    # Beside the ball and a little behind it, so the next leg ends facing the goal.
    return (ball[0] + side * radius_m * -uy - behind_m * ux, ball[1] + side * radius_m * ux - behind_m * uy)
