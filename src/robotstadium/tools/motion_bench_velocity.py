"""Steady sideways walking and turning in place: `walk_side_speed_mps` and `turn_rate_degps`.

A `walk` request at the walk's own limit on one axis (the limits the behavior reads, exported by
`motion.walk_limits`), held for a while on a perturbed model; the speed is measured from ground
truth over the second half, once the walk has reached its stride.
"""

from __future__ import annotations

import math
import statistics
from dataclasses import dataclass, replace

from robotstadium.stadium.simulation import Placement  # isort: skip

from robotstadium.motion.engine import MotionEngine
from robotstadium.motion.walk_limits import WALK_LIMITS
from robotstadium.representations import MotionRequest
from robotstadium.tools.motion_bench_walk import make_simulation
from robotstadium.geometry import wrap_rad


@dataclass(frozen=True)
class VelocityTrial:
    seed: int
    fell: bool
    forward_mps: float  # robot frame at the start of the measuring window
    side_mps: float
    turn_radps: float


def velocity_trial(seed: int, vx_mps: float, vy_mps: float, vtheta_radps: float, duration_s: float = 6.0,
                   stand_s: float = 0.5, video=None) -> VelocityTrial:
    sim = make_simulation(seed)
    frame = sim.reset(seed=seed, placements=[Placement(-1.0, 0.0, 0.0)], ball_xy_m=(2.8, 1.8))[0]
    engine = MotionEngine()
    engine.reset(frame)
    request = MotionRequest(kind="stand", request_id=0)
    start = mid = None
    unwrapped, last_theta = 0.0, None
    fell = False
    while frame.time_s < stand_s + duration_s:
        if frame.time_s >= stand_s and request.kind == "stand":
            request = MotionRequest(kind="walk", vx_mps=vx_mps, vy_mps=vy_mps, vtheta_radps=vtheta_radps, request_id=1)
        command, status = engine.step(frame, request)
        frame = sim.step([replace(command, cameras=())])[0]
        if video is not None:
            video.capture(sim)
        t = sim.truth().robots[0]
        if last_theta is not None:
            unwrapped += wrap_rad(t.theta_rad - last_theta)
        last_theta = t.theta_rad
        if not t.upright or t.body_on_ground or status.fallen != "upright":
            fell = True
            break
        if mid is None and frame.time_s >= stand_s + duration_s / 2:
            mid = (frame.time_s, t.x_m, t.y_m, t.theta_rad, unwrapped)
    end_t = sim.truth().robots[0]
    if fell or mid is None:
        return VelocityTrial(seed, fell, 0.0, 0.0, 0.0)
    span = frame.time_s - mid[0]
    dx, dy = end_t.x_m - mid[1], end_t.y_m - mid[2]
    c, s = math.cos(mid[3]), math.sin(mid[3])
    return VelocityTrial(seed, False, (c * dx + s * dy) / span, (-s * dx + c * dy) / span, (unwrapped - mid[4]) / span)


def bench_velocities(seed: int, trials: int, log=print) -> dict:
    """Sideways (alternately left and right) and turning (alternately both ways) trials."""
    side, turn = [], []
    for k in range(trials):
        sign = 1.0 if k % 2 == 0 else -1.0
        trial = velocity_trial(seed * 1000 + 700 + k, 0.0, sign * WALK_LIMITS.max_side_mps, 0.0)
        side.append(trial)
        log(f"side #{k}: {trial.side_mps:+.3f} m/s sideways, {trial.forward_mps:+.3f} m/s forward{' FELL' if trial.fell else ''}")
    for k in range(trials):
        sign = 1.0 if k % 2 == 0 else -1.0
        trial = velocity_trial(seed * 1000 + 800 + k, 0.0, 0.0, sign * WALK_LIMITS.max_turn_radps)
        turn.append(trial)
        log(f"turn #{k}: {math.degrees(trial.turn_radps):+.1f} deg/s{' FELL' if trial.fell else ''}")
    side_up = [abs(t.side_mps) for t in side if not t.fell]
    turn_up = [abs(math.degrees(t.turn_radps)) for t in turn if not t.fell]
    return {
        "walk_side_trials": len(side),
        "walk_side_falls": sum(t.fell for t in side),
        "walk_side_speed_mps": round(statistics.median(side_up), 3) if side_up else 0.0,
        "turn_rate_trials": len(turn),
        "turn_rate_falls": sum(t.fell for t in turn),
        "turn_rate_degps": round(statistics.median(turn_up), 1) if turn_up else 0.0,
    }
