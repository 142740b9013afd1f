"""The player interface: what the stadium asks of a robot's software, and how one is built.

A player is anything with `step(frame: SensorFrame) -> ActuatorCommand`, called once per control
tick with what the robot senses; it may also offer `debug` (a PlayerDebug-like object with
`state`, `motion`, `pose`, `percepts`, `last_image`, `transitions`, `transition_counts`), which
recordings and summaries read when it is there. A factory is any callable that takes one
`PlayerContext` and returns a player; the stadium finds factories by name (player_registry.py).

    def my_factory(context: PlayerContext) -> MyPlayer: ...
    robotstadium run --player my_package.my_module:my_factory
"""

from __future__ import annotations

from dataclasses import dataclass
from dataclasses import field as dc_field
from typing import Callable, Protocol, runtime_checkable

from robotstadium.field import DEFAULT_FIELD, FieldConfig, GoalColour
from robotstadium.player_settings import DEFAULT_PLAYER_SETTINGS, PlayerSettings
from robotstadium.representations import ActuatorCommand, SensorFrame


@runtime_checkable
class SoccerPlayer(Protocol):
    """One robot's software: sensor frame in, actuator command out, nothing else."""

    def step(self, frame: SensorFrame) -> ActuatorCommand: ...


@dataclass(frozen=True)
class PlayerContext:
    """What a robot's software knows when it is switched on (set-up knowledge, never ground truth)."""

    robot_index: int = 0  # among the robots on the field, 0-based
    team_index: int = 0  # 0 attacks the yellow goal (+x) in the first half, 1 the blue one
    role: str = "field_player"  # a role of behavior/roles.py
    attack: GoalColour = "yellow"  # the goal it attacks now
    field: FieldConfig = dc_field(default_factory=lambda: DEFAULT_FIELD)
    #: the player's section of the configuration tree (perception, localization, behavior, motion)
    settings: PlayerSettings = dc_field(default_factory=lambda: DEFAULT_PLAYER_SETTINGS)
    #: in a refereed match: the GameController's team number, the 1-based player number, the team
    #: size and where the robot is put before READY; outside a match these keep their defaults
    team_number: int = 0
    player_number: int = 1
    players_per_team: int = 1
    start_pose: tuple[float, float, float] | None = None


PlayerFactory = Callable[[PlayerContext], SoccerPlayer]

__all__ = ["SoccerPlayer", "PlayerContext", "PlayerFactory"]
