"""Shoves of a fixed impulse from seeded random directions: the `push_survival_*` keys.

Walking robots walk forwards at the walk's full speed; standing ones stand. Each gets one push on
the torso, 0.1 s long, of a fixed impulse (2.0 N*s walking, 2.5 N*s standing: SPEC 4b turns them
into 0.41 and 0.51 m/s of body velocity), after 3 s, and is judged from ground truth 3 s later.
A survivor may have stepped: only a torso or a knee on the carpet counts as a fall.

The walk is deterministic, so a push 3 s into every walk lands in the same moment of the gait
(the right foot late in its swing): `push_survival_walking` is that moment's figure. The
`_any_phase` trials add a seeded delay of up to one gait cycle (two steps), the same directions.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

import numpy as np

from robotstadium.stadium.simulation import Placement, Simulation, StadiumConfig  # isort: skip

from robotstadium import nao
from robotstadium.motion.engine import MotionEngine
from robotstadium.motion.walk import WalkConfig
from robotstadium.motion.walk_limits import WALK_LIMITS
from robotstadium.representations import MotionRequest

PUSH_DURATION_S = 0.1


@dataclass(frozen=True)
class PushSurvivalConfig:
    walking_impulse_ns: float = 2.0
    standing_impulse_ns: float = 2.5
    trials_per_kind: int = 40
    before_s: float = 3.0
    after_s: float = 3.0
    any_phase: bool = True  # also the walking trials at a random moment of the gait

    def __post_init__(self) -> None:
        for name in ("walking_impulse_ns", "standing_impulse_ns", "before_s", "after_s"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise ValueError(f"{name} must be finite and positive, got {value}")
        if self.trials_per_kind < 1:
            raise ValueError(f"trials_per_kind must be at least 1, got {self.trials_per_kind}")


def push_trial(sim: Simulation, seed: int, impulse_ns: float, angle_rad: float, walking: bool,
               config: PushSurvivalConfig = PushSurvivalConfig(), video=None,
               engine: MotionEngine | None = None, delay_s: float = 0.0) -> bool:
    """True when the robot is still on its feet `after_s` after the shove (at before_s + delay_s)."""
    frames = sim.reset(seed, [Placement(-1.0, 0.0, 0.0)])
    engine = engine or MotionEngine()
    engine.reset(frames[0])
    request = (MotionRequest(kind="walk", vx_mps=WALK_LIMITS.max_forward_mps, request_id=1) if walking
               else MotionRequest(request_id=1))
    dt = sim.config.control_timestep_s
    push_tick = int(round((config.before_s + delay_s) / dt))
    force_n = impulse_ns / PUSH_DURATION_S
    for k in range(push_tick + int(round(config.after_s / dt))):
        if k == push_tick:
            sim.push(0, (force_n * math.cos(angle_rad), force_n * math.sin(angle_rad), 0.0), PUSH_DURATION_S)
        command, _ = engine.step(frames[0], request)
        frames = sim.step([command])
        if video is not None:
            video.capture(sim)
        truth = sim.truth().robots[0]
        if not truth.upright or truth.body_on_ground:
            return False
    return True


def bench_push_survival(seed: int, config: PushSurvivalConfig = PushSurvivalConfig(),
                        log: Callable[[str], None] = lambda s: None, video_for=None) -> dict:
    """video_for(kind) -> a Video or None, for the first trial of each kind."""
    sim = Simulation(StadiumConfig())
    rng = np.random.default_rng([seed, 47])
    out: dict = {}
    for kind, impulse in (("walking", config.walking_impulse_ns), ("standing", config.standing_impulse_ns)):
        survived = 0
        for k in range(config.trials_per_kind):
            angle = float(rng.uniform(-math.pi, math.pi))
            video = video_for(kind) if (video_for is not None and k == 0) else None
            ok = push_trial(sim, seed * 1000 + 300 + k, impulse, angle, kind == "walking", config, video)
            if video is not None:
                video.close()
            survived += ok
            log(f"push {kind} {impulse:.1f} N*s from {math.degrees(angle):+.0f} deg: {'stood' if ok else 'FELL'}")
        out[f"push_survival_{kind}"] = round(survived / config.trials_per_kind, 3)
        out[f"push_impulse_{kind}_ns"] = impulse
        out[f"push_trials_{kind}"] = config.trials_per_kind
    if config.any_phase:
        cycle_s = 2.0 * WalkConfig().step_duration_s
        survived = 0
        for k in range(config.trials_per_kind):
            angle, delay = float(rng.uniform(-math.pi, math.pi)), float(rng.uniform(0.0, cycle_s))
            ok = push_trial(sim, seed * 1000 + 500 + k, config.walking_impulse_ns, angle, True, config, delay_s=delay)
            survived += ok
            log(f"push walking {config.walking_impulse_ns:.1f} N*s from {math.degrees(angle):+.0f} deg, "
                f"{delay:.2f} s later: {'stood' if ok else 'FELL'}")
        out["push_survival_walking_any_phase"] = round(survived / config.trials_per_kind, 3)
        out["push_trials_walking_any_phase"] = config.trials_per_kind
    out["push_delta_v_walking_mps"] = round(config.walking_impulse_ns / nao.TOTAL_MASS_KG, 3)
    out["push_delta_v_standing_mps"] = round(config.standing_impulse_ns / nao.TOTAL_MASS_KG, 3)
    return out
