"""A small deterministic engine for the behavior automata, run from a table that is plain data.

The paper defines its automaton as a 4-tuple (states, events, transition function, initial state);
`AutomatonTable` is exactly that tuple plus the meaning of every state and event, so the robot, the
diagrams (`diagram.py`) and the tests all read the same object. `Automaton` walks the table: it has
no I/O and no clock of its own, the caller passes the time with every event.

>>> from robotstadium.behavior.field_player_table import FIELD_PLAYER_TABLE
>>> fsm = Automaton(FIELD_PLAYER_TABLE)
>>> fsm.fire("T2", time_s=1.5, cause={"posts": "both"})
'E2'
>>> fsm.log[-1].to_json()
{'time_s': 1.5, 'from': 'E1', 'event': 'T2', 'to': 'E2', 'cause': {'posts': 'both'}}
>>> fsm.fire("T9", time_s=2.0)
Traceback (most recent call last):
    ...
robotstadium.behavior.fsm.UndefinedTransitionError: event T9 is not defined in state E2 of the field_player automaton
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Mapping

CauseValue = float | int | str | bool | None


class UndefinedTransitionError(LookupError):
    """An event fired in a state where the table does not define it: a bug, never a silent no-op."""

    def __init__(self, table: str, state: str, event: str) -> None:
        super().__init__(f"event {event} is not defined in state {state} of the {table} automaton")
        self.table = table
        self.state = state
        self.event = event


@dataclass(frozen=True)
class AutomatonTable:
    """States and events with their meanings, the transition function and the initial state."""

    name: str
    states: Mapping[str, str]  # state id -> meaning, in display order
    events: Mapping[str, str]  # event id -> meaning, in display order
    transitions: Mapping[tuple[str, str], str]  # (state, event) -> next state
    initial: str

    def __post_init__(self) -> None:
        # Read-only views: a table is shared by every robot and must not drift at run time.
        object.__setattr__(self, "states", MappingProxyType(dict(self.states)))
        object.__setattr__(self, "events", MappingProxyType(dict(self.events)))
        object.__setattr__(self, "transitions", MappingProxyType(dict(self.transitions)))
        if self.initial not in self.states:
            raise ValueError(f"{self.name}: initial state {self.initial} is not a state")
        for (state, event), target in self.transitions.items():
            for kind, ident, known in (("state", state, self.states), ("event", event, self.events),
                                       ("state", target, self.states)):
                if ident not in known:
                    raise ValueError(f"{self.name}: transition ({state}, {event}) -> {target} "
                                     f"names unknown {kind} {ident}")

    def next_state(self, state: str, event: str) -> str:
        try:
            return self.transitions[(state, event)]
        except KeyError:
            raise UndefinedTransitionError(self.name, state, event) from None

    def edges(self) -> list[tuple[str, str, str]]:
        """(from, event, to), ordered by state then event as the table lists them."""
        state_rank = {s: i for i, s in enumerate(self.states)}
        event_rank = {e: i for i, e in enumerate(self.events)}
        return sorted(((s, e, t) for (s, e), t in self.transitions.items()),
                      key=lambda edge: (state_rank[edge[0]], event_rank[edge[1]]))

    def reachable(self, start: str | None = None) -> frozenset[str]:
        """The states reachable from `start` (the initial state by default), breadth first."""
        start = self.initial if start is None else start
        seen = {start}
        queue = deque([start])
        while queue:
            state = queue.popleft()
            for s, _, target in self.edges():
                if s == state and target not in seen:
                    seen.add(target)
                    queue.append(target)
        return frozenset(seen)


@dataclass(frozen=True)
class TransitionRecord:
    """One fired event: when, from where, to where, and the percept values that caused it."""

    time_s: float
    from_state: str
    event: str
    to_state: str
    cause: Mapping[str, CauseValue] = field(default_factory=dict)

    def to_json(self) -> dict[str, object]:
        return {"time_s": self.time_s, "from": self.from_state, "event": self.event,
                "to": self.to_state, "cause": dict(self.cause)}


class Automaton:
    """The current state of one table, a log of every transition and a count per event."""

    def __init__(self, table: AutomatonTable, start_time_s: float = 0.0) -> None:
        self.table = table
        self._state = table.initial
        self._entered_at_s = start_time_s
        self._log: list[TransitionRecord] = []
        self._counts = {event: 0 for event in table.events}

    @property
    def state(self) -> str:
        return self._state

    @property
    def entered_at_s(self) -> float:
        """When the current state was last entered (a self-loop re-enters it)."""
        return self._entered_at_s

    @property
    def log(self) -> tuple[TransitionRecord, ...]:
        return tuple(self._log)

    @property
    def counts(self) -> dict[str, int]:
        return dict(self._counts)

    def can_fire(self, event: str) -> bool:
        return (self._state, event) in self.table.transitions

    def fire(self, event: str, time_s: float, cause: Mapping[str, CauseValue] | None = None) -> str:
        """Take the transition for `event` from the current state and return the new state."""
        if event not in self.table.events:
            raise UndefinedTransitionError(self.table.name, self._state, event)
        target = self.table.next_state(self._state, event)
        self._log.append(TransitionRecord(float(time_s), self._state, event, target, dict(cause or {})))
        self._counts[event] += 1
        self._state = target
        self._entered_at_s = float(time_s)
        return target
