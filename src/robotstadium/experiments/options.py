"""The options eval and sweep share for where their episodes run (backends.py)."""

from __future__ import annotations

import typer

BACKEND_OPTION = typer.Option("local", "--backend", help="local (a process pool on this machine) | ray (a Ray "
                              "runtime on this machine, or the cluster at --address; needs the 'cluster' extra)")
ADDRESS_OPTION = typer.Option(None, "--address", help="with --backend ray: the Ray cluster's head, HOST:PORT "
                              "(its GCS port, 6379 by default) or auto")


def check_batch(episodes: int, jobs: int, time_limit_s: float | None) -> None:
    """Bad --episodes, --jobs or --time-limit of a batch of episodes exits 2 naming it."""
    import math

    from robotstadium.errors import fail
    from robotstadium.seeds import MAX_EPISODES

    if not 1 <= episodes <= MAX_EPISODES:
        fail(f"--episodes must be 1..{MAX_EPISODES}, got {episodes}")
    if not 1 <= jobs <= 64:
        fail(f"--jobs must be 1..64, got {jobs}")
    if time_limit_s is not None and not (math.isfinite(time_limit_s) and 0 < time_limit_s <= 3600):
        fail(f"--time-limit must be in (0, 3600], got {time_limit_s}")


def episodes_backend(episodes: int, jobs: int, time_limit_s: float | None, name: str, address: str | None):
    """Eval's and sweep's bounds checked, and the backend the options name (bad input exits 2
    before anything runs: a dead --address before the configuration or a player loads)."""
    from robotstadium.experiments.backends import make_backend

    check_batch(episodes, jobs, time_limit_s)
    return make_backend(name, jobs, address)
