"""Tuning the get-up's keyframes under physics: `robotstadium motion-tune`, seeded and repeatable.

A get-up is judged where it will be used: from the poses shoves leave the robot in. Robots
standing or walking are shoved from seeded directions (as the bench does, other seeds); when the
get-up reaches the motion being tuned, the whole simulation and motion engine are saved
(`stadium.snapshot`). Each candidate is then played from every saved start and scored by the
time from its first keyframe to standing, confirmed by ground truth and by still standing a
second later. After the candidate the get-up goes on as in play: a roll is judged by the rise it
leads to (a roll that leaves the robot on a flank, or in a pose the rise fails from, costs the
attempts that follow), and a failed rise by the attempts after it; a start that does not stand
within `limit_s` costs `failure_cost_s`.

The candidates are the motion with each keyframe group's duration scaled (`log` factors), and for
a roll also each joint angle a keyframe sets moved (20 degrees per unit); CMA-ES (the `cma`
package, `pip install robotstadium[tune]`) searches them. The result is a motion file for
`robotstadium/data/motions/`, with the score of the old and the new motion on the starts.
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass, replace
from typing import Callable

import numpy as np

from robotstadium.stadium.simulation import Simulation, StadiumConfig  # isort: skip

from robotstadium import nao
from robotstadium.motion.engine import MotionEngine
from robotstadium.motion.keyframes import KeyframeMotion, KeyframePlayer
from robotstadium.motion.poses import STAND_POSE_RAD
from robotstadium.representations import MotionRequest, SensorFrame
from robotstadium.stadium.snapshot import SimSnapshot, restore, snapshot
from robotstadium.tools.motion_bench_pushes import shove, start_trial

SHOVE_N = 40.0  # the get-up bench's shove: it topples a standing or walking robot from any side


@dataclass(frozen=True)
class TuningConfig:
    failure_cost_s: float = 25.0
    confirm_s: float = 1.0  # a get-up must still stand this long after it ends
    limit_s: float = 20.0
    angle_unit_deg: float = 20.0
    population: int = 8
    sigma: float = 0.3


@dataclass(frozen=True, eq=False)
class TuningStart:
    """A robot lying as a shove left it, the motion under tuning about to begin."""

    state: SimSnapshot
    engine: MotionEngine
    frame: SensorFrame  # the frame the motion began with
    request: MotionRequest


def _quiet(command):
    return replace(command, cameras=())  # nothing here looks: rendering would only cost time


def collect_starts(sim: Simulation, motion_name: str, count: int, seed: int) -> list[TuningStart]:
    """Shove robots until `count` of them reach `motion_name` (some never need it)."""
    rng = np.random.default_rng([seed, 5])
    starts: list[TuningStart] = []
    for k in range(4 * count):
        if len(starts) == count:
            break
        frames, engine, request = start_trial(sim, seed * 1000 + k, walking=k % 2 == 0)
        angle = float(rng.uniform(-math.pi, math.pi))
        pushed = False
        while frames[0].time_s < 20.0:
            if not pushed and frames[0].time_s >= 2.0:
                shove(sim, SHOVE_N, angle)
                pushed = True
            before = frames[0]
            command, status = engine.step(before, request)
            frames = sim.step([_quiet(command)])
            if status.fallen in ("fallen_front", "fallen_back") and request.kind != "get_up":
                request = MotionRequest(kind="get_up", request_id=request.request_id + 1)
            player = engine.get_up._player
            if engine.motion.startswith("get_up") and engine.get_up.motion_name == motion_name \
                    and player is not None and player.start_time_s == before.time_s:
                starts.append(TuningStart(snapshot(sim), copy.deepcopy(engine), before, request))
                break
            if pushed and status.fallen == "upright" and frames[0].time_s > 5.0 and not engine.motion.startswith("get_up"):
                break  # it did not fall
    return starts


def _begin(sim: Simulation, start: TuningStart, motion: KeyframeMotion) -> tuple[MotionEngine, SensorFrame]:
    restore(sim, start.state)
    engine = copy.deepcopy(start.engine)
    engine.get_up._player = KeyframePlayer(motion, start.frame)
    frames = sim.step([_quiet(engine.step(start.frame, start.request)[0])])
    return engine, frames[0]


def stand_time_s(sim: Simulation, start: TuningStart, motion: KeyframeMotion, config: TuningConfig) -> float | None:
    """Seconds from the motion's start to standing (None: not within `limit_s`).

    After the candidate the get-up goes on as in play, choosing its next motions from the files:
    a roll is judged by the rise it leads to, and a rise that fails costs the attempts after it.
    Standing is confirmed by ground truth and by still standing `confirm_s` later.
    """
    engine, frame = _begin(sim, start, motion)
    while frame.time_s < start.frame.time_s + config.limit_s and not engine.get_up.finished:
        frame = sim.step([_quiet(engine.step(frame, start.request)[0])])[0]
    if not engine.get_up.succeeded:
        return None
    took = frame.time_s - start.frame.time_s
    stand = MotionRequest(request_id=start.request.request_id + 1)
    until = frame.time_s + config.confirm_s
    while frame.time_s < until:
        truth = sim.truth().robots[0]
        if not truth.upright or truth.body_on_ground:
            return None
        frame = sim.step([_quiet(engine.step(frame, stand)[0])])[0]
    return took


def score(sim: Simulation, starts: list[TuningStart], motion: KeyframeMotion, config: TuningConfig) -> float:
    """Mean seconds to standing over the starts, `failure_cost_s` for each that did not stand."""
    times = [stand_time_s(sim, start, motion, config) for start in starts]
    return sum(config.failure_cost_s if t is None else t for t in times) / len(starts)


def duration_groups(motion: KeyframeMotion) -> list[list[int]]:
    """Keyframes whose durations scale together: a run of same-prefix rise steps (r70 ... r0) is one."""
    groups: list[list[int]] = []
    for i, k in enumerate(motion.keyframes):
        prev = motion.keyframes[i - 1].name if i else ""
        if i and k.name[:1] == "r" and prev[:1] == "r" and k.name[1:2].isdigit() and prev[1:2].isdigit():
            groups[-1].append(i)
        else:
            groups.append([i])
    return groups


def angle_slots(motion: KeyframeMotion, raw_keyframes: list[dict]) -> list[tuple[int, int]]:
    """(keyframe, joint) pairs a roll may move: the joints each keyframe of the file sets."""
    return [(i, nao.JOINT_INDEX[j]) for i, k in enumerate(raw_keyframes) for j in k.get("joints_deg", {})]


def candidate(motion: KeyframeMotion, x: np.ndarray, groups: list[list[int]], slots: list[tuple[int, int]],
              config: TuningConfig) -> KeyframeMotion:
    frames = list(motion.keyframes)
    for group, factor in zip(groups, x):
        for i in group:
            frames[i] = replace(frames[i], duration_s=max(0.03, frames[i].duration_s * math.exp(float(factor))))
    set_by = set(slots)
    for (i, j), delta in zip(slots, x[len(groups):]):
        # the move holds until a later keyframe sets the joint itself
        for k in range(i, len(frames)):
            if k > i and (k, j) in set_by:
                break
            angles = frames[k].angles_rad.copy()
            angles[j] = float(np.clip(angles[j] + math.radians(float(delta) * config.angle_unit_deg),
                                      nao.JOINT_LOWER_RAD[j], nao.JOINT_UPPER_RAD[j]))
            frames[k] = replace(frames[k], angles_rad=angles)
    return replace(motion, keyframes=tuple(frames))


def tune(motion: KeyframeMotion, raw_keyframes: list[dict], starts: list[TuningStart], iterations: int, seed: int,
         config: TuningConfig = TuningConfig(), log: Callable[[str], None] = lambda s: None,
         sim: Simulation | None = None) -> tuple[KeyframeMotion, float, float]:
    """(the best motion found, its cost, the given motion's cost), both on `starts`."""
    try:
        import cma
    except ImportError as error:  # an optional extra: the command says how to get it
        raise RuntimeError("motion-tune needs the cma package: pip install 'robotstadium[tune]'") from error
    sim = sim or Simulation(StadiumConfig())
    groups = duration_groups(motion)
    slots = angle_slots(motion, raw_keyframes) if motion.name == "roll_over_back" else []
    base_cost = score(sim, starts, motion, config)
    log(f"{motion.name}: {len(starts)} starts, cost {base_cost:.3f} s as it is")
    es = cma.CMAEvolutionStrategy(np.zeros(len(groups) + len(slots)), config.sigma,
                                  {"seed": seed + 1, "popsize": config.population, "verbose": -9})
    best, best_cost = motion, base_cost
    for it in range(iterations):
        xs = es.ask()
        costs = []
        for x in xs:
            trial = candidate(motion, np.asarray(x), groups, slots, config)
            costs.append(score(sim, starts, trial, config))
            if costs[-1] < best_cost:
                best, best_cost = trial, costs[-1]
        es.tell(xs, costs)
        log(f"iteration {it + 1}/{iterations}: best {best_cost:.3f} s ({best.duration_s:.2f} s of keyframes)")
    return best, best_cost, base_cost


def motion_to_dict(motion: KeyframeMotion, description: str) -> dict:
    """The motion as a data file, in the files' own form: a keyframe lists the joints it changes
    (degrees, 0.1 deg), the first one those it changes from the stand pose."""
    keyframes = []
    previous = STAND_POSE_RAD
    previous_stiffness = None
    for k in motion.keyframes:
        entry: dict = {"name": k.name, "duration_s": round(k.duration_s, 3)}
        if previous_stiffness is None or not np.array_equal(k.stiffness, previous_stiffness):
            if np.all(k.stiffness == k.stiffness[0]):  # one value for every joint, as the files write it
                entry["stiffness"] = round(float(k.stiffness[0]), 3)
            else:
                entry["stiffness_joints"] = {n: round(float(s), 3) for n, s in zip(nao.JOINT_NAMES, k.stiffness)}
        entry["joints_deg"] = {n: _degrees_inside(j, float(a)) for j, (n, a) in enumerate(zip(nao.JOINT_NAMES, k.angles_rad))
                               if abs(a - previous[j]) > 1e-6}
        if k.interpolation != "min_jerk":
            entry["interpolation"] = k.interpolation
        keyframes.append(entry)
        previous, previous_stiffness = k.angles_rad, k.stiffness
    return {"name": motion.name, "description": description, "base": "stand", "keyframes": keyframes}


def _degrees_inside(joint: int, angle_rad: float) -> float:
    """Degrees to 0.1, rounded inwards at a limit (a rounded -5.29 deg would be outside)."""
    low = math.ceil(math.degrees(nao.JOINT_LOWER_RAD[joint]) * 10) / 10
    high = math.floor(math.degrees(nao.JOINT_UPPER_RAD[joint]) * 10) / 10
    return min(high, max(low, round(math.degrees(angle_rad), 1)))
