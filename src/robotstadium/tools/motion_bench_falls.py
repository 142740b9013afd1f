"""One benchmark trial of a real fall: a standing robot is shoved, falls, is detected, stands up.

The shove is `sim.push` on the torso (seeded force and duration), never a robot placed on the
ground. The controllers -- fall detector, protective posture, get-up -- see only SensorFrames;
ground truth is read here to score them: when the torso (or head) first touches the carpet, which
way the robot really fell, and whether it ends standing.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

# The stadium first: it picks the headless OpenGL backend, which must happen before mujoco loads.
from robotstadium.stadium.simulation import Placement, Simulation  # isort: skip

import mujoco  # noqa: E402
import numpy as np  # noqa: E402

from robotstadium.tools.motion_bench_video import Video
from robotstadium.motion.fall_detector import FallDetector, protective_command
from robotstadium.motion.get_up import GetUp
from robotstadium.motion.poses import STAND_POSE_RAD
from robotstadium.representations import ActuatorCommand


@dataclass(frozen=True)
class FallTrialConfig:
    push_force_n: tuple[float, float] = (30.0, 45.0)  # seeded range, along the fall direction
    push_lateral_n: float = 6.0  # seeded sideways component, +-
    push_duration_s: tuple[float, float] = (0.15, 0.25)
    stand_before_s: float = 0.3
    timeout_s: float = 30.0
    stand_after_s: float = 1.5  # standing this long after the get-up to count as a success
    standing_height_m: float = 0.25  # torso origin above the carpet when standing


@dataclass(frozen=True)
class FallTrial:
    side: str  # the side the push aimed for: "front" or "back"
    seed: int
    fell_side: str | None  # how the robot really landed (ground truth), None if it did not fall
    detected_as: str | None  # the detector's first lying state
    latency_s: float  # from the torso touching the carpet to the detection (inf: never detected)
    stood_up: bool
    attempts: int
    getup_time_s: float  # from the detection to standing (inf if it never stood)


def torso_touches_ground(sim: Simulation, robot: int = 0) -> bool:
    """Ground truth: the torso or the head is in contact with the carpet."""
    m, d = sim.model, sim.data
    carpet = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, "green_carpet")
    body = {mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, f"r{robot}_{g}") for g in ("torso", "head")}
    for k in range(d.ncon):
        c = d.contact[k]
        if (c.geom1 == carpet and c.geom2 in body) or (c.geom2 == carpet and c.geom1 in body):
            return True
    return False


def fall_trial(sim: Simulation, side: str, seed: int, config: FallTrialConfig = FallTrialConfig(),
               video: Video | None = None) -> FallTrial:
    rng = np.random.default_rng([seed, 23 if side == "front" else 29])
    frame = sim.reset(seed, [Placement(0.0, 0.0, 0.0)], ball_xy_m=(2.5, 1.5), joint_angles_rad=STAND_POSE_RAD)[0]
    sign = 1.0 if side == "front" else -1.0
    force = (sign * rng.uniform(*config.push_force_n), rng.uniform(-config.push_lateral_n, config.push_lateral_n), 0.0)
    duration = rng.uniform(*config.push_duration_s)
    detector, get_up = FallDetector(), GetUp()
    stand = ActuatorCommand(STAND_POSE_RAD.copy(), np.ones(len(STAND_POSE_RAD)))
    pushed = False
    touch_s = detect_s = stood_s = None
    fell_side = detected_as = None
    getting_up = False
    t0 = frame.time_s
    while frame.time_s - t0 < config.timeout_s:
        if not pushed and frame.time_s - t0 >= config.stand_before_s:
            sim.push(0, force, duration)
            pushed = True
        state = detector.update(frame)
        if touch_s is None and torso_touches_ground(sim):
            touch_s = frame.time_s
            fell_side = "front" if sim.truth().robots[0].pitch_rad > 0 else "back"
        if state in ("fallen_front", "fallen_back") and detect_s is None:
            detect_s, detected_as = frame.time_s, state
        if state in ("fallen_front", "fallen_back") and not getting_up:
            get_up.start(frame, state)
            getting_up = True
        if getting_up:
            command = get_up.step(frame, state)
            if get_up.finished:
                getting_up = False
                if not get_up.succeeded:
                    break
                stood_s = frame.time_s
        elif state == "falling":
            command = protective_command(frame)
        else:
            command = stand
        frame = sim.step([replace(command, cameras=())])[0]  # no camera: nothing here looks
        if video is not None:
            video.capture(sim)
        if stood_s is not None and frame.time_s - stood_s >= config.stand_after_s:
            break
    truth = sim.truth().robots[0]
    standing = truth.upright and truth.torso_height_m > config.standing_height_m and not truth.body_on_ground
    stood_up = stood_s is not None and standing
    latency = math.inf
    if touch_s is not None and detect_s is not None:
        latency = max(0.0, detect_s - touch_s)
    return FallTrial(side, seed, fell_side, detected_as, latency, stood_up, get_up.attempts,
                     (stood_s - detect_s) if (stood_up and detect_s is not None) else math.inf)
