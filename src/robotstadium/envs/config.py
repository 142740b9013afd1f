"""The environments' keyword arguments: one frozen dataclass, validated when the environment is made.

`gymnasium.make("robotstadium/NaoSoccer-v0", decision_period_s=0.2, time_limit_s=60)` passes its
keyword arguments here. An unknown name is refused naming itself (and the nearest known one); a
bad value is refused naming the argument and the value. The scenario's own checks (placements
inside the field, the ball not inside the robot, disturbance periods) are the paper's experiment's
(`experiments.episode.validate`), so the environment and `robotstadium run` accept the same starts.

Reward shaping (off by default, `reward_shaping={"term": weight, ...}`; the referee's ground truth,
never part of the observation):
- `robot_to_ball`: weight x (metres the robot came nearer to the ball during the step)
- `ball_to_goal`: weight x (metres the ball came nearer to the attacked goal's centre)
- `fall`: -weight for every fall (torso from upright to more than 45 deg off vertical)
"""

from __future__ import annotations

import difflib
import math
from dataclasses import dataclass, fields, replace
from typing import Any, Mapping

from robotstadium.experiments.episode_config import EpisodeConfig, validate

SHAPING_TERMS = ("robot_to_ball", "ball_to_goal", "fall")
CONTROL_TICK_S = 0.010  # the stadium's control tick (StadiumConfig.control_timestep_s)


@dataclass(frozen=True)
class SoccerEnvConfig:
    """The scenario and the interface of NaoSoccer-v0 (and, with its own defaults, of the others)."""

    decision_period_s: float = 0.1  # one env step; the motion engine runs every 10 ms inside it
    time_limit_s: float = 180.0  # truncated here (simulated time)
    robot_pose: tuple[float, float, float] | None = None  # x_m, y_m, theta_deg; None: drawn from the seed
    ball_xy: tuple[float, float] | None = None  # metres; None: drawn from the seed
    start_fallen: str | None = None  # "front" | "back"
    move_ball_every_s: float | None = None  # the paper's moved ball: somewhere else every this often
    push_every_s: float | None = None  # a shove on the torso this often, magnitude in push_force_n
    push_force_n: tuple[float, float] = EpisodeConfig.push_force_n
    attack: str = "yellow"
    reward_shaping: Mapping[str, float] | None = None
    clip_actions: bool = False  # True: actions outside the space are clipped, not refused
    info_every_step: bool = False  # True: the episode's statistics in every step's info, not only the last's
    camera: str | None = "CameraTop"  # NaoSoccerJoints-v0 only: the camera it looks through (None: none)

    def episode(self, seed: int) -> EpisodeConfig:
        """The paper's experiment with these settings (start drawn from `seed` where not given)."""
        pose = None
        if self.robot_pose is not None:
            x, y, theta_deg = self.robot_pose
            pose = (float(x), float(y), math.radians(float(theta_deg)))
        ball = None if self.ball_xy is None else (float(self.ball_xy[0]), float(self.ball_xy[1]))
        return EpisodeConfig(seed=seed, robot_pose=pose, ball_xy_m=ball, start_fallen=self.start_fallen,
                             time_limit_s=self.time_limit_s, move_ball_every_s=self.move_ball_every_s,
                             push_every_s=self.push_every_s, push_force_n=tuple(self.push_force_n),
                             attack=self.attack, video=False)

    @property
    def ticks_per_step(self) -> int:
        return int(round(self.decision_period_s / CONTROL_TICK_S))


def _number(name: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ValueError(f"{name} must be a finite number, got {value!r}")
    return float(value)


def _pair(name: str, value: Any, size: int) -> tuple[float, ...]:
    try:
        items = tuple(value)
    except TypeError:
        raise ValueError(f"{name} must be {size} numbers, got {value!r}") from None
    if len(items) != size:
        raise ValueError(f"{name} must be {size} numbers, got {value!r}")
    return tuple(_number(name, v) for v in items)


def check_config(cfg: SoccerEnvConfig, min_period_s: float = 0.02) -> SoccerEnvConfig:
    """The configuration with its values checked (ValueError naming the argument otherwise)."""
    period = _number("decision_period_s", cfg.decision_period_s)
    ticks = period / CONTROL_TICK_S
    if not (min_period_s - 1e-9 <= period <= 1.0) or abs(ticks - round(ticks)) > 1e-6:
        raise ValueError(f"decision_period_s must be a multiple of {CONTROL_TICK_S} s in "
                         f"[{min_period_s}, 1.0], got {cfg.decision_period_s!r}")
    changes: dict[str, Any] = {"decision_period_s": period}
    changes["time_limit_s"] = _number("time_limit_s", cfg.time_limit_s)
    if cfg.robot_pose is not None:
        changes["robot_pose"] = _pair("robot_pose", cfg.robot_pose, 3)
    if cfg.ball_xy is not None:
        changes["ball_xy"] = _pair("ball_xy", cfg.ball_xy, 2)
    changes["push_force_n"] = _pair("push_force_n", cfg.push_force_n, 2)
    lo, hi = changes["push_force_n"]
    if not 0.0 <= lo <= hi:
        raise ValueError(f"push_force_n must be (low, high) with 0 <= low <= high, got {cfg.push_force_n!r}")
    for name in ("move_ball_every_s", "push_every_s"):
        if getattr(cfg, name) is not None:
            changes[name] = _number(name, getattr(cfg, name))
    for name in ("clip_actions", "info_every_step"):
        if not isinstance(getattr(cfg, name), bool):
            raise ValueError(f"{name} must be True or False, got {getattr(cfg, name)!r}")
    if cfg.camera not in (None, "CameraTop", "CameraBottom"):
        raise ValueError(f"camera must be 'CameraTop', 'CameraBottom' or None, got {cfg.camera!r}")
    shaping = dict(cfg.reward_shaping or {})
    for term, weight in shaping.items():
        if term not in SHAPING_TERMS:
            raise ValueError(f"unknown reward_shaping term {term!r} (known: {', '.join(SHAPING_TERMS)})")
        shaping[term] = _number(f"reward_shaping[{term!r}]", weight)
    changes["reward_shaping"] = shaping
    checked = replace(cfg, **changes)
    # the paper's experiment names the bad placement, attack, time limit or disturbance
    validate(checked.episode(0))
    return checked


def config_from_kwargs(kwargs: Mapping[str, Any], defaults: SoccerEnvConfig = SoccerEnvConfig(),
                       min_period_s: float = 0.02, known: tuple[str, ...] | None = None) -> SoccerEnvConfig:
    """A checked configuration from an environment's keyword arguments; unknown names are refused."""
    names = known or tuple(f.name for f in fields(SoccerEnvConfig))
    for key in kwargs:
        if key not in names:
            near = difflib.get_close_matches(key, names, n=1)
            hint = f" (did you mean {near[0]!r}?)" if near else ""
            raise TypeError(f"unknown keyword argument {key!r}{hint}; known: {', '.join(names)}")
    return check_config(replace(defaults, **kwargs), min_period_s)


__all__ = ["SoccerEnvConfig", "SHAPING_TERMS", "check_config", "config_from_kwargs"]
