"""`robotstadium env-bench`: the figures as one JSON line, bad input exits with code 2."""

import json

import pytest
from typer.testing import CliRunner

from robotstadium import cli


@pytest.fixture(scope="module")
def runner():
    cli._register()
    return CliRunner()


def test_speed_and_one_fsm_episode_as_json(runner):
    res = runner.invoke(cli.app, ["env-bench", "--sections", "speed,joints,fsm", "--steps", "20", "--episodes", "1",
                                  "--seed", "3", "--jobs", "1", "--json"])
    assert res.exit_code == 0, res.output
    figures = json.loads(res.stdout.strip().splitlines()[-1])
    assert figures["nao_soccer_steps_per_s"] > 0 and figures["nao_soccer_sim_rtf"] > 0
    assert figures["joints_steps_per_s"] > 0 and figures["joints_steps_per_s_cpu"] > 0
    assert figures["fsm_policy_episodes"] == 1 and figures["fsm_policy_goal_rate"] in (0.0, 1.0)
    assert "vector_speedup_2" not in figures  # only the sections asked for


def test_the_cpu_time_of_other_processes_is_read_from_proc():
    import os
    import time

    from robotstadium.envs.bench_vector import processes_cpu_s

    start = time.process_time()
    while time.process_time() - start < 0.3:  # burn 0.3 s of CPU
        pass
    mine = processes_cpu_s([os.getpid()])
    assert mine is not None and mine >= 0.25  # the clock ticks of this process, seen as another's
    assert processes_cpu_s([2**22 + 12345]) is None  # no such process


@pytest.mark.parametrize("args, words", [
    (["--sections", "fast"], ["--sections", "'fast'"]),
    (["--steps", "1"], ["--steps", "1"]),
    (["--episodes", "0"], ["--episodes", "0"]),
    (["--jobs", "0"], ["--jobs", "0"]),
])
def test_bad_options_exit_2_naming_the_value(runner, args, words):
    res = runner.invoke(cli.app, ["env-bench", *args])
    assert res.exit_code == 2
    for word in words:
        assert word in res.stderr


def test_vector_rounds_give_the_vector_the_independent_processes_and_where_the_cpu_goes():
    from robotstadium.envs.bench_vector import vector_speedup

    figures = vector_speedup(steps=10, seed=0, rounds=2)
    assert len(figures["vector_speedup_2_rounds"]) == 2 and len(figures["independent_speedup_2_rounds"]) == 2
    assert figures["vector_speedup_2"] > 0 and figures["independent_speedup_2"] > 0
    assert figures["vector_steps_per_round"] == 10
    assert figures["vector_over_independent"] > 0 and figures["vector_overhead_ms_per_step"] > 0
    for key in ("single", "independent", "vector_workers", "vector_main"):
        assert figures[f"cpu_ms_per_env_step_{key}"] > 0, key
