"""Episodes as Ray tasks: a local Ray runtime, or a cluster joined at `--address` (extra `[cluster]`).

Each task is given its EpisodeTask only (backends.py); Ray's worker processes import robotstadium
themselves, so every node needs the same robotstadium installed. A task is never retried: a
worker that dies (killed, out of memory, its node lost) loses its episode, which comes back as
`error` with Ray's reason, and the others go on.
"""

from __future__ import annotations

import logging
import os
import socket
import sys
import threading
from typing import Hashable, Iterable

from robotstadium.errors import EXIT_BAD_INPUT, BadInput
from robotstadium.experiments.backends import EpisodeTask, OnDone, error_summary, run_task

#: how long a cluster's address may take to answer, and then to let this command join, before
#: the command gives up (bad input): together well within 30 s
CONNECT_TIMEOUT_S = 5.0
JOIN_TIMEOUT_S = 15.0
RAY_OPTIONS = dict(logging_level=logging.WARNING, log_to_driver=False, ignore_reinit_error=True)
#: the local runtime's shared-memory object store: tasks and results are small summaries
LOCAL_OBJECT_STORE_BYTES = 200 * 2**20


def _ray(loopback: bool = False):
    os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")  # no usage report leaves the machine
    if loopback and "ray" not in sys.modules:
        # a runtime of this machine's own listens on 127.0.0.1 (Ray would take the outward address)
        os.environ.setdefault("RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER", "0")
    try:
        import ray
    except ModuleNotFoundError:
        raise BadInput("--backend ray: Ray is not installed (pip install 'robotstadium[cluster]')") from None
    return ray


def _auth_hint() -> str:
    return "" if os.environ.get("RAY_AUTH_MODE") == "token" else (
        "; a cluster with token authentication (Ray's default for a head on this machine) needs "
        "RAY_AUTH_MODE=token and its token (`ray get-auth-token` on the head) in RAY_AUTH_TOKEN")


def _give_up(address: str) -> None:
    """The watchdog's end of a join that hangs: Ray's wait cannot be interrupted from Python."""
    print(f"error: --address {address}: something answers there, but no Ray cluster let this command join "
          f"within {JOIN_TIMEOUT_S:.0f} s{_auth_hint()}", file=sys.stderr, flush=True)
    os._exit(EXIT_BAD_INPUT)


def check_address(address: str) -> None:
    """A cluster's address must answer on TCP before Ray is asked to join it (Ray itself would
    retry for minutes): HOST:PORT, or `auto` (the cluster `ray start` last started here)."""
    if address == "auto":
        return
    host, sep, port = address.rpartition(":")
    if not sep or not host or not port.isdigit() or not 0 < int(port) < 65536:
        raise BadInput(f"--address must be HOST:PORT (the head's GCS port, e.g. 10.0.0.5:6379) or auto, "
                       f"got {address!r}")
    try:
        with socket.create_connection((host.strip("[]"), int(port)), timeout=CONNECT_TIMEOUT_S):
            pass
    except OSError as exc:
        raise BadInput(f"--address {address}: no Ray cluster answers there ({exc.strerror or exc})") from None


class RayBackend:
    """Without an address: a Ray runtime on this machine with `jobs` CPUs, started when the episodes
    start and stopped afterwards. With one: the cluster's, joined at once (before anything runs),
    and as many episodes in flight as it has CPUs (at least `jobs`)."""

    def __init__(self, jobs: int, address: str | None = None) -> None:
        self.jobs = jobs
        self.address = address
        if address is not None:
            check_address(address)  # first: it needs no Ray, and a dead address is known at once
        self.ray = _ray(loopback=address is None)  # Ray missing is bad input, found before anything runs
        self.cluster_window = self._join() if address is not None else None

    def _join(self) -> int:
        ray = self.ray
        # Ray waits minutes for a server that accepts connections but is no Ray cluster
        watchdog = threading.Timer(JOIN_TIMEOUT_S, _give_up, args=(self.address,))
        watchdog.daemon = True
        watchdog.start()
        try:
            ray.init(address=self.address, **RAY_OPTIONS)
        except (ConnectionError, RuntimeError, ray.exceptions.RayError) as exc:
            why = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
            raise BadInput(f"--address {self.address}: cannot join the Ray cluster there ({why}){_auth_hint()}") from None
        finally:
            watchdog.cancel()
        return max(self.jobs, int(ray.cluster_resources().get("CPU", self.jobs)))

    def _connect(self):
        if self.cluster_window is not None:
            return self.ray, self.cluster_window
        self.ray.init(address="local", num_cpus=self.jobs, include_dashboard=False,
                      object_store_memory=LOCAL_OBJECT_STORE_BYTES, **RAY_OPTIONS)
        return self.ray, self.jobs

    def run(self, tasks: Iterable[EpisodeTask], on_done: OnDone) -> None:
        ray, window = self._connect()
        remote = ray.remote(num_cpus=1, max_retries=0)(run_task)
        todo = iter(tasks)
        pending: dict = {}
        try:
            while True:
                while len(pending) < window and (task := next(todo, None)) is not None:
                    pending[remote.remote(task)] = task
                if not pending:
                    return
                ready, _ = ray.wait(list(pending), num_returns=1)
                for ref in ready:
                    task = pending.pop(ref)
                    key, summary = self._result(ray, ref, task)
                    on_done(key, summary)
        finally:
            for ref in pending:
                ray.cancel(ref, force=True)
            ray.shutdown()

    @staticmethod
    def _result(ray, ref, task: EpisodeTask) -> tuple[Hashable, dict]:
        try:
            return ray.get(ref)
        except ray.exceptions.RayError as exc:
            reason = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
            return task.key, error_summary(task.config.seed, f"worker died: {type(exc).__name__}: {reason}")


__all__ = ["RayBackend", "check_address", "CONNECT_TIMEOUT_S"]
