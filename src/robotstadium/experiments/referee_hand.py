"""The referee's hand: robots lifted and stood on the spots both they and the referee know.

A removed robot goes to its removal spot on the touch line of its own half, at half time every
robot to its start spot of the new half (team_setup.py). The hand comes a moment after the call:
by then the robot has heard it in a packet and stopped walking (lifted mid-step, a robot was
stood on one foot in a walking posture and fell); it is set down on its feet in the stand pose.
"""

from __future__ import annotations

from typing import Callable

from robotstadium import team_setup
from robotstadium.field import FieldConfig

Spot = tuple[float, float, float]  # field frame (x m, y m, heading rad)


class RefereeHand:
    def __init__(self, players_per_team: int, field: FieldConfig, pickup_after_s: float,
                 team_of: Callable[[int], int], attacks: Callable[[int], str]) -> None:
        self.players_per_team = players_per_team
        self.spots = team_setup.touch_line_spots(field)
        self.pickup_after_s = pickup_after_s
        self.team_of, self.attacks = team_of, attacks
        self._due: dict[int, tuple[float, Spot]] = {}  # robot -> (when, where)

    def _player(self, r: int) -> int:
        return r % self.players_per_team + 1

    def removal_spot(self, r: int) -> Spot:
        """Where robot `r` stands while removed (its team's side as of now)."""
        return team_setup.removal_spot(self.players_per_team, self._player(r), self.attacks(self.team_of(r)) == "yellow",
                                       self.spots)

    def start_spot(self, r: int) -> Spot:
        """Where robot `r` walks in from (its team's side as of now)."""
        return team_setup.start_spot(self.players_per_team, self._player(r), self.attacks(self.team_of(r)) == "yellow",
                                     self.spots)

    @staticmethod
    def place(sim, r: int, spot: Spot) -> None:
        from robotstadium.stadium.simulation import Placement

        sim.place_robot(r, Placement(*spot), stand_up=True)

    def lift(self, sim, r: int, t: float, spot: Spot) -> None:
        """Robot `r` onto `spot`, `pickup_after_s` after `t` (at once without a delay)."""
        if self.pickup_after_s <= 0.0:
            self.place(sim, r, spot)
        else:
            self._due[r] = (t + self.pickup_after_s, spot)

    def lift_due(self, sim, t: float) -> None:
        for r, (due_s, spot) in list(self._due.items()):
            if t >= due_s:
                del self._due[r]
                self.place(sim, r, spot)

    def cancel(self, r: int) -> None:
        self._due.pop(r, None)

    @property
    def pending(self) -> dict[int, tuple[float, Spot]]:
        return dict(self._due)
