"""Triangulation: exact bearings give the pose back; noise degrades it gracefully."""

from __future__ import annotations

import math

import numpy as np
import pytest

from robotstadium.field import DEFAULT_FIELD
from robotstadium.localization.landmarks import field_landmarks
from robotstadium.localization.triangulation import (
    LandmarkSighting,
    carry_sighting,
    head_to_robot_bearing,
    triangulate,
    wrap_rad,
)
from robotstadium.representations import Odometry, RobotPose

MARKS = field_landmarks(DEFAULT_FIELD)


def _sight(pose, name, noise_rad=0.0, distance=False, view=(0.0, 0.0), rng=None, dist_noise=0.0):
    x, y, th = pose
    mark = MARKS[name]
    vx = x + math.cos(th) * view[0] - math.sin(th) * view[1]
    vy = y + math.sin(th) * view[0] + math.cos(th) * view[1]
    bearing = math.atan2(mark.y_m - vy, mark.x_m - vx) - th
    d = math.hypot(mark.x_m - x, mark.y_m - y) if distance else None
    if rng is not None:
        bearing += rng.normal(0, noise_rad)
        if d is not None:
            d *= 1 + rng.normal(0, dist_noise)
    return LandmarkSighting(mark.x_m, mark.y_m, float(wrap_rad(bearing)), d, view)


def _err(result, pose):
    p = result.pose
    return math.hypot(p.x_m - pose[0], p.y_m - pose[1]), abs(float(wrap_rad(p.theta_rad - pose[2])))


@pytest.mark.parametrize("pose", [(1.0, 0.5, 0.2), (-1.5, -1.0, 0.6), (2.0, 1.2, -0.4), (0.0, 0.0, 0.0)])
def test_two_posts_and_a_distance_return_the_pose(pose):
    sightings = [_sight(pose, "yellow_left", distance=True, view=(0.05, 0.01)), _sight(pose, "yellow_right", view=(0.04, -0.02))]
    result = triangulate(sightings)
    assert result.method == "resection"
    if result.ambiguous:  # two triangles fit two bearings and one side: a rough prior picks
        assert result.pose.std_xy_m > 0.1
        prior = RobotPose(pose[0] + 0.3, pose[1] - 0.2, pose[2], 0.5, 0.3, True)
        result = triangulate(sightings, prior=prior)
    d, a = _err(result, pose)
    assert d < 1e-6 and a < 1e-6


@pytest.mark.parametrize("pose", [(1.0, 0.5, 1.2), (-2.0, -0.5, -1.0), (0.5, -1.5, -2.5)])
def test_three_bearings_post_and_beacon_return_the_pose(pose):
    names = ("yellow_left", "yellow_right", "beacon_left") if pose[2] > 0 else ("blue_left", "blue_right", "beacon_right")
    result = triangulate([_sight(pose, n) for n in names])
    assert result.method == "resection"
    d, a = _err(result, pose)
    assert d < 1e-6 and a < 1e-6


def test_two_bearings_alone_use_apex_or_prior():
    pose = (1.5, 0.0, 0.0)  # facing the yellow goal squarely: the apex is the truth
    result = triangulate([_sight(pose, "yellow_left"), _sight(pose, "yellow_right")])
    assert result.method == "arc_apex"
    assert _err(result, pose)[0] < 0.01
    oblique = (1.0, 1.0, -0.3)
    prior = RobotPose(0.9, 1.1, -0.25, 0.2, 0.1, True)
    result = triangulate([_sight(oblique, "yellow_left"), _sight(oblique, "yellow_right")], prior=prior)
    assert result.method == "arc_prior"
    assert _err(result, oblique)[0] < 0.15  # the arc point closest to the prior
    assert result.pose.std_xy_m >= 0.3  # and it says it is not measured


def test_noise_degrades_gracefully():
    rng = np.random.default_rng(7)
    errors = {0.5: [], 2.0: []}
    for noise_deg in errors:
        for _ in range(100):
            pose = (rng.uniform(0.5, 2.2), rng.uniform(-1.2, 1.2), rng.uniform(-0.5, 0.5))
            s = [
                _sight(pose, "yellow_left", math.radians(noise_deg), True, rng=rng, dist_noise=0.05),
                _sight(pose, "yellow_right", math.radians(noise_deg), True, rng=rng, dist_noise=0.05),
            ]
            errors[noise_deg].append(_err(triangulate(s), pose))
    small, large = (np.median(np.array(errors[k]), axis=0) for k in (0.5, 2.0))
    assert large[0] < 0.15 and large[1] < math.radians(5)
    assert small[0] <= large[0] and small[1] <= large[1]


def test_degenerate_input_returns_none():
    pose = (0.0, 0.0, 0.0)
    assert triangulate([_sight(pose, "yellow_left")]) is None
    same = _sight(pose, "yellow_left")
    assert triangulate([same, same]) is None


def test_head_relative_and_carried_sightings():
    assert head_to_robot_bearing(0.1, 0.5) == pytest.approx(0.6)
    assert head_to_robot_bearing(3.0, 1.0) == pytest.approx(4.0 - 2 * math.pi)
    # a post seen, then the robot walks and turns: carried over, the sighting still fits the pose
    start, then_odo = (0.5, 0.3, 0.2), Odometry(0.0, 0.0, 0.0)
    old = _sight(start, "yellow_left", view=(0.05, 0.0))
    now_odo = Odometry(0.3, 0.1, 0.4)  # moved in the odometry frame (aligned with start)
    c, s = math.cos(start[2]), math.sin(start[2])
    now = (start[0] + c * 0.3 - s * 0.1, start[1] + s * 0.3 + c * 0.1, start[2] + 0.4)
    carried = carry_sighting(old, then_odo, now_odo)
    fresh = _sight(now, "yellow_right", distance=True)
    prior = RobotPose(now[0] - 0.2, now[1] + 0.2, now[2], 0.5, 0.3, True)  # two triangles fit: a rough prior picks
    result = triangulate([carried, fresh], prior=prior)
    d, a = _err(result, now)
    assert d < 1e-6 and a < 1e-6
