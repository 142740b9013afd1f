"""The self-locator on a walk under physics: vision percepts plus the motion layer's odometry.

One run: the robot is placed at a seeded pose, the filter starts around that pose (as after a
kick-off placement), and the robot walks a seeded gentle curve for `duration_s` while its head
sweeps. Every camera frame goes through the real vision, every tick's odometry and percepts
through the SelfLocator; the error is the filter's pose against `sim.truth()` at the end.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from robotstadium.geometry import wrap_rad
from robotstadium.localization.self_locator import SelfLocator
from robotstadium.perception.colour_table import ColourTable
from robotstadium.perception.perceptor import Perceptor
from robotstadium.representations import HeadRequest, MotionRequest, RobotPose


@dataclass(frozen=True)
class WalkRunConfig:
    duration_s: float = 10.0
    forward_mps: float = 0.12
    turn_radps_max: float = 0.12
    initial_std_xy_m: float = 0.2
    initial_std_theta_rad: float = math.radians(10.0)
    head_pitch_rad: float = math.radians(5.0)


@dataclass(frozen=True)
class WalkRunResult:
    seed: int
    error_m: float
    error_deg: float
    fell: bool
    frames: int
    frames_with_landmarks: int
    distance_walked_m: float


def filter_run(seed: int, table: ColourTable, cfg: WalkRunConfig = WalkRunConfig()) -> WalkRunResult:
    from robotstadium.motion.engine import MotionEngine
    from robotstadium.stadium.simulation import Placement, Simulation

    rng = np.random.default_rng([seed, 41])
    x, y = rng.uniform(-1.5, 1.5), rng.uniform(-1.0, 1.0)
    theta = math.atan2(-y, (3.0 if rng.random() < 0.5 else -3.0) - x) + rng.uniform(-0.5, 0.5)
    sim = Simulation()
    frame = sim.reset(seed=seed, placements=[Placement(x, y, theta)], ball_xy_m=(0.0, -2.6))[0]
    start = sim.truth().robots[0]
    engine = MotionEngine()
    engine.reset(frame)
    perceptor = Perceptor(table)
    locator = SelfLocator(seed=seed, initial_pose=RobotPose(start.x_m, start.y_m, start.theta_rad, cfg.initial_std_xy_m,
                                                           cfg.initial_std_theta_rad, True))
    turn = rng.uniform(-cfg.turn_radps_max, cfg.turn_radps_max)
    request = MotionRequest(kind="walk", vx_mps=cfg.forward_mps, vtheta_radps=turn,
                            head=HeadRequest(kind="sweep", pitch_rad=cfg.head_pitch_rad), request_id=1)
    frames = seen = 0
    fell = False
    ticks = int(round(cfg.duration_s / sim.config.control_timestep_s))
    for _ in range(ticks):
        command, status = engine.step(frame, request)
        frame = sim.step([command])[0]
        percepts = perceptor(frame)
        if percepts is not None:
            frames += 1
            seen += bool(percepts.posts or percepts.beacons)
        locator.update_from_status(status, () if percepts is None else percepts)
        fell = fell or status.fallen != "upright"
    end = sim.truth().robots[0]
    pose = locator.pose
    dth = wrap_rad(pose.theta_rad - end.theta_rad)
    return WalkRunResult(seed, math.hypot(pose.x_m - end.x_m, pose.y_m - end.y_m), math.degrees(abs(dth)), fell,
                         frames, seen, math.hypot(end.x_m - start.x_m, end.y_m - start.y_m))
