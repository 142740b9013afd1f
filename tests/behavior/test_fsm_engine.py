"""The engine: deterministic, logs every transition with its cause, rejects undefined events."""

from __future__ import annotations

import pytest

from robotstadium.behavior.field_player_table import FIELD_PLAYER_TABLE
from robotstadium.behavior.fsm import Automaton, UndefinedTransitionError


def test_a_full_cycle_of_the_paper():
    fsm = Automaton(FIELD_PLAYER_TABLE)
    assert fsm.state == "E1"
    path = ["T1", "T2", "T3", "T4", "T5", "T6", "T9", "T10", "T11"]
    states = [fsm.fire(event, time_s=i * 0.5, cause={"i": i}) for i, event in enumerate(path)]
    assert states == ["E1", "E2", "E3", "E3", "E4", "E5", "E6", "E7", "E1"]
    assert fsm.counts["T1"] == 1 and fsm.counts["T12"] == 0 and sum(fsm.counts.values()) == 9
    record = fsm.log[5]
    assert (record.time_s, record.from_state, record.event, record.to_state) == (2.5, "E4", "T6", "E5")
    assert record.cause == {"i": 5}
    assert record.to_json() == {"time_s": 2.5, "from": "E4", "event": "T6", "to": "E5", "cause": {"i": 5}}
    assert fsm.entered_at_s == 4.0


def test_undefined_event_raises_naming_state_and_event():
    fsm = Automaton(FIELD_PLAYER_TABLE)
    with pytest.raises(UndefinedTransitionError) as info:
        fsm.fire("T9", time_s=1.0)
    assert info.value.state == "E1" and info.value.event == "T9"
    assert "T9" in str(info.value) and "E1" in str(info.value)
    # Nothing changed: no silent half-transition.
    assert fsm.state == "E1" and fsm.log == () and fsm.counts["T9"] == 0


def test_unknown_event_name_raises_too():
    fsm = Automaton(FIELD_PLAYER_TABLE)
    with pytest.raises(UndefinedTransitionError, match="T99"):
        fsm.fire("T99", time_s=0.0)


def test_fall_from_every_state_then_stand_up():
    for start_path in ([], ["T2"], ["T2", "T3"], ["T2", "T3", "T5"], ["T2", "T3", "T5", "T6"],
                       ["T2", "T3", "T5", "T7"], ["T2", "T3", "T5", "T7", "T10"]):
        fsm = Automaton(FIELD_PLAYER_TABLE)
        for event in start_path:
            fsm.fire(event, 0.0)
        assert fsm.fire("T12", 1.0, {"fallen": "fallen_front"}) == "E8"
        assert fsm.fire("T12", 2.0) == "E8"  # fell again while getting up
        assert fsm.fire("T13", 3.0) == "E1"
        assert fsm.log[-3].cause == {"fallen": "fallen_front"}


def test_self_loop_re_enters_the_state():
    fsm = Automaton(FIELD_PLAYER_TABLE, start_time_s=0.0)
    fsm.fire("T1", 3.0)
    assert fsm.state == "E1" and fsm.entered_at_s == 3.0
    assert fsm.can_fire("T2") and not fsm.can_fire("T3")


def test_the_engine_docstring_example_runs():
    import doctest

    import robotstadium.behavior.fsm as fsm_module

    result = doctest.testmod(fsm_module)
    assert result.attempted == 5 and result.failed == 0
