"""The skills action space: the motion engine's walk, head, camera and kicks, as a Gymnasium Dict.

    walk    Box(-1, 1, (3,)): vx, vy, omega as fractions of what the walk grants (`walk_limits`):
            +1 vx is the fastest forward walk, -1 the fastest backward one; |walk| below
            WALK_DEADBAND on every axis stops the walk and stands
    head    Box(-1, 1, (2,)): yaw, pitch as fractions of the neck's limits on that side of zero
            (0 looks straight ahead, level; +1 pitch looks as far down as the neck goes)
    camera  Discrete(2): 0 CameraTop, 1 CameraBottom (the observation's next image)
    kick    Discrete(5): KICKS (a side kick pushes the ball sideways with the inside of that foot)

Getting up after a fall is not an action: the robot stands up on its own, as the player does,
and while it is falling, lying or getting up the other skills wait (the engine refuses them).
A kick, once begun, runs to its end; a kick action still held in a step after it ended starts
another one (never within the step it ended in).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Mapping

import numpy as np
from gymnasium import spaces

from robotstadium import nao
from robotstadium.motion.engine import EngineConfig
from robotstadium.motion.engine_requests import RequestLimits
from robotstadium.representations import HeadRequest, MotionRequest, MotionStatus

KICKS = ("none", "left", "right", "side_left", "side_right")  # the kicking foot; side_*: the side kick
WALK_DEADBAND = 0.05  # a walk this slow on every axis (fraction of the limits) is standing still
_YAW, _PITCH = nao.JOINTS["HeadYaw"], nao.JOINTS["HeadPitch"]


def walk_limits(engine: EngineConfig = EngineConfig()) -> RequestLimits:
    """What the walk grants, as the motion engine clamps requests to it: the one place the
    environments read the walk's limits from."""
    return engine.requests or RequestLimits.from_walk(engine.walk)


def action_space() -> spaces.Dict:
    return spaces.Dict({
        "walk": spaces.Box(-1.0, 1.0, (3,), np.float32),
        "head": spaces.Box(-1.0, 1.0, (2,), np.float32),
        "camera": spaces.Discrete(len(nao.CAMERA_NAMES)),
        "kick": spaces.Discrete(len(KICKS)),
    })


@dataclass(frozen=True)
class SkillCommand:
    """One decoded action, in SI units."""

    vx_mps: float
    vy_mps: float
    vtheta_radps: float
    stand: bool
    head_yaw_rad: float
    head_pitch_rad: float
    camera: str
    kick: str


def _box(action: Mapping, key: str, size: int, clip: bool) -> np.ndarray:
    try:
        value = np.asarray(action[key], dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"action[{key!r}] must be {size} numbers, got {action[key]!r}") from None
    if value.shape != (size,):
        raise ValueError(f"action[{key!r}] must have shape ({size},), got {value.shape}")
    if not np.all(np.isfinite(value)):
        raise ValueError(f"action[{key!r}] = {value.tolist()} is not finite")
    if clip:
        return np.clip(value, -1.0, 1.0)
    bad = np.flatnonzero(np.abs(value) > 1.0 + 1e-6)
    if bad.size:
        i = int(bad[0])
        raise ValueError(f"action[{key!r}][{i}] = {value[i]:.6g} is outside [-1, 1] "
                         "(make the environment with clip_actions=True to clip)")
    return np.clip(value, -1.0, 1.0)


def _discrete(action: Mapping, key: str, n: int, clip: bool) -> int:
    value = action[key]
    try:
        number = float(np.asarray(value).reshape(()))
    except (TypeError, ValueError):
        raise ValueError(f"action[{key!r}] must be an integer in [0, {n - 1}], got {value!r}") from None
    if not math.isfinite(number) or number != int(number):
        raise ValueError(f"action[{key!r}] must be an integer in [0, {n - 1}], got {value!r}")
    index = int(number)
    if not 0 <= index < n:
        if not clip:
            raise ValueError(f"action[{key!r}] = {index} is outside [0, {n - 1}] "
                             "(make the environment with clip_actions=True to clip)")
        index = min(max(index, 0), n - 1)
    return index


def _signed(fraction: float, negative: float, positive: float) -> float:
    return fraction * (positive if fraction >= 0 else negative)


def decode_action(action: Any, limits: RequestLimits, clip: bool = False) -> SkillCommand:
    """An action of `action_space()` in SI units; anything outside the space raises ValueError
    naming the key (or, with clip, is clipped into it: non-numbers are refused all the same)."""
    if not isinstance(action, Mapping):
        raise ValueError(f"action must be a dict with keys walk, head, camera, kick; got {type(action).__name__}")
    expected = ("walk", "head", "camera", "kick")
    for key in action:
        if key not in expected:
            raise ValueError(f"unknown action key {key!r} (known: {', '.join(expected)})")
    for key in expected:
        if key not in action:
            raise ValueError(f"action has no {key!r} (needs: {', '.join(expected)})")
    walk = _box(action, "walk", 3, clip)
    head = _box(action, "head", 2, clip)
    camera = _discrete(action, "camera", len(nao.CAMERA_NAMES), clip)
    kick = _discrete(action, "kick", len(KICKS), clip)
    return SkillCommand(
        vx_mps=_signed(walk[0], limits.max_backward_mps, limits.max_forward_mps),
        vy_mps=float(walk[1]) * limits.max_side_mps, vtheta_radps=float(walk[2]) * limits.max_turn_radps,
        stand=bool(np.all(np.abs(walk) < WALK_DEADBAND)),
        head_yaw_rad=_signed(head[0], -_YAW.lower_rad, _YAW.upper_rad),
        head_pitch_rad=_signed(head[1], -_PITCH.lower_rad, _PITCH.upper_rad),
        camera=nao.CAMERA_NAMES[camera], kick=KICKS[kick])


def encode_head(yaw_rad: float, pitch_rad: float) -> np.ndarray:
    """Head angles as the action's fractions (the inverse of the decoding, clipped)."""
    yaw = yaw_rad / (_YAW.upper_rad if yaw_rad >= 0 else -_YAW.lower_rad)
    pitch = pitch_rad / (_PITCH.upper_rad if pitch_rad >= 0 else -_PITCH.lower_rad)
    return np.clip(np.array([yaw, pitch], np.float32), -1.0, 1.0)


def encode_walk(vx_mps: float, vy_mps: float, vtheta_radps: float, limits: RequestLimits) -> np.ndarray:
    vx = vx_mps / (limits.max_forward_mps if vx_mps >= 0 else limits.max_backward_mps)
    return np.clip(np.array([vx, vy_mps / limits.max_side_mps, vtheta_radps / limits.max_turn_radps], np.float32),
                   -1.0, 1.0)


class SkillDriver:
    """Turns the decoded action into the engine's MotionRequest, every 10 ms tick.

    A request keeps its id while it continues (a walk steered by new velocities, a kick under
    way); a new skill gets a new id. A robot lying on the ground is sent `get_up`, anew whenever
    a get-up ended with it still down."""

    def __init__(self) -> None:
        self.request = MotionRequest("stand", request_id=0)
        self._kick_allowed = True

    def begin_step(self) -> None:
        """A new env step: on its first tick a held kick may start another kick (a kick that ended
        mid-step is not started again by the same action's remaining ticks)."""
        self._kick_allowed = True

    def _new(self, kind: str, head: HeadRequest, **values) -> MotionRequest:
        self.request = MotionRequest(kind, head=head, request_id=self.request.request_id + 1, **values)
        return self.request

    def next_request(self, command: SkillCommand, status: MotionStatus) -> MotionRequest:
        head = HeadRequest(kind="fixed", yaw_rad=command.head_yaw_rad, pitch_rad=command.head_pitch_rad,
                           camera=command.camera)
        current = self.request
        if status.motion == "fallen" and status.fallen in ("fallen_front", "fallen_back"):
            return self._new("get_up", head)
        if status.motion == "falling" or status.motion.startswith("get_up"):
            return MotionRequest(current.kind, current.vx_mps, current.vy_mps, current.vtheta_radps,
                                 kick_foot=current.kick_foot, kick_style=current.kick_style, head=head,
                                 request_id=current.request_id)
        if status.refused is not None and status.request_id == current.request_id:
            # refused while the robot was falling, and it caught itself: the same id would stay
            # refused for good, so the skill is asked for anew
            current = self.request = MotionRequest("stand", request_id=current.request_id)
        if command.kick != "none":
            style = "side" if command.kick.startswith("side") else "forward"
            foot = command.kick.removeprefix("side_")
            same = current.kind == "kick" and (current.kick_foot, current.kick_style) == (foot, style)
            finished = status.request_id == current.request_id and (status.done or status.refused is not None)
            allowed, self._kick_allowed = self._kick_allowed, False
            if same and (not finished or not allowed):
                return MotionRequest("kick", kick_foot=foot, kick_style=style, head=head, request_id=current.request_id)
            return self._new("kick", head, kick_foot=foot, kick_style=style)
        if command.stand:
            if current.kind == "stop":
                return MotionRequest("stop", head=head, request_id=current.request_id)
            return self._new("stop", head)
        velocities = dict(vx_mps=command.vx_mps, vy_mps=command.vy_mps, vtheta_radps=command.vtheta_radps)
        if current.kind == "walk" and not (status.request_id == current.request_id and status.done):
            self.request = MotionRequest("walk", head=head, request_id=current.request_id, **velocities)
            return self.request
        return self._new("walk", head, **velocities)


__all__ = ["KICKS", "WALK_DEADBAND", "SkillCommand", "SkillDriver", "action_space", "decode_action",
           "encode_head", "encode_walk", "walk_limits"]
