"""The paper's scenario as the environments play it: the referee's side, from ground truth only.

One robot, one ball, the goal to attack. The start comes from the experiment's own draw
(`experiments.episode.draw_start`); the ball leaving the field is the rules of `ball_rules`
(throw-in, goal kick, corner); the disturbances (a moved ball, a shove) are the experiment's.
The referee reads `Simulation.truth()`, and so does the reward; the policy never sees either.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from robotstadium.envs.config import SoccerEnvConfig
from robotstadium.experiments import ball_rules
from robotstadium.experiments.episode_config import EpisodeConfig, draw_start, random_ball_spot
from robotstadium.stadium.simulation import Placement, Simulation



@dataclass
class EpisodeStats:
    falls: int = 0
    ball_moves: int = 0
    pushes: int = 0
    throw_ins: int = 0
    outcome: str | None = None  # "goal", "own_goal", "timeout" once the episode ended
    goal_time_s: float | None = None
    events: list = field(default_factory=list)


class SoccerScenario:
    """`start(sim, seed)` places robot and ball; `after_tick(sim)` after every 10 ms tick applies
    the referee's hand and returns the reward of that tick (goal +1, own goal -1, shaping)."""

    def __init__(self, config: SoccerEnvConfig) -> None:
        self.config = config
        self.shaping = dict(config.reward_shaping or {})
        self._shaped = "robot_to_ball" in self.shaping or "ball_to_goal" in self.shaping

    def start(self, sim: Simulation, seed: int) -> list:
        self.episode: EpisodeConfig = self.config.episode(seed)
        robot, ball = draw_start(self.episode)
        self.start_pose, self.start_ball = robot, ball
        frames = sim.reset(seed, [Placement(*robot, lying=self.episode.start_fallen)], ball_xy_m=ball)
        self.rng = np.random.default_rng([seed, 13])  # the experiment's disturbance stream
        self.stats = EpisodeStats()
        self._next_move = self.episode.move_ball_every_s or math.inf
        self._next_push = self.episode.push_every_s or math.inf
        self._last_touch: str | None = None
        truth = sim.truth()
        self._was_upright = truth.robots[0].upright
        self._distances = self._measure(truth)
        return frames

    def _measure(self, truth) -> tuple[float, float]:
        r, b = truth.robots[0], truth.ball
        goal_x = self.episode.field.goal_x_m(self.episode.attack)
        return math.hypot(b.x_m - r.x_m, b.y_m - r.y_m), math.hypot(b.x_m - goal_x, b.y_m)

    @property
    def done(self) -> bool:
        return self.stats.outcome in ("goal", "own_goal")

    def after_tick(self, sim: Simulation) -> float:
        cfg, stats, f = self.episode, self.stats, self.episode.field
        truth = sim.truth()
        t, r, b = sim.time_s, truth.robots[0], truth.ball
        reward = 0.0
        if math.hypot(b.x_m - r.x_m, b.y_m - r.y_m) < ball_rules.BALL_TOUCH_DISTANCE_M:
            self._last_touch = cfg.attack
        if self._was_upright and not r.upright:
            stats.falls += 1
            reward -= self.shaping.get("fall", 0.0)
        self._was_upright = r.upright
        reward += self._shaping(truth)
        event = ball_rules.ball_out(f, t, b.x_m, b.y_m, b.z_m, self._last_touch)
        placed = False
        if event is not None:
            stats.events.append((round(t, 2), event.kind))
            if event.kind in ("goal_yellow", "goal_blue"):
                own = event.kind != f"goal_{cfg.attack}"
                stats.outcome, stats.goal_time_s = ("own_goal" if own else "goal"), t
                return reward + (-1.0 if own else 1.0)
            sim.place_ball(*event.replace_xy_m)
            stats.throw_ins += 1
            placed = True
        if t >= self._next_move:
            self._next_move += cfg.move_ball_every_s
            sim.place_ball(*random_ball_spot(self.rng, cfg, r.x_m, r.y_m))
            stats.ball_moves += 1
            placed = True
        if t >= self._next_push:
            self._next_push += cfg.push_every_s
            angle = self.rng.uniform(-math.pi, math.pi)
            magnitude = self.rng.uniform(*cfg.push_force_n)
            sim.push(0, (magnitude * math.cos(angle), magnitude * math.sin(angle), 0.0), 0.1)
            stats.pushes += 1
        if placed and self._shaped:
            self._distances = self._measure(sim.truth())  # the referee's hand earns nothing
        return reward

    def _shaping(self, truth) -> float:
        if not self._shaped:
            return 0.0
        to_ball, to_goal = self._measure(truth)
        reward = (self.shaping.get("robot_to_ball", 0.0) * (self._distances[0] - to_ball)
                  + self.shaping.get("ball_to_goal", 0.0) * (self._distances[1] - to_goal))
        self._distances = (to_ball, to_goal)
        return reward

    def info(self, sim: Simulation) -> dict:
        s = self.stats
        return {"sim_time_s": round(sim.time_s, 3), "outcome": s.outcome, "falls": s.falls,
                "ball_moves": s.ball_moves, "pushes": s.pushes, "throw_ins": s.throw_ins,
                "time_to_goal_s": None if s.goal_time_s is None else round(s.goal_time_s, 3)}


__all__ = ["SoccerScenario", "EpisodeStats"]
