"""The ablation's rows, commands and table (no episodes played here: the table is built from summaries)."""

from __future__ import annotations

import pytest

from robotstadium.behavior.departures import DEPARTURES
from robotstadium.behavior.field_player_config import DEFAULT_FIELD_PLAYER, paper_rules
from robotstadium.config.options import effective
from robotstadium.errors import BadInput
from robotstadium.experiments import ablation as ab


def test_one_row_per_switch_between_the_default_and_paper_strict():
    rows = ab.rows()
    assert rows[0].name == "default" and rows[0].sets == () and rows[0].player == "paper"
    assert rows[-1].name == "paper-strict" and rows[-1].player == "paper-strict"
    switched = [d for d in DEPARTURES if d.key is not None]
    assert [r.departure for r in rows[1:-1]] == switched


@pytest.mark.parametrize("row", ab.rows()[1:-1], ids=lambda r: r.name)
def test_each_row_sets_its_switch_alone_through_the_configuration(row):
    played = effective(None, list(row.sets), {}).behavior.field_player
    assert played == paper_rules(DEFAULT_FIELD_PLAYER, (row.departure.key,))
    assert played != DEFAULT_FIELD_PLAYER


def test_the_commands_are_eval_with_the_same_seeds_and_the_disturbance_passed_through():
    row = ab.select("walk-rule")[0]
    args = ab.eval_args(row, 40, 2, 1, "paper", None)
    assert args[:7] == ["eval", "--episodes", "40", "--jobs", "2", "--seed", "1"]
    assert "behavior.field_player.walk.walk_rule=paper" in args and "experiment.disturb=paper" in args
    assert "--player" in ab.eval_args(ab.select("paper-strict")[0], 40, 2, 1, None, None)
    with pytest.raises(BadInput, match="known: default, walk-rule"):
        ab.select("walk-rule,nothing")


def test_the_table_has_every_departure_and_the_readme_section_is_replaced_in_place():
    summary = {"goal_rate": 0.9, "episodes": 10, "outcomes": {"goal": 9}, "time_to_goal_s_median": 41.25}
    names = [r.name for r in ab.rows()]
    text = ab.table({n: summary for n in names}, {n: f"robotstadium eval {n}" for n in names}, None)
    for d in DEPARTURES:
        assert d.name in text
    assert text.count("0.90 (9/10)") == len(names) and "41.2" in text and "no switch" in text
    section = ab.section([text], 10, "robotstadium ablation --episodes 10")
    readme = "# x\n\nintro\n\n## Later\n"
    once = ab.splice(readme, section)
    assert once.startswith(readme.rstrip("\n")) and ab.TITLE in once
    again = ab.splice(once.replace("0.90", "0.80"), section)
    assert again == once and again.count(ab.TITLE) == 1


def test_an_interrupted_row_gives_its_table_from_what_it_stored(tmp_path):
    from robotstadium.experiments.evaluation import ResultStore

    assert ab.stored(tmp_path, 10) is None
    store = ResultStore(tmp_path)
    for e, outcome in enumerate(("goal", "timeout", "goal")):
        store.add(e, {"outcome": outcome, "time_to_goal_s": 10.0 + e if outcome == "goal" else None, "seed": e})
    store.db.close()
    first_two = ab.stored(tmp_path, 2)
    assert first_two["episodes"] == 2 and first_two["goal_rate"] == 0.5
    assert ab.stored(tmp_path, 10)["time_to_goal_s_median"] == 11.0


def test_a_table_of_some_rows_marks_the_others_unmeasured_without_a_command():
    summary = {"goal_rate": 1.0, "episodes": 2, "outcomes": {"goal": 2}, "time_to_goal_s_median": 15.0}
    text = ab.table({"default": summary}, {"default": "robotstadium eval --episodes 2"}, None)
    switched = [d for d in DEPARTURES if d.key is not None]
    assert text.count("not measured | - | - | - |") == len(switched)
    assert "| none: the default, ours everywhere | | | | 1.00 (2/2) | 15.0 |" in text


def test_episodes_that_failed_to_run_are_named_beside_the_goal_rate():
    summary = {"goal_rate": 0.0, "episodes": 40, "outcomes": {"error": 40}, "time_to_goal_s_median": None}
    text = ab.table({"default": summary}, {"default": "robotstadium eval"}, None)
    assert "0.00 (0/40), 40 failed to run" in text
