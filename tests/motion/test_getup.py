"""Getting up after real falls caused by a push (short physics runs)."""

from __future__ import annotations

import numpy as np
import pytest

from robotstadium import nao
from robotstadium.tools.motion_bench_falls import FallTrialConfig, fall_trial
from robotstadium.motion.get_up import GetUpConfig, com_ahead_of_feet_m, motion_for
from robotstadium.motion.poses import STAND_POSE_RAD
from robotstadium.representations import SensorFrame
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
    assert motion_for("fallen_back") == "roll_over_back"  # then the front get-up
    assert motion_for("fallen_back", GetUpConfig(roll_over_when_back=False)) == "get_up_back"
    with pytest.raises(ValueError, match="upright"):
        motion_for("upright")


def _standing_frame(pitch_rad: float) -> SensorFrame:
    return SensorFrame(0.0, STAND_POSE_RAD.copy(), np.array([0.0, 0.0, 9.81]), np.zeros(3), 0.0, pitch_rad,
                       np.full(len(nao.FSR_NAMES), 6.0))


def test_the_balance_sees_the_centre_of_mass_move_ahead_of_the_feet_when_the_robot_leans_forward():
    upright = com_ahead_of_feet_m(_standing_frame(0.0))
    assert abs(upright) < 0.03  # the stand pose keeps it over the soles
    assert com_ahead_of_feet_m(_standing_frame(0.1)) > upright + 0.02  # ~0.25 m high: 0.1 rad ~ 2.5 cm
    assert com_ahead_of_feet_m(_standing_frame(-0.1)) < upright - 0.02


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


def test_a_robot_pushed_onto_its_back_rolls_onto_its_front_and_stands_up(sim):
    trial = fall_trial(sim, "back", seed=1, config=ONE_GET_UP)
    assert trial.fell_side == "back" and trial.detected_as == "fallen_back"
    assert trial.stood_up, trial
    assert trial.attempts == 2  # the roll, then the get-up from the front
