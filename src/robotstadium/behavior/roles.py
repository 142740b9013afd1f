"""The role registry: every automaton a robot can run, by name.

A role is its table (the automaton as data), the behaviour class that runs it, the default
configuration of its thresholds, and the guard and action of each state. The player, the team
player, `robotstadium fsm --role`, the summaries (which events to count) and the recorder's state
colours all read this registry, so a new role is added here once.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable, Mapping

from robotstadium.behavior.field_player import FieldPlayerBehavior
from robotstadium.behavior.field_player_actions import ACTIONS as FIELD_PLAYER_ACTIONS
from robotstadium.behavior.field_player_config import DEFAULT_FIELD_PLAYER
from robotstadium.behavior.field_player_guards import GUARDS as FIELD_PLAYER_GUARDS
from robotstadium.behavior.field_player_table import FIELD_PLAYER_TABLE
from robotstadium.behavior.fsm import AutomatonTable
from robotstadium.behavior.goalkeeper import ACTIONS as GOALKEEPER_ACTIONS
from robotstadium.behavior.goalkeeper import GUARDS as GOALKEEPER_GUARDS
from robotstadium.behavior.goalkeeper import GoalkeeperBehavior
from robotstadium.behavior.goalkeeper_config import DEFAULT_GOALKEEPER
from robotstadium.behavior.goalkeeper_table import GOALKEEPER_TABLE
from robotstadium.behavior.inputs import Triangulator
from robotstadium.behavior.table_behavior import TableBehavior
from robotstadium.field import FieldConfig

#: the colours of a role's states in plots, in the order its table lists them
STATE_PALETTE = ("tab:blue", "tab:cyan", "tab:olive", "tab:purple", "tab:green", "tab:orange", "tab:red", "black",
                 "tab:brown", "tab:pink", "tab:gray")


@dataclass(frozen=True)
class RoleSpec:
    name: str
    table: AutomatonTable
    behaviour_class: type[TableBehavior]
    default_config: Any  # a frozen dataclass: the role's thresholds
    guards: Mapping[str, Callable]  # state -> the guard that decides when to leave it
    actions: Mapping[str, Callable]  # state -> the action that gives its MotionRequest
    #: the event that says the robot stood up again (counted as a get-up in the summaries)
    stood_up_event: str
    #: builds the behaviour: (config, field, triangulator or None, start_time_s) -> TableBehavior
    build: Callable[[Any, FieldConfig, Triangulator | None, float], TableBehavior]

    @property
    def state_colours(self) -> dict[str, str]:
        return {state: STATE_PALETTE[k % len(STATE_PALETTE)] for k, state in enumerate(self.table.states)}

    def event_counts(self, counts: Mapping[str, int]) -> dict[str, int]:
        """One count per event of the table, in the table's order (0 for events never fired)."""
        return {event: int(counts.get(event, 0)) for event in self.table.events}


ROLES: dict[str, RoleSpec] = {
    "field_player": RoleSpec(
        "field_player", FIELD_PLAYER_TABLE, FieldPlayerBehavior, DEFAULT_FIELD_PLAYER,
        FIELD_PLAYER_GUARDS, FIELD_PLAYER_ACTIONS, "T13",
        lambda config, field, triangulator, t: FieldPlayerBehavior(config, field=field, triangulator=triangulator,
                                                                   start_time_s=t)),
    "goalkeeper": RoleSpec(
        "goalkeeper", GOALKEEPER_TABLE, GoalkeeperBehavior, DEFAULT_GOALKEEPER,
        GOALKEEPER_GUARDS, GOALKEEPER_ACTIONS, "K9",
        lambda config, field, triangulator, t: GoalkeeperBehavior(config, field=field, start_time_s=t)),
}


def role(name: str) -> RoleSpec:
    """The registered role; an unknown name raises KeyError listing the known ones."""
    try:
        return ROLES[name]
    except KeyError:
        raise KeyError(f"unknown role {name!r} (known: {', '.join(ROLES)})") from None


def state_colours() -> dict[str, str]:
    """Every registered role's state -> plot colour (state names are distinct across roles)."""
    colours: dict[str, str] = {}
    for spec in ROLES.values():
        colours.update(spec.state_colours)
    return colours


__all__ = ["ROLES", "RoleSpec", "role", "state_colours", "STATE_PALETTE"]
