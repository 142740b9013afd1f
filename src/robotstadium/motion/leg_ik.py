"""Analytic inverse kinematics of the Nao's legs, the coupled HipYawPitch included.

Each leg is HipYawPitch (tilted 45 deg axis) - HipRoll - HipPitch - KneePitch - AnklePitch -
AnkleRoll, the first three meeting at one hip point. For a given HipYawPitch angle the rest is a
roll-pitch / pitch / pitch-roll leg, solved in closed form: the ankle position is met exactly and
the sole is kept parallel to the target sole (its normal is met exactly); only the foot's yaw about
that normal is left to what the HipYawPitch angle gives.

The HipYawPitch angle that makes one leg exact is also closed-form: the foot's x axis must lie in
the leg plane, spanned by the pelvis x axis (the roll axis) and the hip-to-ankle vector. Both legs
share one motor, so `solve_legs` picks one angle (by default the mean of the two exact ones, or
the support leg's) and reports the yaw each foot could not reach.

Targets are sole frames in the torso frame (4x4), as `kinematics.sole_transforms` returns them.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from robotstadium import nao
from robotstadium.motion import leg_kernels as kernels

L_THIGH_M = nao.THIGH_LENGTH_M
L_TIBIA_M = nao.TIBIA_LENGTH_M


@dataclass(frozen=True)
class _LegModel:
    side: str  # "left" | "right"
    hip_m: np.ndarray  # hip point in the torso frame
    hyp_axis: np.ndarray  # HipYawPitch axis in the torso frame
    joints: tuple[str, ...]  # nao.LEFT_LEG / RIGHT_LEG (HipYawPitch first)


def _leg(side: str) -> _LegModel:
    if side == "left":
        axis, offset, joints = nao.JOINTS["LHipYawPitch"].axis, nao.JOINT_OFFSETS_M["LHipYawPitch"], nao.LEFT_LEG
    else:
        axis, offset, joints = nao.R_HIP_YAW_PITCH.axis, nao.JOINT_OFFSETS_M["RHipYawPitch"], nao.RIGHT_LEG
    return _LegModel(side, np.array(offset, float), np.array(axis, float), joints)


LEGS = {"left": _leg("left"), "right": _leg("right")}
_LEFT_INDEX = np.array([nao.JOINT_INDEX[n] for n in nao.LEFT_LEG])
_RIGHT_INDEX = np.array([nao.JOINT_INDEX[n] for n in nao.RIGHT_LEG])
#: leg joints in JOINT_NAMES order (LHipYawPitch stands for both hips' shared motor)
_LEG_NAMES = tuple(n for n in nao.JOINT_NAMES if n in set(nao.LEFT_LEG) | set(nao.RIGHT_LEG))
_LEG_INDEX = np.array([nao.JOINT_INDEX[n] for n in _LEG_NAMES])
#: what leg_kernels.solve_legs takes per leg (left, right): hip points, HipYawPitch axes, joint indices
_HIPS = np.array([LEGS["left"].hip_m, LEGS["right"].hip_m])
_AXES = np.array([LEGS["left"].hyp_axis, LEGS["right"].hyp_axis])
_LEGS_INDEX = np.array([_LEFT_INDEX, _RIGHT_INDEX])
_SUPPORT = {"left": 0, "right": 1}  # the exact leg; anything else: the mean of both exact angles


@dataclass(frozen=True)
class LegSolution:
    hip_yaw_pitch_rad: float
    hip_roll_rad: float
    hip_pitch_rad: float
    knee_pitch_rad: float
    ankle_pitch_rad: float
    ankle_roll_rad: float
    yaw_error_rad: float = 0.0  # foot yaw about the sole normal the coupling could not give
    reach_error_m: float = 0.0  # how far the ankle target lay beyond the straight leg

    def angles(self) -> tuple[float, ...]:
        return (self.hip_yaw_pitch_rad, self.hip_roll_rad, self.hip_pitch_rad,
                self.knee_pitch_rad, self.ankle_pitch_rad, self.ankle_roll_rad)


@dataclass(frozen=True, eq=False)
class LegsSolution:
    joint_angles_rad: np.ndarray  # (21,) the input pose with both legs replaced
    legs: np.ndarray  # (2, 8) the left and the right leg's LegSolution values, in its field order
    clamped_joints: tuple[str, ...] = ()  # leg joints that the limits cut

    @property
    def left(self) -> LegSolution:
        return LegSolution(*self.legs[0].tolist())

    @property
    def right(self) -> LegSolution:
        return LegSolution(*self.legs[1].tolist())


def exact_hip_yaw_pitch(side: str, sole_in_torso: np.ndarray) -> float:
    """The HipYawPitch angle that lets this leg reach its sole pose exactly.

    The ankle target is the sole frame lifted by FootHeight; the foot's x axis must lie in the
    leg plane: (R(h) ex) . w = cos h (ex . w) + sin h ((k x ex) . w) = 0 with w = (ankle - hip) x
    foot x, ex orthogonal to the axis k. tan has period pi: the solution kept has the pelvis x
    axis pointing forward."""
    leg = LEGS[side]
    return kernels.exact_hip_yaw_pitch(leg.hip_m, leg.hyp_axis, _as_matrix(sole_in_torso), nao.FOOT_HEIGHT_M)


def _as_matrix(sole: np.ndarray) -> np.ndarray:
    return np.ascontiguousarray(sole, dtype=float)


def solve_leg(side: str, sole_in_torso: np.ndarray, hip_yaw_pitch_rad: float | None = None) -> LegSolution:
    """Joint angles of one leg; HipYawPitch given (coupled) or chosen to make the leg exact.

    In the pelvis frame (after HipYawPitch) hip roll puts the leg plane through the ankle; the
    knee follows from the hip-ankle distance (law of cosines), hip pitch from the thigh's lean off
    that line; ankle pitch and roll carry the sole normal onto the target's; what the coupling
    could not give is the yaw between the reached and the wanted foot x axes. Compiled in
    leg_kernels.solve_leg."""
    leg = LEGS[side]
    h = exact_hip_yaw_pitch(side, sole_in_torso) if hip_yaw_pitch_rad is None else float(hip_yaw_pitch_rad)
    values = kernels.solve_leg(leg.hip_m, leg.hyp_axis, _as_matrix(sole_in_torso), h,
                               L_THIGH_M, L_TIBIA_M, nao.FOOT_HEIGHT_M)
    return LegSolution(*values)


def solve_legs(
    base_pose_rad: np.ndarray,
    left_sole: np.ndarray,
    right_sole: np.ndarray,
    support: str | None = None,
) -> LegsSolution:
    """Both legs with the one shared HipYawPitch.

    support=None uses the mean of the two exact angles (both feet share the yaw error);
    "left"/"right" makes that leg exact (the stance foot must not twist on the ground).
    Compiled in one call (leg_kernels.solve_legs): the same kernels as solve_leg, then the limits.
    """
    limited, legs, cut = kernels.solve_legs(
        np.asarray(base_pose_rad, dtype=float), _HIPS, _AXES, _as_matrix(left_sole), _as_matrix(right_sole),
        _SUPPORT.get(support or "", -1), L_THIGH_M, L_TIBIA_M, nao.FOOT_HEIGHT_M, _LEGS_INDEX, _LEG_INDEX,
        nao.JOINT_LOWER_RAD, nao.JOINT_UPPER_RAD)
    clamped = tuple(_LEG_NAMES[i] for i in np.flatnonzero(cut)) if cut.any() else ()
    return LegsSolution(limited, legs, clamped)
