"""The paper's experiment: one robot, one ball, play until a goal or the time limit.

The stadium's loop (stadium_loop.py, the match's too) steps the player and the stadium; the
episode's task runs after each step: its rules (episode_rules.py: touches, goals, throw-ins, ball
moves, shoves, falls), as the match's referee does, and what it measures and records. The player
only ever gets SensorFrames and returns ActuatorCommands. Results are written as they come.
"""

from __future__ import annotations

import math
import time
from typing import Callable

import numpy as np

from robotstadium.behavior.roles import ROLES
from robotstadium.experiments.episode_config import EpisodeConfig, draw_start, validate
from robotstadium.experiments.episode_rules import EpisodeRules
from robotstadium.experiments.play_metrics import PlayMetrics
from robotstadium.experiments.recording import EpisodeRecorder
from robotstadium.faults import FaultInjector
from robotstadium.experiments.stadium_loop import OnePlayer, play
from robotstadium.experiments.state_times import StateTimes
from robotstadium.player_interface import PlayerContext
from robotstadium.player_registry import build_player
from robotstadium.stadium.simulation import Placement, Simulation, StadiumConfig
from robotstadium.stadium.world import WorldConfig


def episode_context(cfg: EpisodeConfig) -> PlayerContext:
    """What the episode's one robot knows when switched on: the goal it attacks, the map, its settings."""
    extra = {"settings": cfg.player_settings} if cfg.player_settings is not None else {}
    return PlayerContext(robot_index=0, team_index=0, role="field_player", attack=cfg.attack, field=cfg.field, **extra)


def run_episode(cfg: EpisodeConfig, player_factory: Callable | None = None,
                on_tick: Callable[[float], None] | None = None) -> dict:
    """Play one episode; returns the summary (also written to out_dir/summary.json).

    The player is cfg.player (a registered name or MODULE:FACTORY) unless `player_factory`, a
    callable without arguments, builds it instead. A spec that builds no player raises
    PlayerSpecError (bad input); a player that raises ends the episode with outcome "error"."""
    validate(cfg)
    wall0 = time.perf_counter()
    robot, ball = draw_start(cfg)
    sim = Simulation(StadiumConfig(world=WorldConfig(field=cfg.field)))
    faults = FaultInjector(cfg.faults, cfg.seed, 1)
    frames = faults.frames(sim.reset(cfg.seed, [Placement(*robot, lying=cfg.start_fallen)], ball_xy_m=ball))
    faults.weaken(sim)
    player = player_factory() if player_factory is not None else build_player(cfg.player, episode_context(cfg))
    recorder = EpisodeRecorder(cfg.out_dir, video=cfg.video, field=cfg.field, record=cfg.record, viewer=cfg.viewer,
                               video_config=cfg.video_config)
    task = EpisodeTask(cfg, player, recorder)
    rules = task.rules
    time_limit_s = task.time_limit_s
    error = None

    def player_failed(exc: Exception) -> None:
        nonlocal error
        rules.outcome, error = "error", f"{type(exc).__name__}: {exc}"
        recorder.event("player_error", sim.time_s, {"error": error})

    try:
        play(sim, frames, OnePlayer(player, player_failed), task, faults, on_tick)
    except KeyboardInterrupt:  # Ctrl-C or a kill: the summary says so, what was written stays
        rules.outcome = "interrupted"
        raise
    finally:
        counts, get_ups = _event_counts(player)
        outcome, goal_time, stats = rules.outcome, rules.goal_time_s, rules.stats
        loc_errors = task.loc_errors
        summary = {
            "scored": outcome == "goal",
            "outcome": outcome,
            "time_to_goal_s": round(goal_time, 2) if goal_time is not None else None,
            "goals": len(rules.goal_times_s),
            "goal_times_s": [round(g, 2) for g in rules.goal_times_s],
            "sim_time_s": round(sim.time_s, 2),
            "wall_time_s": round(time.perf_counter() - wall0, 2),
            "falls": stats["falls"],
            "get_ups": get_ups,
            "ball_moves": stats["ball_moves"],
            "pushes": stats["pushes"],
            "throw_ins": stats["throw_ins"],
            **rules.disturbance.summary,
            "time_limit_s": time_limit_s,
            "transition_counts": counts,
            **task.state_times.summary(),
            "localization_error_m_median": round(float(np.median(loc_errors)), 3) if loc_errors else None,
            "localization_error_m_p95": round(float(np.percentile(loc_errors, 95)), 3) if loc_errors else None,
            # once a second, for the evaluation's figures over all episodes' ticks
            "localization_errors_m_1hz": [round(e, 3) for e in loc_errors[::10]],
            **task.metrics.summary(),
            "seed": cfg.seed,
            "start": {"robot_x_m": round(robot[0], 3), "robot_y_m": round(robot[1], 3),
                      "robot_theta_deg": round(math.degrees(robot[2]), 1), "ball_x_m": round(ball[0], 3),
                      "ball_y_m": round(ball[1], 3), "start_fallen": cfg.start_fallen, "attack": cfg.attack},
            "player": cfg.player if player_factory is None else getattr(player_factory, "__name__", "custom"),
        }
        if error is not None:
            summary["error"] = error
        if cfg.faults.active:
            summary["faults"] = faults.summary()
        summary.update(cfg.configuration or {})
        recorder.close(summary)
    return summary


class EpisodeTask:
    """The episode's side of the stadium loop: its rules (episode_rules.py) and what it measures
    of the one player (E2's fixes, time in each state, its own pose against the truth) and records.
    The player's debug is read for the measures and the paper's moved ball, never fed back."""

    def __init__(self, cfg: EpisodeConfig, player, recorder: EpisodeRecorder) -> None:
        self.player = player
        self.recorder = recorder
        self.rules = EpisodeRules(cfg, recorder)
        self.time_limit_s = self.rules.disturbance.time_limit_s
        self.metrics = PlayMetrics()
        self.state_times = StateTimes()
        self.loc_errors: list[float] = []  # the player's own position against the truth, at 10 Hz

    def over(self, sim) -> bool:
        return sim.time_s >= self.time_limit_s - 1e-9

    def after_step(self, sim, frames) -> bool:
        player, recorder = self.player, self.recorder
        truth = sim.truth()
        t = sim.time_s
        dt = sim.config.control_timestep_s
        self.metrics.tick(player, truth, recorder)
        debug = getattr(player, "debug", None)
        state = getattr(debug, "state", None)
        self.state_times.tick(state, getattr(debug, "role", None), dt)
        if self.rules.after_step(sim, truth, state):
            recorder.tick(sim, player, truth, force_frame=True, frames=frames)
            return True
        r = truth.robots[0]
        pose = getattr(debug, "pose", None)
        if pose is not None and pose.valid and int(round(t / dt)) % 10 == 0:
            self.loc_errors.append(math.hypot(pose.x_m - r.x_m, pose.y_m - r.y_m))
        recorder.tick(sim, player, truth, frames=frames)
        return False


def _event_counts(player) -> tuple[dict[str, int], int | None]:
    """The player's event counts over its role's table, and its get-ups; ({}, None) without a debug."""
    debug = getattr(player, "debug", None)
    counts = getattr(debug, "transition_counts", None)
    if counts is None:
        return {}, None
    spec = ROLES.get(getattr(debug, "role", None) or "")
    if spec is None:
        return {str(k): int(v) for k, v in counts.items()}, None
    return spec.event_counts(counts), spec.event_counts(counts)[spec.stood_up_event]
