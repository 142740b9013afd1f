"""Measured speed of the stadium (`robotstadium bench`): figures are measured here, never asserted."""

from __future__ import annotations

import os
import statistics
import time

import robotstadium.stadium.mujoco_gl  # noqa: F401  (the OpenGL backend, before mujoco)
import mujoco
import numpy as np

from robotstadium import nao
from robotstadium.nao import STAND_POSE_RAD
from robotstadium.representations import ActuatorCommand
from robotstadium.stadium.simulation import Placement, Simulation, StadiumConfig


def _stand(cameras: tuple[str, ...]) -> ActuatorCommand:
    return ActuatorCommand(STAND_POSE_RAD.copy(), np.ones(nao.JOINT_COUNT), cameras)


def raw_step_rtf(sim_seconds: float = 4.0) -> float:
    sim = Simulation(StadiumConfig())
    sim.reset(0, [Placement(0.0, 0.0, 0.0)])
    steps = int(sim_seconds / sim.model.opt.timestep)
    t0 = time.perf_counter()
    for _ in range(steps):
        mujoco.mj_step(sim.model, sim.data)
    return sim_seconds / (time.perf_counter() - t0)


def sim_rtf(robot_count: int, sim_seconds: float = 4.0, cameras: tuple[str, ...] = ("CameraTop",)) -> float:
    sim = Simulation(StadiumConfig.for_robots(robot_count))
    sim.reset(0, [Placement(-2.0 + 0.8 * i, (-1) ** i * 0.5, 0.0) for i in range(robot_count)])
    commands = [_stand(cameras)] * robot_count
    sim.step(commands)  # the first frame creates the GL context: not part of the measurement
    ticks = int(sim_seconds / sim.config.control_timestep_s)
    t0 = time.perf_counter()
    for _ in range(ticks):
        sim.step(commands)
    return sim_seconds / (time.perf_counter() - t0)


def render_ms(count: int = 100) -> float:
    sim = Simulation(StadiumConfig())
    sim.reset(0, [Placement(0.0, 0.0, 0.0)])
    sim.render_camera(0)
    times = []
    for _ in range(count):
        t0 = time.perf_counter()
        sim.render_camera(0)
        times.append((time.perf_counter() - t0) * 1000)
    return statistics.median(times)


def _cpu_counters() -> list[int] | None:
    """user, nice, system, idle, iowait, irq, softirq, steal (Linux's /proc/stat), or None."""
    try:
        with open("/proc/stat") as f:
            return [int(v) for v in f.readline().split()[1:9]]
    except (OSError, ValueError):
        return None


def steal_share(before: list[int] | None, after: list[int] | None) -> float | None:
    """The share of CPU time the hypervisor gave to other machines meanwhile: on a shared virtual
    machine the same code runs slower when this is high, so the figures say under what load."""
    if before is None or after is None:
        return None
    delta = [a - b for a, b in zip(after, before)]
    total = sum(delta)
    return round(delta[7] / total, 3) if total > 0 else None


def run_bench(sim_seconds: float = 4.0, progress=None) -> dict:
    parts = [
        ("raw_step_rtf", lambda: raw_step_rtf(sim_seconds)),
        ("sim_rtf_1robot_nocamera", lambda: sim_rtf(1, sim_seconds, ())),
        ("sim_rtf_1robot_camera", lambda: sim_rtf(1, sim_seconds)),
        ("sim_rtf_6robots_camera", lambda: sim_rtf(6, sim_seconds)),
        ("render_ms_160x120", render_ms),
    ]
    out: dict = {}
    counters = _cpu_counters()
    for name, fn in parts:
        if progress:
            progress(name)
        out[name] = round(fn(), 3)
    sim = Simulation(StadiumConfig())
    out["robot_joint_count"] = nao.JOINT_COUNT
    out["robot_hinge_joints_incl_slaved"] = sum(
        1 for j in range(sim.model.njnt)
        if sim.model.jnt_type[j] == mujoco.mjtJoint.mjJNT_HINGE
        and (mujoco.mj_id2name(sim.model, mujoco.mjtObj.mjOBJ_JOINT, j) or "").startswith("r0_")
    )
    out["robot_mass_kg"] = round(float(sum(sim.model.body_mass[b] for b in sim._robot_bodies[0])), 4)
    out["rtf_camera_share_of_raw"] = round(out["sim_rtf_1robot_camera"] / out["raw_step_rtf"], 3)
    out["gl_backend"] = os.environ.get("MUJOCO_GL")
    out["cpu_steal_share"] = steal_share(counters, _cpu_counters())
    out["load_average_1min"] = round(os.getloadavg()[0], 2)
    return out
