"""The engine in the stadium: a kick request goes to the keyframed kick and the robot stays up."""

from __future__ import annotations

from dataclasses import replace

from robotstadium.tools.motion_bench_walk import make_simulation
from robotstadium.motion.engine import MotionEngine
from robotstadium.motion.kicks import kick_geometry
from robotstadium.representations import MotionRequest
from robotstadium.stadium.simulation import Placement


def test_kick_through_the_engine_moves_the_ball_and_reports_done():
    sim = make_simulation(5)
    spot = kick_geometry("left", "forward")
    frame = sim.reset(seed=5, placements=[Placement(-1.5, 0.0, 0.0)], ball_xy_m=(-1.5 + spot.ball_x_m, spot.ball_y_m))[0]
    engine = MotionEngine()
    engine.reset(frame)
    seen = set()
    status = None
    for k in range(450):
        request = MotionRequest() if k < 30 else MotionRequest(kind="kick", kick_foot="left", request_id=1)
        command, status = engine.step(frame, request)
        frame = sim.step([replace(command, cameras=())])[0]
        seen.add(status.motion)
        if k > 40 and status.done:
            break
    truth = sim.truth()
    assert "kick_forward_left" in seen
    assert status.done and status.motion == "stand" and status.fallen == "upright"
    assert truth.robots[0].upright and not truth.robots[0].body_on_ground
    assert truth.ball.x_m - (-1.5 + spot.ball_x_m) > 0.5  # forward


def test_walk_with_velocities_then_stop_ends_standing_still():
    import math

    sim = make_simulation(8)
    frame = sim.reset(seed=8, placements=[Placement(-1.5, 0.0, 0.0)], ball_xy_m=(2.0, 1.0))[0]
    engine = MotionEngine()
    engine.reset(frame)
    status = None
    for k in range(600):
        if k < 30:
            request = MotionRequest()
        elif k < 280:
            request = MotionRequest(kind="walk", vx_mps=0.2, vtheta_radps=0.2, request_id=1)
        else:
            request = MotionRequest(kind="stop", request_id=2)
        command, status = engine.step(frame, request)
        frame = sim.step([replace(command, cameras=())])[0]
        if k > 280 and status.done:
            break
    truth = sim.truth().robots[0]
    assert status.done and status.motion == "stand"
    assert truth.upright and not truth.body_on_ground
    assert truth.x_m + 1.5 > 0.2  # it walked
    assert math.degrees(truth.theta_rad) > 15.0  # and turned left
    # the odometry followed, without ground truth
    assert math.hypot(status.odometry.x_m - (truth.x_m + 1.5), status.odometry.y_m - truth.y_m) < 0.05
    assert abs(status.odometry.theta_rad - truth.theta_rad) < math.radians(3)


def test_standing_the_ankles_lean_against_a_tilt_and_hold_still_when_there_is_none():
    import math

    import numpy as np

    from robotstadium import nao
    from robotstadium.motion.engine import EngineConfig

    sim = make_simulation(3)
    frame = sim.reset(seed=3, placements=[Placement(0.0, 0.0, 0.0)], ball_xy_m=(2.0, 1.0))[0]
    engine, bare = MotionEngine(), MotionEngine(EngineConfig(stand_balance=None))
    engine.reset(frame)
    bare.reset(frame)
    ankles = [nao.JOINT_INDEX["LAnklePitch"], nao.JOINT_INDEX["RAnklePitch"]]
    targets, tilts = [], []
    for _ in range(500):  # 5 s standing under physics: no rocking of its own
        command, _ = engine.step(frame, MotionRequest())
        frame = sim.step([replace(command, cameras=())])[0]
        targets.append(command.joint_targets_rad[ankles].copy())
        tilts.append(math.hypot(sim.truth().robots[0].roll_rad, sim.truth().robots[0].pitch_rad))
    assert max(tilts[-200:]) < math.radians(3.0)
    assert np.ptp(np.array(targets[-200:]), axis=0).max() < math.radians(1.0)
    # the same frame, told the torso leans 6 deg forward: toes down, against the lean
    leaning = replace(frame, inertial_pitch_rad=frame.inertial_pitch_rad + 0.1)
    for _ in range(5):
        with_balance, _ = engine.step(leaning, MotionRequest())
        without, _ = bare.step(leaning, MotionRequest())
    assert np.all(with_balance.joint_targets_rad[ankles] > without.joint_targets_rad[ankles] + 0.01)
