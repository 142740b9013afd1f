"""The paper's field player: Table I run by the engine, guards deciding, actions moving.

One tick: `observe` turns the inputs into a situation; T12 (fallen) is checked above every state,
as the paper wants a fall to interrupt any task; then the current state's guard may fire an event,
and a state entered this way may decide at once (E2, E4 take no time), up to a bound; finally the
current state's action gives the MotionRequest.
"""

from __future__ import annotations

from robotstadium.behavior.field_player_actions import ACTIONS, enter
from robotstadium.behavior.field_player_config import DEFAULT_FIELD_PLAYER, FieldPlayerConfig
from robotstadium.behavior.field_player_guards import GUARDS, fallen
from robotstadium.behavior.field_player_table import FIELD_PLAYER_TABLE
from robotstadium.behavior.fsm import Automaton, TransitionRecord
from robotstadium.behavior.inputs import BehaviorInputs, Triangulator
from robotstadium.behavior.localize import localization_triangulator
from robotstadium.behavior.situation import FieldPlayerMemory, Situation, observe
from robotstadium.field import DEFAULT_FIELD, FieldConfig
from robotstadium.representations import MotionRequest

#: events after which the robot must act before it decides again (a self-loop, or a fall)
_ACT_FIRST = frozenset({"T1", "T4", "T12"})


class FieldPlayerBehavior:
    """`step(inputs) -> (MotionRequest, fired_events)`, one call per control tick."""

    def __init__(self, config: FieldPlayerConfig = DEFAULT_FIELD_PLAYER, field: FieldConfig = DEFAULT_FIELD,
                 triangulator: Triangulator | None = None, start_time_s: float = 0.0) -> None:
        self.config = config
        self.field = field
        # The localisation module's triangulation unless another one (a test oracle) is injected.
        self.triangulator = triangulator if triangulator is not None else localization_triangulator(field)
        self.fsm = Automaton(FIELD_PLAYER_TABLE, start_time_s)
        self.memory = FieldPlayerMemory()
        self._started = False
        self.last_situation: Situation | None = None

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

    @property
    def replans(self) -> int:
        return self.memory.replans

    # --- the tick ----------------------------------------------------------------------------
    def _situation(self, inputs: BehaviorInputs) -> Situation:
        return observe(inputs, self.memory, self.fsm.state, self.fsm.entered_at_s, self.config)

    def _localize(self, inputs: BehaviorInputs) -> None:
        """E2's work: triangulate from the remembered posts, else take the world model's pose."""
        m = self.memory
        if m.located is not None:
            return
        pose, source = None, "none"
        if {"left", "right"} <= set(m.posts):
            posts = (m.posts["left"], m.posts["right"])
            pose, source = self.triangulator(posts, inputs.attack_colour, inputs.motion.odometry), "triangulation"
        if (pose is None or not pose.valid) and inputs.pose.valid:
            pose, source = inputs.pose, "world_model"
        if pose is not None and pose.valid:
            m.located, m.located_source, m.located_odometry = pose, source, inputs.motion.odometry

    def step(self, inputs: BehaviorInputs) -> tuple[MotionRequest, tuple[str, ...]]:
        c = self.config
        s = self._situation(inputs)
        if not self._started:
            self._started = True
            enter(self.fsm.state, None, s, self.memory, c, self.field)
            s = self._situation(inputs)
        fired: list[str] = []
        for _ in range(c.max_events_per_tick):
            decision = fallen(s, self.memory, c, self.field) or GUARDS[s.state](s, self.memory, c, self.field)
            if decision is None:
                break
            event, cause = decision
            self.fsm.fire(event, inputs.time_s, cause)
            fired.append(event)
            s = self._situation(inputs)
            enter(self.fsm.state, event, s, self.memory, c, self.field)
            s = self._situation(inputs)
            if event in _ACT_FIRST:
                break
        if s.state == "E2":
            self._localize(inputs)
        self.last_situation = s
        return ACTIONS[s.state](s, self.memory, c, self.field), tuple(fired)
