"""The soak: refereed matches in a row in one process, and what each leaves behind.

After each match: the resident memory, the open file descriptors and the child processes of
this process. A leak shows as memory that keeps growing from one match to the next, descriptors
that stay open, or workers that outlive their match.
"""

from __future__ import annotations

import multiprocessing
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Callable


@dataclass(frozen=True)
class SoakConfig:
    half_s: float = 600.0
    matches: int = 2
    seed: int = 0
    players_per_team: int = 3
    brain_processes: int = 1
    out_dir: Path | None = None  # each match's events, score and summary in match_<k>/
    referee: object | None = None  # None: the referee's defaults (tests shorten READY and SET)


def resident_mb() -> float:
    """This process's resident memory (VmRSS), in MiB."""
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024.0
    raise RuntimeError("no VmRSS in /proc/self/status")


def open_descriptors() -> int:
    return len(os.listdir("/proc/self/fd"))


def child_processes() -> int:
    """Children still alive (joined ones are reaped by active_children), but multiprocessing's
    resource tracker: the first spawned worker starts it, one per process, and it ends with it."""
    me = str(os.getpid())
    multiprocessing.active_children()
    count = 0
    for pid in os.listdir("/proc"):
        if pid.isdigit():
            try:
                fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
                command = Path(f"/proc/{pid}/cmdline").read_bytes()
            except OSError:
                continue  # it ended while we looked
            count += fields[1] == me and fields[0] != "Z" and b"multiprocessing.resource_tracker" not in command
    return count


def run_soak(cfg: SoakConfig, on_match: Callable[[int, dict], None] | None = None) -> dict:
    from robotstadium.experiments.match import MatchConfig, run_match
    from robotstadium.experiments.match_watch import WatchConfig

    before = {"resident_mb": round(resident_mb(), 1), "open_descriptors": open_descriptors(),
              "child_processes": child_processes()}
    after: list[dict] = []
    for k in range(cfg.matches):
        summary = run_match(MatchConfig(
            half_s=cfg.half_s, seed=cfg.seed + k, video=False, players_per_team=cfg.players_per_team,
            brain_processes=cfg.brain_processes, referee=cfg.referee, watch=WatchConfig(video=False, record=False),
            out_dir=None if cfg.out_dir is None else Path(cfg.out_dir) / f"match_{k}"))
        state = {"resident_mb": round(resident_mb(), 1), "open_descriptors": open_descriptors(),
                 "child_processes": child_processes(), "completed": summary["completed"],
                 "score": summary["score"], "sim_time_s": summary["sim_time_s"], "cpu_time_s": summary["cpu_time_s"]}
        after.append(state)
        if on_match is not None:
            on_match(k, state)
    first, last = after[0], after[-1]
    return {
        "matches": cfg.matches, "half_s": cfg.half_s, "before": before, "after_each_match": after,
        "resident_mb_after_first": first["resident_mb"], "resident_mb_after_last": last["resident_mb"],
        "resident_growth_after_first_ratio": round(last["resident_mb"] / first["resident_mb"] - 1.0, 4),
        # the first match opens what a process keeps (the renderer's context, caches): a leak is growth after it
        "open_descriptors_after_first": first["open_descriptors"] - before["open_descriptors"],
        "open_descriptors_growth_after_first": last["open_descriptors"] - first["open_descriptors"],
        "child_processes_left": last["child_processes"] - before["child_processes"],
        "all_completed": all(a["completed"] for a in after),
    }


__all__ = ["SoakConfig", "run_soak", "resident_mb", "open_descriptors", "child_processes"]
