"""Many seeded episodes in parallel processes; each finished one is stored at once (SQLite + CSV).

An interrupted evaluation keeps what finished; `resume` skips the episodes already stored.
"""

from __future__ import annotations

import csv
import io
import json
import math
import sqlite3
import time
from dataclasses import replace
from pathlib import Path
from typing import Callable

import numpy as np

from robotstadium.experiments.backends import Backend, EpisodeTask, LocalBackend
from robotstadium.errors import BadInput
from robotstadium.experiments import state_times
from robotstadium.experiments.episode_config import EpisodeConfig
from robotstadium.outputs import atomic_path, write_text
from robotstadium.seeds import EPISODE_SEED_STRIDE

CSV_FIELDS = ("episode", "seed", "outcome", "scored", "time_to_goal_s", "sim_time_s", "wall_time_s", "falls",
              "get_ups", "ball_moves", "localization_error_m_median", "transition_counts", "start", "goals",
              "replans", "triangulation_error_m_median")


def episode_config(base_seed: int, episode: int, disturb: str, time_limit_s: float | None,
                   base: EpisodeConfig | None = None) -> EpisodeConfig:
    """Episode `episode`'s configuration: `base` (player, settings, margins, the profile's overrides)
    with its own seed, the disturbance profile `disturb` and the time limit (None: the profile's)."""
    base = base or EpisodeConfig()
    return replace(base, seed=base_seed * EPISODE_SEED_STRIDE + episode, disturb=disturb, time_limit_s=time_limit_s,
                   video=False, out_dir=None)


class ResultStore:
    """episodes.sqlite (one row per finished episode, and the wall time of every part of the
    evaluation: a resumed one reports them all) and episodes.csv, rewritten whole from it."""

    def __init__(self, out_dir: Path) -> None:
        out_dir.mkdir(parents=True, exist_ok=True)
        path = out_dir / "episodes.sqlite"
        try:
            self.db = sqlite3.connect(path)
            self.db.execute("CREATE TABLE IF NOT EXISTS episodes (episode INTEGER PRIMARY KEY, seed INTEGER, summary TEXT)")
            self.db.execute("CREATE TABLE IF NOT EXISTS parts (part INTEGER PRIMARY KEY, wall_time_s REAL)")
            self.db.commit()
        except sqlite3.DatabaseError as exc:
            raise BadInput(f"--out {out_dir}: {path.name} is not an SQLite database of episodes ({exc})") from None
        self.csv_path = out_dir / "episodes.csv"
        self.part = self.db.execute("SELECT COALESCE(MAX(part), -1) + 1 FROM parts").fetchone()[0]

    def done(self) -> dict[int, dict]:
        return {e: json.loads(s) for e, s in self.db.execute("SELECT episode, summary FROM episodes")}

    def earlier_wall_time_s(self) -> float:
        """The wall time of the parts before this one (0 for a fresh evaluation)."""
        return float(self.db.execute("SELECT COALESCE(SUM(wall_time_s), 0) FROM parts WHERE part < ?",
                                     (self.part,)).fetchone()[0])

    def record_wall_time(self, wall_time_s: float) -> None:
        self.db.execute("INSERT OR REPLACE INTO parts VALUES (?, ?)", (self.part, wall_time_s))
        self.db.commit()

    def add(self, episode: int, summary: dict) -> None:
        self.db.execute("INSERT OR REPLACE INTO episodes VALUES (?, ?, ?)", (episode, summary.get("seed"), json.dumps(summary)))
        self.db.commit()
        self.write_csv()

    def write_csv(self) -> None:
        rows = io.StringIO()
        w = csv.DictWriter(rows, CSV_FIELDS, extrasaction="ignore")
        w.writeheader()
        for episode, summary in sorted(self.done().items()):
            w.writerow(csv_row(episode, summary))
        write_text(self.csv_path, rows.getvalue())


def csv_row(episode: int, summary: dict) -> dict:
    """An episode's CSV row (CSV_FIELDS; the nested fields as JSON)."""
    row = dict(summary, episode=episode)
    row["transition_counts"] = json.dumps(summary.get("transition_counts", {}))
    row["start"] = json.dumps(summary.get("start", {}))
    return row


def evaluate(episodes: int, jobs: int, seed: int, disturb: str, out_dir: Path, resume: bool,
             time_limit_s: float | None, on_result: Callable[[int, dict], None] | None = None,
             base: EpisodeConfig | None = None, backend: Backend | None = None) -> dict:
    """`base` carries what every episode shares beyond the seed: the player and its settings;
    `disturb` names the disturbance profile (disturbance.py), `time_limit_s` None takes its limit;
    `backend` runs the episodes (default: a local pool of `jobs` processes)."""
    wall0 = time.perf_counter()
    store = ResultStore(out_dir)
    results = store.done() if resume else {}
    todo = [EpisodeTask(e, episode_config(seed, e, disturb, time_limit_s, base)) for e in range(episodes) if e not in results]
    for e, s in results.items():
        if on_result:
            on_result(e, s)
    try:
        if todo:
            def done(e: int, summary: dict) -> None:
                store.add(e, summary)
                results[e] = summary
                if on_result:
                    on_result(e, summary)

            (backend or LocalBackend(jobs)).run(todo, done)
    finally:  # an interrupted part counts too: the resumed evaluation reports all parts' time
        part_wall_s = time.perf_counter() - wall0
        store.record_wall_time(part_wall_s)
    # The time reported is the time recorded, so a resumed evaluation never reports less than
    # its first part did (measuring again after the commit could round the other way).
    wall = store.earlier_wall_time_s() + part_wall_s
    return aggregate([results[e] for e in sorted(results) if e < episodes], wall) | {"parts": store.part + 1}


def aggregate(summaries: list[dict], wall_time_s: float) -> dict:
    n = len(summaries)
    goals = [s for s in summaries if s.get("outcome") == "goal"]
    times = [s["time_to_goal_s"] for s in goals if s.get("time_to_goal_s") is not None]
    events = list(dict.fromkeys(e for s in summaries for e in s.get("transition_counts", {})))
    coverage = {e: int(sum(s.get("transition_counts", {}).get(e, 0) for s in summaries)) for e in events}
    falls = [s["falls"] for s in summaries if s.get("falls") is not None]
    # every episode's once-a-second errors pooled: the figures over all ticks, not per episode
    loc = [e for s in summaries for e in s.get("localization_errors_m_1hz") or ()]
    fixes = [e for s in summaries for e in s.get("triangulation_errors_m") or ()]  # every E2 fix
    replans = [s["replans"] for s in summaries if s.get("replans") is not None]
    goal_counts = [s["goals"] for s in summaries if s.get("goals") is not None]
    return {
        "episodes": n,
        "goal_rate": round(len(goals) / n, 3) if n else None,
        "time_to_goal_s_median": round(float(np.median(times)), 2) if times else None,
        "time_to_goal_s_p90": round(float(np.percentile(times, 90)), 2) if times else None,
        "falls_per_episode": round(float(np.mean(falls)), 3) if falls else None,
        "localization_error_m_median": round(float(np.median(loc)), 3) if loc else None,
        "localization_error_m_p95": round(float(np.percentile(loc, 95)), 3) if loc else None,
        "triangulation_error_m_median": round(float(np.median(fixes)), 3) if fixes else None,
        "triangulation_fixes": len(fixes),
        "goals_per_episode": round(float(np.mean(goal_counts)), 3) if goal_counts else None,
        "replans_per_episode": round(float(np.mean(replans)), 3) if replans else None,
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
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=100)
    plt.close(fig)
    return [path]


__all__ = ["evaluate", "aggregate", "save_plots", "episode_config"]
