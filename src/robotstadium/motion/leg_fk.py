"""Fast forward kinematics of the legs for the 100 Hz loop: sole poses and the whole-body CoM.

`kinematics.link_transforms` is the reference (general, all 25 links); the walk needs the legs'
part several times per tick, so this module precomputes each leg joint's Rodrigues matrices and
caches the upper body's mass moment, which only changes when the head or the arms move. The tests
check it against `kinematics` to 1e-12.
"""

from __future__ import annotations

import math

import numpy as np

from robotstadium import kinematics, nao

_LEG_LINKS = ("Pelvis", "Hip", "Thigh", "Tibia", "Ankle", "Foot")
_LEG_JOINTS = ("HipYawPitch", "HipRoll", "HipPitch", "KneePitch", "AnklePitch", "AnkleRoll")
_UPPER_INDICES = np.array([nao.JOINT_INDEX[n] for n in nao.JOINT_NAMES if n not in set(nao.LEFT_LEG) | set(nao.RIGHT_LEG)])


def _skew(axis) -> np.ndarray:
    a = np.asarray(axis, float)
    a = a / np.linalg.norm(a)
    return np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])


def _chain(prefix: str) -> list[tuple[int, np.ndarray, np.ndarray, np.ndarray, float, np.ndarray]]:
    """Per joint: (index into q, K, K^2, offset, link mass, link CoM)."""
    out = []
    for joint, link in zip(_LEG_JOINTS, _LEG_LINKS):
        name = prefix + joint
        spec = nao.R_HIP_YAW_PITCH if name == "RHipYawPitch" else nao.JOINTS[name]
        index = nao.JOINT_INDEX["LHipYawPitch" if joint == "HipYawPitch" else name]
        k = _skew(spec.axis)
        mass, com = nao.LINK_MASSES[prefix + link]
        out.append((index, k, k @ k, np.array(nao.JOINT_OFFSETS_M[name], float), mass, np.array(com, float)))
    return out


_CHAINS = {"left": _chain("L"), "right": _chain("R")}
_EYE = np.eye(3)
_SOLE_DOWN = np.array([0.0, 0.0, -nao.FOOT_HEIGHT_M])


def _leg(q: np.ndarray, side: str) -> tuple[np.ndarray, np.ndarray, float]:
    """(sole transform, mass moment sum(m * c), mass) of one leg in the torso frame."""
    rot = _EYE
    pos = np.zeros(3)
    moment = np.zeros(3)
    mass_sum = 0.0
    for index, k, k2, offset, mass, com in _CHAINS[side]:
        a = q[index]
        pos = pos + rot @ offset
        rot = rot @ (_EYE + math.sin(a) * k + (1.0 - math.cos(a)) * k2)
        moment += mass * (pos + rot @ com)
        mass_sum += mass
    sole = np.eye(4)
    sole[:3, :3] = rot
    sole[:3, 3] = pos + rot @ _SOLE_DOWN
    return sole, moment, mass_sum


class LegKinematics:
    """Soles and whole-body CoM from joint angles; the upper body's part is cached."""

    def __init__(self) -> None:
        self._upper_key: bytes | None = None
        self._upper_moment = np.zeros(3)

    def _upper(self, q: np.ndarray) -> np.ndarray:
        key = np.asarray(q)[_UPPER_INDICES].tobytes()
        if key != self._upper_key:
            frames = kinematics.link_transforms(q)
            moment = np.zeros(3)
            for link, (mass, com) in nao.LINK_MASSES.items():
                if link[1:] in _LEG_LINKS and link[0] in "LR":
                    continue
                moment += mass * (frames[link] @ np.array([*com, 1.0]))[:3]
            self._upper_key, self._upper_moment = key, moment
        return self._upper_moment

    def soles(self, q: np.ndarray) -> dict[str, np.ndarray]:
        return {side: _leg(q, side)[0] for side in ("left", "right")}

    def soles_and_com(self, q: np.ndarray) -> tuple[dict[str, np.ndarray], np.ndarray]:
        left, m_left, _ = _leg(q, "left")
        right, m_right, _ = _leg(q, "right")
        com = (self._upper(q) + m_left + m_right) / nao.TOTAL_MASS_KG
        return {"left": left, "right": right}, com

    def centre_of_mass(self, q: np.ndarray) -> np.ndarray:
        return self.soles_and_com(q)[1]
