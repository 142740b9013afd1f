"""The paper's field player: Table I run by the engine, guards deciding, actions moving.

The tick itself is `TableBehavior.step`; this class plugs in the field player's table, guards
(field_player_guards.py), entry bookkeeping and actions (field_player_actions.py), and E2's work:
triangulation by an injected function.
"""

from __future__ import annotations

from robotstadium.behavior.field_player_actions import ACTIONS, enter
from robotstadium.behavior.field_player_config import DEFAULT_FIELD_PLAYER, FieldPlayerConfig
from robotstadium.behavior.field_player_guards import GUARDS, fallen
from robotstadium.behavior.field_player_table import FIELD_PLAYER_TABLE
from robotstadium.behavior.inputs import BehaviorInputs, Triangulator, localization_triangulator
from robotstadium.behavior.situation import BehaviorMemory, Situation
from robotstadium.behavior.table_behavior import Fired, TableBehavior
from robotstadium.field import DEFAULT_FIELD, FieldConfig
from robotstadium.representations import MotionRequest


class FieldPlayerBehavior(TableBehavior):
    """`step(inputs) -> (MotionRequest, fired_events)`, one call per control tick."""

    act_first = frozenset({"T1", "T4", "T12"})

    def __init__(self, config: FieldPlayerConfig = DEFAULT_FIELD_PLAYER, field: FieldConfig = DEFAULT_FIELD,
                 triangulator: Triangulator | None = None, start_time_s: float = 0.0) -> None:
        super().__init__(FIELD_PLAYER_TABLE, config, config.max_events_per_tick, BehaviorMemory(), start_time_s)
        self.config = config
        self.field = field
        # The localisation module's triangulation unless another one (a test oracle) is injected.
        self.triangulator = triangulator if triangulator is not None else localization_triangulator(field)

    @property
    def replans(self) -> int:
        return self.memory.replans

    def decide(self, s: Situation) -> Fired | None:
        c, m = self.config, self.memory
        return fallen(s, m, c, self.field) or GUARDS[s.state](s, m, c, self.field)

    def enter(self, state: str, event: str | None, s: Situation) -> None:
        enter(state, event, s, self.memory, self.config, self.field)

    def act(self, s: Situation, inputs: BehaviorInputs) -> MotionRequest:
        if s.state == "E2":
            self._localize(inputs)
        return ACTIONS[s.state](s, self.memory, self.config, self.field)

    def _localize(self, inputs: BehaviorInputs) -> None:
        """E2's work: triangulate from the remembered posts, else take the world model's pose."""
        m = self.memory
        if m.located is not None:
            return
        pose, source = None, "none"
        if {"left", "right"} <= set(m.posts):
            posts = (m.posts["left"], m.posts["right"])
            pose, source = self.triangulator(posts, inputs.attack_colour, inputs.motion.odometry), "triangulation"
        if (pose is None or not pose.valid) and inputs.pose.valid and self.config.pose_source == "filter":
            pose, source = inputs.pose, "world_model"
        if pose is not None and pose.valid:
            m.located, m.located_source, m.located_odometry = pose, source, inputs.motion.odometry
