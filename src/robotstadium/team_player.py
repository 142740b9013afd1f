"""A player in a refereed match: the game-state layer and team roles above the paper's automaton.

    received bytes -> GameStateTracker (GameController packets only) -> GameStateBehavior
                   -> TeamMessageReceiver (teammates)                -> role (striker/supporter)
    play: goalkeeper automaton, or the paper's field-player automaton (striker; alone when no
          teammate is heard), or a supporting position; else stand / walk to a position.

The team player knows the game only from the packets it receives. Its starting spot on the touch
line is set-up knowledge (teams walk in from there), as is the touch line a removed robot is put on.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from robotstadium.behavior.inputs import BehaviorInputs
from robotstadium.behavior.walk_control import WalkControlConfig, walk_velocities
from robotstadium.gamecontroller.codec import encode_return_data
from robotstadium.gamecontroller.game_state_layer import GameStateBehavior, GameStateLayerConfig
from robotstadium.gamecontroller.packets import ReturnData
from robotstadium.gamecontroller.team_message import RoleIntent, TeamMessage, TeamMessageReceiver, encode_team_message
from robotstadium.gamecontroller.tracker import GameStateTracker, TrackerConfig
from robotstadium.player import Player, PlayerConfig
from robotstadium.representations import HeadRequest, MotionRequest, RobotPose, SensorFrame


@dataclass(frozen=True)
class TeamPlayerConfig:
    team_number: int
    player_number: int  # 1-based
    team_index: int  # 0 attacks the yellow goal (+x) in the first half, 1 the blue one
    players_per_team: int = 3
    goalkeeper_number: int = 1
    team_message_interval_s: float = 0.5  # 24 bytes twice a second: 384 bit/s, far below 1 Mbit/s
    start_pose: tuple[float, float, float] | None = None  # field frame, known at set-up
    #: a striker hands over only to a teammate this much faster to the ball (no flapping)
    role_hysteresis_s: float = 2.0
    support_distance_m: float = 1.2


class TeamPlayer(Player):
    def __init__(self, config: TeamPlayerConfig) -> None:
        self.team_config = config
        self.is_goalkeeper = config.player_number == config.goalkeeper_number
        super().__init__(PlayerConfig(attack="yellow" if config.team_index == 0 else "blue"))
        role = "goalkeeper" if self.is_goalkeeper else "striker"
        self.layer = GameStateBehavior(GameStateLayerConfig(role=role, attack_positive_x_in_first_half=config.team_index == 0))
        self.tracker = GameStateTracker(TrackerConfig(config.team_number, config.player_number))
        mates = range(1, config.players_per_team + 1)
        self.mates = TeamMessageReceiver(config.team_number, config.player_number, mates)
        self.role = role
        self.goalkeeper = None
        if self.is_goalkeeper:
            try:
                from robotstadium.behavior.goalkeeper import GoalkeeperBehavior
            except ImportError:  # without a goalkeeper automaton, it plays the field player's
                GoalkeeperBehavior = None
            if GoalkeeperBehavior is not None:
                self.goalkeeper = GoalkeeperBehavior()
        self.walk_config = WalkControlConfig()
        self._next_message_s = 0.0
        self._sequence = 0
        self._request_id = 1_000_000
        self._last_action = None
        self.decision = None
        if config.start_pose is not None:
            self.self_locator.reset(RobotPose(*config.start_pose, 0.3, 0.3, True))

    # --- the top layer -------------------------------------------------------------------------
    def decide(self, frame: SensorFrame, inputs: BehaviorInputs) -> MotionRequest:
        t = frame.time_s
        self.tracker.feed_many(frame.received, t)
        self.mates.feed_many(frame.received, t)
        game = self.tracker.state(t)
        self.decision = decision = self.layer.decide(game, t)
        attack = "yellow" if decision.attack_positive_x else "blue"
        inputs = BehaviorInputs(inputs.time_s, inputs.percepts, inputs.pose, inputs.ball, inputs.motion, attack)
        if decision.action != self._last_action:
            self._request_id += 1  # every top-level change starts a fresh motion request
            self._last_action = decision.action
        if decision.action == "play":
            if self.goalkeeper is not None:
                request, _ = self.goalkeeper.step(inputs)
                return request
            self.role = self._choose_role(t, inputs)
            if self.role == "supporter" and decision.may_play_ball:
                return self._support(inputs)
            if not decision.may_play_ball:
                return self._stand(look_at_ball=True)
            request, _ = self.behavior.step(inputs)
            return request
        if decision.action in ("go_to_kickoff_position", "re_enter") and decision.target is not None:
            target = decision.target
            request = self._go_to(inputs.pose, (target.x_m, target.y_m), target.theta_rad)
            if decision.action == "re_enter" and self._near(inputs.pose, (target.x_m, target.y_m), 0.3):
                self.layer.reentry_done(game)
            return request
        return self._stand(look_at_ball=decision.action != "stop")

    def _choose_role(self, t: float, inputs: BehaviorInputs) -> str:
        """Striker = the field player who would reach the ball first; without teammates, striker."""
        mine = self._time_to_ball(inputs)
        others = [m for p, m in self.mates.heard_from(t).items() if p != self.team_config.goalkeeper_number and not m.fallen]
        if not others:
            return "striker"
        margin = self.team_config.role_hysteresis_s if self.role == "striker" else 0.0
        best_other = min((m.time_to_ball_s, m.player) for m in others)
        if best_other[0] + margin < mine or (abs(best_other[0] - mine) < 1e-6 and best_other[1] < self.team_config.player_number):
            return "supporter"
        return "striker"

    def _time_to_ball(self, inputs: BehaviorInputs) -> float:
        if not (inputs.ball.valid and inputs.pose.valid) or inputs.motion.fallen != "upright":
            return 60.0
        d = math.hypot(inputs.ball.x_m - inputs.pose.x_m, inputs.ball.y_m - inputs.pose.y_m)
        bearing = math.atan2(inputs.ball.y_m - inputs.pose.y_m, inputs.ball.x_m - inputs.pose.x_m) - inputs.pose.theta_rad
        return d / 0.15 + abs(math.remainder(bearing, 2 * math.pi)) / 0.5

    def _support(self, inputs: BehaviorInputs) -> MotionRequest:
        """Stay behind the ball, towards our own goal and to the side, facing the ball."""
        own_x = -3.0 if inputs.attack_colour == "yellow" else 3.0
        bx, by = (inputs.ball.x_m, inputs.ball.y_m) if inputs.ball.valid else (0.0, 0.0)
        dx = own_x - bx
        k = self.team_config.support_distance_m / max(1e-6, math.hypot(dx, 0.6))
        target = (bx + dx * min(k, 1.0), max(-1.6, min(1.6, by + (0.6 if by < 0 else -0.6))))
        heading = math.atan2(by - target[1], bx - target[0])
        return self._go_to(inputs.pose, target, heading)

    def _go_to(self, pose: RobotPose, target_xy: tuple[float, float], heading_rad: float) -> MotionRequest:
        if not pose.valid:
            return self._stand(look_at_ball=False, sweep=True)
        dx, dy = target_xy[0] - pose.x_m, target_xy[1] - pose.y_m
        c, s = math.cos(pose.theta_rad), math.sin(pose.theta_rad)
        rel = (c * dx + s * dy, -s * dx + c * dy)
        if math.hypot(*rel) < 0.12 and abs(math.remainder(heading_rad - pose.theta_rad, 2 * math.pi)) < 0.2:
            return self._stand(look_at_ball=True)
        vx, vy, vth = walk_velocities(rel, math.remainder(heading_rad - pose.theta_rad, 2 * math.pi), self.walk_config)
        return MotionRequest("walk", vx_mps=vx, vy_mps=vy, vtheta_radps=vth, head=HeadRequest("sweep", pitch_rad=0.3),
                             request_id=self._request_id)

    def _near(self, pose: RobotPose, xy: tuple[float, float], radius_m: float) -> bool:
        return pose.valid and math.hypot(pose.x_m - xy[0], pose.y_m - xy[1]) < radius_m

    def _stand(self, look_at_ball: bool, sweep: bool = False) -> MotionRequest:
        head = HeadRequest("sweep", pitch_rad=0.35) if (sweep or look_at_ball) else HeadRequest("fixed")
        return MotionRequest("stand", head=head, request_id=self._request_id)

    # --- what the robot sends --------------------------------------------------------------------
    def outgoing(self, frame: SensorFrame) -> tuple[bytes, ...]:
        t = frame.time_s
        out = []
        due = self.tracker.return_packet_due(t)
        if due is not None:
            out.append(due)
        if t + 1e-9 >= self._next_message_s:
            self._next_message_s = t + self.team_config.team_message_interval_s
            self._sequence = (self._sequence + 1) % 256
            pose, ball = self.pose, self.ball
            intent = {"goalkeeper": RoleIntent.GOALKEEPER, "striker": RoleIntent.STRIKER,
                      "supporter": RoleIntent.SUPPORTER}.get(self.role, RoleIntent.NONE)
            message = TeamMessage(
                team=self.team_config.team_number, player=self.team_config.player_number,
                pose_x_m=_clip(pose.x_m), pose_y_m=_clip(pose.y_m), pose_theta_rad=math.remainder(pose.theta_rad, 2 * math.pi),
                pose_valid=pose.valid, ball_x_m=_clip(ball.x_m), ball_y_m=_clip(ball.y_m), ball_valid=ball.valid,
                ball_age_s=min(60.0, max(0.0, t - ball.last_seen_s)) if ball.valid else 60.0,
                role=intent, time_to_ball_s=min(60.0, self._time_to_ball_from_state()),
                fallen=self.status.fallen != "upright", sequence=self._sequence,
            )
            out.append(encode_team_message(message))
        return tuple(out)

    def _time_to_ball_from_state(self) -> float:
        inputs = BehaviorInputs(0.0, None, self.pose, self.ball, self.status)
        return self._time_to_ball(inputs)


def _clip(v: float, limit: float = 9.9) -> float:
    return max(-limit, min(limit, float(v))) if math.isfinite(v) else 0.0


__all__ = ["TeamPlayer", "TeamPlayerConfig", "ReturnData", "encode_return_data"]
