"""Shoves in physics, as the push bench gives them: the walk moves its landing, the stance steps.

Each case is one the bench's seeded trials showed to topple the robot without the reaction.
"""

from __future__ import annotations

import math
from dataclasses import replace

from robotstadium.stadium.simulation import Simulation, StadiumConfig  # isort: skip

from robotstadium.motion.engine import EngineConfig, MotionEngine
from robotstadium.motion.step_adjust import StepAdjustConfig
from robotstadium.motion.walk import WalkConfig
from robotstadium.tools.motion_bench_push_survival import push_trial

# the bench's any-phase trial 6: pushed to the right 0.46 s later than the fixed moment
WALKING = dict(seed=506, impulse_ns=2.0, angle_rad=math.radians(-77.22), walking=True, delay_s=0.46)
STANDING = dict(seed=300, impulse_ns=2.5, angle_rad=math.radians(142.3), walking=False)


def test_a_walking_robot_shoved_to_the_right_moves_its_landings_and_walks_on():
    walk = replace(WalkConfig(), step_adjust=StepAdjustConfig(enabled=True))  # the kinematic estimate, as configured
    engine = MotionEngine(EngineConfig(walk=walk))
    assert push_trial(Simulation(StadiumConfig()), engine=engine, **WALKING)
    assert engine.walker.landings_adjusted > 0


def test_the_same_shove_topples_a_walk_that_keeps_its_planned_landings():
    walk = replace(WalkConfig(), step_adjust=StepAdjustConfig(enabled=False))
    engine = MotionEngine(EngineConfig(walk=walk))
    assert not push_trial(Simulation(StadiumConfig()), engine=engine, **WALKING)
    assert engine.walker.landings_adjusted == 0


def test_a_standing_robot_shoved_backwards_takes_a_recovery_step():
    engine = MotionEngine()
    assert push_trial(Simulation(StadiumConfig()), engine=engine, **STANDING)
    assert engine.recovery_steps >= 1


def test_the_same_shove_topples_a_robot_that_only_uses_its_ankles():
    engine = MotionEngine(EngineConfig(stand_step_threshold_m=None))
    assert not push_trial(Simulation(StadiumConfig()), engine=engine, **STANDING)
    assert engine.recovery_steps == 0


def test_a_gentle_touch_needs_no_step():
    engine = MotionEngine()
    assert push_trial(Simulation(StadiumConfig()), engine=engine, **{**STANDING, "impulse_ns": 0.5})
    assert engine.recovery_steps == 0
