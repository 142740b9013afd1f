"""The states' meanings, as the table and the diagram show them, say what the code does."""

from __future__ import annotations

from robotstadium.behavior.diagram import to_mermaid
from robotstadium.behavior.field_player_table import FIELD_PLAYER_TABLE
from robotstadium.behavior.goalkeeper_table import GOALKEEPER_TABLE


def test_get_up_labels_say_what_the_motion_does():
    from robotstadium.motion.get_up import GetUpConfig

    get_up = GetUpConfig()
    # the motion rises from the front and rolls a robot lying on its back first (not the paper's way)
    assert get_up.roll_over_when_back and not get_up.roll_over_when_front
    for table, state in ((FIELD_PLAYER_TABLE, "E8"), (GOALKEEPER_TABLE, "G5")):
        meaning = table.states[state]
        assert "from the front" in meaning and "lying on the back" in meaning
        assert f"{state} : {state} {meaning}" in to_mermaid(table)
