"""Where an episode's time goes: seconds in each state of the player's role, and each visit's length.

An episode records both for every state of its role's table (behavior/roles.py); the evaluation
takes medians over episodes (time in each state) and over visits (E6's positioning), so that the
overhead between a ball's sighting and its kick is visible.
"""

from __future__ import annotations

from typing import Iterable

import numpy as np

from robotstadium.behavior.roles import ROLES

#: the field player's position adjustment (Table I): eval reports its median visit
POSITIONING_STATE = "E6"


class StateTimes:
    """`tick(state, dt)` once per control tick with the player's state (None: it tells none)."""

    def __init__(self) -> None:
        self.role: str | None = None
        self.total_s: dict[str, float] = {}
        self.visits_s: dict[str, list[float]] = {}
        self._state: str | None = None

    def tick(self, state: str | None, role: str | None, dt_s: float) -> None:
        if state is None:
            return
        if role != self.role and role in ROLES:
            self.role = role
            for s in ROLES[role].table.states:
                self.total_s.setdefault(s, 0.0)
                self.visits_s.setdefault(s, [])
        self.total_s[state] = self.total_s.get(state, 0.0) + dt_s
        visits = self.visits_s.setdefault(state, [])
        if state != self._state:
            visits.append(0.0)
            self._state = state
        visits[-1] += dt_s

    def summary(self) -> dict:
        """For the episode's summary: {} for a player that told no state."""
        if not self.total_s:
            return {}
        return {"time_in_state_s": {s: round(v, 2) for s, v in self.total_s.items()},
                "state_visits_s": {s: [round(v, 2) for v in vs] for s, vs in self.visits_s.items()}}


def _states(summaries: Iterable[dict]) -> list[str]:
    return list(dict.fromkeys(s for e in summaries for s in e.get("time_in_state_s") or {}))


def aggregate(summaries: list[dict]) -> dict:
    """`time_in_state_s_median`: per state, the median over the episodes that tell their states of
    the seconds spent in it (0 where never entered); `e6_time_s_median`: the median length of one
    visit of E6 over all visits of all episodes."""
    told = [s for s in summaries if s.get("time_in_state_s")]
    per_state = {state: round(float(np.median([s["time_in_state_s"].get(state, 0.0) for s in told])), 2)
                 for state in _states(told)}
    visits = [v for s in told for v in (s.get("state_visits_s") or {}).get(POSITIONING_STATE, ())]
    return {"time_in_state_s_median": per_state or None,
            "e6_time_s_median": round(float(np.median(visits)), 2) if visits else None,
            "e6_visits": len(visits)}


__all__ = ["StateTimes", "aggregate", "POSITIONING_STATE"]
