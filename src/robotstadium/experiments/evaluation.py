"""Many seeded episodes in parallel processes; each finished one is stored at once (SQLite + CSV).

An interrupted evaluation keeps what finished; `resume` skips the episodes already stored.
"""

from __future__ import annotations

import csv
import json
import math
import sqlite3
import time
from dataclasses import replace
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from pathlib import Path
from typing import Callable

import numpy as np

from robotstadium.experiments import state_times
from robotstadium.experiments.episode_config import EpisodeConfig

CSV_FIELDS = ("episode", "seed", "outcome", "scored", "time_to_goal_s", "sim_time_s", "wall_time_s", "falls",
              "get_ups", "ball_moves", "localization_error_m_median", "transition_counts", "start")


def episode_config(base_seed: int, episode: int, disturb: str, time_limit_s: float | None,
                   base: EpisodeConfig | None = None) -> EpisodeConfig:
    """Episode `episode`'s configuration: `base` (player, settings, margins, the profile's overrides)
    with its own seed, the disturbance profile `disturb` and the time limit (None: the profile's)."""
    base = base or EpisodeConfig()
    return replace(base, seed=base_seed * 100_003 + episode, disturb=disturb, time_limit_s=time_limit_s,
                   video=False, out_dir=None)


def _run_one(args: tuple[int, EpisodeConfig]) -> tuple[int, dict]:
    from robotstadium.experiments.episode import run_episode

    episode, cfg = args
    try:
        return episode, run_episode(cfg)
    except Exception as exc:  # an episode that crashed is a result too (and says why)
        return episode, {"outcome": "error", "scored": False, "error": f"{type(exc).__name__}: {exc}", "seed": cfg.seed,
                         "sim_time_s": None, "wall_time_s": None, "falls": None, "get_ups": None, "ball_moves": None,
                         "time_to_goal_s": None, "localization_error_m_median": None, "transition_counts": {}, "start": {}}


class ResultStore:
    def __init__(self, out_dir: Path) -> None:
        out_dir.mkdir(parents=True, exist_ok=True)
        self.db = sqlite3.connect(out_dir / "episodes.sqlite")
        self.db.execute("CREATE TABLE IF NOT EXISTS episodes (episode INTEGER PRIMARY KEY, seed INTEGER, summary TEXT)")
        self.db.commit()
        self.csv_path = out_dir / "episodes.csv"

    def done(self) -> dict[int, dict]:
        return {e: json.loads(s) for e, s in self.db.execute("SELECT episode, summary FROM episodes")}

    def add(self, episode: int, summary: dict) -> None:
        self.db.execute("INSERT OR REPLACE INTO episodes VALUES (?, ?, ?)", (episode, summary.get("seed"), json.dumps(summary)))
        self.db.commit()
        new = not self.csv_path.exists()
        with open(self.csv_path, "a", newline="") as fh:
            w = csv.DictWriter(fh, CSV_FIELDS, extrasaction="ignore")
            if new:
                w.writeheader()
            row = dict(summary, episode=episode)
            row["transition_counts"] = json.dumps(summary.get("transition_counts", {}))
            row["start"] = json.dumps(summary.get("start", {}))
            w.writerow(row)


def evaluate(episodes: int, jobs: int, seed: int, disturb: str, out_dir: Path, resume: bool,
             time_limit_s: float | None, on_result: Callable[[int, dict], None] | None = None,
             base: EpisodeConfig | None = None) -> dict:
    """`base` carries what every episode shares beyond the seed: the player and its settings;
    `disturb` names the disturbance profile (disturbance.py), `time_limit_s` None takes its limit."""
    wall0 = time.perf_counter()
    store = ResultStore(out_dir)
    results = store.done() if resume else {}
    if not resume and results == {} and store.csv_path.exists():
        store.csv_path.unlink()
    todo = [(e, episode_config(seed, e, disturb, time_limit_s, base)) for e in range(episodes) if e not in results]
    for e, s in results.items():
        if on_result:
            on_result(e, s)
    if todo:
        with ProcessPoolExecutor(max_workers=jobs) as pool:
            pending = {pool.submit(_run_one, item) for item in todo}
            while pending:
                finished, pending = wait(pending, return_when=FIRST_COMPLETED)
                for fut in finished:
                    e, summary = fut.result()
                    store.add(e, summary)
                    results[e] = summary
                    if on_result:
                        on_result(e, summary)
    wall = time.perf_counter() - wall0
    return aggregate([results[e] for e in sorted(results) if e < episodes], wall)


def aggregate(summaries: list[dict], wall_time_s: float) -> dict:
    n = len(summaries)
    goals = [s for s in summaries if s.get("outcome") == "goal"]
    times = [s["time_to_goal_s"] for s in goals if s.get("time_to_goal_s") is not None]
    events = list(dict.fromkeys(e for s in summaries for e in s.get("transition_counts", {})))
    coverage = {e: int(sum(s.get("transition_counts", {}).get(e, 0) for s in summaries)) for e in events}
    falls = [s["falls"] for s in summaries if s.get("falls") is not None]
    # every episode's once-a-second errors pooled: the figures over all ticks, not per episode
    loc = [e for s in summaries for e in s.get("localization_errors_m_1hz") or ()]
    return {
        "episodes": n,
        "goal_rate": round(len(goals) / n, 3) if n else None,
        "time_to_goal_s_median": round(float(np.median(times)), 2) if times else None,
        "time_to_goal_s_p90": round(float(np.percentile(times, 90)), 2) if times else None,
        "falls_per_episode": round(float(np.mean(falls)), 3) if falls else None,
        "localization_error_m_median": round(float(np.median(loc)), 3) if loc else None,
        "localization_error_m_p95": round(float(np.percentile(loc, 95)), 3) if loc else None,
        "transition_coverage": coverage,
        **state_times.aggregate(summaries),
        "outcomes": {k: sum(1 for s in summaries if s.get("outcome") == k) for k in ("goal", "own_goal", "timeout", "error")},
        "wall_time_s": round(wall_time_s, 1),
        "episodes_per_hour": round(n / wall_time_s * 3600, 1) if wall_time_s > 0 and n else None,
    }


def save_plots(out_dir: Path, summaries: list[dict]) -> list[Path]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    outcomes = ["goal", "own_goal", "timeout", "error"]
    counts = [sum(1 for s in summaries if s.get("outcome") == o) for o in outcomes]
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
    a.bar(outcomes, counts, color=["tab:green", "tab:red", "tab:grey", "black"])
    a.set_title(f"outcomes of {len(summaries)} episodes (goal rate {counts[0] / max(1, len(summaries)):.0%})")
    times = [s["time_to_goal_s"] for s in summaries if s.get("outcome") == "goal" and s.get("time_to_goal_s")]
    b.hist(times, bins=max(5, int(math.sqrt(max(1, len(times))))), color="tab:green")
    b.set_xlabel("time to goal (s, simulated)")
    b.set_title("time to goal")
    fig.tight_layout()
    path = out_dir / "evaluation.png"
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return [path]


__all__ = ["evaluate", "aggregate", "save_plots", "episode_config"]
