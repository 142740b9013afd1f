"""The paper's experiment: one robot, one ball, play until a goal or the time limit.

The scenario owns the stadium and the referee's hand (ball moves, pushes, throw-ins); the player
only ever gets SensorFrames and returns ActuatorCommands. Results are written as they come.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import numpy as np

from robotstadium.experiments import ball_rules
from robotstadium.experiments.recording import EpisodeRecorder
from robotstadium.field import DEFAULT_FIELD, FieldConfig
from robotstadium.stadium.simulation import Placement, Simulation, StadiumConfig


@dataclass(frozen=True)
class EpisodeConfig:
    seed: int = 0
    robot_pose: tuple[float, float, float] | None = None  # x_m, y_m, theta_rad; None: drawn from the seed
    ball_xy_m: tuple[float, float] | None = None
    start_fallen: str | None = None  # "front" | "back"
    time_limit_s: float = 180.0
    move_ball_every_s: float | None = None
    push_every_s: float | None = None
    #: magnitude range of a random shove, 0.1 s long, that *may* topple the robot: measured by
    #: `motion-bench --sections pushes` (8 trials each, half of them walking), 10 N toppled 0/8,
    #: 15 N 2/8, 20 N 3/8, 25 N 3/8, 30 N 6/8, 35 N 7/8 (with the standing balance, 2026-12-12)
    push_force_n: tuple[float, float] = (10.0, 30.0)
    attack: str = "yellow"
    video: bool = True
    out_dir: Path | None = None
    field: FieldConfig = field(default_factory=lambda: DEFAULT_FIELD)


def validate(cfg: EpisodeConfig) -> None:
    """Bad input raises ValueError naming the value."""
    f = cfg.field
    if cfg.attack not in ("yellow", "blue"):
        raise ValueError(f"--attack must be yellow or blue, got {cfg.attack!r}")
    if not (math.isfinite(cfg.time_limit_s) and 0 < cfg.time_limit_s <= 3600):
        raise ValueError(f"time limit must be in (0, 3600] s, got {cfg.time_limit_s}")
    if cfg.start_fallen not in (None, "front", "back"):
        raise ValueError(f"--start-fallen must be front or back, got {cfg.start_fallen!r}")
    for name, every in (("--move-ball-every", cfg.move_ball_every_s), ("--push-every", cfg.push_every_s)):
        if every is not None and not (math.isfinite(every) and every >= 1.0):
            raise ValueError(f"{name} must be at least 1 s, got {every}")
    if cfg.robot_pose is not None:
        x, y, _ = cfg.robot_pose
        if not f.inside_field(x, y):
            raise ValueError(f"robot position ({x}, {y}) m is outside the field (|x| <= {f.half_length_m}, |y| <= {f.half_width_m})")
    if cfg.ball_xy_m is not None:
        bx, by = cfg.ball_xy_m
        if not f.inside_field(bx, by):
            raise ValueError(f"ball position ({bx}, {by}) m is outside the field")
        if cfg.robot_pose is not None and math.hypot(bx - cfg.robot_pose[0], by - cfg.robot_pose[1]) < 0.12:
            raise ValueError(f"ball ({bx}, {by}) is inside the robot at ({cfg.robot_pose[0]}, {cfg.robot_pose[1]})")


def draw_start(cfg: EpisodeConfig) -> tuple[tuple[float, float, float], tuple[float, float]]:
    """Robot pose and ball position uniformly inside the field, from the seed."""
    rng = np.random.default_rng([cfg.seed, 11])
    f = cfg.field
    robot = cfg.robot_pose
    if robot is None:
        robot = (float(rng.uniform(-f.half_length_m + 0.3, f.half_length_m - 0.3)),
                 float(rng.uniform(-f.half_width_m + 0.3, f.half_width_m - 0.3)), float(rng.uniform(-math.pi, math.pi)))
    ball = cfg.ball_xy_m
    while ball is None or math.hypot(ball[0] - robot[0], ball[1] - robot[1]) < 0.4:
        ball = (float(rng.uniform(-f.half_length_m + 0.2, f.half_length_m - 0.2)),
                float(rng.uniform(-f.half_width_m + 0.2, f.half_width_m - 0.2)))
    return robot, ball


def run_episode(cfg: EpisodeConfig, player_factory: Callable | None = None,
                on_tick: Callable[[float], None] | None = None) -> dict:
    """Play one episode; returns the summary (also written to out_dir/summary.json)."""
    from robotstadium.player import Player, PlayerConfig

    validate(cfg)
    wall0 = time.perf_counter()
    robot, ball = draw_start(cfg)
    sim = Simulation(StadiumConfig())
    frames = sim.reset(cfg.seed, [Placement(*robot, lying=cfg.start_fallen)], ball_xy_m=ball)
    player = (player_factory or (lambda: Player(PlayerConfig(attack=cfg.attack))))()
    rng = np.random.default_rng([cfg.seed, 13])
    recorder = EpisodeRecorder(cfg.out_dir, video=cfg.video, field=cfg.field)
    stats = {"falls": 0, "ball_moves": 0, "pushes": 0, "throw_ins": 0}
    outcome, goal_time = "timeout", None
    loc_errors: list[float] = []
    next_move = cfg.move_ball_every_s or math.inf
    next_push = cfg.push_every_s or math.inf
    was_upright = cfg.start_fallen is None
    last_touch = None
    dt = sim.config.control_timestep_s
    try:
        while sim.time_s < cfg.time_limit_s - 1e-9:
            command = player.step(frames[0])
            frames = sim.step([command])
            truth = sim.truth()
            t = sim.time_s
            r, b = truth.robots[0], truth.ball
            if math.hypot(b.x_m - r.x_m, b.y_m - r.y_m) < 0.25:
                last_touch = cfg.attack
            if was_upright and not r.upright:
                stats["falls"] += 1
            was_upright = r.upright
            event = ball_rules.ball_out(cfg.field, t, b.x_m, b.y_m, b.z_m, last_touch)
            if event is not None:
                recorder.event(event.kind, t, {"x_m": event.x_m, "y_m": event.y_m})
                if event.kind in ("goal_yellow", "goal_blue"):
                    outcome = "goal" if event.kind == f"goal_{cfg.attack}" else "own_goal"
                    goal_time = t
                    recorder.tick(sim, player, truth, force_frame=True)
                    break
                sim.place_ball(*event.replace_xy_m)
                stats["throw_ins"] += 1
            if t >= next_move:
                next_move += cfg.move_ball_every_s
                x, y = _random_ball_spot(rng, cfg.field, r.x_m, r.y_m)
                sim.place_ball(x, y)
                stats["ball_moves"] += 1
                recorder.event("ball_moved", t, {"x_m": x, "y_m": y})
            if t >= next_push:
                next_push += cfg.push_every_s
                angle = rng.uniform(-math.pi, math.pi)
                mag = rng.uniform(*cfg.push_force_n)
                sim.push(0, (mag * math.cos(angle), mag * math.sin(angle), 0.0), 0.1)
                stats["pushes"] += 1
                recorder.event("push", t, {"force_n": round(mag, 1), "angle_deg": round(math.degrees(angle), 1)})
            pose = player.debug.pose
            if pose.valid and int(round(t / dt)) % 10 == 0:
                loc_errors.append(math.hypot(pose.x_m - r.x_m, pose.y_m - r.y_m))
            recorder.tick(sim, player, truth)
            if on_tick is not None:
                on_tick(t)
    finally:
        counts = {f"T{k}": int(player.debug.transition_counts.get(f"T{k}", 0)) for k in range(1, 14)}
        summary = {
            "scored": outcome == "goal",
            "outcome": outcome,
            "time_to_goal_s": round(goal_time, 2) if goal_time is not None else None,
            "sim_time_s": round(sim.time_s, 2),
            "wall_time_s": round(time.perf_counter() - wall0, 2),
            "falls": stats["falls"],
            "get_ups": counts["T13"],
            "ball_moves": stats["ball_moves"],
            "pushes": stats["pushes"],
            "throw_ins": stats["throw_ins"],
            "transition_counts": counts,
            "localization_error_m_median": round(float(np.median(loc_errors)), 3) if loc_errors else None,
            "localization_error_m_p95": round(float(np.percentile(loc_errors, 95)), 3) if loc_errors else None,
            # once a second, for the evaluation's figures over all episodes' ticks
            "localization_errors_m_1hz": [round(e, 3) for e in loc_errors[::10]],
            "seed": cfg.seed,
            "start": {"robot_x_m": round(robot[0], 3), "robot_y_m": round(robot[1], 3),
                      "robot_theta_deg": round(math.degrees(robot[2]), 1), "ball_x_m": round(ball[0], 3),
                      "ball_y_m": round(ball[1], 3), "start_fallen": cfg.start_fallen, "attack": cfg.attack},
        }
        recorder.close(summary)
    return summary


def _random_ball_spot(rng, f: FieldConfig, robot_x: float, robot_y: float) -> tuple[float, float]:
    while True:
        x = float(rng.uniform(-f.half_length_m + 0.3, f.half_length_m - 0.3))
        y = float(rng.uniform(-f.half_width_m + 0.3, f.half_width_m - 0.3))
        if math.hypot(x - robot_x, y - robot_y) > 0.5:
            return x, y
