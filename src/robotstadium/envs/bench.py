"""What `robotstadium env-bench` measures: the environments' speed and the automaton's goal rate.

- nao_soccer_steps_per_s, nao_soccer_sim_rtf: NaoSoccer-v0 stepped with seeded random walk and
  head actions (no kicks: a kick is 3 s of keyframes, not the walk's cost), camera on, in this
  process; rtf is simulated seconds per wall second, rtf_cpu per CPU second of the process;
- vector_speedup_2: gymnasium's AsyncVectorEnv with 2 environments against one environment,
  and independent_speedup_2, the same two processes stepping by themselves: the machine's
  ceiling for two at once (bench_vector.py; `steps` environment steps a round, 5 rounds);
- joints_steps_per_s: NaoSoccerJoints-v0 at 50 Hz, the stand pose with noise, camera on;
  joints_steps_per_s_cpu per CPU second of the process;
- fsm_policy_goal_rate over fsm_policy_episodes seeded episodes (random start from the seed,
  the 180 s limit), FsmPolicy playing; played by `jobs` processes, a deterministic split.
"""

from __future__ import annotations

import multiprocessing
import os
import statistics
import time
from typing import Callable

import numpy as np

ENV_ID = "robotstadium/NaoSoccer-v0"
JOINTS_ID = "robotstadium/NaoSoccerJoints-v0"


def _make(env_id: str = ENV_ID, **kwargs):
    import gymnasium as gym

    import robotstadium.envs  # noqa: F401  (registers the ids in worker processes too)

    return gym.make(env_id, **kwargs)


def walking_actions(seed: int, count: int) -> list[dict]:
    """Seeded random walk and head actions that change every 1 s, no kicks."""
    rng = np.random.default_rng(seed)
    actions = []
    for k in range(count):
        if k % 10 == 0:
            walk = rng.uniform(-1, 1, 3).astype(np.float32)
            walk[0] = abs(walk[0])  # mostly forwards, as a soccer player walks
            head = rng.uniform(-1, 1, 2).astype(np.float32)
            camera = int(rng.integers(0, 2))
        actions.append({"walk": walk, "head": head, "camera": camera, "kick": 0})
    return actions


def _speed_env():
    return _make(time_limit_s=3600.0, robot_pose=(-2.0, 0.0, 0.0), ball_xy=(1.0, 1.0))


def _run_single(env, actions: list[dict], seed: int) -> tuple[float, float, float]:
    """(wall s, this process's CPU s, simulated s) of stepping through `actions`."""
    t0, cpu0 = time.perf_counter(), time.process_time()
    for action in actions:
        *_, terminated, truncated, _ = env.step(action)
        if terminated or truncated:  # a goal by chance: play on from a new start
            env.reset(seed=seed)
    return time.perf_counter() - t0, time.process_time() - cpu0, len(actions) * env.unwrapped.decision_period_s


def soccer_speed(steps: int, seed: int) -> dict:
    env = _speed_env()
    env.reset(seed=seed)
    actions = walking_actions(seed, steps)
    env.step(actions[0])  # the first step pays for compiled kernels and the camera's context
    wall, cpu, sim_s = _run_single(env, actions, seed)
    env.close()
    # rtf_cpu: simulated seconds per CPU second of this process, what an idle core would give
    return {"nao_soccer_steps_per_s": round(steps / wall, 2), "nao_soccer_sim_rtf": round(sim_s / wall, 2),
            "nao_soccer_sim_rtf_cpu": round(sim_s / cpu, 2)}


def joints_speed(steps: int, seed: int) -> dict:
    from robotstadium.envs.nao_soccer_joints import STAND_ACTION

    env = _make(JOINTS_ID, time_limit_s=3600.0, robot_pose=(-2.0, 0.0, 0.0), ball_xy=(1.0, 1.0))
    env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    actions = [np.clip(STAND_ACTION + rng.normal(0, 0.02, STAND_ACTION.shape), -1, 1).astype(np.float32)
               for _ in range(steps)]
    env.step(actions[0])
    t0, cpu0 = time.perf_counter(), time.process_time()
    for action in actions:
        *_, terminated, truncated, _ = env.step(action)
        if terminated or truncated:
            env.reset(seed=seed)
    wall, cpu = time.perf_counter() - t0, time.process_time() - cpu0
    env.close()
    return {"joints_steps_per_s": round(steps / wall, 2), "joints_steps_per_s_cpu": round(steps / cpu, 2)}


def _fsm_episodes(seeds: list[int]) -> list[dict]:
    from robotstadium.envs.fsm_policy import FsmPolicy, play_episode

    env = _make()
    policy = FsmPolicy.for_env(env)
    results = [play_episode(env, policy, seed) for seed in seeds]
    env.close()
    return results


def fsm_goal_rate(episodes: int, seed: int, jobs: int, log: Callable[[str], None]) -> dict:
    seeds = [seed + k for k in range(episodes)]
    chunks = [seeds[j::jobs] for j in range(jobs) if seeds[j::jobs]]
    t0 = time.perf_counter()
    if len(chunks) == 1:
        results = _fsm_episodes(chunks[0])
    else:
        with multiprocessing.get_context("spawn").Pool(len(chunks)) as pool:
            results = [r for part in pool.map(_fsm_episodes, chunks) for r in part]
    results.sort(key=lambda r: r["seed"])
    for r in results:
        log(f"fsm seed {r['seed']}: {r['outcome']} at {r['sim_time_s']} s, {r['falls']} falls")
    goals = [r for r in results if r["outcome"] == "goal"]
    times = [r["time_to_goal_s"] for r in goals]
    return {
        "fsm_policy_goal_rate": round(len(goals) / len(results), 3),
        "fsm_policy_episodes": len(results),
        "fsm_policy_own_goals": sum(r["outcome"] == "own_goal" for r in results),
        "fsm_policy_time_to_goal_s_median": round(statistics.median(times), 2) if times else None,
        "fsm_policy_falls_per_episode": round(sum(r["falls"] for r in results) / len(results), 2),
        "fsm_policy_failed_seeds": [r["seed"] for r in results if r["outcome"] != "goal"],
        "fsm_policy_wall_s": round(time.perf_counter() - t0, 1),
    }


SECTIONS = ("speed", "vector", "joints", "fsm")


def run_env_bench(sections: tuple[str, ...] = SECTIONS, steps: int = 300, episodes: int = 20, seed: int = 0,
                  jobs: int = 2, log: Callable[[str], None] = lambda _: None) -> dict:
    from robotstadium.stadium.bench import _cpu_counters, steal_share

    counters = _cpu_counters()
    out: dict = {}
    if "speed" in sections or "vector" in sections:
        log("NaoSoccer-v0 speed")
        out.update(soccer_speed(steps, seed))
    if "vector" in sections:
        from robotstadium.envs.bench_vector import vector_speedup

        log("AsyncVectorEnv with 2 environments, and 2 processes stepping by themselves")
        out.update(vector_speedup(steps, seed))
    if "joints" in sections:
        log("NaoSoccerJoints-v0 speed")
        out.update(joints_speed(5 * steps, seed))
    if "fsm" in sections:
        log(f"FsmPolicy, {episodes} episodes")
        out.update(fsm_goal_rate(episodes, seed, jobs, log))
    out["cpu_steal_share"] = steal_share(counters, _cpu_counters())
    out["load_average_1min"] = round(os.getloadavg()[0], 2)  # 5 engineers may share the 2 cores
    return out


__all__ = ["SECTIONS", "run_env_bench", "walking_actions"]
