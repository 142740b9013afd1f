"""The tables are exactly the paper's Table I (SPEC section 6) and the goalkeeper's design."""

from __future__ import annotations

import pytest

from robotstadium.behavior.field_player_table import FIELD_PLAYER_TABLE
from robotstadium.behavior.fsm import AutomatonTable
from robotstadium.behavior.goalkeeper_table import GOALKEEPER_TABLE

# Written out by hand from SPEC section 6, independently of the table module.
PAPER_TRANSITIONS = {
    ("E1", "T1"): "E1", ("E1", "T2"): "E2",
    ("E2", "T3"): "E3",
    ("E3", "T4"): "E3", ("E3", "T5"): "E4",
    ("E4", "T6"): "E5", ("E4", "T7"): "E6",
    ("E5", "T8"): "E3", ("E5", "T9"): "E6",
    ("E6", "T10"): "E7", ("E6", "T8"): "E3",
    ("E7", "T11"): "E1",
    ("E8", "T13"): "E1",
    ("E1", "T12"): "E8", ("E2", "T12"): "E8", ("E3", "T12"): "E8", ("E4", "T12"): "E8",
    ("E5", "T12"): "E8", ("E6", "T12"): "E8", ("E7", "T12"): "E8", ("E8", "T12"): "E8",
}
PAPER_STATES = [f"E{i}" for i in range(1, 9)]
PAPER_EVENTS = [f"T{i}" for i in range(1, 14)]

KEEPER_TRANSITIONS = {
    ("G1", "K1"): "G1", ("G1", "K2"): "G2",
    ("G2", "K3"): "G1", ("G2", "K4"): "G3", ("G2", "K6"): "G4",
    ("G3", "K5"): "G2",
    ("G4", "K3"): "G1", ("G4", "K4"): "G3", ("G4", "K7"): "G2",
    ("G5", "K9"): "G1",
    ("G1", "K8"): "G5", ("G2", "K8"): "G5", ("G3", "K8"): "G5", ("G4", "K8"): "G5",
    ("G5", "K8"): "G5",
}


def test_field_player_table_is_the_papers():
    assert list(FIELD_PLAYER_TABLE.states) == PAPER_STATES
    assert list(FIELD_PLAYER_TABLE.events) == PAPER_EVENTS
    assert dict(FIELD_PLAYER_TABLE.transitions) == PAPER_TRANSITIONS
    assert FIELD_PLAYER_TABLE.initial == "E1"
    assert len(FIELD_PLAYER_TABLE.transitions) == 21


def test_every_pair_outside_the_paper_is_rejected():
    for state in PAPER_STATES:
        for event in PAPER_EVENTS:
            if (state, event) in PAPER_TRANSITIONS:
                assert FIELD_PLAYER_TABLE.next_state(state, event) == PAPER_TRANSITIONS[(state, event)]
            else:
                with pytest.raises(LookupError):
                    FIELD_PLAYER_TABLE.next_state(state, event)


def test_t8_leaves_both_e5_and_e6_and_t12_every_state():
    assert FIELD_PLAYER_TABLE.next_state("E5", "T8") == "E3"
    assert FIELD_PLAYER_TABLE.next_state("E6", "T8") == "E3"
    assert {s for (s, e) in FIELD_PLAYER_TABLE.transitions if e == "T12"} == set(PAPER_STATES)


def test_every_meaning_is_written():
    for table in (FIELD_PLAYER_TABLE, GOALKEEPER_TABLE):
        for meaning in list(table.states.values()) + list(table.events.values()):
            assert len(meaning) >= 8


@pytest.mark.parametrize("table", [FIELD_PLAYER_TABLE, GOALKEEPER_TABLE], ids=lambda t: t.name)
def test_every_state_reachable_and_every_event_used(table: AutomatonTable):
    assert table.reachable() == frozenset(table.states)
    assert {e for (_, e) in table.transitions} == set(table.events)
    # And from every state the initial state can be reached again (no dead end).
    for state in table.states:
        assert table.initial in table.reachable(state)


def test_goalkeeper_table_is_its_design():
    assert dict(GOALKEEPER_TABLE.transitions) == KEEPER_TRANSITIONS
    assert GOALKEEPER_TABLE.initial == "G1"
    assert list(GOALKEEPER_TABLE.states) == ["G1", "G2", "G3", "G4", "G5"]


def test_table_is_read_only_and_checked():
    with pytest.raises(TypeError):
        FIELD_PLAYER_TABLE.transitions[("E1", "T9")] = "E6"  # type: ignore[index]
    with pytest.raises(ValueError, match="unknown state X"):
        AutomatonTable("bad", {"A": "a state"}, {"e": "an event"}, {("A", "e"): "X"}, "A")
    with pytest.raises(ValueError, match="initial state"):
        AutomatonTable("bad", {"A": "a state"}, {"e": "an event"}, {}, "B")
