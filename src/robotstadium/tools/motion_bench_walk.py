"""Walk and turn trials in the stadium, through the motion engine only (benchmarks and tests).

A trial builds a perturbed model from its seed (masses +-10 %, foot friction 0.7-1.2, servo gains
+-20 %: the controller keeps the nominal model), lets the robot stand, sends one request and
measures the result from ground truth: fell or not, distance, speed, heading error.
"""

from __future__ import annotations

import math
import statistics
from dataclasses import dataclass, replace
from pathlib import Path

from robotstadium.stadium.simulation import Perturbation, Placement, Simulation, StadiumConfig  # isort: skip

from robotstadium.motion.engine import EngineConfig, MotionEngine
from robotstadium.representations import MotionRequest
from robotstadium.geometry import wrap_rad


@dataclass(frozen=True)
class WalkTrialConfig:
    distance_m: float = 2.0
    stand_s: float = 0.5
    timeout_s: float = 30.0
    start: Placement = Placement(-1.5, 0.0, 0.0)
    perturbed: bool = True


@dataclass(frozen=True)
class WalkTrial:
    seed: int
    fell: bool
    done: bool
    distance_m: float  # along the start heading
    lateral_m: float
    duration_s: float  # from the request to done (or to the fall)
    heading_error_rad: float  # final heading minus the requested one (ground truth)
    odometry_error_m: float  # |odometry - truth| displacement at the end
    steady_speed_mps: float = 0.0  # over the middle half of the distance (no start, no stop)

    @property
    def speed_mps(self) -> float:
        return self.distance_m / self.duration_s if self.duration_s > 0 else 0.0


def make_simulation(seed: int, perturbed: bool = True) -> Simulation:
    return Simulation(StadiumConfig(perturbation=Perturbation() if perturbed else None))


def run_request(sim: Simulation, seed: int, request: MotionRequest, config: WalkTrialConfig = WalkTrialConfig(),
                engine_config: EngineConfig = EngineConfig(), video=None) -> WalkTrial:
    """Stand, send `request` until it is done, a fall, or the timeout; measure with truth."""
    frame = sim.reset(seed=seed, placements=[config.start], ball_xy_m=(2.8, 1.8))[0]
    engine = MotionEngine(engine_config)
    engine.reset(frame)
    stand = MotionRequest(kind="stand", request_id=0)
    for _ in range(int(config.stand_s / sim.config.control_timestep_s)):
        command, _ = engine.step(frame, stand)
        frame = sim.step([replace(command, cameras=())])[0]  # no images: nothing here looks
    t0 = sim.truth().robots[0]
    odo0 = engine.odometry.pose
    start_s, fell, done = frame.time_s, False, False
    c, s = math.cos(t0.theta_rad), math.sin(t0.theta_rad)
    quarter = config.distance_m / 4 if request.kind == "walk_to" else math.inf
    crossed: list[float] = []  # times at which a quarter and three quarters of the way were passed
    while frame.time_s - start_s < config.timeout_s:
        command, status = engine.step(frame, request)
        frame = sim.step([replace(command, cameras=())])[0]
        if video is not None:
            video.capture(sim)
        truth = sim.truth().robots[0]
        along_now = c * (truth.x_m - t0.x_m) + s * (truth.y_m - t0.y_m)
        if len(crossed) < 2 and along_now >= quarter * (1 + 2 * len(crossed)):
            crossed.append(frame.time_s)
        if not truth.upright or truth.body_on_ground or status.fallen != "upright":
            fell = True
            break
        if status.done:
            done = True
            break
    t1 = sim.truth().robots[0]
    dx, dy = t1.x_m - t0.x_m, t1.y_m - t0.y_m
    along, lateral = c * dx + s * dy, -s * dx + c * dy
    odo = engine.odometry.pose.relative_to(odo0)
    wanted = request.dtheta_rad if request.kind in ("walk_to", "turn") else 0.0
    heading_error = wrap_rad(t1.theta_rad - t0.theta_rad - wanted)
    steady = 2 * quarter / (crossed[1] - crossed[0]) if len(crossed) == 2 and crossed[1] > crossed[0] else 0.0
    return WalkTrial(seed, fell, done, along, lateral, frame.time_s - start_s, heading_error,
                     math.hypot(odo.x_m - along, odo.y_m - lateral), steady)


def walk_trial(seed: int, config: WalkTrialConfig = WalkTrialConfig(), engine_config: EngineConfig = EngineConfig(),
               video=None) -> WalkTrial:
    sim = make_simulation(seed, config.perturbed)
    request = MotionRequest(kind="walk_to", dx_m=config.distance_m, request_id=1)
    return run_request(sim, seed, request, config, engine_config, video)


def turn_trial(seed: int, angle_rad: float, config: WalkTrialConfig = WalkTrialConfig(),
               engine_config: EngineConfig = EngineConfig(), video=None) -> WalkTrial:
    sim = make_simulation(seed, config.perturbed)
    request = MotionRequest(kind="turn", dtheta_rad=angle_rad, request_id=1)
    return run_request(sim, seed, request, config, engine_config, video)


def _video(out_dir: Path | None, name: str):
    if out_dir is None:
        return None
    from robotstadium.tools.motion_bench_video import Video

    out_dir.mkdir(parents=True, exist_ok=True)
    return Video(out_dir / name, azimuth_deg=120.0)


def bench_walk(trials: int = 20, seed: int = 0, out_dir: Path | None = None, log=print,
               config: WalkTrialConfig = WalkTrialConfig(), engine_config: EngineConfig = EngineConfig()) -> dict:
    """The walk keys of motion-bench: straight walks, then turns of 90, 180 and -45 deg."""
    walks = []
    for i in range(trials):
        video = _video(out_dir, "walk.mp4") if i == 0 else None
        trial = walk_trial(seed * 1000 + i, config, engine_config, video)
        if video is not None:
            video.close()
        log(f"walk #{i}: {trial.distance_m:.2f} m in {trial.duration_s:.1f} s ({trial.speed_mps:.3f} m/s, "
            f"{trial.steady_speed_mps:.3f} m/s in the middle), "
            f"heading {math.degrees(trial.heading_error_rad):+.1f} deg, odometry error {trial.odometry_error_m:.3f} m"
            f"{' FELL' if trial.fell else ''}")
        walks.append(trial)
    turns = []
    for k, angle_deg in enumerate((90.0, 180.0, -45.0)):
        video = _video(out_dir, "turn_90.mp4") if k == 0 else None
        trial = turn_trial(seed * 1000 + 500 + k, math.radians(angle_deg), config, engine_config, video)
        if video is not None:
            video.close()
        log(f"turn {angle_deg:+.0f} deg: error {math.degrees(trial.heading_error_rad):+.1f} deg in "
            f"{trial.duration_s:.1f} s, drift {math.hypot(trial.distance_m, trial.lateral_m):.3f} m{' FELL' if trial.fell else ''}")
        turns.append(trial)
    upright = [t for t in walks if not t.fell]
    return {
        "walk_trials": len(walks),
        "walk_falls": sum(t.fell for t in walks),
        "walk_speed_mps": round(statistics.median([t.speed_mps for t in upright]), 3) if upright else 0.0,
        "walk_speed_steady_mps": round(statistics.median([t.steady_speed_mps for t in upright]), 3) if upright else 0.0,
        "walk_distance_m_median": round(statistics.median([t.distance_m for t in walks]), 3),
        "walk_heading_error_deg_max": round(max(abs(math.degrees(t.heading_error_rad)) for t in walks), 2),
        "walk_odometry_error_m_max": round(max(t.odometry_error_m for t in walks), 3),
        "turn_trials": len(turns),
        "turn_falls": sum(t.fell for t in turns),
        "turn_error_deg_max": round(max(abs(math.degrees(t.heading_error_rad)) for t in turns), 2),
    }
