"""How hard a shove topples the robot: the `pushes` section of `robotstadium motion-bench`.

A robot standing or walking forwards (every other trial) gets a 0.1 s push on the torso in a
seeded random direction after 3 s, and is judged 3 s later from ground truth. The evaluation's
`--disturb` push range is chosen from this table: a shove that *may* topple the robot.
"""

from __future__ import annotations

import math
from typing import Callable

import numpy as np

from robotstadium.motion.engine import MotionEngine
from robotstadium.representations import MotionRequest
from robotstadium.stadium.simulation import Placement, Simulation, StadiumConfig

PUSH_DURATION_S = 0.1
FORCES_N = (10.0, 15.0, 20.0, 25.0, 30.0, 35.0)


def start_trial(sim: Simulation, seed: int, walking: bool) -> tuple[list, MotionEngine, MotionRequest]:
    """A robot in the own half, standing or walking forwards: its frames, engine and request."""
    frames = sim.reset(seed, [Placement(-1.0, 0.0, 0.0)])
    engine = MotionEngine()
    engine.reset(frames[0])
    request = MotionRequest(kind="walk", vx_mps=0.2, request_id=1) if walking else MotionRequest(request_id=1)
    return frames, engine, request


def shove(sim: Simulation, force_n: float, angle_rad: float) -> None:
    """A horizontal push on the torso, PUSH_DURATION_S long, towards angle_rad (field frame)."""
    sim.push(0, (force_n * math.cos(angle_rad), force_n * math.sin(angle_rad), 0.0), PUSH_DURATION_S)


def push_topples(sim: Simulation, seed: int, force_n: float, angle_rad: float, walking: bool,
                 before_s: float = 3.0, after_s: float = 3.0) -> bool:
    frames, engine, request = start_trial(sim, seed, walking)
    ticks_before = int(round(before_s / sim.config.control_timestep_s))
    ticks_after = int(round(after_s / sim.config.control_timestep_s))
    for k in range(ticks_before + ticks_after):
        if k == ticks_before:
            shove(sim, force_n, angle_rad)
        command, _ = engine.step(frames[0], request)
        frames = sim.step([command])
    return not sim.truth().robots[0].upright


def bench_pushes(seed: int, trials: int, log: Callable[[str], None] = lambda s: None) -> dict:
    sim = Simulation(StadiumConfig())
    rng = np.random.default_rng(seed)
    shares = {}
    for force in FORCES_N:
        fell = sum(push_topples(sim, seed * 1000 + k, force, float(rng.uniform(-math.pi, math.pi)), walking=k % 2 == 0)
                   for k in range(trials))
        shares[f"{force:.0f}"] = round(fell / trials, 3)
        log(f"push {force:.0f} N for {PUSH_DURATION_S} s: {fell}/{trials} toppled")
    return {"push_trials_per_force": trials, "push_duration_s": PUSH_DURATION_S, "push_topple_share_by_force_n": shares}
