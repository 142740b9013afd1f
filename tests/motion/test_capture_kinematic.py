"""The kinematic capture-point error: joints, tilt and foot loads against the walk's plan."""

from __future__ import annotations

import math

import numpy as np
import pytest

from robotstadium import nao
from robotstadium.motion.capture_kinematic import KinematicCaptureEstimator, foot_loads
from robotstadium.motion.footsteps import Pose2D
from robotstadium.motion.leg_fk import LegKinematics
from robotstadium.motion.poses import STAND_POSE_RAD
from robotstadium.motion.step_adjust import StepAdjustConfig
from robotstadium.representations import SensorFrame

DT_S = 0.01
HALF = len(nao.FSR_NAMES) // 2


def frame(t_s: float, pitch_rad: float = 0.0, roll_rad: float = 0.0, left_n: float = 25.0,
          right_n: float = 25.0) -> SensorFrame:
    fsr = np.array([left_n / HALF] * HALF + [right_n / HALF] * HALF)
    return SensorFrame(t_s, STAND_POSE_RAD.copy(), np.array([0.0, 0.0, 9.81]), np.zeros(3), roll_rad, pitch_rad, fsr)


def stance() -> tuple[dict[str, Pose2D], np.ndarray]:
    """The stand's feet on the ground and its CoM, the torso upright over the origin."""
    soles, com_t = LegKinematics().soles_and_com(STAND_POSE_RAD)
    feet = {side: Pose2D(float(s[0, 3]), float(s[1, 3]), math.atan2(s[1, 0], s[0, 0])) for side, s in soles.items()}
    return feet, np.asarray(com_t[:2], dtype=float)


def run(tilt: tuple[float, float], ticks: int = 10, settle: int = 50):
    """Errors of a robot that stands still, then tips by `tilt` (pitch, roll) over `ticks`."""
    feet, com = stance()
    est = KinematicCaptureEstimator(StepAdjustConfig(), com_height_m=0.26, dt_s=DT_S)
    errors = []
    for k in range(settle + ticks):
        share = max(0, k - settle) / ticks
        errors.append(est.update(frame(k * DT_S, share * tilt[0], share * tilt[1]), feet, 0.0, com, np.zeros(2)))
    return errors


def test_a_robot_standing_as_planned_has_no_error():
    last = run((0.0, 0.0))[-1]
    assert abs(last.forward_m) < 1e-9 and abs(last.left_m) < 1e-9


def test_tipping_forward_or_to_the_right_shows_as_an_error_that_way_before_the_body_has_moved():
    forward = run((0.1, 0.0))[-1]  # 0.1 rad of pitch in 0.1 s: the nose goes down
    assert forward.forward_m > StepAdjustConfig().dead_band_side_m and abs(forward.left_m) < 0.2 * forward.forward_m
    right = run((0.0, 0.1))[-1]  # positive roll tips the body onto its right side
    assert right.left_m < -StepAdjustConfig().dead_band_side_m and abs(right.forward_m) < 0.2 * abs(right.left_m)


def test_the_feet_share_the_load_as_their_pressure_sensors_read_it():
    assert foot_loads(frame(0.0, left_n=30.0, right_n=10.0)) == pytest.approx([0.75, 0.25])
    assert foot_loads(frame(0.0, left_n=1.0, right_n=1.0)) is None  # in the air at a heel strike's bounce
