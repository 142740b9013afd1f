"""The motion engine's contract: dispatch, clamping, refusals, odometry in the status."""

from __future__ import annotations

import math

import numpy as np
import pytest

from robotstadium import nao
from robotstadium.motion.engine import MotionEngine
from robotstadium.motion.poses import STAND_POSE_RAD
from robotstadium.representations import MotionRequest, SensorFrame


def _frame(t_s: float, q=STAND_POSE_RAD, pitch_rad: float = 0.0, accel=(0.0, 0.0, 9.81)) -> SensorFrame:
    return SensorFrame(t_s, np.asarray(q, float), np.asarray(accel, float), np.zeros(3), 0.0, pitch_rad, np.full(8, 10.0))


def _engine() -> MotionEngine:
    engine = MotionEngine()
    engine.reset(_frame(0.0))
    return engine


def test_stand_is_done_after_the_transition():
    engine = _engine()
    t, status = 0.0, None
    for k in range(80):
        t = 0.01 * (k + 1)
        command, status = engine.step(_frame(t), MotionRequest(kind="stand", request_id=1))
    assert status.done and status.motion == "stand"
    assert np.allclose(command.joint_targets_rad, STAND_POSE_RAD, atol=1e-9)


def test_walk_request_beyond_limits_is_clamped_and_reported():
    engine = _engine()
    request = MotionRequest(kind="walk", vx_mps=2.0, vy_mps=-1.0, vtheta_radps=0.1, request_id=1)
    command, status = engine.step(_frame(0.01), request)
    assert status.motion == "walk"
    assert set(status.clamped) == {"vx_mps", "vy_mps"}
    assert status.refused is None
    assert engine.walker.velocity.sx_m == pytest.approx(engine.limits.max_forward_mps)
    assert engine.walker.velocity.sy_m == pytest.approx(-engine.limits.max_side_mps)
    assert np.all(command.joint_targets_rad <= nao.JOINT_UPPER_RAD + 1e-12)


def test_turn_beyond_half_a_turn_is_wrapped_and_reported():
    engine = _engine()
    _, status = engine.step(_frame(0.01), MotionRequest(kind="turn", dtheta_rad=math.radians(270), request_id=3))
    assert status.clamped == ("dtheta_rad",)
    target = engine.walker.target_odo
    assert target.theta_rad == pytest.approx(math.radians(-90))


def test_non_finite_and_unknown_requests_are_refused():
    engine = _engine()
    _, status = engine.step(_frame(0.01), MotionRequest(kind="walk", vx_mps=float("nan"), request_id=1))
    assert status.refused and "vx_mps" in status.refused
    assert status.motion == "stand"
    _, status = engine.step(_frame(0.02), MotionRequest(kind="dance", request_id=2))  # type: ignore[arg-type]
    assert status.refused and "dance" in status.refused


def test_requests_during_a_fall_are_refused_and_never_run_later():
    engine = _engine()
    engine.step(_frame(0.01), MotionRequest(kind="walk", vx_mps=0.1, request_id=1))
    # The torso tips forward past the falling threshold.
    status = None
    for k in range(5):
        command, status = engine.step(_frame(0.02 + 0.01 * k, pitch_rad=math.radians(50)),
                                      MotionRequest(kind="walk", vx_mps=0.1, request_id=1))
    assert status.fallen == "falling" and status.motion == "falling"
    assert not engine.walker.active  # the walk was aborted at once
    _, status = engine.step(_frame(0.1, pitch_rad=math.radians(50)), MotionRequest(kind="kick", request_id=2))
    assert status.refused is not None and "falling" in status.refused
    # Lying on the front: the same kick id repeated stays refused; get_up is accepted.
    for k in range(60):
        _, status = engine.step(_frame(0.2 + 0.01 * k, pitch_rad=math.radians(88), accel=(-9.81, 0, 0)),
                                MotionRequest(kind="kick", request_id=2))
    assert status.fallen == "fallen_front" and status.refused is not None
    assert not status.motion.startswith("kick")
    _, status = engine.step(_frame(1.0, pitch_rad=math.radians(88), accel=(-9.81, 0, 0)),
                            MotionRequest(kind="get_up", request_id=3))
    assert status.refused is None and status.motion == "get_up_front"


def test_a_get_up_asked_for_while_falling_starts_once_the_robot_lies():
    engine = _engine()
    engine.step(_frame(0.01), MotionRequest(kind="walk", vx_mps=0.1, request_id=1))
    status = None
    for k in range(5):  # tipping forward past the falling threshold, the get-up asked at once
        _, status = engine.step(_frame(0.02 + 0.01 * k, pitch_rad=math.radians(50)),
                                MotionRequest(kind="get_up", request_id=2))
    assert status.fallen == "falling" and status.motion == "falling"
    assert not status.done  # not "already up": it is not up
    for k in range(60):  # lying on the front, the same request id repeated (as the team player does)
        _, status = engine.step(_frame(0.1 + 0.01 * k, pitch_rad=math.radians(88), accel=(-9.81, 0, 0)),
                                MotionRequest(kind="get_up", request_id=2))
        if status.motion.startswith("get_up"):
            break
    assert status.fallen == "fallen_front" and status.motion == "get_up_front"


def test_a_get_up_asked_for_while_falling_is_done_when_the_fall_is_caught():
    engine = _engine()
    for k in range(5):
        _, status = engine.step(_frame(0.01 + 0.01 * k, pitch_rad=math.radians(50)),
                                MotionRequest(kind="get_up", request_id=2))
    assert status.motion == "falling"
    for k in range(80):  # upright again without lying
        _, status = engine.step(_frame(0.1 + 0.01 * k), MotionRequest(kind="get_up", request_id=2))
    assert status.fallen == "upright" and status.done and not status.motion.startswith("get_up")


def test_kick_while_walking_waits_for_the_walk_to_stop():
    engine = _engine()
    engine.step(_frame(0.01), MotionRequest(kind="walk", vx_mps=0.1, request_id=1))
    _, status = engine.step(_frame(0.02), MotionRequest(kind="kick", kick_foot="left", request_id=2))
    assert status.motion == "walk" and engine.walker.stop_requested
    assert engine._pending is not None and engine._pending.kind == "kick"
