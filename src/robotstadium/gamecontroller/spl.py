"""The SPL GameController 3 packet (RGme version 18, 118 bytes): frozen data and its codec.

Same header as the Humanoid League packet but an 8-bit version: `check_frame` reads the version
with the width of the packet kind it expects, so the two kinds can never be confused.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import construct as cs

from robotstadium.gamecontroller.codec import I16, U8, U16, build_checked, check_frame
from robotstadium.gamecontroller.constants import (
    GAMECONTROLLER_HEADER,
    SPL_MAX_PLAYERS,
    SPL_PACKET_SIZE_BYTES,
    SPL_VERSION,
    SplCompetitionPhase,
    SplCompetitionType,
    SplGamePhase,
    SplGameState,
    SplPenalty,
    SplSetPlay,
    TeamColour,
    is_known,
    name_of,
)


@dataclass(frozen=True)
class SplRobotInfo:
    penalty: int = SplPenalty.NONE
    secs_till_unpenalised: int = 0

    @property
    def penalty_name(self) -> str:
        return name_of(SplPenalty, self.penalty)


def _default_players() -> tuple[SplRobotInfo, ...]:
    return tuple(SplRobotInfo() for _ in range(SPL_MAX_PLAYERS))


@dataclass(frozen=True)
class SplTeamInfo:
    team_number: int = 0
    field_player_colour: int = TeamColour.BLUE
    goalkeeper_colour: int = TeamColour.YELLOW
    goalkeeper: int = 1  # player number of the goalkeeper, 1-based
    score: int = 0
    penalty_shot: int = 0
    single_shots: int = 0
    message_budget: int = 1200  # team messages the team may still send
    players: tuple[SplRobotInfo, ...] = field(default_factory=_default_players)

    def __post_init__(self) -> None:
        if len(self.players) != SPL_MAX_PLAYERS:
            raise ValueError(f"an SPL team has exactly {SPL_MAX_PLAYERS} player slots, got {len(self.players)}")

    @property
    def unknown_fields(self) -> tuple[str, ...]:
        unknown = [name for name in ("field_player_colour", "goalkeeper_colour") if not is_known(TeamColour, getattr(self, name))]
        if not 0 <= self.goalkeeper <= SPL_MAX_PLAYERS:
            unknown.append("goalkeeper")
        unknown += [f"players[{i}].penalty" for i, p in enumerate(self.players) if not is_known(SplPenalty, p.penalty)]
        return tuple(unknown)


_TOP_FIELDS = (
    "packet_number",
    "players_per_team",
    "competition_phase",
    "competition_type",
    "game_phase",
    "state",
    "set_play",
    "first_half",
    "kicking_team",
    "secs_remaining",
    "secondary_time",
)
_ENUM_FIELDS = {
    "competition_phase": SplCompetitionPhase,
    "competition_type": SplCompetitionType,
    "game_phase": SplGamePhase,
    "state": SplGameState,
    "set_play": SplSetPlay,
}


@dataclass(frozen=True)
class SplGameControlData:
    packet_number: int = 0
    players_per_team: int = 5
    competition_phase: int = SplCompetitionPhase.ROUNDROBIN
    competition_type: int = SplCompetitionType.NORMAL
    game_phase: int = SplGamePhase.NORMAL
    state: int = SplGameState.INITIAL
    set_play: int = SplSetPlay.NONE
    first_half: int = 1
    kicking_team: int = 0
    secs_remaining: int = 0
    secondary_time: int = 0
    teams: tuple[SplTeamInfo, SplTeamInfo] = field(default_factory=lambda: (SplTeamInfo(), SplTeamInfo(team_number=1)))

    def __post_init__(self) -> None:
        if len(self.teams) != 2:
            raise ValueError(f"a packet holds exactly 2 teams, got {len(self.teams)}")

    def name_of(self, field_name: str) -> str:
        return name_of(_ENUM_FIELDS[field_name], getattr(self, field_name))

    @property
    def unknown_fields(self) -> tuple[str, ...]:
        unknown = [name for name, enum in _ENUM_FIELDS.items() if not is_known(enum, getattr(self, name))]
        if self.first_half not in (0, 1):
            unknown.append("first_half")
        if not 0 <= self.players_per_team <= SPL_MAX_PLAYERS:
            unknown.append("players_per_team")
        for index, team in enumerate(self.teams):
            unknown += [f"teams[{index}].{name}" for name in team.unknown_fields]
        return tuple(unknown)


SPL_ROBOT_INFO = cs.Struct("penalty" / U8, "secs_till_unpenalised" / U8)
SPL_TEAM_INFO = cs.Struct(
    "team_number" / U8,
    "field_player_colour" / U8,
    "goalkeeper_colour" / U8,
    "goalkeeper" / U8,
    "score" / U8,
    "penalty_shot" / U8,
    "single_shots" / U16,
    "message_budget" / U16,
    "players" / cs.Array(SPL_MAX_PLAYERS, SPL_ROBOT_INFO),
)
SPL_PACKET = cs.Struct(
    "header" / cs.Bytes(4),
    "version" / U8,
    *[name / (I16 if name in ("secs_remaining", "secondary_time") else U8) for name in _TOP_FIELDS],
    "teams" / cs.Array(2, SPL_TEAM_INFO),
)
_SPL_COMPILED = SPL_PACKET.compile()
_TEAM_FIELDS = tuple(sc.name for sc in SPL_TEAM_INFO.subcons if sc.name != "players")


def decode_spl_game_control_data(data: bytes) -> SplGameControlData:
    """An SPL GameController 3 packet (RGme v18, 118 bytes); PacketError if it is not one."""
    raw = check_frame(data, GAMECONTROLLER_HEADER, U8, SPL_VERSION, SPL_PACKET_SIZE_BYTES)
    c = _SPL_COMPILED.parse(raw)
    teams = tuple(
        SplTeamInfo(
            **{name: t[name] for name in _TEAM_FIELDS},
            players=tuple(SplRobotInfo(p.penalty, p.secs_till_unpenalised) for p in t.players),
        )
        for t in c.teams
    )
    return SplGameControlData(**{name: c[name] for name in _TOP_FIELDS}, teams=teams)  # type: ignore[arg-type]


def encode_spl_game_control_data(packet: SplGameControlData) -> bytes:
    values: dict[str, object] = {"header": GAMECONTROLLER_HEADER, "version": SPL_VERSION}
    values |= {name: getattr(packet, name) for name in _TOP_FIELDS}
    values["teams"] = [
        {
            **{name: getattr(team, name) for name in _TEAM_FIELDS},
            "players": [{"penalty": p.penalty, "secs_till_unpenalised": p.secs_till_unpenalised} for p in team.players],
        }
        for team in packet.teams
    ]
    return build_checked(_SPL_COMPILED, values, "SplGameControlData")
