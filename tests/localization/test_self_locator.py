"""The particle filter: converges from a wrong start, recovers after a kidnap, survives a fall."""

from __future__ import annotations

import math

import numpy as np
import pytest

from robotstadium.localization.oracle import OracleConfig
from robotstadium.localization.self_locator import SelfLocator
from robotstadium.representations import GoalPercept, GoalPostPercept, Odometry, Percepts, RobotPose

from robotstadium.localization.synthetic_walk import compose, pose_error, walk


def _run(locator, ticks, kidnap_at_s=None, kidnap_to=None):
    errors = []
    for tick in ticks:
        pose = locator.update(tick.odometry, tick.percepts)
        errors.append((tick.time_s, *pose_error(pose, tick.truth), pose.valid))
    return np.array(errors)


@pytest.mark.parametrize("seed", [0, 1])
def test_converges_from_a_wrong_start_along_a_path(seed):
    # told it is on the other half, facing the other way: the goal colours must undo that
    locator = SelfLocator(seed=seed, initial_pose=RobotPose(1.0, 0.5, 0.3 + math.pi, 0.3, 0.3, True))
    errors = _run(locator, walk(seed, duration_s=20.0, start=(-1.0, -0.5, 0.3), percept_every=2, dt_s=0.02))
    late = errors[errors[:, 0] >= 10.0]
    assert np.median(late[:, 1]) < 0.12
    assert np.median(late[:, 2]) < math.radians(5)
    assert late[:, 3].mean() > 0.9  # and it says it is localised
    assert errors[0, 1] > 1.5  # it really started wrong


def test_converges_from_no_knowledge():
    locator = SelfLocator(seed=4)
    assert not locator.pose.valid
    errors = _run(locator, walk(4, duration_s=15.0, start=(0.5, 1.0, -0.8), percept_every=2, dt_s=0.02))
    late = errors[errors[:, 0] >= 8.0]
    assert np.median(late[:, 1]) < 0.15


def test_recovers_after_a_kidnap():
    seed = 2
    locator = SelfLocator(seed=seed)
    first = _run(locator, walk(seed, duration_s=10.0, start=(-1.5, 0.5, 0.0), percept_every=2, dt_s=0.02))
    assert np.median(first[first[:, 0] > 6.0][:, 1]) < 0.15
    # picked up and put down 2.5 m away, turned; the odometry goes on as if nothing happened
    last_odometry = list(walk(seed, duration_s=10.0, start=(-1.5, 0.5, 0.0), percept_every=2, dt_s=0.02))[-1].odometry
    after, flagged = [], False
    for tick in walk(seed + 10, duration_s=15.0, start=(1.0, -0.8, 2.0), percept_every=2, dt_s=0.02):
        odo = compose(last_odometry, tick.odometry)
        pose = locator.update(odo, tick.percepts)
        after.append((tick.time_s, *pose_error(pose, tick.truth)))
        flagged = flagged or (tick.time_s < 2.0 and not pose.valid)
    after = np.array(after)
    assert after[0, 1] > 1.5
    assert np.median(after[after[:, 0] > 8.0][:, 1]) < 0.15
    assert locator.injected_total > 0
    assert flagged  # soon after the kidnap the pose said it was not to be trusted


def test_a_fall_spreads_the_heading():
    locator = SelfLocator(seed=1, initial_pose=RobotPose(0.0, 0.0, 0.0, 0.02, 0.02, True))
    before = locator.pose.std_theta_rad
    locator.update(Odometry(), (), fallen="fallen_front")
    locator.update(Odometry(), (), fallen="upright")
    assert locator.pose.std_theta_rad > 5 * before


def test_whole_goal_percept_names_the_sides():
    left = GoalPostPercept("yellow", "unknown", 0.3, 40.0)
    right = GoalPostPercept("yellow", "unknown", -0.3, 120.0)
    frame = Percepts(0.0, "CameraTop", posts=(), goals=(GoalPercept("yellow", left, right),))
    locator = SelfLocator(seed=0, initial_pose=RobotPose(0.0, 0.0, 0.0, 1.0, 0.5, True))
    for k in range(30):
        locator.update(Odometry(), (frame,))
    # on the yellow goal's axis, facing it: the apex of the arc where the posts are 0.6 rad apart
    expected_x = 3.05 - 0.8 / math.tan(0.3)
    assert locator.pose.y_m == pytest.approx(0.0, abs=0.3)
    assert locator.pose.theta_rad == pytest.approx(0.0, abs=0.15)
    assert locator.pose.x_m == pytest.approx(expected_x, abs=0.6)


def test_empty_frames_and_no_odometry_are_harmless():
    locator = SelfLocator(seed=3, initial_pose=RobotPose(1.0, 1.0, 1.0, 0.05, 0.05, True))
    pose = locator.update(None, (Percepts(0.0, "CameraTop"),))
    assert pose.x_m == pytest.approx(1.0, abs=0.1) and pose.valid


def test_false_posts_missed_detections_and_unknown_sides_still_converge():
    # 5 % of frames with a made-up post of any colour and side: 2.5 times the vision's allowance
    noisy = OracleConfig(detection_probability=0.8, side_known_probability=0.5, false_post_probability=0.05)
    locator = SelfLocator(seed=6)
    errors = _run(locator, walk(6, duration_s=15.0, start=(-0.5, 0.8, -0.4), percept_every=2, dt_s=0.02, oracle=noisy))
    late = errors[errors[:, 0] >= 8.0]
    assert np.median(late[:, 1]) < 0.15
    assert np.median(late[:, 2]) < math.radians(5)


def test_broken_and_unknown_percepts_are_ignored():
    from robotstadium.representations import BeaconPercept

    locator = SelfLocator(seed=5, initial_pose=RobotPose(0.5, 0.5, 0.0, 0.05, 0.05, True))
    junk = Percepts(0.0, "CameraTop", posts=(GoalPostPercept("yellow", "left", math.nan, 10.0, math.inf),
                                             GoalPostPercept("green", "left", 0.1, 20.0)),
                    beacons=(BeaconPercept("beacon_middle", 0.2, 30.0),))
    pose = locator.update(Odometry(), (junk,))
    assert math.isfinite(pose.x_m) and pose.valid
    assert pose.x_m == pytest.approx(0.5, abs=0.1)


def test_an_odometry_restart_is_not_a_walk():
    locator = SelfLocator(seed=2, initial_pose=RobotPose(1.0, -0.5, 0.5, 0.02, 0.02, True))
    locator.update(Odometry(5.0, 3.0, 1.0))
    pose = locator.update(Odometry(0.0, 0.0, 0.0))  # the motion layer started counting again
    assert pose.x_m == pytest.approx(1.0, abs=0.05) and pose.y_m == pytest.approx(-0.5, abs=0.05)
    pose = locator.update(Odometry(0.1, 0.0, 0.0))  # and a real step after it counts
    assert pose.x_m == pytest.approx(1.0 + 0.1 * math.cos(0.5), abs=0.03)


def test_particles_injected_far_off_the_field_are_brought_back_onto_the_carpet():
    # a post seen near the horizon by a robot tipping over has a distance of kilometres: the
    # particles drawn at it must not leave the carpet (their cluster grid once asked for 26 GiB)
    locator = SelfLocator(seed=3, initial_pose=RobotPose(1.0, 1.0, 1.0, 0.05, 0.05, True))
    far = np.tile([3.0e6, -2.0e6, 0.5], (len(locator.particles), 1))
    locator._injection = lambda k, frames: far[:k].copy()
    locator._w_slow, locator._w_fast = 1.0, 1e-3  # the fit has collapsed: inject
    locator._after_measurements(1e-3, ())
    assert locator.injected_total > 0
    hx, hy = locator.field.carpet_length_m / 2, locator.field.carpet_width_m / 2
    assert np.all(np.abs(locator.particles[:, 0]) <= hx) and np.all(np.abs(locator.particles[:, 1]) <= hy)
    assert locator._estimate(recluster=True).x_m <= hx


def test_the_cluster_of_a_cloud_spread_over_kilometres_is_found_without_a_huge_grid():
    from robotstadium.localization import particle_models as pm

    rng = np.random.default_rng(0)
    cloud = np.column_stack([rng.normal(1.0, 0.05, 200), rng.normal(-0.5, 0.05, 200), rng.normal(0.3, 0.02, 200)])
    cloud[:3, :2] = [[5.0e8, -4.0e8], [-7.0e8, 9.0e8], [1.0e9, 1.0e9]]  # a few wild ones
    x, y, th, *_ = pm.cluster_estimate(cloud, np.full(200, 1 / 200), 0.5, 0.5)
    assert x == pytest.approx(1.0, abs=0.05) and y == pytest.approx(-0.5, abs=0.05) and th == pytest.approx(0.3, abs=0.05)
