"""Leg IK: round trip against the forward kinematics, the HipYawPitch coupling, the fast FK."""

from __future__ import annotations

import math

import numpy as np
import pytest

from robotstadium import kinematics, nao
from robotstadium.motion import leg_ik
from robotstadium.motion.leg_fk import LegKinematics
from robotstadium.motion.poses import STAND_POSE_RAD

LEG_JOINTS = sorted(set(nao.LEFT_LEG) | set(nao.RIGHT_LEG))


def _random_leg_pose(rng: np.random.Generator) -> np.ndarray:
    q = STAND_POSE_RAD.copy()
    for name in LEG_JOINTS:
        j = nao.JOINTS[name]
        i = nao.JOINT_INDEX[name]
        q[i] = np.clip(q[i] + rng.uniform(-0.4, 0.4), j.lower_rad, j.upper_rad)
    for knee in ("LKneePitch", "RKneePitch"):
        q[nao.JOINT_INDEX[knee]] = rng.uniform(0.2, 1.5)  # bent: the solution is unique
    return q


@pytest.mark.parametrize("seed", range(5))
def test_round_trip_through_forward_kinematics(seed):
    rng = np.random.default_rng(seed)
    for _ in range(40):
        q = _random_leg_pose(rng)
        soles = kinematics.sole_transforms(q)
        sol = leg_ik.solve_legs(STAND_POSE_RAD, soles["left"], soles["right"])
        again = kinematics.sole_transforms(sol.joint_angles_rad)
        for side in ("left", "right"):
            assert np.allclose(again[side], soles[side], atol=1e-9)
        legs = [nao.JOINT_INDEX[n] for n in LEG_JOINTS]
        assert np.allclose(sol.joint_angles_rad[legs], q[legs], atol=1e-7)
        assert abs(sol.left.yaw_error_rad) < 1e-7 and abs(sol.right.yaw_error_rad) < 1e-7


def _stance(yaw_left_rad: float, yaw_right_rad: float) -> tuple[np.ndarray, np.ndarray]:
    soles = kinematics.sole_transforms(STAND_POSE_RAD)
    out = []
    for side, yaw in (("left", yaw_left_rad), ("right", yaw_right_rad)):
        t = soles[side].copy()
        t[:3, :3] = kinematics.rotation_about((0, 0, 1), yaw)
        out.append(t)
    return out[0], out[1]


def test_symmetric_toe_out_is_reachable_with_one_hip_yaw_pitch():
    left, right = _stance(math.radians(15), math.radians(-15))
    sol = leg_ik.solve_legs(STAND_POSE_RAD, left, right)
    assert sol.left.hip_yaw_pitch_rad == pytest.approx(sol.right.hip_yaw_pitch_rad)
    assert sol.left.hip_yaw_pitch_rad < -0.1  # the feet open: HipYawPitch negative
    fk = kinematics.sole_transforms(sol.joint_angles_rad)
    assert np.allclose(fk["left"], left, atol=1e-9) and np.allclose(fk["right"], right, atol=1e-9)


def test_same_yaw_for_both_feet_is_not_reachable_and_is_reported():
    # Both feet turned the same way relative to the torso: the one motor cannot do it.
    left, right = _stance(math.radians(10), math.radians(10))
    sol = leg_ik.solve_legs(STAND_POSE_RAD, left, right)
    fk = kinematics.sole_transforms(sol.joint_angles_rad)
    for side, target, leg in (("left", left, sol.left), ("right", right, sol.right)):
        assert np.allclose(fk[side][:3, 3], target[:3, 3], atol=1e-9)  # the position is met
        assert np.allclose(fk[side][:3, 2], target[:3, 2], atol=1e-9)  # the sole stays flat
        assert abs(leg.yaw_error_rad) == pytest.approx(math.radians(10), abs=math.radians(1.5))


def test_support_leg_choice_makes_that_leg_exact():
    left, right = _stance(math.radians(12), 0.0)
    sol = leg_ik.solve_legs(STAND_POSE_RAD, left, right, support="right")
    assert abs(sol.right.yaw_error_rad) < 1e-9
    assert abs(sol.left.yaw_error_rad) > math.radians(3)


def test_unreachable_target_is_clamped_and_reported():
    soles = kinematics.sole_transforms(STAND_POSE_RAD)
    far = soles["left"].copy()
    far[2, 3] -= 0.05  # below the straight leg
    sol = leg_ik.solve_legs(STAND_POSE_RAD, far, soles["right"])
    assert sol.left.reach_error_m > 0.03
    assert np.all(sol.joint_angles_rad >= nao.JOINT_LOWER_RAD - 1e-12)
    assert np.all(sol.joint_angles_rad <= nao.JOINT_UPPER_RAD + 1e-12)


def test_fast_leg_kinematics_matches_reference():
    rng = np.random.default_rng(3)
    kin = LegKinematics()
    for _ in range(20):
        q = STAND_POSE_RAD + rng.uniform(-0.3, 0.3, nao.JOINT_COUNT)
        soles, com = kin.soles_and_com(q)
        ref = kinematics.sole_transforms(q)
        assert np.allclose(com, kinematics.centre_of_mass(q), atol=1e-12)
        assert all(np.allclose(soles[s], ref[s], atol=1e-12) for s in soles)


def _one_leg_at_a_time(base, left, right, support):
    """solve_legs as it was before both legs went into one compiled call: leg by leg, then np.clip."""
    h_left, h_right = leg_ik.exact_hip_yaw_pitch("left", left), leg_ik.exact_hip_yaw_pitch("right", right)
    h = {"left": h_left, "right": h_right}.get(support or "", 0.5 * (h_left + h_right))
    legs = [leg_ik.solve_leg("left", left, h), leg_ik.solve_leg("right", right, h)]
    q = np.array(base, dtype=float)
    for names, leg in zip((nao.LEFT_LEG, nao.RIGHT_LEG), legs):
        q[[nao.JOINT_INDEX[n] for n in names]] = leg.angles()
    limited = nao.clamp_to_limits(q)
    cut = tuple(n for n in nao.JOINT_NAMES if n in LEG_JOINTS and limited[nao.JOINT_INDEX[n]] != q[nao.JOINT_INDEX[n]])
    return limited, legs, cut


@pytest.mark.parametrize("support", [None, "left", "right"])
def test_both_legs_in_one_call_are_bit_for_bit_one_leg_at_a_time(support):
    rng = np.random.default_rng(7)
    clamped_seen = False
    for _ in range(60):
        soles = kinematics.sole_transforms(_random_leg_pose(rng))
        left, right = soles["left"].copy(), soles["right"].copy()
        left[:3, 3] += rng.uniform(-0.03, 0.03, 3)  # sometimes out of reach: the limits cut
        base = STAND_POSE_RAD + rng.uniform(-0.2, 0.2, nao.JOINT_COUNT)
        sol = leg_ik.solve_legs(base, left, right, support)
        limited, legs, cut = _one_leg_at_a_time(base, left, right, support)
        assert sol.joint_angles_rad.tobytes() == limited.tobytes()
        assert (sol.left, sol.right) == tuple(legs)
        assert sol.clamped_joints == cut
        clamped_seen |= bool(cut)
    assert clamped_seen


def test_both_legs_chain_is_bit_for_bit_each_leg():
    from robotstadium.motion import leg_fk

    rng = np.random.default_rng(4)
    kin = LegKinematics()
    for _ in range(20):
        q = STAND_POSE_RAD + rng.uniform(-0.3, 0.3, nao.JOINT_COUNT)
        soles, com = kin.soles_and_com(q)
        (left, m_left, _), (right, m_right, _) = leg_fk._leg(q, "left"), leg_fk._leg(q, "right")
        assert soles["left"].tobytes() == left.tobytes() and soles["right"].tobytes() == right.tobytes()
        assert com.tobytes() == ((kin._upper(q) + m_left + m_right) / nao.TOTAL_MASS_KG).tobytes()
