"""`robotstadium tournament`: sides swapped, results in SQLite, the table and its interval."""

from __future__ import annotations

import json
import sqlite3

import typer
from typer.testing import CliRunner

from robotstadium.experiments import tournament_commands
from robotstadium.experiments.referee import RefereeConfig
from robotstadium.experiments.tournament import TournamentConfig, pairing, run_tournament, table


def test_sides_swap_every_other_match():
    cfg = TournamentConfig(team_a="team", team_b="paper")
    assert [pairing(cfg, k) for k in range(3)] == [("team", "paper"), ("paper", "team"), ("team", "paper")]


def test_the_table_counts_from_each_teams_side_with_a_t_interval():
    results = [dict(match=0, cyan="team", magenta="paper", cyan_goals=2, magenta_goals=0),
               dict(match=1, cyan="paper", magenta="team", cyan_goals=1, magenta_goals=1),
               dict(match=2, cyan="team", magenta="paper", cyan_goals=0, magenta_goals=1)]
    t = table(results, "team", "paper")
    a, b = t["table"]["a"], t["table"]["b"]
    assert (a["wins"], a["draws"], a["losses"], a["goals_for"], a["goals_against"]) == (1, 1, 1, 3, 2)
    assert (b["wins"], b["draws"], b["losses"]) == (1, 1, 1)
    assert t["goal_difference_a_minus_b_mean"] == round((2 + 0 - 1) / 3, 3)
    low, high = t["goal_difference_a_minus_b_ci95"]
    assert low < t["goal_difference_a_minus_b_mean"] < high and high - low > 2.0  # three matches say little


def _app() -> typer.Typer:
    app = typer.Typer()
    tournament_commands.register(app)
    app.command("noop", hidden=True)(lambda: None)
    return app


def test_two_short_matches_are_stored_and_tabled(tmp_path):
    short = RefereeConfig(initial_s=0.5, ready_s=1.0, set_s=0.5)
    out = run_tournament(TournamentConfig(matches=2, half_s=1.0, out_dir=tmp_path, players_per_team=2, referee=short,
                                          camera_fps=5.0))
    assert out["matches"] == 2 and [r["cyan"] for r in out["results"]] == ["team", "paper-team"]
    rows = sqlite3.connect(tmp_path / "tournament.sqlite").execute("SELECT match, seed, cyan FROM matches").fetchall()
    assert rows == [(0, 0, "team"), (1, 1, "paper-team")]
    assert out["table"]["a"]["played"] == out["table"]["b"]["played"] == 2
    assert json.loads((tmp_path / "match_001" / "summary.json").read_text())["teams"] == ["paper-team", "team"]
    assert json.loads((tmp_path / "tournament.json").read_text())["matches"] == 2


def test_bad_options_exit_2_naming_them(tmp_path):
    for args, name in ((["--team-a", "robots"], "--team-a"), (["--matches", "0"], "--matches"), (["--jobs", "99"], "--jobs")):
        result = CliRunner().invoke(_app(), ["tournament", "--out", str(tmp_path), *args])
        assert result.exit_code == 2 and name in result.stderr, args
