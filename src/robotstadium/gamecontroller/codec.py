"""Binary codecs of the Humanoid League GameController packet (v12) and the return packet (v2).

Layouts are `construct` structs written from SPEC section 7 (little-endian). Decoding is strict
and all-or-nothing: header, version and length are checked before any field is read, so a bad
datagram raises `PacketError` with a machine-readable `reason` and is never half-read.
`PacketDecoder` wraps any decode function and counts what it accepted and rejected, by reason.
"""

from __future__ import annotations

import struct
from collections import Counter
from typing import Callable, Generic, Literal, TypeVar

import construct as cs

from robotstadium.gamecontroller.constants import (
    GAMECONTROLLER_HEADER,
    HL_COACH_MESSAGE_BYTES,
    HL_MAX_PLAYERS,
    HL_PACKET_SIZE_BYTES,
    HL_VERSION,
    NO_DROP_IN_TIME,
    RETURN_HEADER,
    RETURN_PACKET_SIZE_BYTES,
    RETURN_VERSION,
)
from robotstadium.gamecontroller.packets import GameControlData, ReturnData, RobotInfo, TeamInfo

RejectReason = Literal["not_bytes", "too_short", "bad_header", "bad_version", "bad_length", "bad_value"]


class PacketError(ValueError):
    """A datagram that is not a valid packet of the expected kind."""

    def __init__(self, reason: RejectReason, detail: str) -> None:
        super().__init__(f"{reason}: {detail}")
        self.reason: RejectReason = reason
        self.detail = detail


U8, U16, I16 = cs.Int8ul, cs.Int16ul, cs.Int16sl

_ROBOT_FIELDS = (
    "penalty",
    "secs_till_unpenalised",
    "number_of_warnings",
    "yellow_card_count",
    "red_card_count",
    "goalkeeper",
)
ROBOT_INFO = cs.Struct(*[name / U8 for name in _ROBOT_FIELDS])

TEAM_INFO = cs.Struct(
    "team_number" / U8,
    "team_colour" / U8,
    "score" / U8,
    "penalty_shot" / U8,
    "single_shots" / U16,
    "coach_sequence" / U8,
    "coach_message" / cs.Bytes(HL_COACH_MESSAGE_BYTES),
    "coach" / ROBOT_INFO,
    "players" / cs.Array(HL_MAX_PLAYERS, ROBOT_INFO),
)

HL_PACKET = cs.Struct(
    "header" / cs.Bytes(4),
    "version" / U16,
    "packet_number" / U8,
    "players_per_team" / U8,
    "game_type" / U8,
    "state" / U8,
    "first_half" / U8,
    "kick_off_team" / U8,
    "secondary_state" / U8,
    "secondary_state_info" / cs.Array(4, U8),
    "drop_in_team" / U8,
    "drop_in_time" / U16,
    "secs_remaining" / I16,
    "secondary_time" / I16,
    "teams" / cs.Array(2, TEAM_INFO),
)

RETURN_PACKET = cs.Struct("header" / cs.Bytes(4), "version" / U8, "team" / U8, "player" / U8, "message" / U8)

# Compiled parsers are several times faster; the player decodes every packet it hears.
_HL_COMPILED = HL_PACKET.compile()
_RETURN_COMPILED = RETURN_PACKET.compile()


def check_frame(data: object, header: bytes, version_struct: cs.Construct, version: int, size: int) -> bytes:
    """Header, then version, then exact length; raise PacketError on the first that is wrong."""
    if not isinstance(data, (bytes, bytearray, memoryview)):
        raise PacketError("not_bytes", f"expected bytes, got {type(data).__name__}")
    data = bytes(data)
    version_end = len(header) + version_struct.sizeof()
    if len(data) < version_end:
        raise PacketError("too_short", f"{len(data)} bytes cannot hold a header and a version")
    if data[: len(header)] != header:
        raise PacketError("bad_header", f"header {data[:len(header)]!r}, expected {header!r}")
    got_version = version_struct.parse(data[len(header) : version_end])
    if got_version != version:
        raise PacketError("bad_version", f"version {got_version}, expected {version}")
    if len(data) != size:
        raise PacketError("bad_length", f"{len(data)} bytes, expected {size} for version {version}")
    return data


def _robot(container: cs.Container) -> RobotInfo:
    return RobotInfo(*(container[name] for name in _ROBOT_FIELDS))


def _team(c: cs.Container) -> TeamInfo:
    return TeamInfo(
        team_number=c.team_number,
        team_colour=c.team_colour,
        score=c.score,
        penalty_shot=c.penalty_shot,
        single_shots=c.single_shots,
        coach_sequence=c.coach_sequence,
        coach_message=bytes(c.coach_message),
        coach=_robot(c.coach),
        players=tuple(_robot(p) for p in c.players),
    )


def decode_game_control_data(data: bytes) -> GameControlData:
    """A Humanoid League packet (RGme v12, 688 bytes); PacketError if it is not one."""
    raw = check_frame(data, GAMECONTROLLER_HEADER, U16, HL_VERSION, HL_PACKET_SIZE_BYTES)
    c = _HL_COMPILED.parse(raw)
    return GameControlData(
        packet_number=c.packet_number,
        players_per_team=c.players_per_team,
        game_type=c.game_type,
        state=c.state,
        first_half=c.first_half,
        kick_off_team=c.kick_off_team,
        secondary_state=c.secondary_state,
        secondary_state_info=tuple(c.secondary_state_info),
        drop_in_team=c.drop_in_team,
        drop_in_time=None if c.drop_in_time == NO_DROP_IN_TIME else c.drop_in_time,
        secs_remaining=c.secs_remaining,
        secondary_time=c.secondary_time,
        teams=(_team(c.teams[0]), _team(c.teams[1])),
    )


def _robot_dict(robot: RobotInfo) -> dict[str, int]:
    return {name: getattr(robot, name) for name in _ROBOT_FIELDS}


def _team_dict(team: TeamInfo) -> dict[str, object]:
    return {
        "team_number": team.team_number,
        "team_colour": team.team_colour,
        "score": team.score,
        "penalty_shot": team.penalty_shot,
        "single_shots": team.single_shots,
        "coach_sequence": team.coach_sequence,
        "coach_message": team.coach_message,  # TeamInfo keeps it zero-padded to 253 bytes
        "coach": _robot_dict(team.coach),
        "players": [_robot_dict(p) for p in team.players],
    }


def build_checked(compiled: cs.Compiled, values: dict[str, object], what: str) -> bytes:
    try:
        return compiled.build(values)
    except (cs.ConstructError, struct.error, TypeError, ValueError) as exc:
        raise ValueError(f"cannot encode {what}: a field is out of range ({exc})".replace("\n", " ")) from exc


def encode_game_control_data(packet: GameControlData) -> bytes:
    """The 688 bytes of a packet. Values outside the known enums are written as they are."""
    values = {
        "header": GAMECONTROLLER_HEADER,
        "version": HL_VERSION,
        **{
            name: getattr(packet, name)
            for name in (
                "packet_number",
                "players_per_team",
                "game_type",
                "state",
                "first_half",
                "kick_off_team",
                "secondary_state",
                "drop_in_team",
                "secs_remaining",
                "secondary_time",
            )
        },
        "secondary_state_info": list(packet.secondary_state_info),
        "drop_in_time": NO_DROP_IN_TIME if packet.drop_in_time is None else packet.drop_in_time,
        "teams": [_team_dict(team) for team in packet.teams],
    }
    return build_checked(_HL_COMPILED, values, "GameControlData")


def decode_return_data(data: bytes) -> ReturnData:
    """A return packet (RGrt v2, 8 bytes); PacketError if it is not one."""
    raw = check_frame(data, RETURN_HEADER, U8, RETURN_VERSION, RETURN_PACKET_SIZE_BYTES)
    c = _RETURN_COMPILED.parse(raw)
    return ReturnData(team=c.team, player=c.player, message=c.message)


def encode_return_data(packet: ReturnData) -> bytes:
    values = {"header": RETURN_HEADER, "version": RETURN_VERSION, "team": packet.team}
    values |= {"player": packet.player, "message": packet.message}
    return build_checked(_RETURN_COMPILED, values, "ReturnData")


T = TypeVar("T")


class PacketDecoder(Generic[T]):
    """Decodes datagrams with one decode function and counts the outcomes.

    `decode` returns None for a rejected datagram (and counts it under its reason), so a caller
    fed by the network never sees an exception from bad input.
    """

    def __init__(self, decode: Callable[[bytes], T] = decode_game_control_data) -> None:  # type: ignore[assignment]
        self._decode = decode
        self.accepted = 0
        self.rejections: Counter[str] = Counter()
        self.last_error: PacketError | None = None

    def decode(self, data: bytes) -> T | None:
        try:
            packet = self._decode(data)
        except PacketError as exc:
            self.rejections[exc.reason] += 1
            self.last_error = exc
            return None
        self.accepted += 1
        return packet

    @property
    def rejected(self) -> int:
        return sum(self.rejections.values())
