"""A sweep: the same seeded episodes at every point of a grid (or of seeded random draws) over any
keys of the configuration tree, on any backend (backends.py).

A point is a few key paths and their values, laid over the command's configuration as `--set`
would be and validated by the same pydantic models before anything runs, so an unknown key or a
value of the wrong type is bad input naming it. Points differ only by their parameters: episode
`e` of every point plays the same seed. Every episode goes into SQLite and CSV (sweep_store.py)
as it finishes; `resume` plays only what is missing.
"""

from __future__ import annotations

import itertools
import tomllib
from dataclasses import dataclass
from typing import Any, Callable, Mapping

import numpy as np

from robotstadium.config import ConfigError, Configuration, config_hash, load
from robotstadium.errors import BadInput
from robotstadium.experiments.backends import Backend, EpisodeTask
from robotstadium.experiments.evaluation import episode_config

#: more points than this is surely a typo (and a week of CPU)
MAX_POINTS = 10_000


@dataclass(frozen=True)
class SweepPoint:
    index: int
    parameters: tuple[tuple[str, Any], ...]  # (key path, value) in the order the keys were given

    @property
    def as_dict(self) -> dict[str, Any]:
        return dict(self.parameters)


def _value(text: str) -> Any:
    """A value as `--set` reads it: a TOML value (3, 0.5, true, "text"), else the text itself."""
    try:
        return tomllib.loads(f"v = {text.strip()}")["v"]
    except tomllib.TOMLDecodeError:
        return text.strip()


def _split(item: str, option: str, example: str) -> tuple[str, str]:
    key, sep, text = item.partition("=")
    key = key.strip()
    if not sep or not key or not all(key.split(".")) or not text.strip():
        raise BadInput(f"{option} {item!r}: expected {example}")
    return key, text


def parse_grid(items: list[str]) -> dict[str, list[Any]]:
    """['KEY=V1,V2,...', ...] -> {key: [values]} (keys in the order given)."""
    grid: dict[str, list[Any]] = {}
    for item in items:
        key, text = _split(item, "--grid", "KEY.PATH=V1,V2,..., e.g. behavior.field_player.ball_close_m=0.2,0.3")
        if key in grid:
            raise BadInput(f"--grid {key}: given twice")
        grid[key] = [_value(v) for v in text.split(",")]
    return grid


def parse_random(items: list[str]) -> dict[str, tuple[float, float]]:
    """['KEY=LOW:HIGH', ...] -> {key: (low, high)}; integers when both bounds are integers."""
    ranges: dict[str, tuple[float, float]] = {}
    for item in items:
        key, text = _split(item, "--random", "KEY.PATH=LOW:HIGH, e.g. experiment.push_every_s=10:40")
        low_text, sep, high_text = text.partition(":")
        low, high = _value(low_text), _value(high_text)
        if not sep or not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in (low, high)):
            raise BadInput(f"--random {item!r}: LOW and HIGH must be numbers, e.g. {key}=10:40")
        if not low <= high:
            raise BadInput(f"--random {item!r}: LOW must not exceed HIGH")
        if key in ranges:
            raise BadInput(f"--random {key}: given twice")
        ranges[key] = (low, high)
    return ranges


def grid_points(grid: Mapping[str, list[Any]]) -> list[SweepPoint]:
    keys = list(grid)
    return [SweepPoint(i, tuple(zip(keys, values))) for i, values in enumerate(itertools.product(*grid.values()))]


def random_points(ranges: Mapping[str, tuple[float, float]], samples: int, seed: int) -> list[SweepPoint]:
    """`samples` points drawn uniformly in each range, from `seed` (the same seed, the same points)."""
    rng = np.random.default_rng([seed, 23])
    points = []
    for i in range(samples):
        values = []
        for key, (low, high) in ranges.items():
            integers = isinstance(low, int) and isinstance(high, int)
            values.append((key, int(rng.integers(low, high + 1)) if integers else round(float(rng.uniform(low, high)), 6)))
        points.append(SweepPoint(i, tuple(values)))
    return points


def point_configurations(points: list[SweepPoint], load_args: tuple, option: str) -> list[Configuration]:
    """Each point's configuration (load_args: config file, sets, flags; the point's values last);
    the first point that does not validate is bad input, named with `option`."""
    if not 1 <= len(points) <= MAX_POINTS:
        raise BadInput(f"{option}: a sweep has 1..{MAX_POINTS} points, got {len(points)}")
    config_file, sets, flags = load_args
    configurations = []
    for point in points:
        try:
            configurations.append(load(config_file, sets, {**flags, **point.as_dict}))
        except ConfigError as exc:
            given = ", ".join(f"{k}={v!r}" for k, v in point.parameters)
            raise BadInput(f"{option} ({given}): {exc}") from None
    return configurations


def point_tasks(point: SweepPoint, configuration: Configuration, episodes: int) -> list[EpisodeTask]:
    """The point's episodes: episode e plays the seed of episode e at every point."""
    exp = configuration.experiment
    base = configuration.episode(video=False, configuration={"config_hash": config_hash(configuration)})
    return [EpisodeTask((point.index, e), episode_config(exp.seed, e, exp.disturb, exp.time_limit_s, base))
            for e in range(episodes)]


def run_sweep(points: list[SweepPoint], configurations: list[Configuration], episodes: int, store, backend: Backend,
              on_result: Callable[[tuple[int, int], dict], None]) -> dict[tuple[int, int], dict]:
    """Play every (point, episode) not yet in `store`, point after point; returns all results."""
    results = store.done()
    for key, summary in results.items():
        on_result(key, summary)
    todo = [task for point, configuration in zip(points, configurations)
            for task in point_tasks(point, configuration, episodes) if task.key not in results]

    def done(key: tuple[int, int], summary: dict) -> None:
        store.add(key, points[key[0]].as_dict, summary)
        results[key] = summary
        on_result(key, summary)

    if todo:
        backend.run(todo, done)
    return results


def point_result(point: SweepPoint, summaries: list[dict]) -> dict:
    """A point's figures: goal rate with its 95 % Wilson interval, median time to goal."""
    from scipy.stats import binomtest

    n = len(summaries)
    goals = sum(1 for s in summaries if s.get("outcome") == "goal")
    times = [s["time_to_goal_s"] for s in summaries if s.get("outcome") == "goal" and s.get("time_to_goal_s") is not None]
    ci = binomtest(goals, n).proportion_ci(0.95, method="wilson") if n else None
    return {
        "point": point.index,
        "parameters": point.as_dict,
        "episodes": n,
        "goal_rate": round(goals / n, 3) if n else None,
        "goal_rate_ci95": [round(float(ci.low), 3), round(float(ci.high), 3)] if ci is not None else None,
        "time_to_goal_s_median": round(float(np.median(times)), 2) if times else None,
        "outcomes": {k: sum(1 for s in summaries if s.get("outcome") == k) for k in ("goal", "own_goal", "timeout", "error")},
    }


__all__ = ["SweepPoint", "parse_grid", "parse_random", "grid_points", "random_points", "point_configurations",
           "point_tasks", "run_sweep", "point_result", "MAX_POINTS"]
