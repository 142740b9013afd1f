"""A player of one's own: three states over the project's vision and motion.

    SEARCH --ball seen--> CHASE --ball at the feet--> KICK --kick done--> SEARCH
                          CHASE --ball lost--> SEARCH

It knows nothing of goals or of its pose: it turns until it sees the ball, walks at it, and kicks
with the foot on the ball's side. Run it with

    robotstadium run --player examples/ball_chaser.py:make_player --robot 0,0,0 --ball 0.8,0

A factory takes one PlayerContext (robot index, team, role, attack colour, field, this player's
section of the configuration) and returns anything with `step(frame) -> ActuatorCommand`.
The optional `debug` lets the recorder show the state in the video and count the events.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

from robotstadium.behavior.fsm import Automaton, AutomatonTable
from robotstadium.motion.engine import EngineConfig, MotionEngine
from robotstadium.perception.providers import make_percept_provider
from robotstadium.player_interface import PlayerContext
from robotstadium.representations import ActuatorCommand, HeadRequest, MotionRequest, MotionStatus, SensorFrame

TABLE = AutomatonTable(
    name="ball_chaser",
    states={"SEARCH": "turn in place until the ball is seen", "CHASE": "walk at the ball",
            "KICK": "kick it with the foot on its side"},
    events={"seen": "ball seen", "lost": "ball not seen for a while", "at_feet": "ball at the feet",
            "kicked": "the kick is over"},
    transitions={("SEARCH", "seen"): "CHASE", ("CHASE", "lost"): "SEARCH", ("CHASE", "at_feet"): "KICK",
                 ("KICK", "kicked"): "SEARCH"},
    initial="SEARCH",
)
LOST_AFTER_S = 2.0
AT_FEET_X_M, AT_FEET_Y_M = 0.45, 0.15  # the ball this near in front: step up to it and kick
KICK_SPOT_X_M, KICK_SPOT_Y_M = 0.15, 0.03  # where a forward kick wants the ball (motion/kicks.py)


@dataclass(frozen=True)
class ChaserDebug:
    state: str
    motion: str
    transitions: tuple
    transition_counts: dict
    pose: None = None
    percepts: object = None
    last_image: object = None


class BallChaser:
    def __init__(self, context: PlayerContext) -> None:
        self.vision = make_percept_provider(context.settings.perception)
        self.motion = MotionEngine(EngineConfig(walk=context.settings.motion.walk))
        self.fsm = Automaton(TABLE)
        self.status = MotionStatus("stand", True)
        self.ball = None  # the last ball percept (robot frame, when it was seen)
        self.ball_seen_s = -math.inf
        self.request_id = 0
        self.phase = "step"  # in KICK: "step" up to the ball, then "kick"
        self.kick_foot = "right"
        self.getting_up = False
        self._started = False

    def step(self, frame: SensorFrame) -> ActuatorCommand:
        if not self._started:
            self.motion.reset(frame)
            self._started = True
        for camera in frame.images:
            percepts = self.vision(frame, camera)
            if percepts is not None and percepts.ball is not None:
                self.ball, self.ball_seen_s = percepts.ball, frame.time_s
        request = self.decide(frame.time_s)
        command, self.status = self.motion.step(frame, request)
        return replace(command, cameras=(request.head.camera,))

    def new_request(self) -> int:
        self.request_id += 1  # the motion starts a request anew only under a new id
        return self.request_id

    def fire(self, event: str, time_s: float) -> None:
        self.fsm.fire(event, time_s)
        self.phase = "step"
        self.new_request()

    def decide(self, t: float) -> MotionRequest:
        ball, status = self.ball, self.status
        seen = t - self.ball_seen_s < LOST_AFTER_S
        look = self.look(t, ball if seen else None)
        if status.fallen != "upright" or self.getting_up:  # a reflex below the automaton
            if not self.getting_up:
                self.getting_up = True
                self.new_request()
            elif status.fallen == "upright" and status.done:
                self.getting_up = False
                self.fsm.fire("lost", t) if self.fsm.state == "CHASE" else None
            return MotionRequest("get_up", head=look, request_id=self.request_id)
        state = self.fsm.state
        if state == "SEARCH" and seen:
            self.fire("seen", t)
        elif state == "CHASE" and not seen:
            self.fire("lost", t)
        elif state == "CHASE" and 0.0 < ball.x_m < AT_FEET_X_M and abs(ball.y_m) < AT_FEET_Y_M:
            self.fire("at_feet", t)
        elif state == "KICK" and status.request_id == self.request_id and status.done:
            if self.phase == "kick":
                self.fire("kicked", t)
            else:
                self.phase = "kick"
                self.new_request()
        if self.fsm.state == "SEARCH":
            return MotionRequest("walk", vtheta_radps=0.4, head=look, request_id=self.request_id)
        if self.fsm.state == "CHASE":
            bearing = math.atan2(ball.y_m, ball.x_m)
            vx = (0.15 if ball.x_m > 0.6 else 0.08) if abs(bearing) < 0.4 else 0.0
            return MotionRequest("walk", vx_mps=vx, vy_mps=max(-0.05, min(0.05, ball.y_m)),
                                 vtheta_radps=max(-0.4, min(0.4, bearing)), head=look, request_id=self.request_id)
        foot = self.kick_foot = self.kick_foot if self.phase == "kick" else ("left" if ball.y_m > 0 else "right")
        if self.phase == "step":  # a few small steps that put the ball in front of the kicking foot
            side = 1.0 if foot == "left" else -1.0
            return MotionRequest("walk_to", dx_m=ball.x_m - KICK_SPOT_X_M, dy_m=ball.y_m - side * KICK_SPOT_Y_M,
                                 head=look, request_id=self.request_id)
        return MotionRequest("kick", kick_foot=foot, head=look, request_id=self.request_id)

    @staticmethod
    def look(t: float, ball) -> HeadRequest:
        """The top camera sees beyond about 0.8 m, the bottom one (40 deg lower) 0.2-1.0 m:
        the nearer the ball the lower the look; searching, each camera for a second in turn."""
        if ball is None:
            return HeadRequest("fixed", camera="CameraTop" if int(t) % 2 else "CameraBottom")
        if ball.distance_m > 0.9:
            return HeadRequest("fixed", camera="CameraTop")
        return HeadRequest("fixed", pitch_rad=0.0 if ball.distance_m > 0.5 else 0.3, camera="CameraBottom")

    @property
    def debug(self) -> ChaserDebug:
        return ChaserDebug(self.fsm.state, self.status.motion, self.fsm.log, self.fsm.counts)


def make_player(context: PlayerContext) -> BallChaser:
    return BallChaser(context)
