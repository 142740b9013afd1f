"""The compiled tick kernels give exactly what the NumPy code they replace gave, and skipping the
contact lists of ticks where nothing can touch changes no contact the referee reads."""

from __future__ import annotations

import numpy as np
import pytest

from robotstadium import nao
from robotstadium.motion.poses import STAND_POSE_RAD
from robotstadium.representations import ActuatorCommand
from robotstadium.stadium import contacts as contacts_module
from robotstadium.stadium import tick_kernels as k
from robotstadium.stadium.simulation import Placement, Simulation, StadiumConfig

LOW, HIGH = nao.JOINT_LOWER_RAD - 1e-6, nao.JOINT_UPPER_RAD + 1e-6
MAX_DELTA = nao.JOINT_MAX_SPEED_RADPS * 0.002


def _numpy_ramp(start, desired, substeps):
    target, out = start.copy(), []
    for _ in range(substeps):
        target += np.minimum(np.maximum(desired - target, -MAX_DELTA), MAX_DELTA)
        out.append(target.copy())
    return np.array(out)


@pytest.mark.parametrize("robots", [1, 3])
def test_the_ramp_is_bit_for_bit_numpys(robots):
    rng = np.random.default_rng(robots)
    for _ in range(200):
        start = rng.uniform(LOW, HIGH, (robots, nao.JOINT_COUNT))
        # far targets (the ramp limits them), near ones (reached at once) and equal ones
        desired = start + rng.choice([-1.0, 1.0, 0.0], start.shape) * rng.uniform(0, 0.2, start.shape)
        out = np.empty((5, robots, nao.JOINT_COUNT))
        k.ramp_set_points(start, desired, MAX_DELTA, out)
        assert out.tobytes() == _numpy_ramp(start, desired, 5).tobytes()


def _numpy_flags(desired, stiffness, last, set_points, pushing):
    flags = 0
    if not ((desired >= LOW).all() and (desired <= HIGH).all()):
        flags |= k.BAD_TARGET
    if not ((stiffness >= 0.0).all() and (stiffness <= 1.0).all()):
        flags |= k.BAD_STIFFNESS
    if not (stiffness == last).all():
        flags |= k.STIFFNESS_CHANGED
    if not pushing and (np.abs(desired - set_points) <= MAX_DELTA).all():
        flags |= k.STEADY
    return flags


def test_the_command_checks_are_numpys():
    rng = np.random.default_rng(3)
    shape = (2, nao.JOINT_COUNT)
    seen = set()
    for trial in range(400):
        set_points = rng.uniform(LOW, HIGH, shape)
        desired = set_points + rng.uniform(-1, 1, shape) * rng.choice([1e-4, 0.02, 3.0])
        stiffness = rng.choice([0.0, 0.5, 1.0], shape)
        last = stiffness.copy() if trial % 2 else rng.choice([0.0, 1.0], shape)
        if trial % 7 == 0:
            desired[rng.integers(2), rng.integers(nao.JOINT_COUNT)] = np.nan
        if trial % 11 == 0:
            stiffness[rng.integers(2), rng.integers(nao.JOINT_COUNT)] = rng.choice([np.nan, -0.1, 1.5])
        for pushing in (False, True):
            flags = k.check_commands(desired, stiffness, last, set_points, LOW, HIGH, MAX_DELTA, pushing)
            assert flags == _numpy_flags(desired, stiffness, last, set_points, pushing)
            seen.add(flags)
    assert {k.BAD_TARGET, k.BAD_STIFFNESS, k.STIFFNESS_CHANGED, k.STEADY} <= {f & b for f in seen for b in (1, 2, 4, 8)}


def test_all_finite():
    assert k.all_finite(np.array([0.0, -1e300, 1e300]))
    for bad in (np.nan, np.inf, -np.inf):
        assert not k.all_finite(np.array([0.0, bad, 1.0]))


STAND = ActuatorCommand(STAND_POSE_RAD.copy(), np.ones(nao.JOINT_COUNT), ())
LIMP = ActuatorCommand(STAND_POSE_RAD.copy(), np.zeros(nao.JOINT_COUNT), ())


def _contact_history(monkeypatch, always_read: bool):
    """Per tick (last ball touch, robot pairs, whether that tick's contacts were read): robots
    apart and the ball alone, then the ball rolled into robot 1, then robot 2 put beside robot 1
    and toppling limp onto it."""
    if always_read:
        monkeypatch.setattr(contacts_module, "contacts_possible", lambda *args: True)
    sim = Simulation(StadiumConfig.for_robots(3))
    sim.reset(0, [Placement(-2.0, 1.0, 0.0), Placement(1.0, -1.0, 0.0), Placement(-2.0, -1.0, 0.0)],
              ball_xy_m=(0.0, 1.5))
    history = []
    for tick in range(300):
        if tick == 60:
            sim.place_ball(0.2, -1.0, vx_mps=1.5)
        if tick == 150:
            sim.place_robot(2, Placement(1.0, -0.75, 0.0))
        sim.step([STAND, STAND, LIMP if tick >= 150 else STAND])
        history.append((sim.contacts.last_ball_touch, sim.contacts.robot_pairs, sim.contacts._watching))
    return history


def test_skipped_contact_lists_change_no_touch_and_no_pair(monkeypatch):
    skipping = _contact_history(monkeypatch, always_read=False)
    reading = _contact_history(monkeypatch, always_read=True)
    assert [h[:2] for h in skipping] == [h[:2] for h in reading]
    touches = {h[0].robot for h in skipping if h[0] is not None}
    pairs = set().union(*(h[1] for h in skipping))
    assert touches == {1} and (1, 2) in pairs  # the scenario has both kinds of contact
    assert sum(not h[2] for h in skipping) > 30  # and ticks where nothing could touch
