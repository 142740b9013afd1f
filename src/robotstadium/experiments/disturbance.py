"""The disturbance profiles of the paper's experiment, by name: what the referee's hand does.

SPEC (paper V.D, "the ball was moved during its gait"). A profile says how long an episode lasts,
when the ball is moved and when the robot is shoved:

- ``none``: nothing disturbs the robot; 180 s.
- ``paper``: the ball is moved while the robot walks to it. Once per approach (a stay in the
  approach state E5), as the robot comes within a distance drawn per approach from [1.0, 2.0] m
  of the ball (ground truth: the referee's view), the ball is put 0.5-1.5 m from where it lay, at least
  0.3 m inside the lines (and, as every moved ball, at least `ball_move_clearance_m` from the
  robot); at most 3 moves an episode. A shove every 30 s. 300 s.
- ``storm``: the ball put anywhere on the field every 20 s, a shove every 30 s; 180 s.

A shove is 10-30 N for 0.1 s from a direction drawn uniformly. The command line's
``--move-ball-every``, ``--push-every`` and ``--time-limit`` override only what they give: a
periodic ball move replaces the profile's own (periodic or on approach).

The approach move needs the robot's state: the rules read it from the player's debug (what the
video shows, never fed back to the player). A player without a state is taken to be approaching
all the time, each move beginning its next approach, so the distance alone triggers its moves.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

from robotstadium.errors import BadInput

#: magnitude range of a random shove, 0.1 s long, that *may* topple the robot: measured by
#: `motion-bench --sections pushes` (8 trials each, half of them walking), 10 N toppled 0/8,
#: 15 N 2/8, 20 N 3/8, 25 N 3/8, 30 N 6/8, 35 N 7/8 (with the standing balance)
SHOVE_FORCE_N = (10.0, 30.0)
SHOVE_DURATION_S = 0.1
#: the field player's "walk to the ball" state (Table I), where the paper moved the ball
APPROACH_STATE = "E5"


@dataclass(frozen=True)
class ApproachMove:
    """The paper's moved ball: during an approach, when the robot comes near enough."""

    state: str = APPROACH_STATE
    #: the robot-to-ball distance that triggers the move is drawn per approach from this range
    trigger_distance_m: tuple[float, float] = (1.0, 2.0)
    #: the ball lands this far from where it lay ...
    move_distance_m: tuple[float, float] = (0.5, 1.5)
    #: ... and at least this far inside the field's lines
    margin_m: float = 0.3
    max_moves: int = 3


@dataclass(frozen=True)
class DisturbanceProfile:
    name: str
    description: str
    time_limit_s: float
    move_ball_every_s: float | None = None  # the ball anywhere on the field this often
    push_every_s: float | None = None
    approach_move: ApproachMove | None = None
    push_duration_s: float = SHOVE_DURATION_S  # its force: experiment.push_force_n (SHOVE_FORCE_N)
    #: which of the fields above the command line (or the configuration) gave, not the profile
    overridden: tuple[str, ...] = field(default=())

    @property
    def summary(self) -> dict:
        """What the summaries record: the profile's name, and what was overridden with what."""
        return {"disturb": self.name,
                "disturb_overrides": {name: getattr(self, name) for name in self.overridden}}


PROFILES: dict[str, DisturbanceProfile] = {
    "none": DisturbanceProfile("none", "nothing, 180 s", time_limit_s=180.0),
    "paper": DisturbanceProfile("paper", "the ball moved 0.5-1.5 m as the robot walks to it (at most 3 times), "
                                "a shove every 30 s, 300 s", time_limit_s=300.0, push_every_s=30.0,
                                approach_move=ApproachMove()),
    "storm": DisturbanceProfile("storm", "the ball anywhere every 20 s, a shove every 30 s, 180 s",
                                time_limit_s=180.0, move_ball_every_s=20.0, push_every_s=30.0),
}


def profile(name: str, option: str = "--disturb") -> DisturbanceProfile:
    """The named profile; an unknown name raises BadInput listing the known ones."""
    try:
        return PROFILES[name]
    except KeyError:
        raise BadInput(f"{option} must be one of {', '.join(PROFILES)}; got {name!r}") from None


def resolve(name: str, time_limit_s: float | None = None, move_ball_every_s: float | None = None,
            push_every_s: float | None = None) -> DisturbanceProfile:
    """The profile with what was given (not None) put over it: a periodic ball move replaces the
    profile's approach move."""
    base = profile(name)
    given = {k: v for k, v in (("time_limit_s", time_limit_s), ("move_ball_every_s", move_ball_every_s),
                               ("push_every_s", push_every_s)) if v is not None}
    for key, value in given.items():
        if not math.isfinite(value):
            raise BadInput(f"{key} must be finite, got {value}")
    approach = None if "move_ball_every_s" in given else base.approach_move
    return replace(base, **given, approach_move=approach, overridden=tuple(given))


__all__ = ["DisturbanceProfile", "ApproachMove", "PROFILES", "profile", "resolve", "SHOVE_FORCE_N",
           "SHOVE_DURATION_S", "APPROACH_STATE"]
