"""The walk in the stadium, through the motors only (short physics runs, perturbed models)."""

from __future__ import annotations

import math

import pytest

from robotstadium.tools.motion_bench_walk import WalkTrialConfig, turn_trial, walk_trial


@pytest.mark.parametrize("seed", [11])
def test_one_metre_walk_stays_up_and_covers_about_a_metre(seed):
    trial = walk_trial(seed, WalkTrialConfig(distance_m=1.0, timeout_s=15.0))
    assert not trial.fell
    assert trial.done
    assert 0.8 <= trial.distance_m <= 1.2
    assert abs(trial.lateral_m) < 0.15
    assert abs(math.degrees(trial.heading_error_rad)) < 5.0
    assert trial.odometry_error_m < 0.15  # the robot's own estimate, without ground truth


def test_turn_of_90_degrees_ends_within_5_degrees():
    trial = turn_trial(12, math.radians(90.0), WalkTrialConfig(timeout_s=15.0))
    assert not trial.fell
    assert trial.done
    assert abs(math.degrees(trial.heading_error_rad)) <= 5.0
    assert math.hypot(trial.distance_m, trial.lateral_m) < 0.1  # in place


def test_side_steps_reach_a_lateral_target():
    from robotstadium.tools.motion_bench_walk import make_simulation, run_request
    from robotstadium.representations import MotionRequest

    request = MotionRequest(kind="walk_to", dy_m=0.12, request_id=1)
    trial = run_request(make_simulation(3), 3, request, WalkTrialConfig(timeout_s=12.0))
    assert not trial.fell and trial.done
    assert trial.lateral_m == pytest.approx(0.12, abs=0.05)
    assert abs(trial.distance_m) < 0.05
