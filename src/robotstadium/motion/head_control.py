"""The neck: the paper's search sweep and ball tracking (SPEC section 6, paper section V.A.5).

Sweep: the head yaw visits positions 40 deg apart, so that successive 46 deg images overlap by
6 deg, from one end of the chosen range to the other; it holds each position for `dwell_s` (long
enough for the head to settle and the camera to deliver a frame) and then counts it in
`sweep_index`, which the behavior reads as "one more sweep step looked at". After a full pass the
elevation changes by 30 deg (the paper: "an angle of 30 degrees is added to the elevation") and
the pass runs back the other way, so the head never jumps across the whole range.

Track: the request gives where the target is in the image (-1..1 of the half-width / half-height,
+x right, +y down). The angle it subtends is added to the head angles *at the moment the image was
taken* (when the request says when that was), so a stale offset repeated every tick does not make
the head overshoot. Every target is clamped into the joint limits.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

import numpy as np

from robotstadium import nao
from robotstadium.representations import HeadRequest, SensorFrame

_YAW = nao.JOINTS["HeadYaw"]
_PITCH = nao.JOINTS["HeadPitch"]


@dataclass(frozen=True)
class HeadConfig:
    sweep_step_rad: float = math.radians(40.0)
    sweep_yaw_min_rad: float = math.radians(-120.0)  # clamped to the joint's -119.5 deg
    sweep_yaw_max_rad: float = math.radians(120.0)
    elevation_step_rad: float = math.radians(30.0)
    min_elevation_change_rad: float = math.radians(10.0)  # a second pass nearer than this looks up
    dwell_s: float = 0.2  # 3 camera frames at 15 fps (0.35 made a pass of 7 positions 3.1 s)
    settle_rad: float = math.radians(4.0)  # the head counts as "there" within this error
    track_gain: float = 0.8  # < 1: a noisy percept moves the head a little less than it asks
    history_s: float = 0.5  # measured head angles kept to look up an image's head pose


def _clamp_yaw(yaw_rad: float) -> float:
    return min(max(yaw_rad, _YAW.lower_rad), _YAW.upper_rad)


def _clamp_pitch(pitch_rad: float) -> float:
    return min(max(pitch_rad, _PITCH.lower_rad), _PITCH.upper_rad)


def sweep_positions_rad(config: HeadConfig = HeadConfig()) -> tuple[float, ...]:
    """The yaw positions of one pass, from the minimum to the maximum, inside the joint limits."""
    count = int(math.floor((config.sweep_yaw_max_rad - config.sweep_yaw_min_rad) / config.sweep_step_rad + 1e-9)) + 1
    return tuple(_clamp_yaw(config.sweep_yaw_min_rad + i * config.sweep_step_rad) for i in range(count))


class HeadController:
    """`step(frame, request, time_s) -> (yaw_target_rad, pitch_target_rad, sweep_index)`."""

    def __init__(self, config: HeadConfig = HeadConfig()) -> None:
        self.config = config
        self.positions_rad = sweep_positions_rad(config)
        self._history: deque[tuple[float, float, float]] = deque()
        self._kind: str | None = None
        self._yaw_rad: float | None = None
        self._pitch_rad: float | None = None
        self.sweep_index = 0
        self._slot = 0
        self._direction = 1
        self._level = 0
        self._arrived_s: float | None = None
        self._last_offset: tuple[float, float] | None = None

    # --- sweep -------------------------------------------------------------------------------
    def _start_sweep(self, yaw_now_rad: float) -> None:
        self.sweep_index = 0
        self._level = 0
        self._arrived_s = None
        # Begin at the end nearer to where the head is, and sweep towards the other end.
        nearest_min = abs(yaw_now_rad - self.positions_rad[0]) <= abs(yaw_now_rad - self.positions_rad[-1])
        self._slot, self._direction = (0, 1) if nearest_min else (len(self.positions_rad) - 1, -1)

    def _sweep_pitch(self, base_pitch_rad: float, step_rad: float | None = None) -> float:
        # Level 0 is the requested elevation, level 1 is 30 deg further down, alternating pass by
        # pass; as far down as the neck goes when that is still a real change of view, else up.
        # A request may name its own step instead (the paper's ball search looks up by 30 deg).
        if self._level == 0:
            return _clamp_pitch(base_pitch_rad)
        if step_rad is not None:
            return _clamp_pitch(base_pitch_rad + step_rad)
        if _PITCH.upper_rad - base_pitch_rad < self.config.min_elevation_change_rad:
            return _clamp_pitch(base_pitch_rad - self.config.elevation_step_rad)
        return _clamp_pitch(base_pitch_rad + self.config.elevation_step_rad)

    def _step_sweep(self, frame: SensorFrame, request: HeadRequest, time_s: float) -> None:
        yaw_goal = self.positions_rad[self._slot]
        pitch_goal = self._sweep_pitch(request.pitch_rad, request.sweep_elevation_step_rad)
        self._yaw_rad, self._pitch_rad = yaw_goal, pitch_goal
        error = max(abs(frame.joint("HeadYaw") - yaw_goal), abs(frame.joint("HeadPitch") - pitch_goal))
        if self._arrived_s is None:
            if error < self.config.settle_rad:
                self._arrived_s = time_s
            return
        if time_s - self._arrived_s < self.config.dwell_s:
            return
        # This position has been looked at: count it and move on.
        self.sweep_index += 1
        self._arrived_s = None
        nxt = self._slot + self._direction
        if 0 <= nxt < len(self.positions_rad):
            self._slot = nxt
        else:  # end of a pass: change elevation and come back
            self._direction = -self._direction
            self._level = 1 - self._level
        self._yaw_rad = self.positions_rad[self._slot]
        self._pitch_rad = self._sweep_pitch(request.pitch_rad, request.sweep_elevation_step_rad)

    # --- tracking ----------------------------------------------------------------------------
    def _angles_at(self, time_s: float) -> tuple[float, float]:
        """Measured head angles closest to `time_s` (the moment an image was taken)."""
        best = min(self._history, key=lambda h: abs(h[0] - time_s))
        return best[1], best[2]

    def _step_track(self, frame: SensorFrame, request: HeadRequest) -> None:
        offset = (request.target_image_x, request.target_image_y)
        if request.target_image_time_s is not None:
            ref_yaw, ref_pitch = self._angles_at(request.target_image_time_s)
        elif offset != self._last_offset or self._yaw_rad is None:
            ref_yaw, ref_pitch = frame.joint("HeadYaw"), frame.joint("HeadPitch")
        else:
            return  # the same percept again: the target set from it still holds
        self._last_offset = offset
        x = min(max(request.target_image_x, -1.0), 1.0)
        y = min(max(request.target_image_y, -1.0), 1.0)
        half_h = math.tan(nao.CAMERA_HFOV_RAD / 2.0)
        half_v = math.tan(nao.vertical_fov_rad() / 2.0)
        # Image right is head yaw negative; image down is head pitch positive.
        self._yaw_rad = _clamp_yaw(ref_yaw - self.config.track_gain * math.atan(x * half_h))
        self._pitch_rad = _clamp_pitch(ref_pitch + self.config.track_gain * math.atan(y * half_v))

    # --- the tick ----------------------------------------------------------------------------
    def step(self, frame: SensorFrame, request: HeadRequest, time_s: float) -> tuple[float, float, int]:
        yaw_now, pitch_now = frame.joint("HeadYaw"), frame.joint("HeadPitch")
        self._history.append((time_s, yaw_now, pitch_now))
        while self._history and self._history[0][0] < time_s - self.config.history_s:
            self._history.popleft()
        if self._yaw_rad is None:
            self._yaw_rad, self._pitch_rad = yaw_now, pitch_now
        if request.kind != self._kind:
            if request.kind == "sweep":
                self._start_sweep(yaw_now)
            self._last_offset = None
            self._kind = request.kind
        if request.kind == "fixed":
            self._yaw_rad, self._pitch_rad = _clamp_yaw(request.yaw_rad), _clamp_pitch(request.pitch_rad)
        elif request.kind == "sweep":
            self._step_sweep(frame, request, time_s)
        elif request.kind == "track":
            self._step_track(frame, request)
        # "keep": hold the last targets.
        return float(self._yaw_rad), float(self._pitch_rad), self.sweep_index

    def apply(self, joint_targets_rad: np.ndarray, yaw_rad: float, pitch_rad: float) -> np.ndarray:
        """Joint targets with the head's two entries replaced."""
        q = np.array(joint_targets_rad, dtype=float)
        q[nao.JOINT_INDEX["HeadYaw"]] = yaw_rad
        q[nao.JOINT_INDEX["HeadPitch"]] = pitch_rad
        return q
