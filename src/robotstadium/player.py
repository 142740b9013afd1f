"""The field player, one tick, top to bottom.

    SensorFrame
      -> perception     camera image -> Percepts (posts, beacons, ball)
      -> localization   odometry + Percepts -> RobotPose (particle filter); ball -> BallEstimate
      -> behavior       the automaton of Table I -> MotionRequest
      -> motion         walk / kick / get-up / head -> joint targets and stiffness
    ActuatorCommand

The player acts on its own estimates only: nothing here imports the stadium.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from robotstadium.behavior.inputs import BehaviorInputs
from robotstadium.behavior.roles import role as registered_role
from robotstadium.field import DEFAULT_FIELD, FieldConfig, GoalColour
from robotstadium.localization.ball_filter import BallFilter
from robotstadium.localization.post_triangulator import make_triangulator
from robotstadium.localization.self_locator import SelfLocator
from robotstadium.motion.engine import EngineConfig, MotionEngine
from robotstadium.perception.providers import make_percept_provider
from robotstadium.player_settings import DEFAULT_PLAYER_SETTINGS, PlayerSettings
from robotstadium.representations import (
    ActuatorCommand, BallEstimate, MotionRequest, MotionStatus, Percepts, RobotPose, SensorFrame,
)


@dataclass(frozen=True)
class PlayerConfig:
    attack: GoalColour = "yellow"
    #: the automaton it runs: a role of behavior/roles.py
    role: str = "field_player"
    #: every stage's configuration; perception is the real vision unless a test hands in an oracle
    settings: PlayerSettings = field(default_factory=lambda: DEFAULT_PLAYER_SETTINGS)


@dataclass(frozen=True)
class PlayerDebug:
    """What the player knows and does this tick, for logs, videos and plots (never fed back)."""

    state: str
    motion: str
    pose: RobotPose
    ball: BallEstimate
    percepts: Percepts | None
    last_image: np.ndarray | None
    transitions: tuple
    transition_counts: dict
    role: str | None = None  # the registered role whose table the state and the events belong to
    #: E2's latest triangulated pose (None before the first), for scoring it against the truth
    triangulation: RobotPose | None = None
    replans: int | None = None  # the field player's replans (situation.BehaviorMemory.replans)


class Player:
    def __init__(self, config: PlayerConfig = PlayerConfig(), field: FieldConfig = DEFAULT_FIELD,
                 perceptor=None) -> None:
        """`perceptor(frame, camera) -> Percepts | None`: the real vision unless a test injects
        another provider (an oracle, for testing the behavior in isolation)."""
        self.config = config
        self.field = field
        self.settings = settings = config.settings
        perception = settings.perception
        if perceptor is not None:
            perception = replace(perception, provider="oracle")
        self.perceptor = make_percept_provider(perception, oracle=perceptor)
        loc = settings.localization
        self.self_locator = SelfLocator(loc.self_locator, field_config=field)
        self.ball_filter = BallFilter(loc.ball_filter)
        self.role_spec = registered_role(config.role)
        self.behavior = self.role_spec.build(settings.role_config(config.role), field,
                                        make_triangulator(field, self._triangulation_prior, loc.triangulation), 0.0)
        self.motion = MotionEngine(EngineConfig(walk=settings.motion.walk))
        self.status = MotionStatus(motion="stand", done=True)
        self.pose = self.self_locator.pose
        self.ball = BallEstimate(0.0, 0.0)
        self.percepts: Percepts | None = None
        self.last_image: np.ndarray | None = None
        self._started = False
        self._seeded_with: RobotPose | None = None

    def step(self, frame: SensorFrame) -> ActuatorCommand:
        if not self._started:
            self.motion.reset(frame)
            self._started = True
        # perception: every camera that brought a new image this tick
        percepts_now = [p for p in (self.perceptor(frame, cam) for cam in frame.images) if p is not None]
        percepts = percepts_now[-1] if percepts_now else None
        if percepts is not None:
            self.percepts = percepts
            self.last_image = frame.images[percepts.camera].pixels_rgb
        # localization: odometry from the last motion status, landmarks from this tick's images
        self.pose = self.self_locator.update_from_status(self.status, percepts_now)
        ball_percept = next((p.ball for p in reversed(percepts_now) if p.ball is not None), None)
        self.ball = self.ball_filter.update(frame.time_s, ball_percept, self.pose)
        # behavior: the automaton decides
        inputs = BehaviorInputs(frame.time_s, percepts, self.pose, self.ball, self.status, self.config.attack)
        request = self.decide(frame, inputs)
        self._seed_from_triangulation()
        # motion: joint targets for this tick; the camera the behavior wants to look through
        command, self.status = self.motion.step(frame, request)
        return replace(command, cameras=(request.head.camera,), send=self.outgoing(frame))

    def _seed_from_triangulation(self) -> None:
        """E2's triangulated pose, once, into the particle filter (it is the better fix)."""
        memory = getattr(self.behavior, "memory", None)
        located = getattr(memory, "located", None)
        if located is not None and memory.located_source == "triangulation" and located is not self._seeded_with:
            self._seeded_with = located
            self.self_locator.seed(located)
            self.pose = self.self_locator.pose

    def _triangulation_prior(self) -> RobotPose | None:
        """What picks between two poses that fit the posts equally: the filter's pose, or, when
        the behavior acts on triangulation alone (pose_source), its own pose carried from E2."""
        if getattr(getattr(self.behavior, "config", None), "pose_source", "filter") == "filter":
            return self.pose
        last = self.behavior.last_situation
        return last.pose if last is not None else None

    def decide(self, frame: SensorFrame, inputs: BehaviorInputs) -> MotionRequest:
        """The role's automaton alone (the paper's single player); a team player puts the game state above it."""
        request, _events = self.behavior.step(inputs)
        return request

    def outgoing(self, frame: SensorFrame) -> tuple[bytes, ...]:
        return ()

    @property
    def debug(self) -> PlayerDebug:
        memory = getattr(self.behavior, "memory", None)
        fix = memory.located if getattr(memory, "located_source", None) == "triangulation" else None
        return PlayerDebug(self.behavior.state, self.status.motion, self.pose, self.ball, self.percepts,
                           self.last_image, self.behavior.log, dict(self.behavior.counts), self.role_spec.name,
                           triangulation=fix, replans=getattr(memory, "replans", None))


__all__ = ["Player", "PlayerConfig", "PlayerDebug"]
