"""Kicks in the stadium: the ball goes where the kick says and the robot stays on its feet."""

from __future__ import annotations

import math

import pytest

from robotstadium.tools.motion_bench_keyframes import KeyframeBenchConfig, kick_trial
from robotstadium.motion.kicks import kick_geometry
from robotstadium.stadium.simulation import Simulation, StadiumConfig

# Short runs: stop soon after the kick instead of waiting for the ball to stop rolling.
SHORT = KeyframeBenchConfig(kick_timeout_s=4.5)


@pytest.fixture(scope="module")
def sim():
    return Simulation(StadiumConfig.for_robots(1))


def test_a_right_forward_kick_moves_the_ball_forward_without_falling(sim):
    trial = kick_trial(sim, "right", "forward", seed=1, config=SHORT)
    assert not trial.fell
    assert trial.distance_m > 1.0
    assert abs(trial.lateral_m) < 0.3 * trial.distance_m  # mostly straight ahead


def test_the_mirrored_left_kick_works_too(sim):
    trial = kick_trial(sim, "left", "forward", seed=2, config=SHORT)
    assert not trial.fell
    assert trial.distance_m > 1.0


def test_a_side_kick_with_the_inside_of_the_right_foot_sends_the_ball_left(sim):
    trial = kick_trial(sim, "right", "side", seed=3, config=SHORT)
    assert kick_geometry("right", "side").direction_rad == pytest.approx(math.pi / 2, abs=1e-3)
    assert not trial.fell
    assert trial.lateral_m > 0.5
    assert trial.distance_m < 1.3 * trial.lateral_m  # sideways, not forward
