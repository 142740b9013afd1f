"""E2's triangulation seeds the particle filter; the head glances at a landmark when it is unsure."""

from __future__ import annotations

import math

from robotstadium.behavior.head_glance import GlanceConfig, HeadGlance
from robotstadium.localization.self_locator import SelfLocator
from robotstadium.player import Player
from robotstadium.representations import RobotPose


def test_a_seed_brings_a_drifted_filter_to_the_triangulated_pose():
    locator = SelfLocator(seed=3, initial_pose=RobotPose(-1.0, 1.0, 0.5, 0.05, 0.05, True))
    assert math.dist((locator.pose.x_m, locator.pose.y_m), (-1.0, 1.0)) < 0.1
    fix = RobotPose(0.5, -0.3, -1.0, 0.04, 0.04, True)
    locator.seed(fix, share=0.6)
    assert math.dist((locator.pose.x_m, locator.pose.y_m), (0.5, -0.3)) < 0.1
    assert abs(math.remainder(locator.pose.theta_rad + 1.0, 2 * math.pi)) < 0.1


def test_the_player_seeds_once_from_each_triangulation():
    player = Player()
    memory = player.behavior.memory
    memory.located, memory.located_source = RobotPose(1.5, 0.5, 2.0, 0.04, 0.04, True), "triangulation"
    player._seed_from_triangulation()
    assert math.dist((player.pose.x_m, player.pose.y_m), (1.5, 0.5)) < 0.15
    injected = player.self_locator.injected_total
    player._seed_from_triangulation()
    assert player.self_locator.injected_total == injected  # the same fix is not seeded twice
    memory.located, memory.located_source = RobotPose(-1.5, 0.5, 2.0, 0.04, 0.04, True), "world_model"
    player._seed_from_triangulation()
    assert player.self_locator.injected_total == injected  # the filter's own pose is no seed


def test_an_uncertain_pose_glances_at_the_nearest_landmark_for_a_while_then_waits():
    glance = HeadGlance(config=GlanceConfig(glance_s=1.0, every_s=5.0))
    sure = RobotPose(0.0, -1.0, 0.0, 0.05, 0.05, True)
    assert glance.head(0.0, sure) is None
    unsure = RobotPose(0.0, -1.0, 0.0, 0.5, 0.2, True)  # facing the yellow goal, beacon to the right
    head = glance.head(1.0, unsure)
    expected = math.atan2(-1.4, 0.0) - 0.0  # the beacon at (0, -2.4) is 90 deg away, the goal
    goal = math.atan2(1.0, 3.0)  # at (3, 0) only 18 deg: the nearest to the viewing direction
    assert head.kind == "fixed" and abs(head.yaw_rad - goal) < 1e-9 and abs(expected) > abs(goal)
    assert glance.head(1.5, unsure) == head and glance.head(2.1, unsure) is None  # over after 1 s
    assert glance.head(5.5, unsure) is None and glance.head(6.1, unsure) is not None  # one in 5 s
    assert glance.head(6.5, unsure, allowed=False) is None  # the ball came near: back at once


def test_non_finite_particles_start_afresh_and_a_non_finite_seed_is_ignored():
    import numpy as np

    from robotstadium.representations import Odometry

    locator = SelfLocator(seed=4, initial_pose=RobotPose(0.5, 0.5, 0.0, 0.05, 0.05, True))
    locator.particles[:10] = np.nan
    locator.seed(RobotPose(float("nan"), 0.0, 0.0, 0.05, 0.05, True))
    pose = locator.update(Odometry(), ())
    assert np.isfinite(locator.particles).all() and locator.non_finite_particles_total == 10
    assert math.isfinite(pose.x_m) and math.dist((pose.x_m, pose.y_m), (0.5, 0.5)) < 0.2


def test_a_seed_off_the_carpet_is_ignored():
    locator = SelfLocator(seed=5, initial_pose=RobotPose(0.5, 0.5, 0.0, 0.05, 0.05, True))
    locator.seed(RobotPose(4.0e6, -2.0e5, 0.3, 0.05, 0.05, True))
    assert locator.injected_total == 0 and math.dist((locator.pose.x_m, locator.pose.y_m), (0.5, 0.5)) < 0.2
