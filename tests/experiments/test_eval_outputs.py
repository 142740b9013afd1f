"""eval's folder: a second eval never mixes with the first; --resume goes on only with the same
experiment, and reports the wall time of all its parts."""

from __future__ import annotations

import json

from typer.testing import CliRunner

from robotstadium import cli

cli._register()
EVAL = ["eval", "--episodes", "2", "--jobs", "1", "--time-limit", "1", "--json"]


def _run(*args: str):
    return CliRunner().invoke(cli.app, [*EVAL, *args])


def test_eval_refuses_mixing_and_resumes_only_the_same_experiment(tmp_path):
    out = str(tmp_path / "e")
    first = _run("--out", out, "--episodes", "1")
    assert first.exit_code == 0, first.output
    wall_first = json.loads(first.stdout.strip().splitlines()[-1])["wall_time_s"]
    again = _run("--out", out, "--episodes", "1")
    assert again.exit_code == 2 and "already holds results" in again.stderr and "--overwrite" in again.stderr
    other = _run("--out", out, "--episodes", "1", "--resume", "--seed", "3")
    assert other.exit_code == 2 and "seed: stored 0, now 3" in other.stderr
    longer = _run("--out", out, "--resume", "--time-limit", "2", "--episodes", "1")
    assert longer.exit_code == 2 and "time_limit_s: stored 1.0, now 2.0" in longer.stderr
    resumed = _run("--out", out, "--episodes", "1", "--resume")
    assert resumed.exit_code == 0, resumed.output
    result = json.loads(resumed.stdout.strip().splitlines()[-1])
    assert result["parts"] == 2 and result["episodes"] == 1 and result["wall_time_s"] >= wall_first
    (tmp_path / "e" / "episodes.sqlite").write_bytes(b"this is not a database" * 100)
    broken = _run("--out", out, "--episodes", "1", "--resume")
    assert broken.exit_code == 2 and "is not an SQLite database" in broken.stderr
    cleared = _run("--out", out, "--episodes", "1", "--overwrite")
    assert cleared.exit_code == 0 and json.loads(cleared.stdout.strip().splitlines()[-1])["parts"] == 1


def test_eval_seeds_are_checked_at_the_command_line(tmp_path):
    for seed in ("-1", str(2**62)):
        bad = _run("--out", str(tmp_path / "s"), "--seed", seed)
        assert bad.exit_code == 2 and f"--seed must be an integer in 0..92230953439943, got {seed}" in bad.stderr
        assert not (tmp_path / "s").exists()
