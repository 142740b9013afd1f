"""Collisions between robots and the pushing foul, judged from the physics contacts (ground truth).

Humanoid League rules: a robot that pushes an opponent so that it falls commits a foul (pushing /
physical contact), punished by a removal penalty. The referee here calls it as a human would from
what it sees: two opponents touched, one of them fell soon after, and the one that stayed up was
walking into the other (its speed towards the other larger than the other's towards it). Two
robots both walking into each other and both staying up is a collision, not a foul; a fall after
touching a teammate is never a foul.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Callable

if TYPE_CHECKING:  # a type only: importing the stadium would load mujoco for `config show`
    from robotstadium.stadium.truth import WorldTruth


@dataclass(frozen=True)
class PushingConfig:
    #: a fall this soon after the contact ended counts as caused by it (a pushed Nao topples in
    #: about a second)
    fall_within_s: float = 2.0
    #: the pusher walked into the other at least this fast (the walk's slowest steps are ~0.05 m/s)
    min_approach_mps: float = 0.03
    #: contacts of one pair this far apart are two collisions
    collision_gap_s: float = 0.5


@dataclass(frozen=True)
class PushingFoul:
    time_s: float
    pusher: int
    victim: int
    pusher_approach_mps: float
    victim_approach_mps: float


@dataclass
class _Contact:
    started_s: float
    last_s: float
    approach_mps: dict[int, float]  # per robot of the pair: its fastest speed towards the other
    judged: bool = False


class PushingJudge:
    """`update(truth)` once a control tick; counts `collisions`, returns new `PushingFoul`s."""

    def __init__(self, team_of: Callable[[int], int], config: PushingConfig = PushingConfig()) -> None:
        self.team_of = team_of
        self.config = config
        self.collisions = 0
        self.fouls: list[PushingFoul] = []
        self._contacts: dict[tuple[int, int], _Contact] = {}
        self._upright: dict[int, bool] = {}

    def update(self, truth: WorldTruth, ignore: frozenset[int] | set[int] = frozenset()) -> list[PushingFoul]:
        """`ignore`: robots not in play (penalised, being lifted): their touches and falls do not count."""
        t = truth.time_s
        robots = truth.robots
        for a, b in truth.robot_contacts:
            if a in ignore or b in ignore:
                continue
            contact = self._contacts.get((a, b))
            if contact is None or t - contact.last_s > self.config.collision_gap_s:
                contact = self._contacts[(a, b)] = _Contact(t, t, {a: 0.0, b: 0.0})
                self.collisions += 1
            contact.last_s = t
            for me, other in ((a, b), (b, a)):
                speed = _approach(robots[me], robots[other])
                contact.approach_mps[me] = max(contact.approach_mps[me], speed)
        stale = [k for k, c in self._contacts.items() if t - c.last_s > self.config.fall_within_s + self.config.collision_gap_s]
        for k in stale:
            del self._contacts[k]
        new: list[PushingFoul] = []
        for r, robot in enumerate(robots):
            fell = self._upright.get(r, True) and not robot.upright
            self._upright[r] = robot.upright
            if fell and r not in ignore:
                foul = self._judge_fall(r, truth)
                if foul is not None:
                    new.append(foul)
        self.fouls += new
        return new

    def _judge_fall(self, victim: int, truth: WorldTruth) -> PushingFoul | None:
        cfg = self.config
        for (a, b), contact in self._contacts.items():
            if victim not in (a, b) or contact.judged or truth.time_s - contact.last_s > cfg.fall_within_s:
                continue
            pusher = b if victim == a else a
            if self.team_of(pusher) == self.team_of(victim) or not truth.robots[pusher].upright:
                continue
            push, back = contact.approach_mps[pusher], contact.approach_mps[victim]
            if push >= cfg.min_approach_mps and push > back:
                contact.judged = True
                return PushingFoul(round(truth.time_s, 2), pusher, victim, round(push, 3), round(back, 3))
        return None


def _approach(me, other) -> float:
    """My speed towards the other robot (m/s, negative when moving away)."""
    dx, dy = other.x_m - me.x_m, other.y_m - me.y_m
    d = math.hypot(dx, dy)
    return 0.0 if d < 1e-6 else (me.vx_mps * dx + me.vy_mps * dy) / d
