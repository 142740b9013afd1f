"""The GameController protocol's numbers (SPEC section 7): headers, versions, sizes, enumerations.

Enumerations are `IntEnum`s so that a decoded raw integer compares equal to its member; decoded
packets keep raw integers (a value outside the known set must survive decoding, flagged, never
turned into an exception or silently into a default). `name_of` gives the name or `UNKNOWN(n)`.
"""

from __future__ import annotations

from enum import IntEnum
from typing import Type

# --- Humanoid League packet (RoboCupGameControlData.h, version 12) -----------------------------
GAMECONTROLLER_HEADER = b"RGme"
HL_VERSION = 12
HL_PACKET_SIZE_BYTES = 688
HL_MAX_PLAYERS = 11
HL_COACH_MESSAGE_BYTES = 253
HL_TEAM_INFO_BYTES = 332
HL_ROBOT_INFO_BYTES = 6

# --- the return packet the robots send back ----------------------------------------------------
RETURN_HEADER = b"RGrt"
RETURN_VERSION = 2
RETURN_PACKET_SIZE_BYTES = 8

# --- SPL GameController 3 packet (version 18) --------------------------------------------------
SPL_VERSION = 18
SPL_PACKET_SIZE_BYTES = 118
SPL_MAX_PLAYERS = 20
SPL_TEAM_INFO_BYTES = 50

#: the longest packet of the three kinds: a file or datagram longer than this is none of them
MAX_PACKET_SIZE_BYTES = max(HL_PACKET_SIZE_BYTES, RETURN_PACKET_SIZE_BYTES, SPL_PACKET_SIZE_BYTES)

# --- ports -------------------------------------------------------------------------------------
GAMECONTROLLER_DATA_PORT = 3838  # the GameController sends here
GAMECONTROLLER_RETURN_PORT = 3939  # the robots answer here

#: kickOffTeam values that mean "dropped ball": GameControllers disagree, so both are accepted
DROPPED_BALL_TEAMS = frozenset({128, 255})
DROPPED_BALL = 128  # what our own encoder writes
#: dropInTime before the first drop-in: the Java GameController sends the short -1 in every packet
NO_DROP_IN_TIME = 0xFFFF


class GameState(IntEnum):
    INITIAL = 0
    READY = 1
    SET = 2
    PLAYING = 3
    FINISHED = 4


class SplGameState(IntEnum):
    INITIAL = 0
    READY = 1
    SET = 2
    PLAYING = 3
    FINISHED = 4
    STANDBY = 5


class SecondaryState(IntEnum):
    NORMAL = 0
    PENALTYSHOOT = 1
    OVERTIME = 2
    TIMEOUT = 3
    DIRECT_FREEKICK = 4
    INDIRECT_FREEKICK = 5
    PENALTYKICK = 6
    CORNER_KICK = 7
    GOAL_KICK = 8
    THROW_IN = 9


class GameType(IntEnum):
    # Not in SPEC section 7: the Humanoid League GameController's own values (choice)
    ROUNDROBIN = 0
    PLAYOFF = 1
    DROPIN = 2


class Penalty(IntEnum):
    NONE = 0
    SUBSTITUTE = 14
    MANUAL = 15
    BALL_MANIPULATION = 30
    PHYSICAL_CONTACT = 31
    ILLEGAL_ATTACK = 32
    ILLEGAL_DEFENSE = 33
    PICKUP_OR_INCAPABLE = 34
    SERVICE = 35


class TeamColour(IntEnum):
    BLUE = 0  # cyan in the Humanoid League
    RED = 1  # magenta in the Humanoid League
    YELLOW = 2
    BLACK = 3
    WHITE = 4
    GREEN = 5
    ORANGE = 6
    PURPLE = 7
    BROWN = 8
    GRAY = 9


class ReturnMessage(IntEnum):
    MAN_PENALISE = 0
    MAN_UNPENALISE = 1
    ALIVE = 2
    # Not in the C header, which stops at 2: the 2024 Java GameController acts on both (SPEC 7a)
    GOALKEEPER = 3  # the sender is now its team's goalkeeper: the GameController moves the flag
    READY_TO_EXECUTE = 4  # the sender's team is ready to take its set piece: the sub-mode advances


class SetPieceMode(IntEnum):
    """secondaryStateInfo[1] during a set piece (SPEC 7a); EXECUTE returns to NORMAL."""

    STAND_STILL = 0  # the referee signals the piece (and places the ball)
    POSITION = 1  # robots may position, the defending team keeps its distance
    PREPARE = 2  # robots stand still again until the piece is executed


class SplCompetitionPhase(IntEnum):
    ROUNDROBIN = 0
    PLAYOFF = 1


class SplCompetitionType(IntEnum):
    NORMAL = 0
    DYNAMIC_BALL_HANDLING = 1


class SplGamePhase(IntEnum):
    NORMAL = 0
    PENALTYSHOOT = 1
    OVERTIME = 2
    TIMEOUT = 3


class SplSetPlay(IntEnum):
    NONE = 0
    GOAL_KICK = 1
    PUSHING_FREE_KICK = 2
    CORNER_KICK = 3
    KICK_IN = 4
    PENALTY_KICK = 5


class SplPenalty(IntEnum):
    NONE = 0
    ILLEGAL_BALL_CONTACT = 1
    PLAYER_PUSHING = 2
    ILLEGAL_MOTION_IN_SET = 3
    INACTIVE_PLAYER = 4
    ILLEGAL_POSITION = 5
    LEAVING_THE_FIELD = 6
    REQUEST_FOR_PICKUP = 7
    LOCAL_GAME_STUCK = 8
    ILLEGAL_POSITION_IN_SET = 9
    PLAYER_STANCE = 10
    SUBSTITUTE = 14
    MANUAL = 15


def is_known(enum: Type[IntEnum], value: int) -> bool:
    return value in enum._value2member_map_


def name_of(enum: Type[IntEnum], value: int) -> str:
    """The member's name, or `UNKNOWN(n)` for a value outside the known set."""
    member = enum._value2member_map_.get(value)
    return member.name if member is not None else f"UNKNOWN({value})"
