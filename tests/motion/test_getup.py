"""Getting up after real falls caused by a push (short physics runs)."""

from __future__ import annotations

import pytest

from robotstadium.motion.bench_falls import FallTrialConfig, fall_trial
from robotstadium.motion.get_up import GetUpConfig, motion_for
from robotstadium.stadium.simulation import Simulation, StadiumConfig


# Short runs: long enough for the fall and the first motion(s), not for every retry.
FALL_ONLY = FallTrialConfig(timeout_s=5.0)
ONE_GET_UP = FallTrialConfig(timeout_s=14.0)


@pytest.fixture(scope="module")
def sim():
    return Simulation(StadiumConfig.for_robots(1))


def test_the_get_up_motion_depends_on_the_side_facing_up():
    assert motion_for("fallen_front") == "get_up_front"  # over the feet, like a Nao
    assert motion_for("fallen_front", GetUpConfig(roll_over_when_front=True)) == "roll_over_front"  # the paper
    assert motion_for("fallen_back", GetUpConfig(roll_over_when_back=False)) == "get_up_back"
    assert motion_for("fallen_back", GetUpConfig(roll_over_when_back=True)) == "roll_over_back"
    with pytest.raises(ValueError, match="upright"):
        motion_for("upright")


# The get-up from the back does not work yet in this model: the robot sits up and rises onto its
# feet for a moment, then tips back (hip pitch stops at -88 deg, ankle at -68 deg: the centre of
# mass stays ~10 cm behind the feet). Recorded as an expected failure, strict, so that the marker
# must go the day it works.
GETUP_BACK_NOT_YET = pytest.mark.xfail(strict=True, reason="from the back no motion stands yet (COM ~10 cm behind the feet)")


def test_a_push_backwards_lays_the_robot_on_its_back_and_the_get_up_starts(sim):
    trial = fall_trial(sim, "back", seed=1, config=FALL_ONLY)
    assert trial.fell_side == "back" and trial.detected_as == "fallen_back"
    assert trial.latency_s <= 0.5
    assert trial.attempts >= 1


def test_a_robot_pushed_onto_its_front_stands_up_over_its_feet(sim):
    trial = fall_trial(sim, "front", seed=2, config=ONE_GET_UP)
    assert trial.fell_side == "front" and trial.detected_as == "fallen_front"
    assert trial.stood_up, trial
    assert trial.attempts == 1


@GETUP_BACK_NOT_YET
def test_a_robot_pushed_onto_its_back_stands_up_again(sim):
    trial = fall_trial(sim, "back", seed=1, config=ONE_GET_UP)
    assert trial.fell_side == "back" and trial.detected_as == "fallen_back"
    assert trial.stood_up, trial
