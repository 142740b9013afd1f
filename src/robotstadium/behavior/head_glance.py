"""A glance at a landmark when the self-locator grows uncertain, as the reference teams' head
controls do: while the head tracks the ball the robot sees no post or beacon, the particle cloud
spreads with every step, and the pose drifts. A short look at the landmark nearest the current
viewing direction (a goal or a beacon) gives the filter what it needs; then the head goes back.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from robotstadium.field import DEFAULT_FIELD, FieldConfig
from robotstadium.representations import HeadRequest, RobotPose
from robotstadium.geometry import wrap_rad


@dataclass(frozen=True)
class GlanceConfig:
    #: the filter's spread beyond this (or an invalid pose) calls for a glance
    uncertain_std_xy_m: float = 0.2
    glance_s: float = 1.2  # the neck turns in about 0.3 s; two or three frames of the landmark
    every_s: float = 6.0  # at most one glance in this long: the ball is out of view meanwhile
    max_yaw_rad: float = math.radians(110.0)  # the neck's reach less a margin (limit 119.5 deg)
    pitch_rad: float = 0.0  # level: posts (0.9 m) and beacons (0.45 m) cross the camera's height


class HeadGlance:
    def __init__(self, field: FieldConfig = DEFAULT_FIELD, config: GlanceConfig = GlanceConfig()) -> None:
        self.config = config
        self._landmarks = [(field.goal_x_m("yellow"), 0.0), (field.goal_x_m("blue"), 0.0)]
        self._landmarks += [(x, y) for x, y, _ in field.beacons().values()]
        self._until_s = -math.inf
        self._started_s = -math.inf
        self._head: HeadRequest | None = None
        self.glances = 0

    def head(self, time_s: float, pose: RobotPose, allowed: bool = True) -> HeadRequest | None:
        """The head request of a glance under way or starting now, else None (the head as asked)."""
        cfg = self.config
        if time_s < self._until_s:
            if allowed:
                return self._head
            self._until_s = time_s  # the ball came near, or the robot fell: back at once
        uncertain = not pose.valid or pose.std_xy_m > cfg.uncertain_std_xy_m
        if not (allowed and uncertain and time_s - self._started_s >= cfg.every_s):
            return None
        yaw = self._nearest_yaw(pose)
        if yaw is None:
            return None
        self._started_s, self._until_s = time_s, time_s + cfg.glance_s
        self._head = HeadRequest("fixed", yaw_rad=yaw, pitch_rad=cfg.pitch_rad)
        self.glances += 1
        return self._head

    def _nearest_yaw(self, pose: RobotPose) -> float | None:
        yaws = [wrap_rad(math.atan2(y - pose.y_m, x - pose.x_m) - pose.theta_rad)
                for x, y in self._landmarks]
        reachable = [a for a in yaws if abs(a) <= self.config.max_yaw_rad]
        return min(reachable, key=abs) if reachable else None
