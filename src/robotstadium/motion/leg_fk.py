"""Fast forward kinematics of the legs for the 100 Hz loop: sole poses and the whole-body CoM.

`kinematics.link_transforms` is the reference (general, all 25 links); the walk needs the legs'
part several times per tick, so this module precomputes each leg joint's Rodrigues matrices (the
chain itself runs compiled, in leg_kernels) and caches the upper body's mass moment, which only changes when the head or the arms move. The tests
check it against `kinematics` to 1e-12.
"""

from __future__ import annotations


import numpy as np

from robotstadium import kinematics, nao
from robotstadium.motion.leg_kernels import leg_chain, legs_chain

_LEG_LINKS = ("Pelvis", "Hip", "Thigh", "Tibia", "Ankle", "Foot")
_LEG_JOINTS = ("HipYawPitch", "HipRoll", "HipPitch", "KneePitch", "AnklePitch", "AnkleRoll")
_UPPER_INDICES = np.array([nao.JOINT_INDEX[n] for n in nao.JOINT_NAMES if n not in set(nao.LEFT_LEG) | set(nao.RIGHT_LEG)])


def _skew(axis) -> np.ndarray:
    a = np.asarray(axis, float)
    a = a / np.linalg.norm(a)
    return np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])


def _chain(prefix: str) -> dict[str, np.ndarray]:
    """One leg's constants stacked per joint: q indices, K, K^2, offsets, masses, link CoMs."""
    idx, ks, k2s, offsets, masses, coms = [], [], [], [], [], []
    for joint, link in zip(_LEG_JOINTS, _LEG_LINKS):
        name = prefix + joint
        spec = nao.R_HIP_YAW_PITCH if name == "RHipYawPitch" else nao.JOINTS[name]
        idx.append(nao.JOINT_INDEX["LHipYawPitch" if joint == "HipYawPitch" else name])
        k = _skew(spec.axis)
        ks.append(k)
        k2s.append(k @ k)
        offsets.append(nao.JOINT_OFFSETS_M[name])
        mass, com = nao.LINK_MASSES[prefix + link]
        masses.append(mass)
        coms.append(com)
    return {"idx": np.array(idx), "k": np.array(ks), "k2": np.array(k2s), "offset": np.array(offsets, float),
            "mass": np.array(masses, float), "com": np.array(coms, float), "total_mass": float(sum(masses))}


_CHAINS = {"left": _chain("L"), "right": _chain("R")}
#: both chains' constants stacked (left, right) for leg_kernels.legs_chain
_BOTH = tuple(np.array([_CHAINS["left"][key], _CHAINS["right"][key]]) for key in ("idx", "k", "k2", "offset", "mass", "com"))


#: per leg, leg_chain's constants in its order, and the leg's mass
_ARGS = {side: (tuple(c[key] for key in ("idx", "k", "k2", "offset", "mass", "com")), c["total_mass"])
         for side, c in _CHAINS.items()}


def _leg(q: np.ndarray, side: str) -> tuple[np.ndarray, np.ndarray, float]:
    """(sole transform, mass moment sum(m * c), mass) of one leg in the torso frame."""
    (idx, *constants), mass = _ARGS[side]
    a = np.asarray(q, float)[idx]  # a fancy index: a new contiguous array
    sole, moment = leg_chain(a, *constants, nao.FOOT_HEIGHT_M)
    return sole, moment, mass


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

    def sole(self, q: np.ndarray, side: str) -> np.ndarray:
        return _leg(q, side)[0]

    def soles_and_com(self, q: np.ndarray) -> tuple[dict[str, np.ndarray], np.ndarray]:
        soles, moments = legs_chain(np.asarray(q, float), *_BOTH, nao.FOOT_HEIGHT_M)
        com = (self._upper(q) + moments[0] + moments[1]) / nao.TOTAL_MASS_KG
        return {"left": soles[0], "right": soles[1]}, com

    def centre_of_mass(self, q: np.ndarray) -> np.ndarray:
        return self.soles_and_com(q)[1]
