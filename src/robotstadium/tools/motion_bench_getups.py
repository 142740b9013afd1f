"""Getting up after a shove from any direction: the `getups` section of `robotstadium motion-bench`.

The keyframe section measures get-ups after falls straight forwards or backwards from a standing
start. In play the robot is shoved from any side, often while walking, and lands on a flank, with
its arms and legs anywhere. Here a robot standing or walking (every other trial) gets a shove in
a seeded direction hard enough to topple it, and the motion engine is asked to get up the way
the field player's E8 asks: a `get_up` request once it lies, a fresh one when the last has ended
with the robot still down or has run for the behavior's get-up timeout. Judged from ground truth:
standing on its feet and still standing `STAY_UP_S` later (a rise that topples over at its end
has not stood; the trial goes on as E8 would), and how long it took from the shove to the
standing that lasted.
"""

from __future__ import annotations

import math
import statistics
from dataclasses import dataclass
from typing import Callable

import numpy as np

from robotstadium.behavior.field_player_config import DEFAULT_FIELD_PLAYER
from robotstadium.representations import MotionRequest
from robotstadium.stadium.simulation import Simulation, StadiumConfig
from robotstadium.tools.motion_bench_falls import FallTrialConfig
from robotstadium.tools.motion_bench_pushes import shove, start_trial

PUSH_FORCE_N = 40.0  # the pushes section: 35 N toppled 7 of 8
#: standing this long after the get-up to count, as for the keyframes section's falls
STAY_UP_S = FallTrialConfig().stand_after_s


@dataclass(frozen=True)
class GetUpTrial:
    seed: int
    angle_deg: float
    walking: bool
    fell: bool
    stood_up: bool
    requests: int  # get_up requests the behavior's E8 would have sent
    time_to_stand_s: float  # from the shove to standing again (inf: not within the time limit)
    #: each motion of the get-ups, with when it began (s after the shove): where the time went
    motions: tuple[tuple[str, float], ...] = ()


def get_up_after_push(sim: Simulation, seed: int, angle_rad: float, walking: bool, before_s: float = 2.0,
                      limit_s: float = 60.0, get_up_timeout_s: float = DEFAULT_FIELD_PLAYER.get_up_timeout_s,
                      video=None) -> GetUpTrial:
    frames, engine, request = start_trial(sim, seed, walking)
    dt = sim.config.control_timestep_s
    pushed_s, asked_s, requests, fell, stood_s, lasted = None, None, 0, False, None, False
    motions: list[tuple[str, float]] = []
    attempts = 0
    while frames[0].time_s < before_s + limit_s:
        t = frames[0].time_s
        if pushed_s is None and t >= before_s:
            shove(sim, PUSH_FORCE_N, angle_rad)
            pushed_s = t
        command, status = engine.step(frames[0], request)
        if pushed_s is not None and status.motion.startswith("get_up"):
            # every motion a get-up plays counts one attempt (a new get-up starts again from 0)
            if engine.get_up.attempts not in (0, attempts):
                motions.append((engine.get_up.playing, round(t - pushed_s, 2)))
            attempts = engine.get_up.attempts
        frames = sim.step([command])
        if video is not None:
            video.capture(sim)
        lying = status.fallen in ("fallen_front", "fallen_back")
        fell = fell or lying
        if lying and request.kind != "get_up":
            requests, asked_s = requests + 1, t
            request = MotionRequest(kind="get_up", request_id=request.request_id + 1)
        elif request.kind == "get_up":
            ended = status.request_id == request.request_id and status.done
            if ended and status.fallen == "upright":
                truth = sim.truth().robots[0]
                if truth.upright and not truth.body_on_ground:
                    stood_s = t + dt
                    request = MotionRequest(kind="stand", request_id=request.request_id + 1)
            if lying and (ended or t - asked_s > get_up_timeout_s):  # as field_player_guards.fallen_cause
                requests, asked_s = requests + 1, t  # E8 -> T12 -> E8: ask again
                request = MotionRequest(kind="get_up", request_id=request.request_id + 1)
        if stood_s is not None:
            if lying:  # up, then down again before it had stood STAY_UP_S (asked to get up above)
                stood_s = None
            elif t + dt - stood_s >= STAY_UP_S:
                lasted = True
                break
        if pushed_s is not None and not fell and t - pushed_s > 3.0:
            break  # it did not topple
    took = (stood_s - pushed_s) if (lasted and stood_s is not None and pushed_s is not None) else math.inf
    return GetUpTrial(seed, round(math.degrees(angle_rad), 1), walking, fell, lasted, requests, took, tuple(motions))


def bench_getups(seed: int, trials: int, log: Callable[[str], None] = lambda s: None, video_for=None) -> dict:
    """video_for(k) -> a Video or None: the first two trials are filmed (a walking and a standing one)."""
    sim = Simulation(StadiumConfig())
    rng = np.random.default_rng([seed, 31])
    results = []
    for k in range(trials):
        video = video_for(k) if (video_for is not None and k < 2) else None
        trial = get_up_after_push(sim, seed * 1000 + k, float(rng.uniform(-math.pi, math.pi)), walking=k % 2 == 0,
                                  video=video)
        if video is not None:
            video.close()
        results.append(trial)
        log(f"get-up #{k}: shove at {trial.angle_deg:.0f} deg ({'walking' if trial.walking else 'standing'}): "
            + (f"stood after {trial.time_to_stand_s:.1f} s, {trial.requests} request(s)" if trial.stood_up
               else ("did not fall" if not trial.fell else "still down after the time limit"))
            + "".join(f"; {name} at {at_s:.2f} s" for name, at_s in trial.motions))
    fallen = [t for t in results if t.fell]
    times = sorted(t.time_to_stand_s for t in fallen)
    return {
        "getup_trials": trials,
        "getup_fell": len(fallen),
        "getup_stood_share": round(sum(t.stood_up for t in fallen) / len(fallen), 3) if fallen else None,
        "getup_time_s_median": round(statistics.median(times), 2) if times else None,
        "getup_time_s_p90": round(times[min(len(times) - 1, int(math.ceil(0.9 * len(times))) - 1)], 2) if times else None,
        "getup_requests_mean": round(statistics.mean(t.requests for t in fallen), 2) if fallen else None,
    }
