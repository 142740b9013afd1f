"""Fall detection: synthetic inertial readings, then real falls caused by a push (short physics)."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from robotstadium import nao
from robotstadium.tools.motion_bench_falls import torso_touches_ground
from robotstadium.motion.fall_detector import FallDetector, protective_command, up_vector
from robotstadium.motion.poses import STAND_POSE_RAD
from robotstadium.representations import ActuatorCommand, SensorFrame
from robotstadium.stadium.simulation import Placement, Simulation, StadiumConfig


def _frame(t_s, pitch_deg=0.0, roll_deg=0.0, gyro=(0.0, 0.0, 0.0)) -> SensorFrame:
    up = up_vector(math.radians(roll_deg), math.radians(pitch_deg))
    return SensorFrame(t_s, STAND_POSE_RAD.copy(), 9.81 * up, np.asarray(gyro, float),
                       math.radians(roll_deg), math.radians(pitch_deg), np.zeros(8))


def _feed(detector, pitches_deg, t0=0.0, gyro=(0.0, 0.0, 0.0), roll_deg=0.0):
    states = []
    for i, p in enumerate(pitches_deg):
        states.append(detector.update(_frame(t0 + 0.01 * i, p, roll_deg, gyro)))
    return states


def test_up_vector_matches_gravity_in_the_torso_frame():
    assert np.allclose(up_vector(0.0, 0.0), [0, 0, 1])
    assert np.allclose(up_vector(0.0, math.pi / 2), [-1, 0, 0])  # face down: the chest faces the ground
    assert np.allclose(up_vector(0.0, -math.pi / 2), [1, 0, 0])  # on the back


def test_standing_and_swaying_stays_upright():
    detector = FallDetector()
    states = _feed(detector, [10 * math.sin(0.05 * i) for i in range(300)], gyro=(0.2, 0.2, 0))
    assert set(states) == {"upright"}


@pytest.mark.parametrize("sign, side", [(1, "fallen_front"), (-1, "fallen_back")])
def test_a_fall_goes_through_falling_to_the_lying_side(sign, side):
    detector = FallDetector()
    tipping = [sign * 2.0 * i for i in range(46)]  # 0 .. 90 deg in 0.45 s
    states = _feed(detector, tipping, gyro=(0, 3.5, 0)) + _feed(detector, [sign * 90.0] * 30, t0=0.46)
    assert states[0] == "upright" and "falling" in states and states[-1] == side
    assert states.index("falling") < states.index(side)


def test_a_robot_lying_still_is_classified_at_once_and_stays_until_upright_for_a_while():
    detector = FallDetector()
    assert _feed(detector, [-90.0] * 3)[-1] == "fallen_back"
    # a get-up passes through large tilts; only a sustained upright torso ends the fall
    states = _feed(detector, [-60, -30, -10, 0, 0], t0=1.0)
    assert states[-1] == "fallen_back"
    assert _feed(detector, [0.0] * 40, t0=2.0)[-1] == "upright"


def test_lying_on_the_side_is_still_front_or_back():
    detector = FallDetector()
    states = _feed(detector, [5.0] * 30, roll_deg=88.0)
    assert states[-1] in ("fallen_front", "fallen_back")


def test_the_protective_posture_is_soft_with_arms_forward():
    cmd = protective_command(_frame(0.0, pitch_deg=40.0))
    j = nao.JOINT_INDEX
    assert cmd.stiffness[j["LKneePitch"]] < 0.5
    assert abs(cmd.joint_targets_rad[j["LShoulderPitch"]]) < math.radians(20)  # arms forward
    assert cmd.joint_targets_rad[j["HeadPitch"]] < 0  # falling forward: head back


@pytest.fixture(scope="module")
def sim():
    return Simulation(StadiumConfig.for_robots(1))


@pytest.mark.parametrize("force_x_n, side", [(40.0, "fallen_front"), (-40.0, "fallen_back")])
def test_real_falls_from_a_push_are_classified_and_detected_soon_after_the_impact(sim, force_x_n, side):
    frame = sim.reset(3, [Placement(0.0, 0.0, 0.0)], ball_xy_m=(2.0, 1.0), joint_angles_rad=STAND_POSE_RAD)[0]
    stand = ActuatorCommand(STAND_POSE_RAD.copy(), np.ones(nao.JOINT_COUNT), cameras=())
    detector = FallDetector()
    touch_s = detect_s = None
    for k in range(200):
        if k == 20:
            sim.push(0, (force_x_n, 0.0, 0.0), 0.2)
        state = detector.update(frame)
        if touch_s is None and torso_touches_ground(sim):
            touch_s = frame.time_s
        if detect_s is None and state.startswith("fallen"):
            detect_s = frame.time_s
        command = protective_command(frame) if state != "upright" else stand
        frame = sim.step([replace(command, cameras=())])[0]
    assert state == side
    assert touch_s is not None and detect_s is not None
    assert detect_s - touch_s <= 0.5
    truth = sim.truth().robots[0]
    assert not truth.upright  # it really lies
    assert (truth.pitch_rad > 0) == (side == "fallen_front")
