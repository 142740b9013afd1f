"""The options eval and sweep share for where their episodes run (backends.py)."""

from __future__ import annotations

import typer

BACKEND_OPTION = typer.Option("local", "--backend", help="local (a process pool on this machine) | ray (a Ray "
                              "runtime on this machine, or the cluster at --address; needs the 'cluster' extra)")
ADDRESS_OPTION = typer.Option(None, "--address", help="with --backend ray: the Ray cluster's head, HOST:PORT "
                              "(its GCS port, 6379 by default) or auto")


def make_backend(name: str, jobs: int, address: str | None):
    """The backend the options name (bad input exits 2 before anything runs)."""
    from robotstadium.experiments.backends import make_backend as make

    return make(name, jobs, address)
