"""A synthetic walk for the filter tests and the bench: true path, drifting odometry, oracle percepts.

The truth here is made up by the walk itself, not taken from the stadium, so the filter can be
exercised in milliseconds; the stadium-backed walk is perception-bench's (tools/perception_walk).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from robotstadium.geometry import wrap_rad
from robotstadium import nao
from robotstadium.localization.oracle import OracleConfig, OraclePerceptProvider, head_joint_angles
from robotstadium.representations import Odometry


@dataclass(frozen=True)
class Tick:
    time_s: float
    truth: tuple[float, float, float]
    odometry: Odometry
    percepts: tuple


def walk(seed: int, duration_s: float = 20.0, start=(-1.0, -0.5, 0.3), dt_s: float = nao.CONTROL_PERIOD_S,
         percept_every: int = 10, odo_scale: float = 1.08, odo_turn_bias_radps: float = 0.02,
         oracle: OracleConfig = OracleConfig()):
    """Walk forward at 0.15 m/s while turning slowly, sweeping the head in 40 deg steps."""
    rng = np.random.default_rng(seed)
    provider = OraclePerceptProvider(oracle, seed=seed)
    x, y, th = start
    ox = oy = oth = 0.0
    sweep = [-1.4, -0.7, 0.0, 0.7, 1.4, 0.7, 0.0, -0.7]
    for k in range(int(duration_s / dt_s)):
        t = k * dt_s
        v, w = 0.15, 0.25 * math.sin(0.2 * t)
        if abs(x) > 2.3 or abs(y) > 1.5:  # turn back towards the centre near the edges
            w = 0.6 * math.sin(math.atan2(-y, -x) - th)
        x += v * dt_s * math.cos(th)
        y += v * dt_s * math.sin(th)
        th += w * dt_s
        # odometry overestimates the step (slip) and drifts in heading, as SPEC 4a saw
        ox += odo_scale * v * dt_s * math.cos(oth)
        oy += odo_scale * v * dt_s * math.sin(oth)
        oth += (w + odo_turn_bias_radps + rng.normal(0, 0.02)) * dt_s
        percepts = ()
        if k % percept_every == 0:
            yaw = sweep[int(t / 0.5) % len(sweep)]
            percepts = (provider.percepts(t, (x, y, th), head_joint_angles(yaw, 0.0)),)
        yield Tick(t, (x, y, th), Odometry(ox, oy, oth), percepts)


def pose_error(pose, truth) -> tuple[float, float]:
    d = math.hypot(pose.x_m - truth[0], pose.y_m - truth[1])
    a = abs(wrap_rad(pose.theta_rad - truth[2]))
    return d, a


def compose(base: Odometry, step: Odometry) -> Odometry:
    """`step` (an odometry that started at zero) continued from `base`: a rigid composition."""
    c, s = math.cos(base.theta_rad), math.sin(base.theta_rad)
    return Odometry(base.x_m + c * step.x_m - s * step.y_m, base.y_m + s * step.x_m + c * step.y_m,
                    base.theta_rad + step.theta_rad)
