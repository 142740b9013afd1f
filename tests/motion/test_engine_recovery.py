"""A robot that is upright again without a get-up (stood up by the referee) stands, not limp."""

import numpy as np

from robotstadium import nao
from robotstadium.motion.engine import MotionEngine
from robotstadium.motion.poses import STAND_POSE_RAD
from robotstadium.representations import MotionRequest, SensorFrame


def _frame(t, pitch_rad):
    g = 9.81
    acc = np.array([-g * np.sin(pitch_rad), 0.0, g * np.cos(pitch_rad)])
    return SensorFrame(t, STAND_POSE_RAD.copy(), acc, np.zeros(3), 0.0, pitch_rad, np.full(8, 5.0))


def test_lifted_upright_after_a_fall_goes_back_to_standing():
    engine = MotionEngine()
    engine.reset(_frame(0.0, 0.0))
    request = MotionRequest("stand", request_id=1)
    t = 0.0
    for _ in range(200):  # lying face down for 2 s
        t += 0.01
        _, status = engine.step(_frame(t, 1.5), request)
    assert status.fallen == "fallen_front"
    assert status.motion in ("falling", "fallen")
    for _ in range(100):  # the referee's hand stands it on the touch line
        t += 0.01
        command, status = engine.step(_frame(t, 0.0), request)
    assert status.fallen == "upright"
    assert status.motion == "stand"
    assert command.stiffness.min() > 0.5
    assert abs(command.joint_targets_rad[nao.JOINT_INDEX["LKneePitch"]] - STAND_POSE_RAD[nao.JOINT_INDEX["LKneePitch"]]) < 0.6
