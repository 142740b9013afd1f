"""The paper's experiment's rules, as the match has its referee: what happens after each physics step.

The referee's view of the ball (touches, goals, the ball leaving the field and its throw-in), the
referee's hand (the ball moved every so often, the robot shoved), and the falls it counts. The
episode's loop only steps the player and the world and asks the rules whether the episode is over.
"""

from __future__ import annotations

import math

import numpy as np

from robotstadium.experiments import ball_rules
from robotstadium.experiments.episode_config import EpisodeConfig, random_ball_spot


class EpisodeRules:
    """`after_step(sim, truth)` once per control tick; True when the episode is over (a goal)."""

    def __init__(self, cfg: EpisodeConfig, recorder) -> None:
        self.cfg = cfg
        self.recorder = recorder
        self.rng = np.random.default_rng([cfg.seed, 13])
        self.stats = {"falls": 0, "ball_moves": 0, "pushes": 0, "throw_ins": 0}
        self.outcome = "timeout"
        self.goal_time_s: float | None = None  # the first goal (or own goal)
        self.goal_times_s: list[float] = []  # every goal in the attacked goal
        # the hand that puts the ball back after a goal draws from its own stream, so that the
        # moves and shoves of an episode are the same whether it plays for one goal or more
        self.respot_rng = np.random.default_rng([cfg.seed, 17])
        self.next_move_s = cfg.move_ball_every_s or math.inf
        self.next_push_s = cfg.push_every_s or math.inf
        self.was_upright = cfg.start_fallen is None
        self.last_touch: str | None = None  # the goal colour attacked by whoever touched the ball last

    def after_step(self, sim, truth) -> bool:
        cfg, t = self.cfg, sim.time_s
        r, b = truth.robots[0], truth.ball
        if math.hypot(b.x_m - r.x_m, b.y_m - r.y_m) < ball_rules.BALL_TOUCH_DISTANCE_M:
            self.last_touch = cfg.attack
        if self.was_upright and not r.upright:
            self.stats["falls"] += 1
        self.was_upright = r.upright
        event = ball_rules.ball_out(cfg.field, t, b.x_m, b.y_m, b.z_m, self.last_touch)
        if event is not None:
            self.recorder.event(event.kind, t, {"x_m": event.x_m, "y_m": event.y_m})
            if event.kind in ("goal_yellow", "goal_blue"):
                return self._goal(sim, event.kind, t, r)
            sim.place_ball(*event.replace_xy_m)
            self.stats["throw_ins"] += 1
        if t >= self.next_move_s:
            self.next_move_s += cfg.move_ball_every_s
            x, y = random_ball_spot(self.rng, cfg, r.x_m, r.y_m)
            sim.place_ball(x, y)
            self.stats["ball_moves"] += 1
            self.recorder.event("ball_moved", t, {"x_m": x, "y_m": y})
        if t >= self.next_push_s:
            self.next_push_s += cfg.push_every_s
            angle = self.rng.uniform(-math.pi, math.pi)
            mag = self.rng.uniform(*cfg.push_force_n)
            sim.push(0, (mag * math.cos(angle), mag * math.sin(angle), 0.0), 0.1)
            self.stats["pushes"] += 1
            self.recorder.event("push", t, {"force_n": round(mag, 1), "angle_deg": round(math.degrees(angle), 1)})
        return False

    def _goal(self, sim, kind: str, t: float, r) -> bool:
        """An own goal ends the episode; a goal too once it is the cfg.goals-th. Before that the
        referee puts the ball on a new random spot, as the paper's experimenters did ("the robot
        was able to change its path and score again"), and play goes on."""
        if self.goal_time_s is None:
            self.goal_time_s = t
        if kind != f"goal_{self.cfg.attack}":
            self.outcome = "own_goal"
            return True
        self.goal_times_s.append(t)
        if len(self.goal_times_s) >= self.cfg.goals:
            self.outcome = "goal"
            return True
        x, y = random_ball_spot(self.respot_rng, self.cfg, r.x_m, r.y_m)
        sim.place_ball(x, y)
        self.recorder.event("ball_respotted", t, {"x_m": x, "y_m": y, "goals": len(self.goal_times_s)})
        return False


__all__ = ["EpisodeRules"]
