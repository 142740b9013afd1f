"""What a user tunes in a match, with its defaults: light on purpose (no stadium), so that the
configuration tree reads it without starting the simulator. MatchConfig takes its defaults here."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class MatchSettings:
    half_s: float = 600.0
    players_per_team: int = 3  # with 2 or 3, player 1 keeps goal
    camera_fps: float = 15.0  # per robot; 30 is the Nao's maximum
    seed: int = 0
    #: worker processes for the robots' software; None: one per spare core
    brain_processes: int | None = None
    #: each team's player, by registered name or MODULE:FACTORY (player_registry.py)
    team_a: str = "team"
    team_b: str = "team"


MATCH_DEFAULTS = MatchSettings()
