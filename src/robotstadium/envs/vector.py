"""Several environments at once: gymnasium's AsyncVectorEnv, each worker process on one core if asked.

    envs = async_vector_env(2, time_limit_s=60.0)          # NaoSoccer-v0, two workers
    envs = async_vector_env(4, env_id="robotstadium/NaoSoccerJoints-v0", pin_workers=True)

Why pinning is offered: a vector step is a barrier (the main process sends both actions, waits
for both results), and a worker woken on another core than its last one starts with cold caches.
Measured on this 2-core VM (`robotstadium env-bench --sections vector --json`, pinned and
unpinned vectors stepped in the same rounds), it does not settle it: vector_speedup_2 pinned
against unpinned 1.371 / 0.759, 0.963 / 1.059 and 1.26 / 1.166 in three runs with the host's
steal at 6 %, 24 % and 0.1 %. So gymnasium's plain behaviour is the default and pinning an option
(`pin_workers=True`): worker i keeps to core i modulo the cores this process may use; the main
process, which mostly waits, stays free. Where the platform has no `os.sched_setaffinity`
(macOS, Windows) pinning is skipped.

Why the workers poll before they sleep (`poll_s`, 5 ms by default): in lockstep, a worker that
blocks on its pipe between steps comes back slower. Measured here, one worker stepping NaoSoccer-v0
used 4.3 CPU ms a step against 3.5 ms stepping by itself, and two vector workers 5.6-6.5 ms against
3.7-4.0 ms for the same two processes stepping independently (the VM's idle vCPU loses its core
and its caches). So each worker polls its pipe for up to `poll_s`, yielding its core to anything
else that wants it, and only then blocks; gymnasium's own worker then reads the command as
usual (`worker=` is AsyncVectorEnv's hook for this). Two runs of 8 rounds of 300 steps, the four
vectors in a shuffled order each round: vector_speedup_2 median 1.30 and 1.18 with gymnasium's
worker, 1.36 / 1.48 / 1.32 and 1.30 / 1.32 / 1.36 polling 2 / 5 / 10 ms (5 ms ahead of
gymnasium's in 7 and 6 of the 8 rounds); with the single environment in a process of its own,
env-bench 1.463 against 1.268 (5 of 5 rounds), a scratch run 1.21 against 1.20 (5 of 8): a small
gain, and never a loss beyond the host's noise. `poll_s=0` is gymnasium's worker unchanged.
"""

from __future__ import annotations

import os
import time
from typing import Any, Callable

import gymnasium as gym
from gymnasium.vector import AsyncVectorEnv

DEFAULT_ENV_ID = "robotstadium/NaoSoccer-v0"


def usable_cpus() -> list[int]:
    """The cores this process may run on, in order (all of them where affinity is unknown)."""
    if hasattr(os, "sched_getaffinity"):
        return sorted(os.sched_getaffinity(0))
    return list(range(os.cpu_count() or 1))


class PinnedFactory:
    """A picklable environment factory that first keeps its worker process on one core.

    AsyncVectorEnv also calls the first factory in the main process, for a dummy environment
    whose spaces it reads: there nothing is pinned, or the main process would keep to core 0.
    """

    def __init__(self, cpu: int | None, make: Callable[[], gym.Env]) -> None:
        self.cpu, self.make, self.parent_pid = cpu, make, os.getpid()

    def __call__(self) -> gym.Env:
        if self.cpu is not None and hasattr(os, "sched_setaffinity") and os.getpid() != self.parent_pid:
            os.sched_setaffinity(0, {self.cpu})
        return self.make()


DEFAULT_POLL_S = 0.005


class _PollingPipe:
    """A worker's end of the pipe whose recv polls for up to `poll_s`, yielding, before it blocks."""

    def __init__(self, connection, poll_s: float) -> None:
        self._connection, self._poll_s = connection, poll_s

    def recv(self):
        connection = self._connection
        if not connection.poll(0):
            until = time.perf_counter() + self._poll_s
            while not connection.poll(0) and time.perf_counter() < until:
                os.sched_yield()
        return connection.recv()

    def __getattr__(self, name: str):
        return getattr(self._connection, name)


class PollingWorker:
    """AsyncVectorEnv's `worker=`: gymnasium's own worker, reading its commands through a _PollingPipe."""

    def __init__(self, poll_s: float = DEFAULT_POLL_S) -> None:
        if not (isinstance(poll_s, (int, float)) and 0.0 < poll_s < 1.0):
            raise ValueError(f"poll_s must be a number of seconds between 0 and 1, got {poll_s!r}")
        self.poll_s = float(poll_s)

    def __call__(self, index, env_fn, pipe, parent_pipe, shared_memory, error_queue, autoreset_mode, semaphore):
        from gymnasium.vector.async_vector_env import _async_worker

        return _async_worker(index, env_fn, _PollingPipe(pipe, self.poll_s), parent_pipe, shared_memory,
                             error_queue, autoreset_mode, semaphore)


def polling_worker(poll_s: float) -> PollingWorker | None:
    """The worker for AsyncVectorEnv: None (gymnasium's own) when poll_s is 0."""
    return None if poll_s == 0 else PollingWorker(poll_s)


class _MakeById:
    """`gymnasium.make(env_id, **kwargs)`, picklable for spawned workers."""

    def __init__(self, env_id: str, kwargs: dict[str, Any]) -> None:
        self.env_id, self.kwargs = env_id, kwargs

    def __call__(self) -> gym.Env:
        import robotstadium.envs  # noqa: F401  (registers the ids in a spawned worker)

        return gym.make(self.env_id, **self.kwargs)


def pinned_factories(makers: list[Callable[[], gym.Env]], pin_workers: bool = True) -> list[PinnedFactory]:
    """One factory per maker, worker i on core i modulo the usable cores (or unpinned)."""
    cpus = usable_cpus()
    return [PinnedFactory(cpus[i % len(cpus)] if pin_workers else None, make) for i, make in enumerate(makers)]


def async_vector_env(num_envs: int = 2, *, env_id: str = DEFAULT_ENV_ID, pin_workers: bool = False,
                     poll_s: float = DEFAULT_POLL_S, context: str | None = "spawn",
                     vector_kwargs: dict[str, Any] | None = None, **env_kwargs: Any) -> AsyncVectorEnv:
    """`num_envs` copies of `env_id` made with `env_kwargs`, in gymnasium's AsyncVectorEnv.

    `poll_s`: how long a worker polls for its next command before it sleeps (0: gymnasium's worker).
    `context` defaults to "spawn": a MuJoCo renderer's GL context does not survive a fork.
    `vector_kwargs` go to AsyncVectorEnv as they are (shared_memory, copy, autoreset_mode, ...).
    """
    if isinstance(num_envs, bool) or not isinstance(num_envs, int) or num_envs < 1:
        raise ValueError(f"num_envs must be a whole number >= 1, got {num_envs!r}")
    worker = polling_worker(poll_s)
    makers = [_MakeById(env_id, dict(env_kwargs)) for _ in range(num_envs)]
    return AsyncVectorEnv(pinned_factories(makers, pin_workers), context=context, worker=worker,
                          **(vector_kwargs or {}))


__all__ = ["DEFAULT_ENV_ID", "DEFAULT_POLL_S", "PinnedFactory", "PollingWorker", "async_vector_env", "pinned_factories",
           "polling_worker", "usable_cpus"]
