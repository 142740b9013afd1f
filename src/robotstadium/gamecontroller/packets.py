"""The Humanoid League GameController packet (version 12) and its return packet, as frozen data.

Field names follow RoboCupGameControlData.h in snake case. Enumerations are kept as raw integers;
`unknown_fields` lists (as dotted paths) every value outside the known set, so a packet from a
newer or broken GameController is still readable and its oddities are visible.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from robotstadium.gamecontroller.constants import (
    DROPPED_BALL_TEAMS,
    HL_COACH_MESSAGE_BYTES,
    HL_MAX_PLAYERS,
    GameState,
    GameType,
    Penalty,
    ReturnMessage,
    SecondaryState,
    TeamColour,
    is_known,
    name_of,
)

#: secondary states that are set pieces: secondaryStateInfo[0] is the team, [1] the sub-mode
SET_PIECE_STATES = frozenset({
    SecondaryState.DIRECT_FREEKICK, SecondaryState.INDIRECT_FREEKICK, SecondaryState.PENALTYKICK,
    SecondaryState.CORNER_KICK, SecondaryState.GOAL_KICK, SecondaryState.THROW_IN,
})


@dataclass(frozen=True)
class RobotInfo:
    penalty: int = Penalty.NONE
    secs_till_unpenalised: int = 0
    number_of_warnings: int = 0
    yellow_card_count: int = 0
    red_card_count: int = 0
    goalkeeper: int = 0  # 1 if this robot is its team's goalkeeper

    @property
    def penalised(self) -> bool:
        # SUBSTITUTE is a penalty too: a substitute must not play
        return self.penalty != Penalty.NONE

    @property
    def penalty_name(self) -> str:
        return name_of(Penalty, self.penalty)

    @property
    def unknown_fields(self) -> tuple[str, ...]:
        unknown = []
        if not is_known(Penalty, self.penalty):
            unknown.append("penalty")
        if self.goalkeeper not in (0, 1):
            unknown.append("goalkeeper")
        return tuple(unknown)


def _default_players() -> tuple[RobotInfo, ...]:
    return tuple(RobotInfo() for _ in range(HL_MAX_PLAYERS))


@dataclass(frozen=True)
class TeamInfo:
    team_number: int = 0
    team_colour: int = TeamColour.BLUE
    score: int = 0
    penalty_shot: int = 0  # penalty shot counter
    single_shots: int = 0  # bit i set: penalty shot i was a goal
    coach_sequence: int = 0
    coach_message: bytes = bytes(HL_COACH_MESSAGE_BYTES)
    coach: RobotInfo = field(default_factory=RobotInfo)
    players: tuple[RobotInfo, ...] = field(default_factory=_default_players)

    def __post_init__(self) -> None:
        if len(self.players) != HL_MAX_PLAYERS:
            raise ValueError(f"a team has exactly {HL_MAX_PLAYERS} player slots, got {len(self.players)}")
        if len(self.coach_message) > HL_COACH_MESSAGE_BYTES:
            raise ValueError(f"coach message longer than {HL_COACH_MESSAGE_BYTES} bytes")
        # stored as on the wire (zero-padded), so a packet equals its decoded copy
        object.__setattr__(self, "coach_message", bytes(self.coach_message).ljust(HL_COACH_MESSAGE_BYTES, b"\0"))

    def player(self, number: int) -> RobotInfo:
        """Player by its 1-based number, as on the jersey."""
        if not 1 <= number <= HL_MAX_PLAYERS:
            raise ValueError(f"player number must be 1..{HL_MAX_PLAYERS}, got {number}")
        return self.players[number - 1]

    @property
    def team_colour_name(self) -> str:
        return name_of(TeamColour, self.team_colour)

    @property
    def unknown_fields(self) -> tuple[str, ...]:
        unknown = [] if is_known(TeamColour, self.team_colour) else ["team_colour"]
        unknown += [f"coach.{name}" for name in self.coach.unknown_fields]
        for index, robot in enumerate(self.players):
            unknown += [f"players[{index}].{name}" for name in robot.unknown_fields]
        return tuple(unknown)


@dataclass(frozen=True)
class GameControlData:
    packet_number: int = 0
    players_per_team: int = 3
    game_type: int = GameType.ROUNDROBIN
    state: int = GameState.INITIAL
    first_half: int = 1
    kick_off_team: int = 0  # a team number, or 128 / 255 for a dropped ball
    secondary_state: int = SecondaryState.NORMAL
    secondary_state_info: tuple[int, int, int, int] = (0, 0, 0, 0)
    drop_in_team: int = 0
    drop_in_time: int | None = None  # seconds since the last drop-in; None: none yet (0xFFFF)
    secs_remaining: int = 0  # in the half, signed (negative in stoppage time)
    secondary_time: int = 0  # e.g. seconds left in READY or of a free kick
    teams: tuple[TeamInfo, TeamInfo] = field(default_factory=lambda: (TeamInfo(), TeamInfo(team_number=1)))

    def __post_init__(self) -> None:
        if len(self.teams) != 2:
            raise ValueError(f"a packet holds exactly 2 teams, got {len(self.teams)}")
        if len(self.secondary_state_info) != 4:
            raise ValueError("secondary_state_info has exactly 4 bytes")

    @property
    def set_piece_mode(self) -> int | None:
        """secondaryStateInfo[1] (a `SetPieceMode`) while a set piece is on, else None."""
        return self.secondary_state_info[1] if self.secondary_state in SET_PIECE_STATES else None

    def team(self, team_number: int) -> TeamInfo | None:
        """The team with this number, or None when the packet is not about it."""
        for team in self.teams:
            if team.team_number == team_number:
                return team
        return None

    def opponent(self, team_number: int) -> TeamInfo | None:
        if self.team(team_number) is None:
            return None
        return self.teams[1] if self.teams[0].team_number == team_number else self.teams[0]

    @property
    def dropped_ball(self) -> bool:
        return self.kick_off_team in DROPPED_BALL_TEAMS

    @property
    def state_name(self) -> str:
        return name_of(GameState, self.state)

    @property
    def secondary_state_name(self) -> str:
        return name_of(SecondaryState, self.secondary_state)

    @property
    def game_type_name(self) -> str:
        return name_of(GameType, self.game_type)

    @property
    def kick_off_team_name(self) -> str:
        if self.dropped_ball:
            return "DROPPED_BALL"
        if self.team(self.kick_off_team) is not None:
            return f"TEAM_{self.kick_off_team}"
        return f"UNKNOWN({self.kick_off_team})"

    @property
    def unknown_fields(self) -> tuple[str, ...]:
        unknown = []
        if not 0 <= self.players_per_team <= HL_MAX_PLAYERS:
            unknown.append("players_per_team")
        if not is_known(GameType, self.game_type):
            unknown.append("game_type")
        if not is_known(GameState, self.state):
            unknown.append("state")
        if self.first_half not in (0, 1):
            unknown.append("first_half")
        if self.kick_off_team_name.startswith("UNKNOWN"):
            unknown.append("kick_off_team")
        if not is_known(SecondaryState, self.secondary_state):
            unknown.append("secondary_state")
        for index, team in enumerate(self.teams):
            unknown += [f"teams[{index}].{name}" for name in team.unknown_fields]
        return tuple(unknown)


@dataclass(frozen=True)
class ReturnData:
    """What a robot answers: RGrt version 2. `player` is 1-based."""

    team: int
    player: int
    message: int = ReturnMessage.ALIVE

    @property
    def message_name(self) -> str:
        return name_of(ReturnMessage, self.message)

    @property
    def unknown_fields(self) -> tuple[str, ...]:
        unknown = [] if is_known(ReturnMessage, self.message) else ["message"]
        if not 1 <= self.player <= HL_MAX_PLAYERS:
            unknown.append("player")
        return tuple(unknown)
