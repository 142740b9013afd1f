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

from robotstadium.field import DEFAULT_FIELD, FieldConfig
from robotstadium.geometry import wrap_rad

MAX_PLAYERS_PER_TEAM = 3  # RoboCup 2010 Kid-size: a goalkeeper and two field players


@dataclass(frozen=True)
class TouchLineSpots:
    """Attacking-frame spots (x m, y m, heading rad), one per player number (index 0 = player 1)."""

    start_with_keeper: tuple[tuple[float, float, float], ...]
    start_without_keeper: tuple[tuple[float, float, float], ...]
    removal: tuple[tuple[float, float, float], ...]
    #: an unpenalised robot walks this far straight in before it plays again *(choice)*
    reentry_depth_m: float = 0.55


@dataclass(frozen=True)
class TouchLineLayout:
    """Where on its own touch line each robot stands, from the field's lines (any field size)."""

    #: the goalkeeper starts level with the front of its goal area, the field players this far
    #: from the centre line, the striker nearest (short walks in READY)
    start_from_centre_m: tuple[float, float] = (0.8, 1.6)
    start_inside_m: float = 0.15  # inside the touch line
    #: removed robots stand just outside the touch line, facing in, 0.5 m apart (never overlapping):
    #: the goalkeeper this far from its goal line, the field players this far from the centre line
    keeper_removal_from_goal_line_m: float = 1.2
    removal_from_centre_m: tuple[float, float] = (0.8, 1.3)
    removal_outside_m: float = 0.15
    reentry_depth_m: float = 0.55


def touch_line_spots(field: FieldConfig = DEFAULT_FIELD, layout: TouchLineLayout = TouchLineLayout()) -> TouchLineSpots:
    """The spots on `field`'s touch line of the own half (y < 0 in the attacking frame), facing in."""
    hl, up = field.half_length_m, math.pi / 2
    y_start, y_out = -(field.half_width_m - layout.start_inside_m), -(field.half_width_m + layout.removal_outside_m)
    keeper = (-hl + field.goal_area_depth_m, y_start, up)
    striker, supporter = ((-d, y_start, up) for d in layout.start_from_centre_m)
    removal = ((-hl + layout.keeper_removal_from_goal_line_m, y_out, up),
               *((-d, y_out, up) for d in layout.removal_from_centre_m))
    # without a goalkeeper the field players take the spots nearest the centre
    return TouchLineSpots((keeper, striker, supporter), (striker, supporter, keeper), removal, layout.reentry_depth_m)


TOUCH_LINE_SPOTS = touch_line_spots()


def goalkeeper_number(players_per_team: int) -> int:
    """Player 1 keeps goal in teams of two or three; a lone robot is a field player (0: none)."""
    _check(players_per_team, 1)
    return 1 if players_per_team >= 2 else 0


def to_field(pose: tuple[float, float, float], attack_positive_x: bool) -> tuple[float, float, float]:
    """Attacking frame -> field frame: a team attacking -x sees the field turned by half a turn."""
    x, y, theta = pose
    if attack_positive_x:
        return (x, y, theta)
    return (-x, -y, wrap_rad(theta + math.pi))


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
