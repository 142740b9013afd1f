"""The sweep's points, their validation against the configuration tree, its store and its figures."""

from __future__ import annotations

import csv
import subprocess
import sys

import pytest

from robotstadium.config import DEFAULT_CONFIGURATION
from robotstadium.errors import BadInput
from robotstadium.experiments.sweep import (
    SweepPoint, grid_points, parse_grid, parse_random, point_configurations, point_result, point_tasks, random_points,
)
from robotstadium.experiments.sweep_store import SweepStore

NO_FILE = (None, (), {})


def test_a_grid_is_the_cartesian_product_in_the_order_given():
    grid = parse_grid(["experiment.attack=yellow,blue", "behavior.field_player.ball_close_m=0.2,0.3,0.4"])
    points = grid_points(grid)
    assert len(points) == 6
    assert points[0].as_dict == {"experiment.attack": "yellow", "behavior.field_player.ball_close_m": 0.2}
    assert points[5].as_dict == {"experiment.attack": "blue", "behavior.field_player.ball_close_m": 0.4}
    assert [p.index for p in points] == list(range(6))


def test_random_points_are_seeded_and_inside_their_ranges():
    ranges = parse_random(["experiment.time_limit_s=10.0:40.0", "experiment.seed=3:5"])
    a, b = random_points(ranges, 20, seed=7), random_points(ranges, 20, seed=7)
    assert a == b and a != random_points(ranges, 20, seed=8)
    for point in a:
        values = point.as_dict
        assert 10.0 <= values["experiment.time_limit_s"] <= 40.0
        assert values["experiment.seed"] in (3, 4, 5) and isinstance(values["experiment.seed"], int)


def test_each_point_configures_only_its_keys_and_every_point_plays_the_same_seeds():
    points = grid_points(parse_grid(["behavior.field_player.ball_close_m=0.25,0.35"]))
    configs = point_configurations(points, NO_FILE, "--grid")
    assert [c.behavior.field_player.ball_close_m for c in configs] == [0.25, 0.35]
    assert configs[0].experiment == DEFAULT_CONFIGURATION.experiment
    tasks = [point_tasks(p, c, 3) for p, c in zip(points, configs)]
    assert [t.key for t in tasks[1]] == [(1, 0), (1, 1), (1, 2)]
    assert [t.config.seed for t in tasks[0]] == [t.config.seed for t in tasks[1]]
    assert tasks[1][0].config.player_settings.behavior.field_player.ball_close_m == 0.35


@pytest.mark.parametrize("item, named", [
    ("experiment.nope=1,2", "unknown configuration key experiment.nope"),
    ("experiment.time_limit_s=5,abc", "experiment.time_limit_s"),
    ("experiment.attack=yellow,green", "experiment.attack"),
    ("nosection.key=1", "unknown configuration key nosection"),
])
def test_an_unknown_key_or_a_wrong_value_is_bad_input_naming_it(item, named):
    with pytest.raises(BadInput, match=named):
        point_configurations(grid_points(parse_grid([item])), NO_FILE, "--grid")


@pytest.mark.parametrize("item", ["experiment.time_limit_s", "=1,2", "experiment.time_limit_s=", "a..b=1"])
def test_a_malformed_grid_is_bad_input(item):
    with pytest.raises(BadInput, match="--grid"):
        parse_grid([item])


@pytest.mark.parametrize("item", ["experiment.time_limit_s=1", "experiment.time_limit_s=a:b",
                                  "experiment.time_limit_s=5:1", "experiment.attack=true:false"])
def test_a_malformed_range_is_bad_input(item):
    with pytest.raises(BadInput, match="--random"):
        parse_random([item])


def test_a_points_figures_use_wilsons_interval():
    summaries = [{"outcome": "goal", "time_to_goal_s": t} for t in (10.0, 20.0, 30.0)] + [{"outcome": "timeout"}] * 5
    r = point_result(SweepPoint(2, (("a.b", 1),)), summaries)
    assert (r["point"], r["parameters"], r["episodes"], r["goal_rate"]) == (2, {"a.b": 1}, 8, 0.375)
    assert r["goal_rate_ci95"] == [0.137, 0.694]  # Wilson's for 3 of 8
    assert r["time_to_goal_s_median"] == 20.0
    assert point_result(SweepPoint(0, ()), [{"outcome": "timeout"}])["goal_rate_ci95"][0] == 0.0


def test_the_store_keeps_each_episode_with_its_point_and_resumes_only_the_same_sweep(tmp_path):
    definition = {"points": [{"point": 0, "parameters": {"a.b": 1}}], "episodes": 2, "config_hash": "x"}
    store = SweepStore(tmp_path, definition, resume=False)
    store.add((0, 1), {"a.b": 1}, {"outcome": "goal", "seed": 9, "transition_counts": {"T1": 2}})
    assert SweepStore(tmp_path, definition, resume=True).done() == {
        (0, 1): {"outcome": "goal", "seed": 9, "transition_counts": {"T1": 2}}}
    with open(tmp_path / "episodes.csv") as fh:
        row = next(csv.DictReader(fh))
    assert (row["point"], row["parameters"], row["episode"], row["seed"]) == ("0", '{"a.b": 1}', "1", "9")
    with pytest.raises(BadInput, match="--resume.*episodes"):
        SweepStore(tmp_path, dict(definition, episodes=3), resume=True)
    assert SweepStore(tmp_path, definition, resume=False).done() == {}


def test_the_command_refuses_bad_keys_and_types_with_exit_2_before_running(tmp_path):
    code = "from robotstadium.cli import main; main()"
    for args, named in ((["--grid", "behavior.field_player.nope=1,2"], "behavior.field_player.nope"),
                        (["--random", "experiment.seed=0.5:2", "--samples", "2"], "experiment.seed"),
                        (["--grid", "experiment.attack=blue", "--backend", "local", "--address", "127.0.0.1:6379"],
                         "--address")):
        res = subprocess.run([sys.executable, "-c", code, "sweep", *args, "--out", str(tmp_path / "out")],
                             capture_output=True, text=True, timeout=120)
        assert res.returncode == 2, res.stderr
        assert named in res.stderr and "Traceback" not in res.stderr
    assert not (tmp_path / "out").exists()
