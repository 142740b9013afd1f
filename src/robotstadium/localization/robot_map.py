"""The other robots in the player's world model: seen in its images, and told by its teammates.

A robot percept (robot frame) goes to the field frame with the player's own pose and is merged
into the nearest remembered robot of its colour (or starts a new one); a robot not seen again is
forgotten after a while. Teammates say where they are in their team messages: those positions
stand in for any robot of our colour seen near them (a teammate knows its own place better than we
see it), and a teammate we do not see is still known.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from robotstadium.representations import Percepts, RobotPose


@dataclass(frozen=True)
class RobotObstacle:
    x_m: float  # field frame
    y_m: float
    teammate: bool
    source: str  # "seen" or "told"
    last_seen_s: float


@dataclass(frozen=True)
class RobotMapConfig:
    merge_radius_m: float = 0.5  # a percept this near a remembered robot of its colour is that robot
    smoothing: float = 0.5  # share of a new sighting in the merged position
    forget_after_s: float = 3.0  # robots walk about 0.15 m/s: after 3 s a sighting is 0.5 m stale
    teammate_message_max_age_s: float = 2.0
    #: a seen robot of our colour this near a teammate's own report is that teammate
    teammate_radius_m: float = 0.7
    max_pose_std_m: float = 0.6  # a sighting from a pose worse than this is not placed on the field


@dataclass
class _Track:
    x_m: float
    y_m: float
    colour: str
    last_seen_s: float


class RobotMap:
    def __init__(self, own_colour: str, config: RobotMapConfig = RobotMapConfig()) -> None:
        self.own_colour = own_colour
        self.config = config
        self._tracks: list[_Track] = []
        self._last_percepts_s = -math.inf

    def see(self, percepts: Percepts | None, pose: RobotPose) -> None:
        """The robots of a new image (an image already taken in is ignored)."""
        if percepts is None or percepts.time_s <= self._last_percepts_s:
            return
        self._last_percepts_s = percepts.time_s
        if not pose.valid or pose.std_xy_m > self.config.max_pose_std_m:
            return
        c, s = math.cos(pose.theta_rad), math.sin(pose.theta_rad)
        for p in percepts.robots:
            x, y = pose.x_m + c * p.x_m - s * p.y_m, pose.y_m + s * p.x_m + c * p.y_m
            near = [t for t in self._tracks if t.colour == p.team_colour and math.hypot(t.x_m - x, t.y_m - y) < self.config.merge_radius_m]
            if near:
                track = min(near, key=lambda t: math.hypot(t.x_m - x, t.y_m - y))
                a = self.config.smoothing
                track.x_m, track.y_m = (1 - a) * track.x_m + a * x, (1 - a) * track.y_m + a * y
                track.last_seen_s = percepts.time_s
            else:
                self._tracks.append(_Track(x, y, p.team_colour, percepts.time_s))

    def obstacles(self, time_s: float, teammates: dict[int, tuple[float, float, float]] | None = None) -> tuple[RobotObstacle, ...]:
        """Every robot we know of; `teammates`: player -> (x, y, time told) from team messages."""
        cfg = self.config
        self._tracks = [t for t in self._tracks if time_s - t.last_seen_s <= cfg.forget_after_s]
        told = [(x, y, at) for x, y, at in (teammates or {}).values() if time_s - at <= cfg.teammate_message_max_age_s]
        out = [RobotObstacle(x, y, True, "told", at) for x, y, at in told]
        for t in self._tracks:
            mine = t.colour == self.own_colour
            if mine and any(math.hypot(t.x_m - x, t.y_m - y) < cfg.teammate_radius_m for x, y, _ in told):
                continue
            out.append(RobotObstacle(t.x_m, t.y_m, mine, "seen", t.last_seen_s))
        return tuple(out)
