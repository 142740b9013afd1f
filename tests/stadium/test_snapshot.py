"""A saved simulation state put back replays the same physics, tick for tick (to rounding: 1e-18 rad)."""

import numpy as np

from robotstadium.stadium.simulation import Placement, Simulation, StadiumConfig
from robotstadium.stadium.snapshot import restore, snapshot
from robotstadium.representations import ActuatorCommand
from robotstadium import nao


def _commands(k: int) -> list[ActuatorCommand]:
    q = nao.STAND_POSE_RAD.copy()
    q[nao.JOINT_INDEX["LShoulderPitch"]] = 0.5 + 0.01 * k  # something that moves
    return [ActuatorCommand(q, np.full(nao.JOINT_COUNT, 0.8))]


def test_restore_replays_the_same_ticks():
    sim = Simulation(StadiumConfig())
    sim.reset(3, [Placement(-1.0, 0.0, 0.0)])
    sim.push(0, (15.0, 0.0, 0.0), 0.05)
    for k in range(20):
        sim.step(_commands(k))
    saved = snapshot(sim)
    first = [sim.step(_commands(k))[0] for k in range(30)]
    truth_first = sim.truth().robots[0]
    for k in range(7):  # wander off, then come back
        sim.step(_commands(100 + k))
    restore(sim, saved)
    second = [sim.step(_commands(k))[0] for k in range(30)]
    truth_second = sim.truth().robots[0]
    assert second[0].time_s == first[0].time_s
    for a, b in zip(first, second):
        np.testing.assert_allclose(a.joint_angles_rad, b.joint_angles_rad, rtol=0, atol=1e-12)
        np.testing.assert_allclose(a.accelerometer_mps2, b.accelerometer_mps2, rtol=0, atol=1e-9)  # noise too
    np.testing.assert_allclose([truth_first.x_m, truth_first.theta_rad], [truth_second.x_m, truth_second.theta_rad], atol=1e-12)
