"""Localization figures on synthetic data: `python -m robotstadium.localization.bench [--seeds N]`.

Prints one JSON object as its last line: particle-filter update time and error (synthetic walks
with oracle percepts at 30 frames per second and drifting odometry), kidnap recovery time,
triangulation error and time, ball-filter prediction error and jump-detection delay. Seeded; the
stadium-backed figures are perception-bench's.
"""

from __future__ import annotations

import json
import math
import sys
import time

import numpy as np

from robotstadium.geometry import wrap_rad
from robotstadium.localization.ball_filter import DEFAULT_BALL_FILTER, BallFilter
from robotstadium.localization.landmarks import sightings_from_percepts
from robotstadium.localization.oracle import OraclePerceptProvider, head_joint_angles
from robotstadium.localization.self_locator import SelfLocator
from robotstadium.localization.synthetic_walk import compose, pose_error, walk
from robotstadium.localization.triangulation import triangulate
from robotstadium.representations import RobotPose


def filter_figures(seeds: int) -> dict:
    update_ms, error_m, error_deg, recovery_s = [], [], [], []
    for seed in range(seeds):
        start = (-1.0 + 0.3 * seed, -0.5, 0.3)
        wrong = RobotPose(start[0] + 1.0, start[1] + 0.8, start[2] + 1.0, 0.3, 0.3, True)
        locator = SelfLocator(seed=seed, initial_pose=wrong)
        last = None
        for tick in walk(seed, duration_s=10.0, start=start, percept_every=3):
            t0 = time.perf_counter()
            pose = locator.update(tick.odometry, tick.percepts)
            update_ms.append(1e3 * (time.perf_counter() - t0))
            last = tick
        d, a = pose_error(pose, last.truth)
        error_m.append(d)
        error_deg.append(math.degrees(a))
        # kidnap: put down elsewhere, odometry carries on; time until the error is under 0.2 m
        for tick in walk(seed + 100, duration_s=20.0, start=(1.0, -0.8, 2.0), percept_every=3):
            pose = locator.update(compose(last.odometry, tick.odometry), tick.percepts)
            if pose_error(pose, tick.truth)[0] < 0.2:
                recovery_s.append(tick.time_s)
                break
        else:
            recovery_s.append(math.inf)
    return {
        "pf_update_ms_median": round(float(np.median(update_ms)), 3),
        "pf_update_ms_p95": round(float(np.percentile(update_ms, 95)), 3),
        "pf_error_m_median_after_10s": round(float(np.median(error_m)), 3),
        "pf_error_deg_median_after_10s": round(float(np.median(error_deg)), 2),
        "kidnap_recovery_s_median": round(float(np.median(recovery_s)), 2),
        "kidnap_recovered": int(np.sum(np.isfinite(recovery_s))),
    }


def triangulation_figures(samples: int = 200) -> dict:
    rng = np.random.default_rng(5)
    oracle = OraclePerceptProvider(seed=5)
    err_m, err_deg, call_ms, near_m = [], [], [], []
    while len(err_m) < samples:
        truth = (rng.uniform(-2.5, 2.5), rng.uniform(-1.8, 1.8), rng.uniform(-math.pi, math.pi))
        goal_x = 3.05 if rng.random() < 0.5 else -3.05
        yaw = float(np.clip(math.atan2(-truth[1], goal_x - truth[0]) - truth[2], -1.5, 1.5))
        yaw = wrap_rad(yaw)
        if abs(yaw) > 2.0:
            continue
        sightings = sightings_from_percepts(oracle.percepts(0.0, truth, head_joint_angles(yaw, 0.0)))
        if len(sightings) < 2:
            continue
        t0 = time.perf_counter()
        fix = triangulate(sightings)
        call_ms.append(1e3 * (time.perf_counter() - t0))
        if fix is None:
            continue
        d, a = pose_error(fix.pose, truth)
        err_m.append(d)
        err_deg.append(math.degrees(a))
        if max(math.hypot(s.x_m - truth[0], s.y_m - truth[1]) for s in sightings) <= 3.0:
            near_m.append(d)
    return {
        "triangulation_error_m_median": round(float(np.median(err_m)), 3),
        "triangulation_error_deg_median": round(float(np.median(err_deg)), 2),
        "triangulation_ms_median": round(float(np.median(call_ms)), 2),
        # the geometry, not the solver, limits a far fix: two posts 1.6 m apart seen from 4 m
        "triangulation_error_m_median_within_3m": round(float(np.median(near_m)), 3) if near_m else None,
        "triangulation_samples_within_3m": len(near_m),
    }


def ball_figures() -> dict:
    rng = np.random.default_rng(9)
    robot = RobotPose(-1.0, 0.0, 0.0, 0.03, 0.02, True)
    errors, delays = [], []
    for trial in range(20):
        v0 = rng.uniform(0.6, 1.6)
        ball, decel = BallFilter(), DEFAULT_BALL_FILTER.deceleration_mps2
        for k in range(31):  # one second at 30 Hz of a ball rolling away from the robot
            t = k / 30
            x = 0.3 + v0 * t - 0.5 * decel * t * t
            noisy = x * (1 + rng.normal(0, 0.03))
            ball.observe(t, (noisy, rng.normal(0, 0.02)), robot)
        t_stop = v0 / decel
        tt = min(2.0, t_stop)
        truth = 0.3 + v0 * tt - 0.5 * decel * tt * tt - 1.0
        errors.append(abs(ball.predict_position(1.0)[0] - truth))
        jumps = ball.jumps
        for k in range(10):  # then it is put back 1 m to the side
            ball.observe(2.0 + k / 30, (1.0, 1.0 + rng.normal(0, 0.02)), robot)
            if ball.jumps > jumps:
                delays.append(k + 1)
                break
    return {
        "ball_prediction_error_m_median_1s_ahead": round(float(np.median(errors)), 3),
        "ball_jump_detected_after_observations_median": float(np.median(delays)) if delays else None,
    }


def main(argv: list[str] | None = None) -> None:
    argv = sys.argv[1:] if argv is None else argv
    seeds = int(argv[argv.index("--seeds") + 1]) if "--seeds" in argv else 5
    figures = {"seeds": seeds, **filter_figures(seeds), **triangulation_figures(), **ball_figures()}
    print(json.dumps(figures))


if __name__ == "__main__":
    main()
