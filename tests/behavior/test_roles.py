"""Every registered role: its table, guards and actions agree, and it plays a short scenario."""

from __future__ import annotations

import pytest

from robotstadium.commands.fsm_commands import TABLES
from robotstadium.behavior.roles import ROLES, state_colours
from robotstadium.field import DEFAULT_FIELD
from robotstadium.representations import RobotPose

from .toy_world import ToyWorld, run


@pytest.mark.parametrize("name", sorted(ROLES))
def test_every_state_has_its_guard_and_action(name):
    spec = ROLES[name]
    assert set(spec.guards) == set(spec.table.states)
    assert set(spec.actions) == set(spec.table.states)
    assert spec.stood_up_event in spec.table.events
    assert set(spec.state_colours) == set(spec.table.states)


@pytest.mark.parametrize("name", sorted(ROLES))
def test_a_short_scenario_fires_only_events_the_states_define(name):
    spec = ROLES[name]
    behavior = spec.build(spec.default_config, DEFAULT_FIELD, None, 0.0)
    fired: list[tuple[str, str]] = []
    decide = behavior.decide

    def spy(situation):
        decision = decide(situation)
        if decision is not None:
            fired.append((situation.state, decision[0]))
        return decision

    behavior.decide = spy
    # near its own (blue) goal, the ball in front: the field player goes for it, the keeper guards
    world = ToyWorld(RobotPose(-2.4, 0.2, 0.0), (-1.6, 0.3))
    run(world, behavior, lambda w, b: False, max_time_s=15.0)
    world.knock_down("fallen_back")
    run(world, behavior, lambda w, b: b.counts[spec.stood_up_event] > 0, max_time_s=world.time_s + 15.0)
    assert len(fired) >= 3, fired
    undefined = [pair for pair in fired if pair not in spec.table.transitions]
    assert not undefined, undefined
    assert behavior.counts[spec.stood_up_event] == 1
    assert list(spec.event_counts(behavior.counts)) == list(spec.table.events)


def test_the_commands_and_the_recorder_read_the_registry():
    assert TABLES == {name: spec.table for name, spec in ROLES.items()}
    colours = state_colours()
    assert all(state in colours for spec in ROLES.values() for state in spec.table.states)


@pytest.mark.parametrize("name", sorted(ROLES))
def test_the_player_runs_the_role_it_is_given(name):
    from robotstadium.player import Player, PlayerConfig

    player = Player(PlayerConfig(role=name))
    assert player.behavior.fsm.table is ROLES[name].table
    assert player.debug.role == name
