"""A simulation's whole state, saved and put back: for tuning tools and tests, never for play.

Tuning a get-up from many lying starts costs a shove and a fall per start and candidate; from a
saved state each candidate plays only the motion. What is saved is everything `Simulation.step`
reads: MuJoCo's physics and controls, the servo set-points and stiffness, the clock and the
sensor-noise stream. Putting a state back is a reset (like `Simulation.reset`), not a motion.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass

import mujoco
import numpy as np

from robotstadium.stadium.simulation import Simulation

_STATE = mujoco.mjtState.mjSTATE_FULLPHYSICS | mujoco.mjtState.mjSTATE_CTRL


@dataclass(frozen=True, eq=False)
class SimSnapshot:
    physics: np.ndarray
    time_s: float
    set_points_rad: np.ndarray
    stiffness: np.ndarray
    noise_state: dict


def snapshot(sim: Simulation) -> SimSnapshot:
    physics = np.empty(mujoco.mj_stateSize(sim.model, _STATE))
    mujoco.mj_getState(sim.model, sim.data, physics, _STATE)
    return SimSnapshot(physics, sim.time_s, sim._ctrl_target.copy(), sim._stiffness.copy(),
                       copy.deepcopy(sim.rng.bit_generator.state))


def restore(sim: Simulation, snap: SimSnapshot) -> None:
    """Put the simulation back in the saved state (same model; pushes in flight are dropped)."""
    mujoco.mj_setState(sim.model, sim.data, snap.physics, _STATE)
    sim.time_s = snap.time_s
    sim._ctrl_target = snap.set_points_rad.copy()
    sim._stiffness = snap.stiffness.copy()
    sim._set_gains(sim._stiffness)
    sim.rng.bit_generator.state = copy.deepcopy(snap.noise_state)
    sim._pushes = []
    mujoco.mj_forward(sim.model, sim.data)
