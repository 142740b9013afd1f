"""What a user may tune in a robot's software: the player's section of the configuration tree.

Every default lives in its stage's own frozen config dataclass; this module only gathers them
(perception, localization, behavior per role, motion) so that one object can be handed to a
player and validated as one tree (config/). A role registered in behavior/roles.py gets its
`behavior.<role>` section here by itself.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field, make_dataclass
from typing import Any

from robotstadium.behavior.roles import ROLES
from robotstadium.localization.ball_filter import DEFAULT_BALL_FILTER, BallFilterConfig
from robotstadium.localization.self_locator import DEFAULT_SELF_LOCATOR, SelfLocatorConfig
from robotstadium.localization.triangulation import DEFAULT_TRIANGULATION, TriangulationConfig
from robotstadium.behavior.field_player_config import KickSpots
from robotstadium.motion.walk import WalkConfig
from robotstadium.perception.providers import PerceptionConfig
from robotstadium.team_roles import TeamTuning


def share(value: Any, shared: Any) -> Any:
    """`value` with every nested instance of type(shared) replaced by `shared` (one home for it)."""
    if not dataclasses.is_dataclass(value):
        return value
    changes = {}
    for f in dataclasses.fields(value):
        item = getattr(value, f.name)
        new = shared if type(item) is type(shared) else share(item, shared)
        if new is not item:
            changes[f.name] = new
    return dataclasses.replace(value, **changes) if changes else value


def _default(value: Any):
    return field(default_factory=lambda: value)


@dataclass(frozen=True)
class LocalizationSettings:
    self_locator: SelfLocatorConfig = _default(DEFAULT_SELF_LOCATOR)
    ball_filter: BallFilterConfig = _default(DEFAULT_BALL_FILTER)
    #: E2's triangulation from the remembered posts
    triangulation: TriangulationConfig = _default(DEFAULT_TRIANGULATION)


#: where each right-foot kick wants the ball: the behaviour's kick stance reads it
KickSettings = KickSpots


@dataclass(frozen=True)
class MotionSettings:
    walk: WalkConfig = _default(WalkConfig())
    kicks: KickSettings = _default(KickSettings())


#: behavior.<role> for every registered role, and behavior.team for the match player's own layer
BehaviorSettings = make_dataclass(
    "BehaviorSettings",
    [(name, type(spec.default_config), _default(spec.default_config)) for name, spec in ROLES.items()]
    + [("team", TeamTuning, _default(TeamTuning()))],
    frozen=True)
BehaviorSettings.__module__ = __name__  # so that worker processes unpickle it
BehaviorSettings.__doc__ = "The thresholds of every registered role, and of the team player's layer."


@dataclass(frozen=True)
class PlayerSettings:
    perception: PerceptionConfig = _default(PerceptionConfig())
    localization: LocalizationSettings = _default(LocalizationSettings())
    behavior: BehaviorSettings = _default(BehaviorSettings())  # type: ignore[valid-type]
    motion: MotionSettings = _default(MotionSettings())

    def __post_init__(self) -> None:
        # The kicks' spots have one home, motion.kicks: every role's config gets that one.
        object.__setattr__(self, "behavior", share(self.behavior, self.motion.kicks))

    def role_config(self, role: str) -> Any:
        """The behavior section of `role` (a registered role name)."""
        return getattr(self.behavior, role)


DEFAULT_PLAYER_SETTINGS = PlayerSettings()

__all__ = ["PlayerSettings", "DEFAULT_PLAYER_SETTINGS", "LocalizationSettings", "MotionSettings", "KickSettings",
           "BehaviorSettings"]
