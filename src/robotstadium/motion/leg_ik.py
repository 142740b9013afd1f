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

import math
from dataclasses import dataclass

import numpy as np

from robotstadium import nao

L_THIGH_M = nao.THIGH_LENGTH_M
L_TIBIA_M = nao.TIBIA_LENGTH_M
_EX = np.array([1.0, 0.0, 0.0])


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


@dataclass(frozen=True)
class LegsSolution:
    joint_angles_rad: np.ndarray  # (21,) the input pose with both legs replaced
    left: LegSolution
    right: LegSolution
    clamped_joints: tuple[str, ...] = ()  # leg joints that the limits cut


def _cross(u: np.ndarray, v: np.ndarray) -> np.ndarray:
    # np.cross is ten times slower on 3-vectors, and this runs several times a tick
    return np.array([u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]])


def _ankle_target(sole_in_torso: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Ankle-roll frame origin and rotation from a sole frame (the sole is FootHeight below)."""
    rot = sole_in_torso[:3, :3]
    pos = sole_in_torso[:3, 3] + rot @ np.array([0.0, 0.0, nao.FOOT_HEIGHT_M])
    return pos, rot


def exact_hip_yaw_pitch(side: str, sole_in_torso: np.ndarray) -> float:
    """The HipYawPitch angle that lets this leg reach its sole pose exactly."""
    leg = LEGS[side]
    pos, rot = _ankle_target(sole_in_torso)
    w = _cross(pos - leg.hip_m, rot[:, 0])
    # (R(h) ex) . w = cos h (ex . w) + sin h ((k x ex) . w) = 0; ex is orthogonal to the axis k.
    a = float(w[0])
    b = float(_cross(leg.hyp_axis, _EX) @ w)
    if abs(a) < 1e-12:
        return 0.0
    h = math.atan2(-a, b)
    # tan has period pi: keep the solution with the pelvis x axis pointing forward.
    if h > math.pi / 2:
        h -= math.pi
    elif h < -math.pi / 2:
        h += math.pi
    return h


def _hyp_rotation(leg: _LegModel, h: float) -> np.ndarray:
    k = np.array([[0, -leg.hyp_axis[2], leg.hyp_axis[1]], [leg.hyp_axis[2], 0, -leg.hyp_axis[0]],
                  [-leg.hyp_axis[1], leg.hyp_axis[0], 0]])
    return np.eye(3) + math.sin(h) * k + (1.0 - math.cos(h)) * (k @ k)


def solve_leg(side: str, sole_in_torso: np.ndarray, hip_yaw_pitch_rad: float | None = None) -> LegSolution:
    """Joint angles of one leg; HipYawPitch given (coupled) or chosen to make the leg exact."""
    leg = LEGS[side]
    h = exact_hip_yaw_pitch(side, sole_in_torso) if hip_yaw_pitch_rad is None else hip_yaw_pitch_rad
    pos, rot = _ankle_target(sole_in_torso)
    r_pelvis = _hyp_rotation(leg, h)
    q = r_pelvis.T @ (pos - leg.hip_m)  # ankle in the pelvis frame
    r_des = r_pelvis.T @ rot  # foot orientation in the pelvis frame
    # Hip roll puts the leg plane through the ankle: Rx(r) (x, 0, z) with z < 0.
    roll = math.atan2(q[1], -q[2])
    c, s = math.cos(roll), math.sin(roll)
    rx_t = np.array([[1, 0, 0], [0, c, s], [0, -s, c]])  # Rx(roll)^T
    v = rx_t @ q  # (x, 0, z) in the leg plane
    d = math.hypot(v[0], v[2])
    d_max = L_THIGH_M + L_TIBIA_M
    reach_error = max(0.0, d - d_max)
    d = min(d, d_max - 1e-9)
    cos_knee = (d * d - L_THIGH_M**2 - L_TIBIA_M**2) / (2 * L_THIGH_M * L_TIBIA_M)
    knee = math.acos(max(-1.0, min(1.0, cos_knee)))
    # Ankle at -d (sin beta, cos beta); the thigh leans forward of that line by alpha.
    beta = math.atan2(-v[0], -v[2])
    cos_alpha = (L_THIGH_M**2 + d * d - L_TIBIA_M**2) / (2 * L_THIGH_M * d)
    alpha = math.acos(max(-1.0, min(1.0, cos_alpha)))
    pitch = beta - alpha
    # Ry(phi) Rx(ankle_roll) must carry z onto the target sole normal, seen from the leg plane.
    m = rx_t @ r_des
    nz = m[:, 2]
    ankle_roll = math.atan2(-nz[1], math.hypot(nz[0], nz[2]))
    phi = math.atan2(nz[0], nz[2])
    ankle_pitch = phi - pitch - knee
    # The yaw the coupling left: angle between the reached and the wanted foot x axes.
    cr, sr = math.cos(ankle_roll), math.sin(ankle_roll)
    cp, sp = math.cos(phi), math.sin(phi)
    reached = np.array([[cp, sp * sr, sp * cr], [0, cr, -sr], [-sp, cp * sr, cp * cr]])
    delta = reached.T @ m  # rotation about z only, when the normal matches
    yaw_error = math.atan2(delta[1, 0], delta[0, 0])
    return LegSolution(h, roll, pitch, knee, ankle_pitch, ankle_roll, yaw_error, reach_error)


def solve_legs(
    base_pose_rad: np.ndarray,
    left_sole: np.ndarray,
    right_sole: np.ndarray,
    support: str | None = None,
) -> LegsSolution:
    """Both legs with the one shared HipYawPitch.

    support=None uses the mean of the two exact angles (both feet share the yaw error);
    "left"/"right" makes that leg exact (the stance foot must not twist on the ground).
    """
    h_left = exact_hip_yaw_pitch("left", left_sole)
    h_right = exact_hip_yaw_pitch("right", right_sole)
    h = {"left": h_left, "right": h_right}.get(support or "", 0.5 * (h_left + h_right))
    left = solve_leg("left", left_sole, h)
    right = solve_leg("right", right_sole, h)
    q = np.array(base_pose_rad, dtype=float)
    for leg, sol in ((LEGS["left"], left), (LEGS["right"], right)):
        for name, value in zip(leg.joints, sol.angles()):
            q[nao.JOINT_INDEX[name]] = value
    limited = nao.clamp_to_limits(q)
    leg_names = set(nao.LEFT_LEG) | set(nao.RIGHT_LEG)
    clamped = tuple(n for n in nao.JOINT_NAMES if n in leg_names and limited[nao.JOINT_INDEX[n]] != q[nao.JOINT_INDEX[n]])
    return LegsSolution(limited, left, right, clamped)
