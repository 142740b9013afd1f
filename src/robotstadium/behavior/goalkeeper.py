"""The goalkeeper (issue 6 item 6): its table (goalkeeper_table.py) run by the shared tick.

It stays in its goal area, stands on the line between the ball and its goal centre, side-steps
to block a shot (a fast ball whose path crosses the goal mouth, from the ball filter's velocity)
and clears a ball that lies in its area with a kick towards the opponents' goal.
"""

from __future__ import annotations

import math

from robotstadium.behavior import goalkeeper_rules
from robotstadium.behavior.goalkeeper_config import DEFAULT_GOALKEEPER, GoalkeeperConfig, guard_spot, own_colour
from robotstadium.behavior.goalkeeper_table import GOALKEEPER_TABLE
from robotstadium.behavior.inputs import BehaviorInputs
from robotstadium.behavior.situation import BehaviorMemory, Situation
from robotstadium.behavior.table_behavior import Fired, TableBehavior
from robotstadium.field import DEFAULT_FIELD, FieldConfig
from robotstadium.representations import MotionRequest, RobotPose


class GoalkeeperBehavior(TableBehavior):
    """`step(inputs) -> (MotionRequest, fired_events)`, one call per control tick."""

    act_first = frozenset({"K1", "K8"})

    def __init__(self, config: GoalkeeperConfig = DEFAULT_GOALKEEPER, field: FieldConfig = DEFAULT_FIELD,
                 start_time_s: float = 0.0) -> None:
        super().__init__(GOALKEEPER_TABLE, config.common, config.common.max_events_per_tick, BehaviorMemory(),
                         start_time_s)
        self.config = config
        self.field = field

    def on_start(self, inputs: BehaviorInputs) -> None:
        if self.config.assume_start_on_guard_spot and not inputs.pose.valid:
            # The game places the keeper in its goal: until the world model has a pose, that is it.
            own = own_colour(inputs.attack_colour)
            x, y = guard_spot(None, self.field, own, self.config)
            facing = 0.0 if own == "blue" else math.pi
            self.memory.located = RobotPose(x, y, facing, 0.3, 0.2, True)
            self.memory.located_odometry = inputs.motion.odometry
            self.memory.located_source = "assumed_start"

    def decide(self, s: Situation) -> Fired | None:
        return goalkeeper_rules.decide(s, self.memory, self.config, self.field)

    def enter(self, state: str, event: str | None, s: Situation) -> None:
        goalkeeper_rules.enter(state, event, s, self.memory, self.config)

    def act(self, s: Situation, inputs: BehaviorInputs) -> MotionRequest:
        return goalkeeper_rules.act(s, self.memory, self.config, self.field)
