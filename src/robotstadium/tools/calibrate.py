"""Calibrate the colour table on rendered camera images labelled by the simulator's segmentation.

Seeded robot poses all over the carpet, head angles across the neck's range, the ball and other
robots (cyan and magenta markers) scattered near the camera robot: each image's pixels are
counted per (colour cell, true class), and the table takes each cell's majority class. No physics
is stepped: a reset poses the robots and the renderer sees them where they stand.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import numpy as np

from robotstadium.geometry import wrap_rad
from robotstadium.motion.poses import STAND_POSE_RAD
from robotstadium.nao import JOINT_INDEX
from robotstadium.perception import colour_table as ct

_LEVELS = 1 << ct.TABLE_BITS


@dataclass(frozen=True)
class CalibrationConfig:
    images: int = 300
    seed: int = 0
    robots: int = 4  # the camera robot plus team-mates and opponents in view
    camera: str = "CameraTop"
    head_yaw_deg: tuple[float, float] = (-100.0, 100.0)
    head_pitch_deg: tuple[float, float] = (-35.0, 29.0)
    min_count: int = 1
    min_share: float = 0.6
    noisy_copies: int = 2  # per rendered image, with Gaussian pixel noise of this std (0-255 scale)
    pixel_noise_std: float = 6.0
    look_at_ball_share: float = 0.5  # images aimed at the ball, so that orange is well sampled
    #: carpet pixels this unsaturated (min/max channel) are painted line, not grass
    line_min_whiteness: float = 0.6


def _look_at(robot, ball: tuple[float, float], rng: np.random.Generator) -> tuple[float, float]:
    """Head angles that put the ball near the image centre (a few degrees off, at random)."""
    dx, dy = ball[0] - robot.x_m, ball[1] - robot.y_m
    yaw = math.atan2(dy, dx) - robot.theta_rad
    yaw = wrap_rad(yaw)
    pitch = math.atan2(0.48, math.hypot(dx, dy))  # about the camera's height over the distance
    return yaw + math.radians(rng.uniform(-15, 15)), pitch + math.radians(rng.uniform(-10, 10))


def painted_lines_as_white(rgb: np.ndarray, truth: np.ndarray, min_whiteness: float = 0.6) -> np.ndarray:
    """The segmentation labels the whole carpet green, lines included (they are its texture); the
    carpet holds only grass and white paint, so its unsaturated pixels are the lines."""
    rgb_i = rgb.astype(np.int32)
    whiteness = rgb_i.min(axis=-1) / np.maximum(rgb_i.max(axis=-1), 1)
    out = truth.copy()
    out[(truth == ct.GREEN) & (whiteness >= min_whiteness)] = ct.WHITE
    return out


def _label_map(stadium_labels: tuple[str, ...]) -> np.ndarray:
    """Stadium label index -> colour table class index ("robot" and anything else: unknown)."""
    return np.array([ct.CLASS_INDEX.get(name, ct.UNKNOWN) for name in stadium_labels], dtype=np.uint8)


def random_scene(rng: np.random.Generator, robots: int, field) -> tuple[list, tuple[float, float], np.ndarray]:
    """Placements (camera robot first), a ball position and the camera robot's joint angles."""
    from robotstadium.stadium.simulation import Placement

    half_x, half_y = field.carpet_length_m / 2 - 0.3, field.carpet_width_m / 2 - 0.3
    x, y, th = rng.uniform(-half_x, half_x), rng.uniform(-half_y, half_y), rng.uniform(-math.pi, math.pi)
    placements = [Placement(x, y, th)]
    for _ in range(robots - 1):
        # others stand in front of the camera robot, 0.5-3 m away, so their markers are seen
        d, a = rng.uniform(0.5, 3.0), th + rng.uniform(-0.8, 0.8)
        ox = float(np.clip(x + d * math.cos(a), -half_x, half_x))
        oy = float(np.clip(y + d * math.sin(a), -half_y, half_y))
        placements.append(Placement(ox, oy, rng.uniform(-math.pi, math.pi)))
    d, a = rng.uniform(0.25, 3.5), th + rng.uniform(-0.6, 0.6)
    ball = (float(np.clip(x + d * math.cos(a), -half_x, half_x)), float(np.clip(y + d * math.sin(a), -half_y, half_y)))
    return placements, ball, STAND_POSE_RAD.copy()


def collect_counts(
    config: CalibrationConfig = CalibrationConfig(), progress: Callable[[int], None] | None = None
) -> np.ndarray:
    """(64, 64, 64, classes) counts of rendered pixels per colour cell and true class."""
    from robotstadium.stadium import world
    from robotstadium.stadium.simulation import Simulation, StadiumConfig

    sim = Simulation(StadiumConfig.for_robots(config.robots))
    field = sim.config.world.field
    label_map = _label_map(world.LABELS)
    classes = len(ct.CLASS_NAMES)
    counts = np.zeros(_LEVELS**3 * classes, dtype=np.int64)
    rng = np.random.default_rng(config.seed)
    for k in range(config.images):
        placements, ball, q = random_scene(rng, config.robots, field)
        yaw, pitch = math.radians(rng.uniform(*config.head_yaw_deg)), math.radians(rng.uniform(*config.head_pitch_deg))
        if rng.random() < config.look_at_ball_share:
            yaw, pitch = _look_at(placements[0], ball, rng)
        q[JOINT_INDEX["HeadYaw"]] = float(np.clip(yaw, math.radians(config.head_yaw_deg[0]), math.radians(config.head_yaw_deg[1])))
        q[JOINT_INDEX["HeadPitch"]] = float(np.clip(pitch, math.radians(config.head_pitch_deg[0]), math.radians(config.head_pitch_deg[1])))
        sim.reset(seed=config.seed * 100003 + k, placements=placements, ball_xy_m=ball, joint_angles_rad=q)
        rgb = sim.render_camera(0, config.camera)
        truth = painted_lines_as_white(
            rgb, label_map[sim.render_camera(0, config.camera, segmentation=True)], config.line_min_whiteness
        )
        # the rendered image and noisy copies of it: a real sensor's noise (and any the stadium may
        # add) moves colours around their rendered value, so the table must cover that neighbourhood
        for copy in range(1 + config.noisy_copies):
            pixels = rgb
            if copy:
                noise = rng.normal(0.0, config.pixel_noise_std, rgb.shape)
                pixels = np.clip(rgb + noise.round(), 0, 255).astype(np.uint8)
            p = (pixels >> (8 - ct.TABLE_BITS)).astype(np.int64)
            cell = (p[..., 0] << (2 * ct.TABLE_BITS)) | (p[..., 1] << ct.TABLE_BITS) | p[..., 2]
            counts += np.bincount((cell * classes + truth).ravel(), minlength=counts.size)
        if progress is not None:
            progress(k + 1)
    return counts.reshape(_LEVELS, _LEVELS, _LEVELS, classes)


def calibrate(config: CalibrationConfig = CalibrationConfig(), progress: Callable[[int], None] | None = None) -> ct.ColourTable:
    counts = collect_counts(config, progress)
    return ct.table_from_counts(counts, min_count=config.min_count, min_share=config.min_share)


def pixel_accuracy(table: ct.ColourTable, counts: np.ndarray) -> dict[str, float]:
    """Per-class recall of the table on counted pixels (share of each class's pixels it gets right)."""
    labels = table.labels.reshape(-1)
    flat = counts.reshape(-1, counts.shape[-1])
    out = {}
    for k, name in enumerate(ct.CLASS_NAMES):
        total = flat[:, k].sum()
        if total:
            out[name] = float(flat[labels == k, k].sum() / total)
    return out


def write_table(table: ct.ColourTable, out: Path) -> Path:
    table.save(out)
    return out
