"""Shoves in physics, as the push bench gives them: the walk moves its landing, the stance steps.

Each case is one the bench's seeded trials showed to topple the robot without the reaction.
"""

from __future__ import annotations

import math
from dataclasses import replace

import pytest

from robotstadium.stadium.simulation import Placement, Simulation, StadiumConfig  # isort: skip

from robotstadium.motion.engine import EngineConfig, MotionEngine
from robotstadium.motion.step_adjust import StepAdjustConfig
from robotstadium.motion.walk import WalkConfig
from robotstadium.representations import MotionRequest
from robotstadium.tools.motion_bench_push_survival import PUSH_DURATION_S, push_trial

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


def test_a_walk_asked_for_during_a_recovery_step_walks_at_its_own_pace():
    """The recovery step stays quick, the walk's steps after it are the walk's (they used to be
    recovery steps for the whole walk: 0.20 s each, which tipped a robot over in play)."""
    sim, engine = Simulation(StadiumConfig()), MotionEngine()
    frames = sim.reset(STANDING["seed"], [Placement(-1.0, 0.0, 0.0)])
    engine.reset(frames[0])
    request, dt = MotionRequest(request_id=1), sim.config.control_timestep_s
    for k in range(int(4.0 / dt)):
        if k == int(3.0 / dt):
            force_n = STANDING["impulse_ns"] / PUSH_DURATION_S
            sim.push(0, (force_n * math.cos(STANDING["angle_rad"]), force_n * math.sin(STANDING["angle_rad"]), 0.0),
                     PUSH_DURATION_S)
        if engine.recovery_steps and request.kind != "walk":
            recovery = engine.walker.timeline.steps[0]
            request = MotionRequest(kind="walk", vx_mps=0.2, request_id=2)
        command, status = engine.step(frames[0], request)
        frames = sim.step([command])
    assert request.kind == "walk" and status.motion == "walk" and status.fallen == "upright"
    walk = WalkConfig()
    quick_swing_s = walk.recovery_step_duration_s * (1.0 - walk.double_support_ratio)
    assert recovery.single_support_s == pytest.approx(quick_swing_s)
    later = engine.walker.timeline.steps
    assert len(later) > 1 and all(s.single_support_s > quick_swing_s + 0.03 for s in later[1:])
    assert not engine.walker._recovering
