"""Walk velocities that bring the robot to a target point and heading (robot frame).

Far from the target the robot turns to face it and walks forwards, which is the Nao's fast and
stable gait; near it the robot walks omnidirectionally and turns to the final heading, which is
how the paper's position adjustment combines small lateral steps with a turn (V.A.2).

Two switches choose between the paper's rules and ours. `walk_rule`: "paper" plans legs (V.A.1:
"the desired longitude divided by the step size, and the result is truncated"; it "executes one
step or more, stopping before walking any more"): turn in place to face the target, walk that
many whole steps, stop, look again; "closed_loop" (ours) steers velocities every tick. `turn_rule`:
"paper_10deg" turns in place in multiples of 10 deg, so that at most 5 deg are left (V.A.2);
"continuous" (ours) turns by any angle.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

from robotstadium.behavior.geometry import Point, wrap_rad
from robotstadium.motion.footsteps import StepLimits
from robotstadium.motion.walk_limits import WALK_LIMITS

WalkRule = Literal["paper", "closed_loop"]
TurnRule = Literal["paper_10deg", "continuous"]


@dataclass(frozen=True)
class WalkControlConfig:
    # What the walk grants (motion.walk_limits), not a copy: asking for more was clamped anyway
    max_vx_mps: float = WALK_LIMITS.max_forward_mps
    max_back_vx_mps: float = min(0.06, WALK_LIMITS.max_backward_mps)  # backwards is blind: slower
    max_vy_mps: float = WALK_LIMITS.max_side_mps
    max_vtheta_radps: float = WALK_LIMITS.max_turn_radps
    position_gain_per_s: float = 1.2  # velocity per metre of error, near the target
    cruise_side_gain_per_s: float = 0.4
    #: rad/s per rad of heading error. Low: the walk holds its own heading goal, so a turn rate
    #: accumulates there, and with the step's latency a higher gain made the heading swing +-15 deg
    turn_gain_per_s: float = 0.6
    heading_deadband_rad: float = math.radians(4.0)  # cruising: no turn for smaller errors
    face_target_beyond_m: float = 0.5  # farther than this: face the target and walk forwards
    walk_heading_gate_rad: float = math.radians(35.0)  # forward speed fades to 0 at this error
    slow_down_within_m: float = 0.4  # forward speed ramps down inside this distance
    #: at the full turn rate the forward speed is cut by this fraction: fast curves topple a Nao
    turn_slowdown: float = 0.5
    accel_mps2: float = 0.3  # requested speeds change at most this fast
    angular_accel_radps2: float = 1.5
    #: "paper": whole steps, then stop and look again; "closed_loop" (ours): steered every tick,
    #: so a moved ball changes the path at once and no step is lost to stopping
    walk_rule: WalkRule = "closed_loop"
    #: the paper's step size: the walk's full forward step (what the walk grants, not a copy)
    step_length_m: float = StepLimits().forward_m
    #: "paper_10deg": turns in place in multiples of paper_turn_step_rad; "continuous" (ours): any
    #: angle, as the walk turns to within 2 deg on odometry and the kick wants 7 deg
    turn_rule: TurnRule = "continuous"
    paper_turn_step_rad: float = math.radians(10.0)  # the paper: "intervals of 10 degrees"


def _clip(value: float, low: float, high: float) -> float:
    return min(max(value, low), high)


def walk_velocities(target: Point, final_heading_rad: float | None, config: WalkControlConfig) -> tuple[float, float, float]:
    """(vx, vy, vtheta) toward `target`; final_heading_rad is relative to the robot's heading now."""
    tx, ty = target
    distance = math.hypot(tx, ty)
    bearing = math.atan2(ty, tx) if distance > 1e-6 else 0.0
    turn_max = config.max_vtheta_radps
    if distance > config.face_target_beyond_m or final_heading_rad is None:
        # Cruise: heading error is the bearing of the target; forward speed only when facing it.
        error = 0.0 if abs(bearing) < config.heading_deadband_rad else bearing
        vtheta = _clip(config.turn_gain_per_s * error, -turn_max, turn_max)
        facing = max(0.0, 1.0 - abs(bearing) / config.walk_heading_gate_rad)
        ramp = min(1.0, distance / config.slow_down_within_m)
        vx = config.max_vx_mps * facing * ramp * (1.0 - config.turn_slowdown * abs(vtheta) / turn_max)
        # Little side-stepping on the way: the sway of each step moves the target sideways too.
        vy = _clip(config.cruise_side_gain_per_s * ty, -config.max_vy_mps, config.max_vy_mps) * facing
        return vx, vy, vtheta
    # Fine positioning: every axis at once, proportional and clipped; a large turn first.
    vtheta = _clip(config.turn_gain_per_s * wrap_rad(final_heading_rad), -turn_max, turn_max)
    slow = 1.0 - config.turn_slowdown * abs(vtheta) / turn_max
    vx = _clip(config.position_gain_per_s * tx, -config.max_back_vx_mps, config.max_vx_mps) * slow
    vy = _clip(config.position_gain_per_s * ty, -config.max_vy_mps, config.max_vy_mps) * slow
    return vx, vy, vtheta


def planned_turn_rad(angle_rad: float, config: WalkControlConfig) -> float:
    """The turn in place the robot makes for a wanted turn: the angle itself, or the paper's
    nearest multiple of 10 deg (at most 5 deg left over, 0 below 5 deg)."""
    if config.turn_rule == "continuous":
        return angle_rad
    return config.paper_turn_step_rad * round(angle_rad / config.paper_turn_step_rad)


def paper_leg(target: Point, config: WalkControlConfig) -> tuple[str, float, float] | None:
    """The next leg of the paper's walk to `target` (robot frame) as (kind, dx_m, dtheta_rad): a
    turn in place to face it, else the distance divided by the step size, truncated, in whole
    steps straight ahead ("one step or more"); None when less than half a step is left."""
    distance = math.hypot(*target)
    if distance < config.step_length_m / 2.0:
        return None
    bearing = math.atan2(target[1], target[0])
    turn = planned_turn_rad(bearing, config)
    if config.turn_rule == "continuous" and abs(bearing) < config.heading_deadband_rad:
        turn = 0.0
    if turn != 0.0:
        return "turn", 0.0, turn
    steps = max(1, int(distance / config.step_length_m))
    return "walk_to", steps * config.step_length_m, 0.0
