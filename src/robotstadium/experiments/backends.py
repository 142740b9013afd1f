"""Where eval's and sweep's episodes run: a local process pool (the default) or Ray (ray_backend.py).

A task is an episode's key and its EpisodeConfig: frozen dataclasses of numbers and strings (the
seed, the player's spec, the configuration tree's sections), never a model or a simulator. The
worker that gets it builds its own stadium, and with it chooses its own OpenGL backend (the
stadium's import does, in that process). Each finished episode is handed to `on_done` at once;
an episode whose worker process dies is handed over as outcome `error` with the reason, and the
others go on.
"""

from __future__ import annotations

from collections import deque
from concurrent.futures import FIRST_COMPLETED, wait
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass
from typing import Callable, Hashable, Iterable, Protocol

from robotstadium.errors import BadInput
from robotstadium.experiments.episode_config import EpisodeConfig
from robotstadium.pools import process_pool

BACKENDS = ("local", "ray")

OnDone = Callable[[Hashable, dict], None]


@dataclass(frozen=True)
class EpisodeTask:
    """One episode to play: `key` says where its result goes (eval: the episode's index; sweep:
    (point, episode)), `config` is all the worker is given."""
    key: Hashable
    config: EpisodeConfig


def error_summary(seed: int, reason: str) -> dict:
    """The summary of an episode that produced none (it crashed, or its worker died)."""
    return {"outcome": "error", "scored": False, "error": reason, "seed": seed, "sim_time_s": None,
            "wall_time_s": None, "falls": None, "get_ups": None, "ball_moves": None, "time_to_goal_s": None,
            "localization_error_m_median": None, "transition_counts": {}, "start": {}}


def run_task(task: EpisodeTask) -> tuple[Hashable, dict]:
    """Play one episode in this (worker) process: the stadium is built here."""
    from robotstadium.experiments.episode import run_episode

    try:
        return task.key, run_episode(task.config)
    except Exception as exc:  # an episode that crashed is a result too (and says why)
        return task.key, error_summary(task.config.seed, f"{type(exc).__name__}: {exc}")


class Backend(Protocol):
    def run(self, tasks: Iterable[EpisodeTask], on_done: OnDone) -> None: ...


class LocalBackend:
    """`jobs` worker processes on this machine (concurrent.futures' process pool).

    When a worker process dies, the pool breaks and every episode in flight fails with it; those
    few are played again one at a time, each in a pool of its own, so that only the one whose
    worker dies again is recorded as `error`."""

    def __init__(self, jobs: int) -> None:
        self.jobs = jobs

    def run(self, tasks: Iterable[EpisodeTask], on_done: OnDone) -> None:
        todo = deque(tasks)
        while todo:
            suspects = _pool_run(todo, self.jobs, on_done)
            if suspects is None:
                return
            for task in suspects:
                if len(suspects) == 1 or _pool_run(deque([task]), 1, on_done) is not None:
                    on_done(task.key, error_summary(task.config.seed, "worker process died: the process playing "
                                                    "this episode ended abruptly (killed, or crashed outside Python)"))


def _pool_run(todo: deque, jobs: int, on_done: OnDone) -> list[EpisodeTask] | None:
    """Play `todo` (popping what it starts) with at most `jobs` in flight; None when all finished,
    else the tasks that were in flight when a worker died."""
    in_flight: dict = {}
    with process_pool(jobs) as pool:  # no worker left behind on Ctrl-C or a kill
        while todo or in_flight:
            while todo and len(in_flight) < jobs:
                task = todo.popleft()
                in_flight[pool.submit(run_task, task)] = task
            finished, _ = wait(in_flight, return_when=FIRST_COMPLETED)
            for future in finished:
                task = in_flight.pop(future)
                try:
                    key, summary = future.result()
                except BrokenProcessPool:
                    return [task, *in_flight.values()]
                on_done(key, summary)
    return None


def make_backend(name: str, jobs: int, address: str | None = None) -> Backend:
    """The backend the command line names; bad input (an unknown name, an address without Ray,
    Ray missing) raises BadInput before anything runs."""
    if name not in BACKENDS:
        raise BadInput(f"--backend must be one of {', '.join(BACKENDS)}, got {name!r}")
    if name == "local":
        if address is not None:
            raise BadInput(f"--address {address}: only --backend ray joins a cluster")
        return LocalBackend(jobs)
    from robotstadium.experiments.ray_backend import RayBackend

    return RayBackend(jobs, address)


__all__ = ["EpisodeTask", "LocalBackend", "make_backend", "run_task", "error_summary", "BACKENDS"]
