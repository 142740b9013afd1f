"""Keyframed whole-body motions: data files, mirroring, and a smooth player.

A motion is a list of keyframes, each a full joint target (JOINT_NAMES order) reached
`duration_s` after the previous one. Motions live as JSON in `robotstadium/data/motions/` so
that they can be tuned without touching code:

    {"name": "kick_forward_right", "base": "stand",
     "keyframes": [{"name": "shift", "duration_s": 0.5, "joints_deg": {"LHipRoll": 12}, ...}]}

A joint a keyframe does not mention keeps its value from the previous keyframe (the first one
starts from the `base` pose), so files list only what changes. The player starts from the
*measured* joint angles, never from an assumed pose, so a motion can begin wherever the robot is.
Between keyframes it uses a minimum-jerk profile (zero velocity and acceleration at both ends,
so the servos never see a step) or, for a strike, a linear ramp that keeps the speed up.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Literal

import numpy as np

from robotstadium import nao
from robotstadium.geometry import min_jerk
from robotstadium.motion.poses import STAND_POSE_RAD
from robotstadium.representations import ActuatorCommand, SensorFrame

MOTIONS_DIR = Path(__file__).resolve().parent.parent / "data" / "motions"
Interpolation = Literal["min_jerk", "linear"]

# Mirroring left <-> right: the joint on the other side, and whether its angle changes sign.
# Roll and yaw axes flip under the x-z mirror plane; pitch axes do not. HipYawPitch is one motor
# whose two axes are already each other's mirror image, so its angle is kept.
_NEGATED_ON_MIRROR = ("HeadYaw", "ShoulderRoll", "ElbowYaw", "ElbowRoll", "HipRoll", "AnkleRoll")


def _mirror_partner(name: str) -> str:
    if name == "LHipYawPitch" or not name[0] in "LR":
        return name
    return ("R" if name[0] == "L" else "L") + name[1:]


_MIRROR_INDEX = np.array([nao.JOINT_INDEX[_mirror_partner(n)] for n in nao.JOINT_NAMES])
_MIRROR_SIGN = np.array(
    [-1.0 if any(n.endswith(s) for s in _NEGATED_ON_MIRROR) else 1.0 for n in nao.JOINT_NAMES]
)


def mirror_angles(joint_angles_rad: np.ndarray) -> np.ndarray:
    """The same posture seen in a mirror: left and right swapped, roll and yaw negated."""
    q = np.asarray(joint_angles_rad, dtype=float)
    return _MIRROR_SIGN * q[_MIRROR_INDEX]


@dataclass(frozen=True, eq=False)
class Keyframe:
    name: str
    duration_s: float  # time to reach this keyframe from the previous one
    angles_rad: np.ndarray  # (21,) full joint targets
    stiffness: np.ndarray  # (21,) 0..1
    interpolation: Interpolation = "min_jerk"


@dataclass(frozen=True)
class KeyframeMotion:
    name: str
    keyframes: tuple[Keyframe, ...]
    description: str = ""

    @property
    def duration_s(self) -> float:
        return float(sum(k.duration_s for k in self.keyframes))

    def scaled(self, time_scale: float) -> "KeyframeMotion":
        """The same poses, each reached in time_scale times its duration."""
        if not (time_scale > 0 and math.isfinite(time_scale)):
            raise ValueError(f"time_scale must be finite and positive, got {time_scale}")
        return replace(self, keyframes=tuple(replace(k, duration_s=k.duration_s * time_scale) for k in self.keyframes))

    def mirrored(self, name: str | None = None) -> "KeyframeMotion":
        """The motion for the other side (a right kick becomes a left kick)."""
        frames = tuple(
            replace(k, angles_rad=mirror_angles(k.angles_rad), stiffness=k.stiffness[_MIRROR_INDEX])
            for k in self.keyframes
        )
        return KeyframeMotion(name or _mirrored_name(self.name), frames, self.description + " (mirrored)")


def _mirrored_name(name: str) -> str:
    for a, b in (("right", "left"), ("left", "right")):
        if name.endswith(a):
            return name[: -len(a)] + b
    return name + "_mirrored"


def _joint_map(raw: dict, what: str) -> dict[int, float]:
    out = {}
    for joint, value in raw.items():
        if joint not in nao.JOINT_INDEX:
            raise ValueError(f"{what}: unknown joint {joint!r}")
        out[nao.JOINT_INDEX[joint]] = float(value)
    return out


def motion_from_dict(data: dict) -> KeyframeMotion:
    """Build a motion from its JSON form; joint angles outside the limits are an error."""
    name = data["name"]
    base = data.get("base", "stand")
    if base != "stand":
        raise ValueError(f"motion {name}: unknown base pose {base!r}")
    angles = STAND_POSE_RAD.copy()
    stiffness = np.ones(nao.JOINT_COUNT)
    frames = []
    for i, raw in enumerate(data["keyframes"]):
        what = f"motion {name}, keyframe {i} ({raw.get('name', '')})"
        for idx, deg in _joint_map(raw.get("joints_deg", {}), what).items():
            angles[idx] = math.radians(deg)
        if "stiffness" in raw:
            stiffness = np.full(nao.JOINT_COUNT, float(raw["stiffness"]))
        for idx, s in _joint_map(raw.get("stiffness_joints", {}), what).items():
            stiffness[idx] = s
        outside = (angles < nao.JOINT_LOWER_RAD - 1e-9) | (angles > nao.JOINT_UPPER_RAD + 1e-9)
        if outside.any():
            bad = ", ".join(f"{nao.JOINT_NAMES[j]}={math.degrees(angles[j]):.1f}deg" for j in np.flatnonzero(outside))
            raise ValueError(f"{what}: outside the joint limits: {bad}")
        if float(raw["duration_s"]) <= 0:
            raise ValueError(f"{what}: duration_s must be > 0")
        interp = raw.get("interpolation", "min_jerk")
        if interp not in ("min_jerk", "linear"):
            raise ValueError(f"{what}: unknown interpolation {interp!r}")
        frames.append(Keyframe(raw.get("name", str(i)), float(raw["duration_s"]), angles.copy(), stiffness.copy(), interp))
    if not frames:
        raise ValueError(f"motion {name}: no keyframes")
    return KeyframeMotion(name, tuple(frames), data.get("description", ""))


def load_motion(name: str, directory: Path = MOTIONS_DIR) -> KeyframeMotion:
    """Load `<directory>/<name>.json`."""
    path = directory / f"{name}.json"
    if not path.exists():
        known = ", ".join(sorted(p.stem for p in directory.glob("*.json")))
        raise FileNotFoundError(f"no motion file {path} (known: {known})")
    return motion_from_dict(json.loads(path.read_text()))


def _profile(tau: float, interpolation: Interpolation) -> float:
    tau = min(max(tau, 0.0), 1.0)
    if interpolation == "linear":
        return tau
    return min_jerk(tau)


class KeyframePlayer:
    """Plays one motion from the measured joint angles; call `step` once per control tick."""

    def __init__(self, motion: KeyframeMotion, frame: SensorFrame) -> None:
        self.motion = motion
        self.start_time_s = frame.time_s
        self._start_angles_rad = np.asarray(frame.joint_angles_rad, dtype=float).copy()
        # Each segment's start time, so that lookup is a search instead of a running sum.
        self._ends_s = np.cumsum([k.duration_s for k in motion.keyframes])

    def elapsed_s(self, time_s: float) -> float:
        return time_s - self.start_time_s

    def done(self, time_s: float) -> bool:
        return self.elapsed_s(time_s) >= self.motion.duration_s

    def keyframe_index(self, time_s: float) -> int:
        """Index of the keyframe being approached (len(keyframes) once finished)."""
        return int(np.searchsorted(self._ends_s, self.elapsed_s(time_s), side="right"))

    def targets(self, time_s: float) -> tuple[np.ndarray, np.ndarray]:
        """Joint targets and stiffness at `time_s`."""
        frames = self.motion.keyframes
        i = self.keyframe_index(time_s)
        if i >= len(frames):
            return frames[-1].angles_rad.copy(), frames[-1].stiffness.copy()
        k = frames[i]
        begin_s = self._ends_s[i] - k.duration_s
        q0 = self._start_angles_rad if i == 0 else frames[i - 1].angles_rad
        s = _profile((self.elapsed_s(time_s) - begin_s) / k.duration_s, k.interpolation)
        return q0 + (k.angles_rad - q0) * s, k.stiffness.copy()

    def step(self, frame: SensorFrame) -> ActuatorCommand:
        q, stiffness = self.targets(frame.time_s)
        return ActuatorCommand(nao.clamp_to_limits(q), stiffness)
