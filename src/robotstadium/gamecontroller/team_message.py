"""The team's own messages between teammates: versioned, validated, 24 bytes.

Layout (little-endian), header `RStm`, version 1:
`header char[4]` · `version u8` · `team u8` · `player u8` (1-based) · `flags u8` (bit 0 fallen,
bit 1 pose valid, bit 2 ball valid) · `pose x, y i16 mm` · `theta i16 1e-4 rad` ·
`ball x, y i16 mm` · `ball age u16 ms` · `role u8` · `time to ball u16 ms` · `sequence u8`.
At 5 messages per second and three robots a team sends 2.9 kbit/s (6.2 kbit/s with the UDP and
IP headers), far under the rules' 1 Mbit/s. Values that do not fit are saturated when encoding
(an age of 65.535 s means "old").
"""

from __future__ import annotations

import math
from collections import Counter
from dataclasses import dataclass, replace
from enum import IntEnum
from typing import Iterable

import construct as cs

from robotstadium.gamecontroller.codec import I16, U8, U16, PacketError, build_checked, check_frame
from robotstadium.gamecontroller.constants import GAMECONTROLLER_HEADER, HL_MAX_PLAYERS, RETURN_HEADER
from robotstadium.gamecontroller.relay import RELAY_HEADER
from robotstadium.geometry import wrap_rad

TEAM_MESSAGE_HEADER = b"RStm"
TEAM_MESSAGE_VERSION = 1
TEAM_MESSAGE_SIZE_BYTES = 24
#: coordinates beyond this are not on any field this project knows: the message is corrupt
MAX_ABS_COORDINATE_M = 10.0
U16_MAX = 65535
_THETA_MAX = round(math.pi * 1e4)  # headings are sent in 1e-4 rad, within +-pi


class RoleIntent(IntEnum):
    NONE = 0
    GOALKEEPER = 1
    STRIKER = 2
    SUPPORTER = 3
    DEFENDER = 4


_FALLEN, _POSE_VALID, _BALL_VALID = 1, 2, 4
_KNOWN_FLAGS = _FALLEN | _POSE_VALID | _BALL_VALID

TEAM_MESSAGE = cs.Struct(
    "header" / cs.Bytes(4),
    "version" / U8,
    "team" / U8,
    "player" / U8,
    "flags" / U8,
    "pose_x_mm" / I16,
    "pose_y_mm" / I16,
    "pose_theta_1e4rad" / I16,
    "ball_x_mm" / I16,
    "ball_y_mm" / I16,
    "ball_age_ms" / U16,
    "role" / U8,
    "time_to_ball_ms" / U16,
    "sequence" / U8,
)
_COMPILED = TEAM_MESSAGE.compile()


@dataclass(frozen=True)
class TeamMessage:
    team: int
    player: int  # 1-based
    pose_x_m: float = 0.0
    pose_y_m: float = 0.0
    pose_theta_rad: float = 0.0
    pose_valid: bool = False
    ball_x_m: float = 0.0
    ball_y_m: float = 0.0
    ball_valid: bool = False
    ball_age_s: float = math.inf
    role: int = RoleIntent.NONE
    time_to_ball_s: float = math.inf  # the sender's estimate of how long it needs to reach the ball
    fallen: bool = False
    sequence: int = 0


def _mm(value_m: float) -> int:
    return max(-32767, min(32767, round(value_m * 1000.0)))


def _ms(value_s: float) -> int:
    if math.isnan(value_s) or value_s >= U16_MAX / 1000.0:
        return U16_MAX
    return max(0, round(value_s * 1000.0))


def encode_team_message(message: TeamMessage) -> bytes:
    """24 bytes; non-finite poses raise ValueError (a robot must not broadcast garbage)."""
    for name in ("pose_x_m", "pose_y_m", "pose_theta_rad", "ball_x_m", "ball_y_m"):
        if not math.isfinite(getattr(message, name)):
            raise ValueError(f"{name} must be finite, got {getattr(message, name)}")
    theta = message.pose_theta_rad
    if abs(theta) > math.pi + 5e-5:  # beyond +-pi by more than the resolution: wrap into [-pi, pi]
        theta = wrap_rad(theta)
    flags = (_FALLEN if message.fallen else 0) | (_POSE_VALID if message.pose_valid else 0)
    flags |= _BALL_VALID if message.ball_valid else 0
    values = {
        "header": TEAM_MESSAGE_HEADER,
        "version": TEAM_MESSAGE_VERSION,
        "team": message.team,
        "player": message.player,
        "flags": flags,
        "pose_x_mm": _mm(message.pose_x_m),
        "pose_y_mm": _mm(message.pose_y_m),
        "pose_theta_1e4rad": max(-_THETA_MAX, min(_THETA_MAX, round(theta * 1e4))),
        "ball_x_mm": _mm(message.ball_x_m),
        "ball_y_mm": _mm(message.ball_y_m),
        "ball_age_ms": _ms(message.ball_age_s),
        "role": message.role,
        "time_to_ball_ms": _ms(message.time_to_ball_s),
        "sequence": message.sequence % 256,
    }
    return build_checked(_COMPILED, values, "TeamMessage")


def decode_team_message(data: bytes) -> TeamMessage:
    """PacketError with reason too_short / bad_header / bad_version / bad_length / bad_value."""
    raw = check_frame(data, TEAM_MESSAGE_HEADER, U8, TEAM_MESSAGE_VERSION, TEAM_MESSAGE_SIZE_BYTES)
    c = _COMPILED.parse(raw)
    if c.flags & ~_KNOWN_FLAGS:
        raise PacketError("bad_value", f"unknown flag bits {c.flags:#04x}")
    if c.role not in RoleIntent._value2member_map_:
        raise PacketError("bad_value", f"unknown role {c.role}")
    if not 1 <= c.player <= HL_MAX_PLAYERS:
        raise PacketError("bad_value", f"player number {c.player}")
    if abs(c.pose_theta_1e4rad) > _THETA_MAX:
        raise PacketError("bad_value", f"heading {c.pose_theta_1e4rad * 1e-4:.4f} rad beyond pi")
    coords_mm = (c.pose_x_mm, c.pose_y_mm, c.ball_x_mm, c.ball_y_mm)
    if any(abs(v) > MAX_ABS_COORDINATE_M * 1000 for v in coords_mm):
        raise PacketError("bad_value", f"a coordinate beyond {MAX_ABS_COORDINATE_M} m")
    return TeamMessage(
        team=c.team,
        player=c.player,
        pose_x_m=c.pose_x_mm / 1000.0,
        pose_y_m=c.pose_y_mm / 1000.0,
        pose_theta_rad=c.pose_theta_1e4rad * 1e-4,
        pose_valid=bool(c.flags & _POSE_VALID),
        ball_x_m=c.ball_x_mm / 1000.0,
        ball_y_m=c.ball_y_mm / 1000.0,
        ball_valid=bool(c.flags & _BALL_VALID),
        ball_age_s=math.inf if c.ball_age_ms == U16_MAX else c.ball_age_ms / 1000.0,
        role=c.role,
        time_to_ball_s=math.inf if c.time_to_ball_ms == U16_MAX else c.time_to_ball_ms / 1000.0,
        fallen=bool(c.flags & _FALLEN),
        sequence=c.sequence,
    )


class TeamMessageSender:
    """Stamps team, player and sequence on the robot's messages and sends one per period at most."""

    def __init__(self, team: int, player: int, period_s: float = 0.2) -> None:
        self.team, self.player, self.period_s = team, player, period_s
        self.sequence = 0
        self._last_s: float | None = None

    def message_due(self, time_s: float, message: TeamMessage) -> bytes | None:
        """The bytes to send now (into `ActuatorCommand.send`), or None within the period."""
        if self._last_s is not None and time_s - self._last_s < self.period_s - 1e-9:  # float ticks
            return None
        self._last_s = time_s
        stamped = replace(message, team=self.team, player=self.player, sequence=self.sequence)
        self.sequence = (self.sequence + 1) % 256
        return encode_team_message(stamped)


class TeamMessageReceiver:
    """Keeps teammates' messages: drops (and counts) bad ones, foreign ones and our own echo.

    `teammates` is the set of player numbers expected in this team; a message from any other
    sender is "unknown_sender". The latest message of each teammate is kept with its time.
    """

    def __init__(self, team: int, own_player: int, teammates: Iterable[int]) -> None:
        self.team = team
        self.own_player = own_player
        self.teammates = frozenset(teammates) - {own_player}
        self.accepted = 0
        self.rejections: Counter[str] = Counter()
        self.latest: dict[int, tuple[float, TeamMessage]] = {}
        self.ignored_not_team = 0  # GameController packets on the same channel: not errors

    def feed(self, datagram: bytes, time_s: float) -> TeamMessage | None:
        if isinstance(datagram, (bytes, bytearray)) and bytes(datagram[:4]) in (GAMECONTROLLER_HEADER, RETURN_HEADER,
                                                                                 RELAY_HEADER):
            self.ignored_not_team += 1
            return None
        try:
            message = decode_team_message(datagram)
        except PacketError as exc:
            # a wrong size is reported as such, whatever the sender
            self.rejections[exc.reason] += 1
            return None
        if message.team == self.team and message.player == self.own_player:
            self.rejections["own_message"] += 1  # our own broadcast, looped back
            return None
        if message.team != self.team or message.player not in self.teammates:
            self.rejections["unknown_sender"] += 1
            return None
        self.accepted += 1
        self.latest[message.player] = (time_s, message)
        return message

    def feed_many(self, datagrams: Iterable[bytes], time_s: float) -> list[TeamMessage]:
        return [m for m in (self.feed(d, time_s) for d in datagrams) if m is not None]

    def heard_from(self, time_s: float, max_age_s: float = 2.0) -> dict[int, TeamMessage]:
        """Teammates heard within `max_age_s`: with none, the player plays alone (the paper's FSM)."""
        return {p: m for p, (t, m) in self.latest.items() if time_s - t <= max_age_s}
