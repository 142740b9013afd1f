"""The configuration tree: every section a user tunes, gathered from the stages' own dataclasses.

    field                 FieldConfig (the map the players know, and the stadium built from it)
    perception            PerceptionConfig
    localization          self_locator, ball_filter, triangulation
    behavior.<role>       every registered role's config; behavior.team for the match player
    motion.walk           WalkConfig;  motion.kicks: where each kick wants the ball
    experiment            the episode (run, eval): EpisodeConfig's tunable fields (disturb: the profile)
    match                 MatchSettings, and match.referee (RefereeConfig)
    faults                FaultsConfig: what goes wrong between the stadium and the players

No default is written here: each section is its stage's dataclass, or a dataclass generated from
one (ExperimentSettings from EpisodeConfig, RefereeSettings from RefereeConfig), so a default has
one home and a new field appears in the tree by itself.
"""

from __future__ import annotations

import dataclasses
import typing
from dataclasses import dataclass, field, make_dataclass
from typing import Any

from robotstadium.experiments.episode_config import EpisodeConfig
from robotstadium.experiments.match_settings import MATCH_DEFAULTS, MatchSettings
from robotstadium.experiments.referee import RefereeConfig
from robotstadium.faults.config import NO_FAULTS, FaultsConfig, check_faults
from robotstadium.config.schema import SHARED_TYPES
from robotstadium.field import DEFAULT_FIELD, FieldConfig
from robotstadium.perception.providers import PerceptionConfig
from robotstadium.behavior.field_player_config import KickSpots
from robotstadium.player_settings import (
    DEFAULT_PLAYER_SETTINGS, BehaviorSettings, LocalizationSettings, MotionSettings, PlayerSettings, share,
)


#: the field is the `field` section's and the kick spots motion.kicks', wherever a stage keeps a copy
SHARED_TYPES.update({FieldConfig: "field", KickSpots: "motion.kicks"})


def _default(value: Any):
    return field(default_factory=lambda: value)


def _derived(name: str, source: Any, exclude: set[str], extra: list[tuple] = (), doc: str = "") -> type:
    """A frozen dataclass with `source`'s fields (types and default values) minus `exclude`."""
    hints = typing.get_type_hints(type(source))
    fields = [(f.name, hints[f.name], _default(getattr(source, f.name)))
              for f in dataclasses.fields(source) if f.name not in exclude]
    cls = make_dataclass(name, fields + list(extra), frozen=True)
    cls.__module__ = __name__  # picklable for worker processes
    cls.__doc__ = doc
    return cls


#: experiment: what an episode is, beyond where it starts (--robot, --ball are per run) and what
#: it writes (--out, --no-video); `disturb` names the disturbance profile (experiments/disturbance.py)
ExperimentSettings = _derived(
    "ExperimentSettings", EpisodeConfig(),
    exclude={"robot_pose", "ball_xy_m", "video", "video_config", "record", "viewer", "out_dir", "field",
             "player_settings", "configuration", "faults"},
    doc="EpisodeConfig's tunable fields (same names, same defaults).")

#: match.referee: the referee's timings and rules (half length and team size are match.*)
RefereeSettings = _derived(
    "RefereeSettings", RefereeConfig(), exclude={"half_s", "players_per_team", "field"},
    doc="RefereeConfig's fields (same names, same defaults) but those the match itself sets.")

MatchSection = _derived(
    "MatchSection", MATCH_DEFAULTS, exclude=set(), extra=[("referee", RefereeSettings, _default(RefereeSettings()))],
    doc="MatchSettings's fields and the referee's.")


@dataclass(frozen=True)
class Configuration:
    field: FieldConfig = _default(DEFAULT_FIELD)
    perception: PerceptionConfig = _default(DEFAULT_PLAYER_SETTINGS.perception)
    localization: LocalizationSettings = _default(DEFAULT_PLAYER_SETTINGS.localization)
    behavior: BehaviorSettings = _default(DEFAULT_PLAYER_SETTINGS.behavior)  # type: ignore[valid-type]
    motion: MotionSettings = _default(DEFAULT_PLAYER_SETTINGS.motion)
    experiment: ExperimentSettings = _default(ExperimentSettings())  # type: ignore[valid-type]
    match: MatchSection = _default(MatchSection())  # type: ignore[valid-type]
    faults: FaultsConfig = _default(NO_FAULTS)

    def __post_init__(self) -> None:
        check_faults(self.faults)
        for f in dataclasses.fields(self):
            if f.name != "field":
                object.__setattr__(self, f.name, share(getattr(self, f.name), self.field))
        object.__setattr__(self, "behavior", share(self.behavior, self.motion.kicks))

    @property
    def player_settings(self) -> PlayerSettings:
        """The players' section: what every robot's software is handed in its PlayerContext."""
        return PlayerSettings(perception=self.perception, localization=self.localization, behavior=self.behavior,
                              motion=self.motion)

    def episode(self, **run: Any) -> EpisodeConfig:
        """An EpisodeConfig from the experiment section, the field and the players' settings;
        `run` gives what is per run (robot_pose, ball_xy_m, video, out_dir)."""
        shared = {f.name: getattr(self.experiment, f.name) for f in dataclasses.fields(EpisodeConfig)
                  if hasattr(self.experiment, f.name)}
        return EpisodeConfig(**shared, field=self.field, player_settings=self.player_settings, faults=self.faults, **run)

    def referee(self) -> RefereeConfig:
        r = self.match.referee
        return RefereeConfig(**{f.name: getattr(r, f.name) for f in dataclasses.fields(r)},
                             half_s=self.match.half_s, players_per_team=self.match.players_per_team, field=self.field)


DEFAULT_CONFIGURATION = Configuration()

__all__ = ["Configuration", "DEFAULT_CONFIGURATION", "ExperimentSettings", "RefereeSettings", "MatchSection",
           "MatchSettings"]
