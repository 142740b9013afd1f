"""What two environments at once give against one: gymnasium's AsyncVectorEnv, and the machine's ceiling.

Rounds of measurements, alternately (the load of a shared machine drifts within
minutes, and the median of the rounds' ratios is fairer than one long pair):
- single: one environment stepping by itself in a spawned process of its own, as the workers do
  (stepped in this process, which holds the vectors, it had used more CPU a step than each of two
  independent workers at once: independent_speedup_2 came out above 2), before and after each
  round's vectors, the mean of the two;
- vector: gymnasium's AsyncVectorEnv (defaults: shared memory, copied observations, autoreset)
  with 2 environments, one worker process each, one vector step per batch of 2 actions, as
  `envs.async_vector_env` makes it: each worker polls its pipe for up to 5 ms before it sleeps
  (`envs.vector`); `vector_speedup_2_gymnasium_worker` the same with gymnasium's own worker, and
  `vector_speedup_2_pinned` with each worker kept on its own core (`pin_workers=True`), stepped
  in the same rounds;
- independent: the same two worker processes each stepping its own environment through the
  round's actions by itself (one `call`, no message per step): what two processes at once give on
  this machine without any vectoriser, the ceiling of `vector_speedup_2`.

vector_speedup_2 and independent_speedup_2 are environment steps per wall second against the
single's; the `_cpu` figures are 2 x (CPU s per environment step of the single) / (CPU s per
environment step of the two at once, for the vector its workers and the main process from /proc):
what two idle cores would give. The cpu_ms_per_env_step_* figures say where the CPU goes: the
independent's above the single's is what two processes running at once cost each other (shared
caches, the host's cores); the vector workers' above the independent's is the vectoriser's work in
the workers (the observation into shared memory, the pipe, waking up), the main's its own share.
vector_over_independent: the median of the rounds' vector / independent, the vectoriser's share.

vector_overhead_ms_per_step: the AsyncVectorEnv's own wall time per vector step, measured with two
no-op environments of NaoSoccer-v0's spaces (a fresh observation each step, empty info): the
fixed cost an environment step of T ms pays, speed-up at most 2 T / (T + overhead) on idle cores.
"""

from __future__ import annotations

import os
import statistics
import time

import gymnasium as gym
import numpy as np
from gymnasium.vector import AsyncVectorEnv

from robotstadium.envs.vector import DEFAULT_POLL_S, pinned_factories, polling_worker


class _BenchEnv(gym.Wrapper):
    """The speed environment, which can also play a list of actions by itself (the independent rounds)."""

    def play(self, actions: list[dict], seed: int) -> tuple[float, float]:
        """(wall s, CPU s of this process) of stepping through `actions`."""
        if self.env.unwrapped._needs_reset:  # the vector's last step ended an episode (its autoreset is due)
            self.env.reset(seed=seed)
        t0, cpu0 = time.perf_counter(), time.process_time()
        for action in actions:
            *_, terminated, truncated, _ = self.env.step(action)
            if terminated or truncated:  # a goal by chance: play on from a new start
                self.env.reset(seed=seed)
        return time.perf_counter() - t0, time.process_time() - cpu0


class _NoOpSoccerEnv(gym.Env):
    """NaoSoccer-v0's spaces, nothing simulated: what is left of a vector step is the vectoriser's."""

    def __init__(self) -> None:
        from robotstadium.envs.observations import observation_space
        from robotstadium.envs.skills import action_space

        self.observation_space, self.action_space = observation_space(), action_space()
        self._obs = self.observation_space.sample()

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        return {k: np.copy(v) for k, v in self._obs.items()}, {}

    def step(self, action):
        return {k: np.copy(v) for k, v in self._obs.items()}, 0.0, False, False, {}


def _vector(make, pin_workers: bool, poll_s: float = DEFAULT_POLL_S):
    return AsyncVectorEnv(pinned_factories([make, make], pin_workers), context="spawn", worker=polling_worker(poll_s))


def vector_overhead_ms(steps: int, seed: int, rounds: int = 3, pin_workers: bool = False,
                       poll_s: float = DEFAULT_POLL_S) -> float:
    """Median over rounds of the wall ms per vector step of AsyncVectorEnv over two no-op envs."""
    from robotstadium.envs.bench import walking_actions

    envs = _vector(_NoOpSoccerEnv, pin_workers, poll_s)
    batch = [{k: np.stack([a[k]] * 2) for k in a} for a in walking_actions(seed, steps)]
    walls = []
    try:
        envs.reset(seed=seed)
        envs.step(batch[0])
        for _ in range(rounds):
            t0 = time.perf_counter()
            for action in batch:
                envs.step(action)
            walls.append(1e3 * (time.perf_counter() - t0) / steps)
    finally:
        envs.close()
    return round(statistics.median(walls), 4)


def bench_env() -> _BenchEnv:
    from robotstadium.envs.bench import _speed_env

    return _BenchEnv(_speed_env())


def processes_cpu_s(pids: list[int]) -> float | None:
    """User + system CPU seconds of other processes so far (Linux /proc; None elsewhere)."""
    total = 0.0
    for pid in pids:
        try:
            with open(f"/proc/{pid}/stat") as f:
                fields = f.read().rsplit(")", 1)[1].split()  # after the command's name, which may hold spaces
        except OSError:
            return None
        total += (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")  # utime, stime
    return total


def _median(values: list[float], digits: int) -> float | None:
    return round(statistics.median(values), digits) if values else None


def vector_speedup(steps: int, seed: int, rounds: int = 5) -> dict:
    """`rounds` rounds of `steps` environment steps for each of single, vector and independent."""
    from robotstadium.envs.bench import walking_actions

    single = AsyncVectorEnv([bench_env], context="spawn")  # only its `play` calls: one message a round
    single.reset(seed=seed)
    envs, pinned, plain = _vector(bench_env, False), _vector(bench_env, True), _vector(bench_env, False, poll_s=0)
    vectors = {"vector": envs, "pinned": pinned, "plain": plain}
    actions = walking_actions(seed, steps * rounds + 1)
    batch = [{k: np.stack([a[k]] * 2) for k in a} for a in actions]
    got: dict[str, list[float]] = {k: [] for k in ("vector", "independent", "vector_cpu", "independent_cpu",
                                                   "rate", "ms_single", "ms_workers", "ms_main", "ms_independent",
                                                   "vector_over_independent", "pinned", "plain")}
    try:
        for vector in vectors.values():
            vector.reset(seed=seed)
            vector.step(batch[0])  # the first step pays for compiled kernels and the camera's context
        single.call("play", actions[:1], seed)
        workers = [p.pid for p in envs.processes]
        for k in range(rounds):
            chunk = slice(1 + k * steps, 1 + (k + 1) * steps)
            (wall_single, cpu_single), = single.call("play", actions[chunk], seed)
            walls: dict[str, float] = {}
            names = list(vectors)
            for name in names[k % 3:] + names[:k % 3]:  # a rotating order: the host's speed drifts within a round
                if name == "vector":
                    cpu0, workers0 = time.process_time(), processes_cpu_s(workers)
                t0 = time.perf_counter()
                for action in batch[chunk]:
                    vectors[name].step(action)
                walls[name] = time.perf_counter() - t0
                if name == "vector":
                    cpu_main, workers1 = time.process_time() - cpu0, processes_cpu_s(workers)
            played = envs.call("play", actions[chunk], seed)
            (wall_after, cpu_after), = single.call("play", actions[chunk], seed)
            wall_single, cpu_single = 0.5 * (wall_single + wall_after), 0.5 * (cpu_single + cpu_after)
            for name, wall in walls.items():
                got[name].append(2 * wall_single / wall)
            wall_independent = max(wall for wall, _ in played)
            cpu_independent = sum(cpu for _, cpu in played)
            got["rate"].append(2 * steps / walls["vector"])
            got["vector_over_independent"].append(wall_independent / walls["vector"])
            got["independent"].append(2 * wall_single / wall_independent)
            got["independent_cpu"].append(2 * (2 * cpu_single) / max(cpu_independent, 1e-9))
            got["ms_single"].append(1e3 * cpu_single / steps)
            got["ms_independent"].append(1e3 * cpu_independent / (2 * steps))
            got["ms_main"].append(1e3 * cpu_main / (2 * steps))
            if workers0 is not None and workers1 is not None:
                cpu_vector = workers1 - workers0 + cpu_main
                got["vector_cpu"].append(2 * (2 * cpu_single) / max(cpu_vector, 1e-9))
                got["ms_workers"].append(1e3 * (workers1 - workers0) / (2 * steps))
    finally:
        for vector in vectors.values():
            vector.close()
        single.close()
    complete = len(got["vector_cpu"]) == rounds
    return {"vector_2_steps_per_s": _median(got["rate"], 2),
            "vector_speedup_2": _median(got["vector"], 3),
            "vector_speedup_2_rounds": [round(r, 3) for r in got["vector"]],
            "vector_speedup_2_pinned": _median(got["pinned"], 3),
            "vector_speedup_2_gymnasium_worker": _median(got["plain"], 3),
            "vector_speedup_2_gymnasium_worker_rounds": [round(r, 3) for r in got["plain"]],
            "vector_speedup_2_cpu": _median(got["vector_cpu"], 3) if complete else None,
            "independent_speedup_2": _median(got["independent"], 3),
            "independent_speedup_2_rounds": [round(r, 3) for r in got["independent"]],
            "independent_speedup_2_cpu": _median(got["independent_cpu"], 3),
            "vector_over_independent": _median(got["vector_over_independent"], 3),
            "vector_steps_per_round": steps,
            "vector_overhead_ms_per_step": vector_overhead_ms(1000, seed),
            "vector_overhead_ms_per_step_pinned": vector_overhead_ms(1000, seed, pin_workers=True),
            "vector_overhead_ms_per_step_gymnasium_worker": vector_overhead_ms(1000, seed, poll_s=0),
            "cpu_ms_per_env_step_single": _median(got["ms_single"], 3),
            "cpu_ms_per_env_step_independent": _median(got["ms_independent"], 3),
            "cpu_ms_per_env_step_vector_workers": _median(got["ms_workers"], 3) if complete else None,
            "cpu_ms_per_env_step_vector_main": _median(got["ms_main"], 3)}


__all__ = ["bench_env", "processes_cpu_s", "vector_overhead_ms", "vector_speedup"]
