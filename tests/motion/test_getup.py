"""Getting up after real falls caused by a push (short physics runs)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from robotstadium import nao
from robotstadium.tools.motion_bench_falls import FallTrialConfig, fall_trial
from robotstadium.motion.get_up import GetUp, GetUpConfig, com_ahead_of_feet_m, motion_for
from robotstadium.motion.keyframes import load_motion
from robotstadium.tools.motion_bench_getups import get_up_after_push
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
    assert trial.attempts == 1  # the quick rise, at its first try


def test_a_robot_pushed_onto_its_back_rolls_onto_its_front_and_stands_up(sim):
    trial = fall_trial(sim, "back", seed=1, config=ONE_GET_UP)
    assert trial.fell_side == "back" and trial.detected_as == "fallen_back"
    assert trial.stood_up, trial
    assert trial.attempts == 2  # the roll, then the get-up from the front


def _lying_frame(time_s: float, pitch_rad: float, roll_rad: float = 0.0) -> SensorFrame:
    return SensorFrame(time_s, STAND_POSE_RAD.copy(), np.array([0.0, 0.0, 9.81]), np.zeros(3), roll_rad, pitch_rad,
                       np.zeros(len(nao.FSR_NAMES)))


def _play(get_up: GetUp, t: float, seconds: float, state: str, pitch_rad: float, roll_rad: float = 0.0) -> float:
    for _ in range(int(round(seconds / 0.01))):
        get_up.step(_lying_frame(t, pitch_rad, roll_rad), state)
        t += 0.01
    return t


@pytest.mark.parametrize("roll_rad", [1.5, -1.5])
def test_a_roll_that_stalls_on_a_flank_is_followed_by_a_push_off_with_the_lower_arm(roll_rad):
    get_up = GetUp()
    get_up.start(_lying_frame(0.0, -1.5), "fallen_back")
    t = _play(get_up, 0.0, 0.5, "fallen_back", -1.5)
    assert get_up.motion_name == "roll_over_back" and get_up.attempts == 1
    while get_up.attempts == 1 and t < 10.0:  # the roll plays and ends on a flank
        t = _play(get_up, t, 0.1, "fallen_back", 0.0, roll_rad)
    assert get_up.motion_name == "push_off_flank" and get_up.attempts == 2
    push = get_up._player.motion
    # roll > 0: the left side up, so the right arm is the lower one and pushes (mirrored otherwise)
    lower = nao.JOINT_INDEX["RShoulderRoll" if roll_rad > 0 else "LShoulderRoll"]
    assert abs(push.keyframes[-1].angles_rad[lower]) == pytest.approx(math.radians(76.0))
    while get_up.attempts == 2 and t < 20.0:  # the push ends with the robot still on the flank
        t = _play(get_up, t, 0.1, "fallen_back", 0.0, roll_rad)
    assert get_up.motion_name == "roll_over_back"  # not a second push in a row


def test_a_robot_lying_on_a_flank_after_its_fall_rolls_rather_than_pushes():
    get_up = GetUp()
    get_up.start(_lying_frame(0.0, 0.0, 1.5), "fallen_back")
    _play(get_up, 0.0, 0.5, "fallen_back", 0.0, 1.5)
    assert get_up.motion_name == "roll_over_back"


def test_a_rise_from_the_front_that_tips_over_backwards_rolls_over_at_once():
    get_up = GetUp()
    get_up.start(_lying_frame(0.0, 1.5), "fallen_front")
    t = _play(get_up, 0.0, 0.5, "fallen_front", 1.5)
    assert get_up.motion_name == "get_up_front" and get_up.attempts == 1
    t = _play(get_up, t, get_up.config.tipped_back_s - 0.05, "fallen_back", -1.5)
    assert get_up.motion_name == "get_up_front"  # a moment on the back is not yet a tip-over
    _play(get_up, t, 0.1, "fallen_back", -1.5)
    assert get_up.motion_name == "roll_over_back" and get_up.attempts == 2


def test_a_rise_that_leaves_the_robot_face_down_is_followed_by_the_careful_rise():
    get_up = GetUp()
    get_up.start(_lying_frame(0.0, 1.5), "fallen_front")
    t = _play(get_up, 0.0, 0.5, "fallen_front", 1.5)
    assert get_up._player.motion.name == "get_up_front"
    while get_up.attempts == 1 and t < 20.0:  # the rise plays and ends with the robot still face down
        t = _play(get_up, t, 0.1, "fallen_front", 1.5)
    assert get_up.motion_name == "get_up_front" and get_up._player.motion.name == "get_up_front_careful"
    assert get_up._player.motion.duration_s > 1.5 * load_motion("get_up_front").duration_s


def test_a_roll_that_leaves_the_robot_on_its_back_is_tried_over_the_other_shoulder():
    get_up = GetUp()
    get_up.start(_lying_frame(0.0, -1.5), "fallen_back")
    t = _play(get_up, 0.0, 0.5, "fallen_back", -1.5)
    first = get_up._player.motion
    assert get_up.motion_name == "roll_over_back" and get_up.attempts == 1
    while get_up.attempts == 1 and t < 10.0:  # the roll plays and ends: still on the back
        t = _play(get_up, t, 0.1, "fallen_back", -1.5)
    second = get_up._player.motion
    assert get_up.motion_name == "roll_over_back" and get_up.attempts == 2
    assert second.name == "roll_over_back_sure_mirrored" and first.name == "roll_over_back"
    # mirrored: the right arm does what the left did in the surer roll
    left, right = nao.JOINT_INDEX["LShoulderRoll"], nao.JOINT_INDEX["RShoulderRoll"]
    sure = load_motion("roll_over_back_sure")
    assert first.keyframes[0].angles_rad[right] == pytest.approx(math.radians(-76.0))
    assert second.keyframes[0].angles_rad[left] == pytest.approx(-sure.keyframes[0].angles_rad[right])
    assert sure.duration_s > first.duration_s  # slower: the first roll stays the quick one
    while get_up.attempts == 2 and t < 20.0:  # still on the back: the third roll, the first shoulder again
        t = _play(get_up, t, 0.1, "fallen_back", -1.5)
    assert get_up._player.motion.name == get_up.playing == "roll_over_back_sure"


def test_a_robot_shoved_sideways_lands_on_a_flank_and_stands_up_again(sim):
    trial = get_up_after_push(sim, 5, math.radians(-98.0), walking=False, limit_s=20.0)
    assert trial.fell and trial.stood_up, trial
    assert trial.requests == 1
    # where the time went: each motion with when it began, the last the rise that stood
    names, starts = [m for m, _ in trial.motions], [t for _, t in trial.motions]
    assert names[-1] == "get_up_front" and starts == sorted(starts) and 0.0 < starts[0] < starts[-1] < trial.time_to_stand_s


def test_a_rise_that_goes_over_its_head_is_given_up_for_the_careful_rise_at_once():
    get_up = GetUp()
    get_up.start(_lying_frame(0.0, 1.5), "fallen_front")
    t = _play(get_up, 0.0, 0.5, "fallen_front", 1.5)
    quick = get_up._player
    names = [k.name for k in quick.motion.keyframes]
    check = names.index(get_up.config.crouch_check_keyframe)
    head_down_roll_rad = 3.0  # the torso upside down: up_z = cos(3.0) ~ -0.99
    while quick.keyframe_index(t + 0.01) < check:  # head down while folding up is part of the rise
        t = _play(get_up, t, 0.01, "fallen_front", 0.0, head_down_roll_rad)
        assert get_up._player is quick
    _play(get_up, t, 0.02, "fallen_front", 0.0, head_down_roll_rad)
    assert get_up._player is not quick and get_up._player.motion.name == "get_up_front_careful"
    assert get_up.attempts == 2
    assert t < quick.motion.duration_s  # well before the quick rise's keyframes would have ended


def test_a_rise_whose_crouch_sits_on_the_feet_goes_on_rising():
    get_up = GetUp()
    get_up.start(_lying_frame(0.0, 1.5), "fallen_front")
    t = _play(get_up, 0.0, 0.5, "fallen_front", 1.5)
    quick = get_up._player
    crouch_on_feet_pitch_rad = 1.15  # up = (-0.91, 0, 0.41): leaning far forward over the feet
    while not quick.done(t):
        t = _play(get_up, t, 0.05, "fallen_front", crouch_on_feet_pitch_rad)
        assert get_up._player is quick and get_up.attempts == 1


class _ScriptedEngine:
    """Reports lying from 2.5 s, a finished get-up at 3.0 s, lying again at 3.5 s (a rise that
    toppled over at its end), and a get-up that lasts from `second_rise_s` on (None: never)."""

    def __init__(self, second_rise_s):
        from types import SimpleNamespace

        self.second_rise_s = second_rise_s
        self.get_up = SimpleNamespace(phase="get_up_front", playing="get_up_front", attempts=1)  # what the bench's log reads

    def step(self, frame, request):
        from robotstadium.representations import ActuatorCommand, MotionStatus

        t = frame.time_s
        up = (3.0 <= t < 3.5) or (self.second_rise_s is not None and t >= self.second_rise_s) or t < 2.5
        status = MotionStatus(motion="get_up_back", done=up and request.kind == "get_up",
                              fallen="upright" if up else "fallen_back", request_id=request.request_id)
        return ActuatorCommand(STAND_POSE_RAD.copy(), np.ones(nao.JOINT_COUNT)), status


@pytest.mark.parametrize("second_rise_s", [5.0, None])
def test_a_get_up_counts_only_when_the_robot_is_still_standing_a_while_later(sim, monkeypatch, second_rise_s):
    from robotstadium.representations import MotionRequest
    from robotstadium.tools import motion_bench_getups as bench
    from robotstadium.stadium.simulation import Placement

    def start(sim_, seed, walking):
        frames = sim_.reset(seed, [Placement(-1.0, 0.0, 0.0)])
        return frames, _ScriptedEngine(second_rise_s), MotionRequest(request_id=1)

    monkeypatch.setattr(bench, "start_trial", start)
    monkeypatch.setattr(bench, "shove", lambda *a: None)  # the robot really stands: truth says upright
    trial = bench.get_up_after_push(sim, 0, 0.0, walking=False, limit_s=8.0)
    assert trial.fell
    if second_rise_s is None:
        assert not trial.stood_up and trial.time_to_stand_s == math.inf
    else:
        assert trial.stood_up and trial.requests == 2
        assert trial.time_to_stand_s == pytest.approx(second_rise_s - 2.0, abs=0.05)
