"""A tournament: seeded matches between two teams, sides swapped every other match.

Match k plays seed `seed + k`; in odd matches team B takes the cyan side (it kicks off first and
attacks the yellow goal in the first half), so neither team keeps the side's advantage. Every
result goes into SQLite as it comes (a stopped tournament keeps its matches; `resume` plays only
the missing ones). The table counts wins, draws, losses and goals, and gives the mean goal
difference (A - B) per match with a 95 % interval (Student's t over the matches).
"""

from __future__ import annotations

import json
import math
import sqlite3
from concurrent.futures import as_completed
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import numpy as np
from scipy import stats

from robotstadium.errors import BadInput
from robotstadium.outputs import write_json
from robotstadium.pools import process_pool


@dataclass(frozen=True)
class TournamentConfig:
    matches: int = 10
    team_a: str = "team"
    team_b: str = "paper-team"
    half_s: float = 120.0
    jobs: int = 1
    seed: int = 0
    out_dir: Path = Path("runs/tournament")
    camera_fps: float = 15.0
    players_per_team: int = 3
    #: None: the referee's defaults (tests shorten READY and SET here)
    referee: object | None = None


def pairing(cfg: TournamentConfig, k: int) -> tuple[str, str]:
    """(cyan, magenta) team names of match k."""
    return (cfg.team_a, cfg.team_b) if k % 2 == 0 else (cfg.team_b, cfg.team_a)


def _play(args: tuple[TournamentConfig, int]) -> tuple[int, dict]:
    from robotstadium.experiments.match import MatchConfig, run_match

    cfg, k = args
    teams = pairing(cfg, k)
    out = cfg.out_dir / f"match_{k:03d}"
    summary = run_match(MatchConfig(half_s=cfg.half_s, seed=cfg.seed + k, video=False, out_dir=out,
                                    camera_fps=cfg.camera_fps, teams=teams, players_per_team=cfg.players_per_team,
                                    referee=cfg.referee))
    return k, summary


class TournamentStore:
    def __init__(self, out_dir: Path) -> None:
        out_dir.mkdir(parents=True, exist_ok=True)
        path = out_dir / "tournament.sqlite"
        try:
            self.db = sqlite3.connect(path)
            self.db.execute("CREATE TABLE IF NOT EXISTS matches (match INTEGER PRIMARY KEY, seed INTEGER, cyan TEXT, "
                            "magenta TEXT, cyan_goals INTEGER, magenta_goals INTEGER, completed INTEGER, summary TEXT)")
            self.db.commit()
        except sqlite3.DatabaseError as exc:
            raise BadInput(f"--out {out_dir}: {path.name} is not an SQLite database of matches ({exc})") from None

    def add(self, k: int, seed: int, teams: tuple[str, str], summary: dict) -> None:
        score = summary["score"]
        self.db.execute("INSERT OR REPLACE INTO matches VALUES (?, ?, ?, ?, ?, ?, ?, ?)",
                        (k, seed, teams[0], teams[1], score[0], score[1], int(bool(summary.get("completed"))),
                         json.dumps(summary)))
        self.db.commit()

    def results(self) -> list[dict]:
        rows = self.db.execute("SELECT match, seed, cyan, magenta, cyan_goals, magenta_goals, completed FROM matches ORDER BY match")
        return [dict(zip(("match", "seed", "cyan", "magenta", "cyan_goals", "magenta_goals", "completed"), r)) for r in rows]

    def close(self) -> None:
        self.db.close()


def table(results: list[dict], team_a: str, team_b: str) -> dict:
    """Wins, draws, goals, and the goal difference A - B per match with its 95 % interval."""
    diffs = []
    rows = {side: {"team": name, "played": 0, "wins": 0, "draws": 0, "losses": 0, "goals_for": 0, "goals_against": 0}
            for side, name in (("a", team_a), ("b", team_b))}
    for r in results:
        # team A is cyan in even matches (pairing)
        cyan, magenta = r["cyan_goals"], r["magenta_goals"]
        a_goals, b_goals = (cyan, magenta) if r["match"] % 2 == 0 else (magenta, cyan)
        diffs.append(a_goals - b_goals)
        for side, mine, theirs in (("a", a_goals, b_goals), ("b", b_goals, a_goals)):
            row = rows[side]
            row["played"] += 1
            row["goals_for"] += mine
            row["goals_against"] += theirs
            row["wins" if mine > theirs else "draws" if mine == theirs else "losses"] += 1
    n = len(diffs)
    mean = float(np.mean(diffs)) if n else None
    interval = None
    if n >= 2:
        sd = float(np.std(diffs, ddof=1))
        half = float(stats.t.ppf(0.975, n - 1)) * sd / math.sqrt(n)
        interval = [round(mean - half, 3), round(mean + half, 3)]
    return {"matches": n, "table": rows, "goal_difference_a_minus_b_mean": None if mean is None else round(mean, 3),
            "goal_difference_a_minus_b_ci95": interval}


def run_tournament(cfg: TournamentConfig, on_result: Callable[[int, dict], None] | None = None,
                   resume: bool = False) -> dict:
    store = TournamentStore(cfg.out_dir)
    done = {r["match"] for r in store.results()} if resume else set()
    todo = [k for k in range(cfg.matches) if k not in done]
    try:
        if cfg.jobs <= 1:
            for k in todo:
                _record(store, cfg, *_play((cfg, k)), on_result)
        else:
            with process_pool(cfg.jobs) as pool:
                for future in as_completed([pool.submit(_play, (cfg, k)) for k in todo]):
                    _record(store, cfg, *future.result(), on_result)
        results = [r for r in store.results() if r["match"] < cfg.matches]
    finally:
        store.close()
    out = {"team_a": cfg.team_a, "team_b": cfg.team_b, "half_s": cfg.half_s, "seed": cfg.seed,
           **table(results, cfg.team_a, cfg.team_b),
           "incomplete_matches": sum(1 for r in results if not r["completed"]),
           "results": results}
    write_json(cfg.out_dir / "tournament.json", out)
    return out


def _record(store: TournamentStore, cfg: TournamentConfig, k: int, summary: dict,
            on_result: Callable[[int, dict], None] | None) -> None:
    store.add(k, cfg.seed + k, pairing(cfg, k), summary)
    if on_result is not None:
        on_result(k, summary)
