"""perception-bench: the vision figures on images the stadium renders for a robot's camera.

Each sample places the robot (and two others) by a seeded reset, lets it settle a few ticks in its
stand pose with the sample's head angles, takes one camera frame and runs the player's perception
on it. Ground truth (robot pose, ball) comes from `sim.truth()`; what is visible comes from the
simulator's segmentation of the same view. Scoring is in `perception_scoring`. Then a few walks
under physics measure the self-locator fed by this vision (`perception_walk`).
"""

from __future__ import annotations

import json
import math
import time
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import Callable

import numpy as np

from robotstadium.field import DEFAULT_FIELD
from robotstadium.motion.poses import STAND_POSE_RAD
from robotstadium.nao import JOINT_INDEX
from robotstadium.perception import colour_table as ct
from robotstadium.perception.camera_model import camera_view
from robotstadium.perception.perceptor import perceive_image
from robotstadium.representations import ActuatorCommand
from robotstadium.tools import perception_scoring as score
from robotstadium.tools.perception_robots import RobotBenchConfig, run_robot_samples
from robotstadium.tools.perception_walk import WalkRunConfig, filter_run
from robotstadium.geometry import wrap_rad


@dataclass(frozen=True)
class BenchConfig:
    samples: int = 200
    seed: int = 0
    pictures: int = 6
    settle_ticks: int = 10  # 0.1 s: the servos reach the head angles, the body comes to rest
    robots: int = 3  # the camera robot and two others that may hide the ball or posts
    ball_range_m: tuple[float, float] = (0.25, 3.2)
    pixel_noise_std: float = 0.0  # Gaussian noise added to every pixel (0-255 scale)
    walks: int = 3  # filter runs: about 6 s of computing each
    walk_duration_s: float = 10.0
    robot_samples: int = 100  # scenes with six robots for the robot detector (perception_robots)


def sample_scene(rng: np.random.Generator, k: int, cfg: BenchConfig):
    """Placements, ball position and head angles of sample k: a mix of the player's situations."""
    from robotstadium.stadium.simulation import Placement

    f = DEFAULT_FIELD
    x, y = rng.uniform(-f.half_length_m + 0.2, f.half_length_m - 0.2), rng.uniform(-f.half_width_m + 0.2, f.half_width_m - 0.2)
    mode = k % 3
    if mode == 0:  # E1: look for a goal, head level
        gx = f.goal_x_m("yellow" if rng.random() < 0.5 else "blue")
        theta = math.atan2(-y, gx - x) + rng.uniform(-0.4, 0.4)
        yaw, pitch = rng.uniform(-0.5, 0.5), rng.uniform(-0.15, 0.15)
    elif mode == 1:  # E3/E4: look down at the ball
        theta = rng.uniform(-math.pi, math.pi)
        yaw, pitch = rng.uniform(-0.6, 0.6), rng.uniform(0.1, 0.5)
    else:  # anything: a head sweep at a random moment
        theta = rng.uniform(-math.pi, math.pi)
        yaw, pitch = rng.uniform(-1.6, 1.6), rng.uniform(-0.3, 0.5)
    d = rng.uniform(*cfg.ball_range_m)
    a = theta + yaw + rng.uniform(-0.45, 0.45)
    # on the carpet but never inside a goal, where the net would throw it out
    ball = (float(np.clip(x + d * math.cos(a), -2.95, 2.95)), float(np.clip(y + d * math.sin(a), -2.4, 2.4)))
    places = [Placement(x, y, theta)]
    for _ in range(cfg.robots - 1):
        while True:
            ox, oy = rng.uniform(-3.2, 3.2), rng.uniform(-2.2, 2.2)
            if math.hypot(ox - x, oy - y) > 0.5 and math.hypot(ox - ball[0], oy - ball[1]) > 0.3:
                break
        places.append(Placement(ox, oy, rng.uniform(-math.pi, math.pi)))
    return places, ball, float(yaw), float(pitch)


def run_bench(cfg: BenchConfig, table: ct.ColourTable, out: Path, progress: Callable[[int], None] | None = None) -> dict:
    from robotstadium.stadium.simulation import Simulation, StadiumConfig

    sim = Simulation(StadiumConfig.for_robots(cfg.robots))
    rng = np.random.default_rng(cfg.seed)
    noise_rng = np.random.default_rng([cfg.seed, 17])
    rows = []
    idle = ActuatorCommand(STAND_POSE_RAD, np.ones(len(STAND_POSE_RAD)), cameras=())
    pictures_left = cfg.pictures
    with open(out / "samples.jsonl", "w") as log:
        for k in range(cfg.samples):
            places, ball, yaw, pitch = sample_scene(rng, k, cfg)
            q = STAND_POSE_RAD.copy()
            q[JOINT_INDEX["HeadYaw"]], q[JOINT_INDEX["HeadPitch"]] = yaw, pitch
            sim.reset(seed=cfg.seed * 1000 + k, placements=places, ball_xy_m=ball, joint_angles_rad=q)
            hold = ActuatorCommand(q, np.ones(len(q)), cameras=())
            others = [idle] * (cfg.robots - 1)
            for _ in range(cfg.settle_ticks - 1):
                sim.step([hold, *others])
            frame = sim.step([ActuatorCommand(q, np.ones(len(q)), cameras=("CameraTop",)), *others])[0]
            image = frame.images["CameraTop"]
            if cfg.pixel_noise_std > 0:  # a sensor's noise, which the stadium's renderer does not add
                noise = noise_rng.normal(0.0, cfg.pixel_noise_std, image.pixels_rgb.shape).round()
                image = replace(image, pixels_rgb=np.clip(image.pixels_rgb + noise, 0, 255).astype(np.uint8))
            # the camera pose (localization's forward kinematics) is timed apart from the vision
            t0 = time.perf_counter()
            view = camera_view(image, frame.inertial_roll_rad, frame.inertial_pitch_rad)
            t1 = time.perf_counter()
            result = perceive_image(image, frame, table, view=view)
            t2 = time.perf_counter()
            seg = sim.render_camera(0, "CameraTop", segmentation=True)
            row = score.score_sample(k, result, seg, sim.truth(), (t2 - t1) * 1e3)
            row["camera_pose_ms"] = (t1 - t0) * 1e3
            rows.append(row)
            log.write(json.dumps(row) + "\n")
            log.flush()
            if pictures_left > 0 and (result.percepts.posts or result.percepts.ball or k >= cfg.samples - pictures_left):
                score.write_picture(out / f"sample_{k:03d}.png", image.pixels_rgb, result)
                pictures_left -= 1
            if progress is not None:
                progress(k + 1)
    figures = score.summarize(rows)
    if cfg.robot_samples > 0:
        figures.update(run_robot_samples(RobotBenchConfig(samples=cfg.robot_samples, seed=cfg.seed), table, out))
    walks = []
    with open(out / "walks.jsonl", "w") as log:
        for w in range(cfg.walks):
            result = filter_run(cfg.seed * 1000 + w, table, WalkRunConfig(duration_s=cfg.walk_duration_s))
            walks.append(result)
            log.write(json.dumps(asdict(result)) + "\n")
            log.flush()
            if progress is not None:
                progress(cfg.samples + w + 1)
    if walks:
        figures["filter_error_m_median"] = float(np.median([r.error_m for r in walks]))
        figures["filter_error_deg_median"] = float(np.median([r.error_deg for r in walks]))
        figures["filter_walks"] = len(walks)
        figures["filter_walks_fell"] = sum(r.fell for r in walks)
        figures["filter_error_note"] = f"{cfg.walk_duration_s:g} s walks under physics, filter started near the true pose"
    else:
        figures["filter_error_note"] = "no walks run (--walks 0)"
    figures["table"] = table.source
    figures["pixel_noise_std"] = cfg.pixel_noise_std
    (out / "figures.json").write_text(json.dumps(figures, indent=2))
    return figures
