"""Forward kinematics of the Nao from its joint angles (the robot's own model, not the simulator's).

Every link frame is expressed in the torso frame as a 4x4 homogeneous transform. The chain is
built from `robotstadium.nao`: each joint sits at a fixed offset in its parent link and rotates
about its axis; RHipYawPitch always equals LHipYawPitch (one motor).
"""

from __future__ import annotations

import math

import numpy as np
from numpy.linalg import _umath_linalg

from robotstadium import nao

_EYE4 = np.eye(4)

# Joints in an order where every parent link comes before its children.
_CHAIN: tuple[nao.JointSpec, ...] = tuple(
    [nao.JOINTS[n] for n in ("HeadYaw", "HeadPitch")]
    + [nao.JOINTS[s + n] for s in "LR" for n in ("ShoulderPitch", "ShoulderRoll", "ElbowYaw", "ElbowRoll")]
    + [nao.JOINTS["LHipYawPitch"], nao.R_HIP_YAW_PITCH]
    + [nao.JOINTS[s + n] for s in "LR" for n in ("HipRoll", "HipPitch", "KneePitch", "AnklePitch", "AnkleRoll")]
)


def rotation_about(axis: tuple[float, float, float] | np.ndarray, angle_rad: float) -> np.ndarray:
    """3x3 rotation matrix about a unit axis (Rodrigues)."""
    a = np.asarray(axis, dtype=float)
    a = a / np.linalg.norm(a)
    k = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + np.sin(angle_rad) * k + (1 - np.cos(angle_rad)) * (k @ k)


def transform(rotation: np.ndarray | None = None, translation=(0.0, 0.0, 0.0)) -> np.ndarray:
    t = _EYE4.copy()  # np.eye(4) builds it anew, several times slower; the walk makes three a tick
    if rotation is not None:
        t[:3, :3] = rotation
    t[:3, 3] = translation
    return t


def inverse_transform(t: np.ndarray) -> np.ndarray:
    """np.linalg.inv of a 4x4 rigid transform, bit for bit: the same LAPACK gufunc without the
    wrapper's checks and error-state context, which cost three times the inversion (the walk
    inverts its torso pose every tick). A rigid transform is never singular."""
    return _umath_linalg.inv(np.asarray(t, dtype=float), signature="d->d")


def _joint_value(joint_angles_rad: np.ndarray, name: str) -> float:
    if name == "RHipYawPitch":
        name = "LHipYawPitch"
    return float(joint_angles_rad[nao.JOINT_INDEX[name]])


def _precompute():
    """Per joint of the chain: its skew matrix K and K^2 (Rodrigues) and its offset, once."""
    out = []
    for j in _CHAIN:
        a = np.asarray(j.axis, dtype=float)
        a = a / np.linalg.norm(a)
        k = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
        index = nao.JOINT_INDEX["LHipYawPitch" if j.name == "RHipYawPitch" else j.name]
        out.append((j.link, j.parent_link, index, k, k @ k, np.asarray(nao.JOINT_OFFSETS_M[j.name], float)))
    return tuple(out)


_PRECOMPUTED = _precompute()
_EYE3 = np.eye(3)


def link_transforms(joint_angles_rad: np.ndarray) -> dict[str, np.ndarray]:
    """Pose of every link's joint frame in the torso frame."""
    frames = {"torso": np.eye(4)}
    q = np.asarray(joint_angles_rad, dtype=float)
    for link, parent, index, k, k2, offset in _PRECOMPUTED:
        angle = q[index]
        local = np.empty((4, 4))
        local[:3, :3] = _EYE3 + math.sin(angle) * k + (1.0 - math.cos(angle)) * k2
        local[:3, 3] = offset
        local[3] = (0.0, 0.0, 0.0, 1.0)
        frames[link] = frames[parent] @ local
    return frames


def sole_transforms(joint_angles_rad: np.ndarray) -> dict[str, np.ndarray]:
    """Pose of each sole (the ground contact point under the ankle) in the torso frame."""
    frames = link_transforms(joint_angles_rad)
    down = transform(translation=(0.0, 0.0, -nao.FOOT_HEIGHT_M))
    return {"left": frames["LFoot"] @ down, "right": frames["RFoot"] @ down}


def camera_transform(joint_angles_rad: np.ndarray, camera: str = "CameraTop") -> np.ndarray:
    """Camera frame in the torso frame: x along the optical axis, y left, z up (Nao convention)."""
    head = link_transforms(joint_angles_rad)["head"]
    tilt = rotation_about((0, 1, 0), nao.CAMERA_TILT_RAD[camera])
    return head @ transform(tilt, nao.CAMERA_OFFSETS_M[camera])


def centre_of_mass(joint_angles_rad: np.ndarray) -> np.ndarray:
    """Whole-body centre of mass (m) in the torso frame."""
    frames = link_transforms(joint_angles_rad)
    total = np.zeros(3)
    for link, (mass_kg, com) in nao.LINK_MASSES.items():
        total += mass_kg * (frames[link] @ np.array([*com, 1.0]))[:3]
    return total / nao.TOTAL_MASS_KG
