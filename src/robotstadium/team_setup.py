"""What robots and referee both know before the kick-off: where robots stand on the touch line.

Teams walk in from the touch line of their own half (start spots), and a robot removed for a
penalty is put by the referee's hand on that same touch line (removal spots), as the RobotStadium
supervisor did. Both are agreed set-up knowledge, like the field's map: the referee uses them to
place robots, the player to know where it stands after a removal (its self-locator cannot sense
being carried). Spots are given in the *attacking frame* (x towards the goal the team attacks,
so its own half is x < 0, and its touch line is y < 0); `to_field` turns them into field frame.

Player numbers are 1-based; with two or more players per team, player 1 is the goalkeeper.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

MAX_PLAYERS_PER_TEAM = 3  # RoboCup 2010 Kid-size: a goalkeeper and two field players


@dataclass(frozen=True)
class TouchLineSpots:
    """Attacking-frame spots (x m, y m, heading rad), one per player number (index 0 = player 1)."""

    #: the goalkeeper starts nearest its goal, the striker nearest the centre: short walks in READY
    start_with_keeper: tuple[tuple[float, float, float], ...] = (
        (-2.4, -1.85, math.pi / 2), (-0.8, -1.85, math.pi / 2), (-1.6, -1.85, math.pi / 2))
    start_without_keeper: tuple[tuple[float, float, float], ...] = (
        (-0.8, -1.85, math.pi / 2), (-1.6, -1.85, math.pi / 2), (-2.4, -1.85, math.pi / 2))
    #: just outside the touch line (y = -2.0), facing in; 0.5 m apart so robots never overlap
    removal: tuple[tuple[float, float, float], ...] = (
        (-1.8, -2.15, math.pi / 2), (-0.8, -2.15, math.pi / 2), (-1.3, -2.15, math.pi / 2))
    #: an unpenalised robot walks this far straight in before it plays again *(choice)*
    reentry_depth_m: float = 0.55


TOUCH_LINE_SPOTS = TouchLineSpots()


def goalkeeper_number(players_per_team: int) -> int:
    """Player 1 keeps goal in teams of two or three; a lone robot is a field player (0: none)."""
    _check(players_per_team, 1)
    return 1 if players_per_team >= 2 else 0


def to_field(pose: tuple[float, float, float], attack_positive_x: bool) -> tuple[float, float, float]:
    """Attacking frame -> field frame: a team attacking -x sees the field turned by half a turn."""
    x, y, theta = pose
    if attack_positive_x:
        return (x, y, theta)
    return (-x, -y, math.remainder(theta + math.pi, 2.0 * math.pi))


def start_spot(players_per_team: int, player: int, attack_positive_x: bool,
               spots: TouchLineSpots = TOUCH_LINE_SPOTS) -> tuple[float, float, float]:
    """Field-frame pose where `player` stands before READY."""
    _check(players_per_team, player)
    table = spots.start_with_keeper if goalkeeper_number(players_per_team) else spots.start_without_keeper
    return to_field(table[player - 1], attack_positive_x)


def removal_spot(players_per_team: int, player: int, attack_positive_x: bool,
                 spots: TouchLineSpots = TOUCH_LINE_SPOTS) -> tuple[float, float, float]:
    """Field-frame pose where the referee stands `player` during a removal penalty."""
    _check(players_per_team, player)
    return to_field(spots.removal[player - 1], attack_positive_x)


def reentry_point(player: int, spots: TouchLineSpots = TOUCH_LINE_SPOTS) -> tuple[float, float, float]:
    """Attacking-frame point straight in from the removal spot, where an unpenalised robot plays again."""
    x, y, theta = spots.removal[player - 1]
    return (x, y + spots.reentry_depth_m, theta)


def _check(players_per_team: int, player: int) -> None:
    if not 1 <= players_per_team <= MAX_PLAYERS_PER_TEAM:
        raise ValueError(f"players per team must be 1..{MAX_PLAYERS_PER_TEAM}, got {players_per_team}")
    if not 1 <= player <= players_per_team:
        raise ValueError(f"player number must be 1..{players_per_team}, got {player}")
