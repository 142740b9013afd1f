"""Checking the behavior's requests: clamp to what the walk can do, refuse what makes no sense.

The speed limits follow from the walk's step limits and step time: a forward step of 0.10 m every
0.40 s is 0.25 m/s; sideways and turning steps only open with one foot in two, so their speeds
are half a step per step time.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields, replace

from robotstadium.motion.footsteps import Pose2D
from robotstadium.motion.walk import WalkConfig
from robotstadium.representations import MotionRequest
from robotstadium.geometry import wrap_rad


@dataclass(frozen=True)
class RequestLimits:
    max_forward_mps: float
    max_backward_mps: float
    max_side_mps: float
    max_turn_radps: float
    max_walk_to_m: float = 8.0  # further than the field's diagonal is a mistake upstream
    kinds: tuple[str, ...] = ("stand", "walk", "walk_to", "turn", "kick", "get_up", "stop")

    @staticmethod
    def from_walk(walk: WalkConfig) -> "RequestLimits":
        step, t = walk.limits, walk.step_duration_s
        return RequestLimits(step.forward_m / t, step.backward_m / t, step.side_m / (2 * t),
                             (step.turn_rad + step.closing_turn_rad) / (2 * t))


def _clip(value: float, low: float, high: float) -> float:
    return min(high, max(low, value))


def clamp_request(request: MotionRequest, limits: RequestLimits) -> tuple[MotionRequest, tuple[str, ...], str | None]:
    """(the request within limits, the names of the fields that were clamped, a refusal or None)."""
    if request.kind not in limits.kinds:
        return request, (), f"refused: unknown motion kind {request.kind!r}"
    for f in fields(MotionRequest):
        value = getattr(request, f.name)
        if isinstance(value, float) and not math.isfinite(value):
            return request, (), f"refused: {f.name} is {value}"
    if request.kind == "kick" and (request.kick_foot not in ("left", "right") or request.kick_style not in ("forward", "side")):
        return request, (), f"refused: no kick {request.kick_style!r} with the {request.kick_foot!r} foot"
    changes: dict[str, float] = {}
    if request.kind == "walk":
        wanted = {
            "vx_mps": _clip(request.vx_mps, -limits.max_backward_mps, limits.max_forward_mps),
            "vy_mps": _clip(request.vy_mps, -limits.max_side_mps, limits.max_side_mps),
            "vtheta_radps": _clip(request.vtheta_radps, -limits.max_turn_radps, limits.max_turn_radps),
        }
        changes = {k: v for k, v in wanted.items() if v != getattr(request, k)}
    elif request.kind in ("walk_to", "turn"):
        distance = math.hypot(request.dx_m, request.dy_m) if request.kind == "walk_to" else 0.0
        if distance > limits.max_walk_to_m:
            scale = limits.max_walk_to_m / distance
            changes.update(dx_m=request.dx_m * scale, dy_m=request.dy_m * scale)
        # Turning by more than half a turn is turning the other way round.
        wrapped = wrap_rad(request.dtheta_rad)
        if abs(request.dtheta_rad) > math.pi and wrapped != request.dtheta_rad:
            changes["dtheta_rad"] = wrapped
    return (replace(request, **changes) if changes else request), tuple(sorted(changes)), None


def relative_target(odometry: Pose2D, request: MotionRequest) -> Pose2D:
    """The odometry-frame pose a walk_to / turn request asks for, from the current pose."""
    if request.kind == "turn":
        return odometry.compose(Pose2D(0.0, 0.0, request.dtheta_rad))
    return odometry.compose(Pose2D(request.dx_m, request.dy_m, request.dtheta_rad))
