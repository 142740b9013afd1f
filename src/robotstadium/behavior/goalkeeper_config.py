"""The goalkeeper's thresholds, and the geometry of its goal area (pure functions of the map)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from robotstadium.behavior.field_player_config import FieldPlayerConfig
from robotstadium.behavior.geometry import Point, goal_centre
from robotstadium.field import DEFAULT_FIELD, FieldConfig, GoalColour


@dataclass(frozen=True)
class GoalkeeperConfig:
    guard_radius_m: float = 0.40  # stand this far from the goal centre, towards the ball *(choice)*
    line_margin_m: float = 0.10  # keep this far inside the goal area's edges
    position_deadband_m: float = 0.05  # nearer the guard spot than this: stand still
    face_ball_deadband_rad: float = math.radians(10.0)
    #: standing on its spot, the keeper walks again only when the spot moved this far or the
    #: ball this far round (the deadbands above without hysteresis made it start a walk every
    #: few seconds, and it fell on its spot with nobody near)
    reposition_beyond_m: float = 0.15
    reface_beyond_rad: float = math.radians(25.0)
    shot_speed_mps: float = 0.35  # slower than this towards the goal: not a shot
    shot_horizon_s: float = 3.0  # a shot crossing the goal line later than this is not urgent
    shot_margin_m: float = 0.25  # a shot this far outside a post still counts
    #: the ball's rolling deceleration on the carpet (the field map's calibration)
    ball_deceleration_mps2: float = DEFAULT_FIELD.ball.rolling_deceleration_mps2
    block_vy_mps: float = 0.10  # side-steps as fast as the walk allows (the motion clamps)
    block_timeout_s: float = 3.0
    stopped_speed_mps: float = 0.12  # slower than this: the shot is over
    area_entry_margin_m: float = 0.10  # the ball this far outside the area counts as inside
    area_exit_margin_m: float = 0.40  # cleared when it is this far outside
    ball_lost_s: float = 4.0
    #: a robot nearer the guard spot than this stands on it: the keeper takes another spot
    robot_clearance_m: float = 0.40
    #: the keeper leaves a ball in its area to a teammate nearer to it (its own goals came from
    #: both walking at it), and leaves a clearance when the teammate is nearer by this much
    yield_to_teammate: bool = True
    yield_margin_m: float = 0.2
    #: without a world-model pose the keeper assumes it started on its guard spot, facing the field
    assume_start_on_guard_spot: bool = True
    #: sweeps, head tracking, kick stance and walk gains are the field player's
    common: FieldPlayerConfig = field(default_factory=FieldPlayerConfig)


DEFAULT_GOALKEEPER = GoalkeeperConfig()


def own_colour(attack_colour: GoalColour) -> GoalColour:
    return "blue" if attack_colour == "yellow" else "yellow"


def field_sign(own: GoalColour) -> float:
    """+1 when the keeper's goal is at -x (it faces +x), -1 when at +x."""
    return 1.0 if own == "blue" else -1.0


def in_goal_area(point: Point, field: FieldConfig, own: GoalColour, margin_m: float) -> bool:
    gx = field.goal_x_m(own)
    depth = (point[0] - gx) * field_sign(own)  # metres in front of the goal line
    return -margin_m <= depth <= field.goal_area_depth_m + margin_m and \
        abs(point[1]) <= field.goal_area_width_m / 2 + margin_m


def guard_spot(ball: Point | None, field: FieldConfig, own: GoalColour, c: GoalkeeperConfig) -> Point:
    """On the line from the goal centre to the ball, inside the goal area."""
    gx, gy = goal_centre(field, own)
    sign = field_sign(own)
    line_x = field.goal_x_m(own)
    if ball is None:
        return (line_x + sign * c.guard_radius_m, 0.0)
    dx, dy = ball[0] - gx, ball[1] - gy
    norm = math.hypot(dx, dy)
    if norm < 1e-6 or dx * sign <= 0:  # ball level with or behind the goal: guard the near post
        dx, dy, norm = sign, math.copysign(1.0, ball[1] - gy), math.sqrt(2.0)
    x, y = gx + dx / norm * c.guard_radius_m, gy + dy / norm * c.guard_radius_m
    near, far = line_x + sign * c.line_margin_m, line_x + sign * (field.goal_area_depth_m - c.line_margin_m)
    x = min(max(x, min(near, far)), max(near, far))
    y_max = field.post_centre_y_m
    return (x, min(max(y, -y_max), y_max))


def spot_clear_of_robots(spot: Point, robots, field: FieldConfig, own: GoalColour, c: GoalkeeperConfig) -> Point:
    """The guard spot, or one free of robots (field frame (x, y, teammate)): first back along the
    line to the goal (still between ball and goal), else sideways along the area, away from the
    robot. Walking onto a robot's spot is a collision, with an opponent a pushing foul."""
    def free(p: Point) -> bool:
        return all(math.hypot(x - p[0], y - p[1]) >= c.robot_clearance_m for x, y, _ in robots)

    if free(spot):
        return spot
    near_x = field.goal_x_m(own) + field_sign(own) * c.line_margin_m
    for k in range(1, 5):  # a quarter of the way back at a time, to the line's margin
        u = k / 4
        back = (spot[0] + (near_x - spot[0]) * u, spot[1] * (1.0 - 0.5 * u))
        if free(back):
            return back
    x, y = spot
    y_max = field.goal_area_width_m / 2 - c.line_margin_m
    for rx, ry, _ in robots:
        if math.hypot(rx - x, ry - y) < c.robot_clearance_m:
            side = 1.0 if ry <= y else -1.0
            y = min(max(ry + side * c.robot_clearance_m, -y_max), y_max)
    return x, y


def teammate_nearer_ball(ball: Point, me: Point, robots, margin_m: float) -> bool:
    """Whether a teammate (robots: field frame (x, y, teammate)) is nearer `ball` than `me` by more
    than `margin_m`: it is playing the ball."""
    mine = math.dist(ball, me)
    return any(mate and math.hypot(x - ball[0], y - ball[1]) + margin_m < mine for x, y, mate in robots)


def predict_crossing(ball: Point, velocity: tuple[float, float], line_x_m: float,
                     c: GoalkeeperConfig) -> tuple[float, float] | None:
    """Where (y) and when (s) a rolling ball crosses the line x = line_x_m; None if it will not."""
    vx, vy = velocity
    if abs(vx) < 1e-6 or (line_x_m - ball[0]) * vx <= 0:
        return None
    time_s = (line_x_m - ball[0]) / vx
    speed = math.hypot(vx, vy)
    # It stops after speed^2 / 2a: a ball that stops before the line is no shot.
    travel = speed * time_s
    if travel > speed * speed / (2.0 * c.ball_deceleration_mps2):
        return None
    return ball[1] + vy * time_s, time_s
