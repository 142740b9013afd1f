"""The paper's experiment's rules, as the match has its referee: what happens after each physics step.

The referee's view of the ball (touches, goals, the ball leaving the field and its throw-in), the
referee's hand (the disturbance profile's moved ball and shoves, disturbance.py), and the falls it
counts. The episode's loop only steps the player and the world and asks the rules whether the
episode is over. The paper's moved ball waits for the robot's approach: the loop hands the rules
the player's state from its debug, which nothing gives back to the player.
"""

from __future__ import annotations

import math

import numpy as np

from robotstadium.experiments import ball_rules
from robotstadium.experiments.episode_config import EpisodeConfig, nearby_ball_spot, random_ball_spot


class EpisodeRules:
    """`after_step(sim, truth, player_state)` once per control tick; True when the episode is over (a goal)."""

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
        self.disturbance = cfg.disturbance()
        self.next_move_s = self.disturbance.move_ball_every_s or math.inf
        self.next_push_s = self.disturbance.push_every_s or math.inf
        #: the approach in progress (paper profile): its trigger distance (None: no approach), and
        #: the robot's last distance to the ball in it (the move fires when it comes within the trigger)
        self.approach_trigger_m: float | None = None
        self.approach_last_m = math.inf
        self.approach_moved = False  # this approach's one move is done
        self.was_upright = cfg.start_fallen is None
        self.last_touch: str | None = None  # the goal colour attacked by whoever touched the ball last

    def after_step(self, sim, truth, player_state: str | None = None) -> bool:
        cfg, t, d = self.cfg, sim.time_s, self.disturbance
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
            self.next_move_s += d.move_ball_every_s
            self._move_ball(sim, t, random_ball_spot(self.rng, cfg, r.x_m, r.y_m), "periodic")
        self._approach_move(sim, t, (r.x_m, r.y_m), (b.x_m, b.y_m), player_state)
        if t >= self.next_push_s:
            self.next_push_s += d.push_every_s
            angle = self.rng.uniform(-math.pi, math.pi)
            mag = self.rng.uniform(*cfg.push_force_n)
            sim.push(0, (mag * math.cos(angle), mag * math.sin(angle), 0.0), d.push_duration_s)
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

    def _move_ball(self, sim, t: float, xy: tuple[float, float], reason: str) -> None:
        sim.place_ball(*xy)
        self.stats["ball_moves"] += 1
        self.recorder.event("ball_moved", t, {"x_m": xy[0], "y_m": xy[1], "reason": reason})

    def _approach_move(self, sim, t: float, robot_xy, ball_xy, player_state: str | None) -> None:
        """The paper's moved ball (disturbance.ApproachMove): once per approach (a stay in E5), as
        the robot comes within the approach's drawn distance of the ball; a player without a
        state is always approaching, and each move begins its next approach."""
        move = self.disturbance.approach_move
        if move is None or self.stats["ball_moves"] >= move.max_moves:
            return
        if player_state is not None and player_state != move.state:
            self.approach_trigger_m, self.approach_moved = None, False  # the approach is over
            return
        if self.approach_moved:
            return
        distance = math.dist(robot_xy, ball_xy)
        if self.approach_trigger_m is None:  # a new approach: its own trigger distance
            self.approach_trigger_m, self.approach_last_m = float(self.rng.uniform(*move.trigger_distance_m)), distance
            return
        came_within = distance <= self.approach_trigger_m < self.approach_last_m
        self.approach_last_m = distance
        if came_within and distance >= move.trigger_distance_m[0]:
            spot = nearby_ball_spot(self.rng, self.cfg, ball_xy, robot_xy, move.move_distance_m, move.margin_m)
            self._move_ball(sim, t, spot, "approach")
            # the approach ends when the robot leaves E5; a robot that tells no state begins a
            # new one with the moved ball
            self.approach_trigger_m, self.approach_moved = None, player_state is not None


__all__ = ["EpisodeRules"]
