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
"""

from __future__ import annotations

import os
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
                     context: str | None = "spawn", vector_kwargs: dict[str, Any] | None = None,
                     **env_kwargs: Any) -> AsyncVectorEnv:
    """`num_envs` copies of `env_id` made with `env_kwargs`, in gymnasium's AsyncVectorEnv.

    `context` defaults to "spawn": a MuJoCo renderer's GL context does not survive a fork.
    `vector_kwargs` go to AsyncVectorEnv as they are (shared_memory, copy, autoreset_mode, ...).
    """
    if isinstance(num_envs, bool) or not isinstance(num_envs, int) or num_envs < 1:
        raise ValueError(f"num_envs must be a whole number >= 1, got {num_envs!r}")
    makers = [_MakeById(env_id, dict(env_kwargs)) for _ in range(num_envs)]
    return AsyncVectorEnv(pinned_factories(makers, pin_workers), context=context, **(vector_kwargs or {}))


__all__ = ["DEFAULT_ENV_ID", "PinnedFactory", "async_vector_env", "pinned_factories", "usable_cpus"]
