"""Players by name or by path through the command line: the example runs, bad specs exit 2."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from robotstadium.player_registry import ENTRY_POINT_GROUP, registered_players

REPO = Path(__file__).resolve().parents[2]
EXAMPLE = "examples/ball_chaser.py:make_player"

RAISING_PLAYER = '''
from robotstadium.builtin_players import paper

class Raising:
    def __init__(self, context):
        self.inner = paper(context)

    def step(self, frame):
        if frame.time_s > 0.5:
            raise RuntimeError("my automaton broke")
        return self.inner.step(frame)

def make(context):
    return Raising(context)

def no_step(context):
    return object()

NOT_CALLABLE = 3
'''


def cli(*args: str, cwd: Path = REPO) -> subprocess.CompletedProcess:
    code = "from robotstadium.cli import main; main()"
    return subprocess.run([sys.executable, "-c", code, *args], cwd=cwd, capture_output=True, text=True, timeout=600)


def last_json(stdout: str) -> dict:
    return json.loads(stdout.strip().splitlines()[-1])


@pytest.fixture(scope="module")
def raising(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("players") / "raising_player.py"
    path.write_text(RAISING_PLAYER)
    return path


def test_the_project_registers_its_players_as_entry_points():
    from importlib.metadata import entry_points

    names = {ep.name for ep in entry_points(group=ENTRY_POINT_GROUP)}
    assert {"paper", "goalkeeper", "team"} <= names
    assert {"paper", "goalkeeper", "team"} <= set(registered_players())


def test_the_example_player_plays_through_robotstadium_run(tmp_path):
    out = tmp_path / "run"
    result = cli("run", "--player", EXAMPLE, "--robot", "0,0,0", "--ball", "0.8,0", "--time-limit", "30",
                 "--no-video", "--out", str(out), "--json")
    assert result.returncode == 0, result.stderr
    summary = last_json(result.stdout)
    assert summary["player"] == EXAMPLE
    # its own automaton's events, counted from its debug: it saw the ball and got it to its feet
    assert summary["transition_counts"]["seen"] >= 1 and summary["transition_counts"]["at_feet"] >= 1
    trace = (out / "trace.jsonl").read_text()
    assert '"to": "CHASE"' in trace and '"to": "KICK"' in trace
    assert (out / "summary.json").exists() and (out / "field.png").exists()


@pytest.mark.parametrize("spec, reason", [
    ("nobody", "registered: paper, paper-strict, goalkeeper, team"),
    ("no_such_module_xyz:make", "does not import"),
    ("{raising}:NOT_CALLABLE", "not callable"),
    ("{raising}:missing", "has no 'missing'"),
    ("{raising}:no_step", "no step(frame)"),
])
def test_bad_player_specs_exit_2_with_the_reason(spec, reason, raising, tmp_path):
    result = cli("run", "--player", spec.format(raising=raising), "--out", str(tmp_path), "--no-video")
    assert result.returncode == 2, (result.stdout, result.stderr)
    assert reason in result.stderr and "Traceback" not in result.stderr


def test_a_bad_team_exits_2_naming_its_option(tmp_path):
    result = cli("match", "--team-b", "nobody", "--half-s", "1", "--out", str(tmp_path), "--no-video")
    assert result.returncode == 2 and "--team-b" in result.stderr


def test_a_player_that_raises_ends_its_run_with_error_and_keeps_the_files(raising, tmp_path):
    result = cli("run", "--player", f"{raising}:make", "--seed", "3", "--time-limit", "20", "--no-video",
                 "--out", str(tmp_path), "--json")
    assert result.returncode == 0, result.stderr
    summary = last_json(result.stdout)
    assert summary["outcome"] == "error" and summary["error"] == "RuntimeError: my automaton broke"
    assert summary["sim_time_s"] < 1.0
    written = json.loads((tmp_path / "summary.json").read_text())
    assert written["error"] == summary["error"]
    assert "player_error" in (tmp_path / "trace.jsonl").read_text()


def test_in_a_match_the_other_robots_play_on_when_one_player_raises(raising, tmp_path):
    from robotstadium.experiments.match import MatchConfig, run_match
    from robotstadium.experiments.referee import RefereeConfig

    referee = RefereeConfig(initial_s=0.5, ready_s=1.0, set_s=0.5)
    summary = run_match(MatchConfig(half_s=1.0, seed=1, video=False, out_dir=tmp_path, players_per_team=1,
                                    referee=referee, teams=("team", f"{raising}:make")))
    assert summary["completed"]
    assert summary["players"] == {"team_a": "team", "team_b": f"{raising}:make"}
    assert set(summary["player_errors"]) == {"1"}
    assert summary["player_errors"]["1"]["error"] == "RuntimeError: my automaton broke"


def test_a_player_without_debug_runs_records_and_is_summarised(tmp_path):
    from robotstadium.builtin_players import paper
    from robotstadium.experiments.episode import EpisodeConfig, run_episode
    from robotstadium.player_interface import PlayerContext

    class Quiet:  # only step(): no state, no pose, no events to show
        def __init__(self):
            self._inner = paper(PlayerContext())

        def step(self, frame):
            return self._inner.step(frame)

    summary = run_episode(EpisodeConfig(seed=4, time_limit_s=1.0, video=False, out_dir=tmp_path), player_factory=Quiet)
    assert summary["outcome"] == "timeout" and summary["sim_time_s"] == 1.0
    assert summary["transition_counts"] == {} and summary["get_ups"] is None
    assert summary["localization_error_m_median"] is None
    assert (tmp_path / "field.png").exists() and (tmp_path / "trace.jsonl").exists()
