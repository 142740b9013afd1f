"""The keyframe part of the motion benchmark: kicks, get-ups from real falls, fall-detection latency.

`bench_keyframes(out_dir, seed)` returns the keys `kick_distance_m_right`, `kick_distance_m_left`,
`kick_distance_m_side` (medians over seeded kicks, the ball placed at the foot within a centimetre),
`kick_falls`, `getup_success_front`, `getup_success_back` (fractions over falls caused by a push)
and `fall_detect_latency_s` (worst case, from the torso touching the carpet), and writes MP4s of a
kick and of a get-up. The controllers see only SensorFrames; ground truth is read here only to
score them. Standalone: `python -m robotstadium.tools.motion_bench_keyframes --json [--out DIR]`.
"""

from __future__ import annotations

import json
import math
import statistics
import sys
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from robotstadium.tools.motion_bench_falls import FallTrial, fall_trial
from robotstadium.tools.motion_bench_video import Video
from robotstadium.motion.fall_detector import FallDetector, protective_command
from robotstadium.motion.keyframes import KeyframePlayer
from robotstadium.motion.kicks import KickFoot, KickStyle, kick_geometry, kick_motion
from robotstadium.motion.poses import STAND_POSE_RAD
from robotstadium.representations import ActuatorCommand
from robotstadium.stadium.simulation import Placement, Simulation, StadiumConfig


@dataclass(frozen=True)
class KeyframeBenchConfig:
    kicks_per_kind: int = 10
    falls_per_side: int = 10
    ball_jitter_m: float = 0.01  # seeded variation of the ball around the kick spot
    settle_s: float = 0.4  # standing before the kick starts
    ball_stopped_mps: float = 0.02
    kick_timeout_s: float = 12.0


@dataclass(frozen=True)
class KickTrial:
    foot: str
    style: str
    seed: int
    distance_m: float  # how far the ball went from where it lay
    lateral_m: float  # its displacement along the robot's y axis (side kicks)
    fell: bool


def _stand() -> ActuatorCommand:
    return ActuatorCommand(STAND_POSE_RAD.copy(), np.ones(len(STAND_POSE_RAD)), cameras=())


def kick_trial(sim: Simulation, foot: KickFoot, style: KickStyle, seed: int,
               config: KeyframeBenchConfig = KeyframeBenchConfig(), video: Video | None = None) -> KickTrial:
    """One kick from a standing start, the ball at the foot; runs until the ball stops."""
    rng = np.random.default_rng([seed, 11])
    geometry = kick_geometry(foot, style)
    # Forward kicks start from the own half so the ball has room; side kicks from the touch line
    # the ball moves away from.
    robot_x, robot_y = (-2.3, 0.0) if style == "forward" else (0.0, -1.5 if geometry.direction_rad > 0 else 1.5)
    jitter = rng.uniform(-config.ball_jitter_m, config.ball_jitter_m, 2)
    ball0 = (robot_x + geometry.ball_x_m + jitter[0], robot_y + geometry.ball_y_m + jitter[1])
    frame = sim.reset(seed, [Placement(robot_x, robot_y, 0.0)], ball_xy_m=ball0, joint_angles_rad=STAND_POSE_RAD)[0]
    detector = FallDetector()
    player: KeyframePlayer | None = None
    fell = False
    start_s = frame.time_s
    while True:
        t = frame.time_s - start_s
        if player is None and t >= config.settle_s:
            player = KeyframePlayer(kick_motion(foot, style), frame)
        state = detector.update(frame)
        truth = sim.truth()
        if state != "upright" or not truth.robots[0].upright or truth.robots[0].body_on_ground:
            fell = True
        if fell:
            command = protective_command(frame)
        elif player is None or player.done(frame.time_s):
            command = _stand()
        else:
            command = player.step(frame)
        # No camera frames: nothing here looks, and rendering would cost more than the physics.
        frame = sim.step([replace(command, cameras=())])[0]
        if video is not None:
            video.capture(sim)
        kick_over = player is not None and player.done(frame.time_s)
        if (kick_over and truth.ball.speed_mps < config.ball_stopped_mps) or t > config.kick_timeout_s:
            break
    b = sim.truth().ball
    return KickTrial(foot, style, seed, math.hypot(b.x_m - ball0[0], b.y_m - ball0[1]), b.y_m - ball0[1], fell)


def _median(values: list[float]) -> float | None:
    return round(float(statistics.median(values)), 3) if values else None


def bench_keyframes(out_dir: Path | None = None, seed: int = 0,
                    config: KeyframeBenchConfig = KeyframeBenchConfig(), log=print) -> dict:
    """All keyframe figures as one dict (the motion-bench command merges it into its JSON)."""
    sim = Simulation(StadiumConfig.for_robots(1))
    if out_dir is not None:
        out_dir.mkdir(parents=True, exist_ok=True)
    kicks: dict[str, list[KickTrial]] = {}
    for key, foot, style in (("right", "right", "forward"), ("left", "left", "forward"), ("side", "right", "side")):
        trials = []
        for i in range(config.kicks_per_kind):
            video = Video(out_dir / f"kick_{key}.mp4") if (out_dir is not None and i == 0) else None
            trial = kick_trial(sim, foot, style, seed * 1000 + i, config, video)
            if video is not None:
                video.close()
            log(f"kick {key} #{i}: {trial.distance_m:.2f} m{' FELL' if trial.fell else ''}")
            trials.append(trial)
        kicks[key] = trials
    falls: dict[str, list[FallTrial]] = {}
    for side in ("back", "front"):
        trials = []
        for i in range(config.falls_per_side):
            video = Video(out_dir / f"getup_{side}.mp4") if (out_dir is not None and i == 0) else None
            trial = fall_trial(sim, side, seed * 1000 + i, video=video)
            if video is not None:
                video.close()
            log(f"fall {side} #{i}: fell {trial.fell_side}, detected {trial.detected_as} "
                f"latency {trial.latency_s:.2f} s, stood up {trial.stood_up}")
            trials.append(trial)
        falls[side] = trials
    latencies = [t.latency_s for ts in falls.values() for t in ts if math.isfinite(t.latency_s)]
    missed = sum(1 for ts in falls.values() for t in ts if t.fell_side is not None and not math.isfinite(t.latency_s))
    return {
        "kick_distance_m_right": _median([t.distance_m for t in kicks["right"]]),
        "kick_distance_m_left": _median([t.distance_m for t in kicks["left"]]),
        "kick_distance_m_side": _median([t.distance_m for t in kicks["side"]]),
        "kick_falls": sum(t.fell for ts in kicks.values() for t in ts),
        "kick_trials": sum(len(ts) for ts in kicks.values()),
        "getup_success_front": _fraction([t.stood_up for t in falls["front"]]),
        "getup_success_back": _fraction([t.stood_up for t in falls["back"]]),
        # null when nothing was measured; a fall never detected makes the worst case unbounded (null too,
        # with falls_undetected saying how many)
        "fall_detect_latency_s": round(max(latencies), 3) if latencies and not missed else None,
        "falls_undetected": missed,
        "falls_wrong_side": sum(1 for ts in falls.values() for t in ts if t.fell_side and t.detected_as != f"fallen_{t.fell_side}"),
    }


def _fraction(flags: list[bool]) -> float | None:
    return round(sum(flags) / len(flags), 3) if flags else None


def main(argv: list[str] | None = None) -> int:
    import argparse

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=None, help="folder for the MP4s")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--kicks", type=int, default=KeyframeBenchConfig.kicks_per_kind)
    parser.add_argument("--falls", type=int, default=KeyframeBenchConfig.falls_per_side)
    parser.add_argument("--json", action="store_true", help="print the figures as one JSON line")
    args = parser.parse_args(argv)
    config = KeyframeBenchConfig(kicks_per_kind=args.kicks, falls_per_side=args.falls)
    result = bench_keyframes(args.out, args.seed, config, log=lambda s: print(s, file=sys.stderr))
    print(json.dumps(result) if args.json else json.dumps(result, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
