"""The paper's experiment as configuration: where robot and ball start, what disturbs them, for how long.

Light on purpose (no stadium): the configuration tree and the command line read and check it
without starting the simulator.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from dataclasses import field as dc_field
from pathlib import Path

import numpy as np

from robotstadium.errors import BadInput
from robotstadium.experiments.disturbance import SHOVE_FORCE_N, DisturbanceProfile, PROFILES, resolve
from robotstadium.experiments.video import VideoConfig, validate_video
from robotstadium.faults.config import NO_FAULTS, FaultsConfig
from robotstadium.field import DEFAULT_FIELD, FieldConfig, GoalColour


@dataclass(frozen=True)
class EpisodeConfig:
    seed: int = 0
    robot_pose: tuple[float, float, float] | None = None  # x_m, y_m, theta_rad; None: drawn from the seed
    ball_xy_m: tuple[float, float] | None = None
    start_fallen: str | None = None  # "front" | "back"
    #: the disturbance profile (experiment/disturbance.py: none, paper, storm); the three
    #: fields after it override the profile's values where given (None: the profile's)
    disturb: str = "none"
    time_limit_s: float | None = None
    move_ball_every_s: float | None = None
    push_every_s: float | None = None
    #: the episode ends at this many goals (or the time limit); after each goal before the last
    #: the referee puts the ball on a new random spot
    goals: int = 1
    push_force_n: tuple[float, float] = SHOVE_FORCE_N  # a shove's magnitude range (disturbance.py)
    attack: GoalColour = "yellow"
    video: bool = True
    video_config: VideoConfig = dc_field(default_factory=VideoConfig)
    record: bool = False  # replay.rrd (the run command turns it on)
    viewer: bool = False  # MuJoCo's interactive viewer beside the simulation
    out_dir: Path | None = None
    field: FieldConfig = dc_field(default_factory=lambda: DEFAULT_FIELD)
    #: drawn starts keep this far inside the field's lines: the robot, and the ball
    robot_start_margin_m: float = 0.3
    ball_start_margin_m: float = 0.2
    #: a drawn ball lies at least this far from the drawn robot
    ball_start_clearance_m: float = 0.4
    #: a moved ball lands this far inside the lines and at least this far from the robot
    ball_move_margin_m: float = 0.3
    ball_move_clearance_m: float = 0.5
    #: the player, by registered name or MODULE:FACTORY (player_registry.py)
    player: str = "paper"
    #: the player's configuration (player_settings.PlayerSettings; None: the defaults)
    player_settings: object | None = None
    #: what goes wrong between the stadium and the player (the configuration's faults section)
    faults: FaultsConfig = NO_FAULTS
    #: the effective configuration tree (config/) as plain data, recorded in the summary with its hash
    configuration: dict | None = dc_field(default=None, compare=False)

    def disturbance(self) -> DisturbanceProfile:
        """The profile with this configuration's overrides; an unknown name raises BadInput."""
        return resolve(self.disturb, self.time_limit_s, self.move_ball_every_s, self.push_every_s)


def validate(cfg: EpisodeConfig) -> None:
    """Bad input raises BadInput naming the value."""
    f = cfg.field
    if cfg.video:
        validate_video(cfg.video_config)
    if cfg.attack not in ("yellow", "blue"):
        raise BadInput(f"--attack must be yellow or blue, got {cfg.attack!r}")
    if cfg.disturb not in PROFILES:
        raise BadInput(f"--disturb must be one of {', '.join(PROFILES)}; got {cfg.disturb!r}")
    if cfg.time_limit_s is not None and not (math.isfinite(cfg.time_limit_s) and 0 < cfg.time_limit_s <= 3600):
        raise BadInput(f"--time-limit: the time limit must be in (0, 3600] s, got {cfg.time_limit_s}")
    if not (isinstance(cfg.goals, int) and cfg.goals >= 1):
        raise BadInput(f"--goals must be at least 1, got {cfg.goals}")
    if cfg.start_fallen not in (None, "front", "back"):
        raise BadInput(f"--start-fallen must be front or back, got {cfg.start_fallen!r}")
    for name, every in (("--move-ball-every", cfg.move_ball_every_s), ("--push-every", cfg.push_every_s)):
        if every is not None and not (math.isfinite(every) and every >= 1.0):
            raise BadInput(f"{name} must be at least 1 s, got {every}")
    if cfg.robot_pose is not None:
        x, y, _ = cfg.robot_pose
        if not f.inside_field(x, y):
            raise BadInput(f"--robot {x},{y}: the robot position is outside the field (|x| <= {f.half_length_m}, "
                           f"|y| <= {f.half_width_m} m)")
    if cfg.ball_xy_m is not None:
        bx, by = cfg.ball_xy_m
        if not f.inside_field(bx, by):
            raise BadInput(f"--ball {bx},{by}: the ball position is outside the field (|x| <= {f.half_length_m}, "
                           f"|y| <= {f.half_width_m} m)")
        if cfg.robot_pose is not None and math.hypot(bx - cfg.robot_pose[0], by - cfg.robot_pose[1]) < 0.12:
            raise BadInput(f"--ball {bx},{by} is inside the robot at --robot {cfg.robot_pose[0]},{cfg.robot_pose[1]} "
                           f"(nearer than 0.12 m)")


def draw_start(cfg: EpisodeConfig) -> tuple[tuple[float, float, float], tuple[float, float]]:
    """Robot pose and ball position uniformly inside the field, from the seed. A position the user
    gave is used exactly: a drawn robot keeps ball_start_clearance_m from a given ball, a drawn ball
    from the robot (validate refuses a given pair that overlaps)."""
    rng = np.random.default_rng([cfg.seed, 11])
    f = cfg.field
    ball = cfg.ball_xy_m
    clear = cfg.ball_start_clearance_m

    def too_close(r: tuple, b: tuple | None) -> bool:
        return b is not None and math.hypot(b[0] - r[0], b[1] - r[1]) < clear

    robot = cfg.robot_pose
    rm = cfg.robot_start_margin_m
    while robot is None or (cfg.robot_pose is None and too_close(robot, ball)):
        robot = (float(rng.uniform(-f.half_length_m + rm, f.half_length_m - rm)),
                 float(rng.uniform(-f.half_width_m + rm, f.half_width_m - rm)), float(rng.uniform(-math.pi, math.pi)))
    bm = cfg.ball_start_margin_m
    while ball is None or (cfg.ball_xy_m is None and too_close(robot, ball)):
        ball = (float(rng.uniform(-f.half_length_m + bm, f.half_length_m - bm)),
                float(rng.uniform(-f.half_width_m + bm, f.half_width_m - bm)))
    return robot, ball


def random_ball_spot(rng, cfg: EpisodeConfig, robot_x: float, robot_y: float) -> tuple[float, float]:
    """Where the referee's hand puts the ball when it moves it: inside the field, away from the robot."""
    f, margin = cfg.field, cfg.ball_move_margin_m
    while True:
        x = float(rng.uniform(-f.half_length_m + margin, f.half_length_m - margin))
        y = float(rng.uniform(-f.half_width_m + margin, f.half_width_m - margin))
        if math.hypot(x - robot_x, y - robot_y) > cfg.ball_move_clearance_m:
            return x, y


def nearby_ball_spot(rng, cfg: EpisodeConfig, ball_xy_m: tuple[float, float], robot_xy_m: tuple[float, float],
                     distance_m: tuple[float, float], margin_m: float) -> tuple[float, float]:
    """Where the paper's hand puts the ball: `distance_m` from where it lay, `margin_m` inside the
    lines, away from the robot; anywhere (random_ball_spot) if 200 draws found no such spot."""
    f = cfg.field
    for _ in range(200):
        r, angle = rng.uniform(*distance_m), rng.uniform(-math.pi, math.pi)
        x, y = ball_xy_m[0] + r * math.cos(angle), ball_xy_m[1] + r * math.sin(angle)
        if (abs(x) <= f.half_length_m - margin_m and abs(y) <= f.half_width_m - margin_m
                and math.dist((x, y), robot_xy_m) > cfg.ball_move_clearance_m):
            return float(x), float(y)
    return random_ball_spot(rng, cfg, *robot_xy_m)


__all__ = ["EpisodeConfig", "validate", "draw_start", "random_ball_spot", "nearby_ball_spot"]
