"""The tick shared by every role: observe, decide through the role's table, act.

A fall is checked above every state, as the paper wants it to interrupt any task; then the current
state's guard may fire an event, and a state entered this way may decide at once (the field
player's E2 and E4 take no time), up to a bound; finally the current state's action gives the
MotionRequest. Roles supply the table, the guards, the entry bookkeeping and the actions.
"""

from __future__ import annotations

from dataclasses import replace

from robotstadium.behavior.fsm import Automaton, AutomatonTable, CauseValue, TransitionRecord
from robotstadium.behavior.inputs import BehaviorInputs
from robotstadium.behavior.situation import BehaviorMemory, Situation, observe
from robotstadium.behavior.field_player_config import FieldPlayerConfig
from robotstadium.representations import MotionRequest

Fired = tuple[str, dict[str, CauseValue]]


class TableBehavior:
    """`step(inputs) -> (MotionRequest, fired_events)`, one call per control tick."""

    #: events after which the robot must act before it decides again (self-loops, falls)
    act_first: frozenset[str] = frozenset()

    def __init__(self, table: AutomatonTable, common: FieldPlayerConfig, max_events_per_tick: int,
                 memory: BehaviorMemory, start_time_s: float = 0.0) -> None:
        self.fsm = Automaton(table, start_time_s)
        self.memory = memory
        self._common = common
        self._max_events = max_events_per_tick
        self._started = False
        self.last_situation: Situation | None = None

    # --- what a role provides -------------------------------------------------------------------
    def decide(self, s: Situation) -> Fired | None:
        raise NotImplementedError

    def enter(self, state: str, event: str | None, s: Situation) -> None:
        raise NotImplementedError

    def act(self, s: Situation, inputs: BehaviorInputs) -> MotionRequest:
        raise NotImplementedError

    def on_start(self, inputs: BehaviorInputs) -> None:
        """Called once, before the first situation is built."""

    # --- read-outs for logs, overlays and tests ---------------------------------------------
    @property
    def state(self) -> str:
        return self.fsm.state

    @property
    def log(self) -> tuple[TransitionRecord, ...]:
        return self.fsm.log

    @property
    def counts(self) -> dict[str, int]:
        return self.fsm.counts

    # --- the tick ----------------------------------------------------------------------------
    def _situation(self, inputs: BehaviorInputs) -> Situation:
        return observe(inputs, self.memory, self.fsm.state, self.fsm.entered_at_s, self._common)

    def step(self, inputs: BehaviorInputs) -> tuple[MotionRequest, tuple[str, ...]]:
        if not self._started:
            self._started = True
            self.on_start(inputs)
            self.enter(self.fsm.state, None, self._situation(inputs))
        s = self._situation(inputs)
        fired: list[str] = []
        for _ in range(self._max_events):
            decision = self.decide(s)
            if decision is None:
                break
            event, cause = decision
            self.fsm.fire(event, inputs.time_s, cause)
            fired.append(event)
            self.enter(self.fsm.state, event, self._situation(inputs))
            s = self._situation(inputs)
            if event in self.act_first:
                break
        self.last_situation = s
        return self._distinct(self.act(s, inputs)), tuple(fired)

    def _distinct(self, request: MotionRequest) -> MotionRequest:
        """A different kind of motion under the id just used is a new request: the motion would
        take the same id for "go on with what you do" and ignore, say, a stand after a walk."""
        m = self.memory
        if request.request_id == m.sent_request_id and request.kind != m.sent_kind:
            m.new_request()
            request = replace(request, request_id=m.request_id)
        m.sent_request_id, m.sent_kind = request.request_id, request.kind
        return request
