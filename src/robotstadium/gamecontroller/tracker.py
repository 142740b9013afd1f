"""The player's knowledge of the game, built only from the GameController packets it receives.

Sans-IO: `GameStateTracker.feed(datagram, time_s)` takes the bytes as they came (from
`SensorFrame.received` in the simulator, or from `GameControllerClient` on a real network).
A packet changes the tracked state only if it is valid, about the player's own team, not older
than the last one, and has known values in every field the tracker reads; everything else is
dropped and counted by reason. Lost packets are harmless: the state is that of the last good
packet, which the GameController repeats twice a second.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, replace

from robotstadium.gamecontroller.codec import PacketDecoder, decode_game_control_data, encode_return_data
from robotstadium.gamecontroller.constants import (
    HL_MAX_PLAYERS,
    RETURN_HEADER,
    GameState,
    ReturnMessage,
    Penalty,
    SecondaryState,
    name_of,
)
from robotstadium.gamecontroller.packets import GameControlData, ReturnData
from robotstadium.gamecontroller.relay import RELAY_HEADER
from robotstadium.gamecontroller.team_message import TEAM_MESSAGE_HEADER

#: a teammate's relayed packet is unwrapped by the player and fed as a packet (relay.py)
OTHER_PROTOCOL_HEADERS = frozenset({RETURN_HEADER, TEAM_MESSAGE_HEADER, RELAY_HEADER})


@dataclass(frozen=True)
class TrackerConfig:
    team_number: int
    player_number: int  # 1-based, as on the jersey
    #: without a valid packet for this long the GameController counts as lost (4 missed cycles)
    connection_timeout_s: float = 2.0
    #: a packet number behind the last one is a late or replayed packet, unless the last one is
    #: this old (then the GameController was restarted and counts from 0 again)
    stale_horizon_s: float = 5.0
    #: the robot answers ALIVE at most this often, once it has heard the GameController
    return_period_s: float = 1.0

    def __post_init__(self) -> None:
        if not 0 <= self.team_number <= 255:
            raise ValueError(f"team number must be 0..255, got {self.team_number}")
        if not 1 <= self.player_number <= HL_MAX_PLAYERS:
            raise ValueError(f"player number must be 1..{HL_MAX_PLAYERS}, got {self.player_number}")


@dataclass(frozen=True)
class TrackedGameState:
    """The game as the player believes it is. Before the first packet: INITIAL, `heard` False."""

    heard: bool = False  # at least one valid packet was received
    team_number: int = 0  # our own
    connected: bool = False  # a valid packet arrived within the connection timeout
    state: int = GameState.INITIAL
    state_since_s: float = 0.0  # time of the first packet showing the current state
    secondary_state: int = SecondaryState.NORMAL
    secondary_state_team: int = 0  # the team a free kick / throw-in is for (secondaryStateInfo[0])
    set_piece_mode: int | None = None  # a SetPieceMode during a set piece (secondaryStateInfo[1])
    first_half: bool = True
    kick_off_team: int = 0
    own_kick_off: bool | None = None  # None for a dropped ball (either team may play it)
    own_score: int = 0
    opponent_score: int = 0
    own_team_colour: int = 0
    penalty: int = Penalty.NONE  # the player's own
    goalkeeper: bool = False  # the GameController lists this player as its team's goalkeeper
    penalty_since_s: float = 0.0  # time of the first packet showing the current penalty
    unpenalised_at_s: float | None = None  # when the last penalty ended (None: never penalised)
    secs_till_unpenalised: int = 0
    secs_remaining: int = 0  # as of the last packet
    secondary_time: int = 0
    last_packet_time_s: float | None = None
    packet_number: int = 0

    @property
    def state_name(self) -> str:
        return name_of(GameState, self.state)

    @property
    def secondary_state_name(self) -> str:
        return name_of(SecondaryState, self.secondary_state)

    @property
    def penalised(self) -> bool:
        return self.penalty != Penalty.NONE

    @property
    def dropped_ball(self) -> bool:
        return self.heard and self.own_kick_off is None


class GameStateTracker:
    """Follows the game from packets. Counts: `accepted`, `rejections` (by reason)."""

    def __init__(self, config: TrackerConfig) -> None:
        self.config = config
        self._decoder: PacketDecoder[GameControlData] = PacketDecoder(decode_game_control_data)
        self._own_rejections: Counter[str] = Counter()
        self._state = TrackedGameState()
        self.last_packet: GameControlData | None = None
        self.ignored_not_gc = 0  # datagrams of other protocols (team messages), not errors
        self._last_return_s: float | None = None

    # --- input -------------------------------------------------------------------------------
    def feed(self, datagram: bytes, time_s: float) -> bool:
        """One datagram; True if it was a good packet for this team and was applied."""
        if isinstance(datagram, (bytes, bytearray)) and bytes(datagram[:4]) in OTHER_PROTOCOL_HEADERS:
            # team messages and robots' answers share the channel: not errors, just not for us
            self.ignored_not_gc += 1
            return False
        packet = self._decoder.decode(datagram)
        if packet is None:
            return False
        reason = self._why_not_applicable(packet, time_s)
        if reason is not None:
            self._own_rejections[reason] += 1
            return False
        self._apply(packet, time_s)
        return True

    def feed_many(self, datagrams: tuple[bytes, ...] | list[bytes], time_s: float) -> int:
        return sum(self.feed(datagram, time_s) for datagram in datagrams)

    def _why_not_applicable(self, packet: GameControlData, time_s: float) -> str | None:
        own_index = next((i for i, t in enumerate(packet.teams) if t.team_number == self.config.team_number), None)
        if own_index is None:
            return "foreign"
        # the enumerations it acts on; kickOffTeam is a team number, and one not in the packet
        # (some GameControllers send 0 before the coin toss) is only "not ours"
        read = {"state", "secondary_state", "first_half"}
        read.add(f"teams[{own_index}].players[{self.config.player_number - 1}].penalty")
        if read.intersection(packet.unknown_fields):
            return "unknown_value"
        last = self._state.last_packet_time_s
        if last is not None and time_s - last < self.config.stale_horizon_s:
            behind = (self._state.packet_number - packet.packet_number) % 256
            if 0 < behind < 128:  # 8-bit sequence number: "behind" modulo 256
                return "stale"
        return None

    def _apply(self, packet: GameControlData, time_s: float) -> None:
        own = packet.team(self.config.team_number)
        opponent = packet.opponent(self.config.team_number)
        assert own is not None and opponent is not None
        robot = own.player(self.config.player_number)
        old = self._state
        new_state_since = old.state_since_s if old.heard and old.state == packet.state else time_s
        new_penalty_since = old.penalty_since_s if old.heard and old.penalty == robot.penalty else time_s
        unpenalised_at = old.unpenalised_at_s
        if old.penalised and robot.penalty == Penalty.NONE:
            unpenalised_at = time_s
        self._state = TrackedGameState(
            heard=True,
            team_number=self.config.team_number,
            connected=True,
            state=packet.state,
            state_since_s=new_state_since,
            secondary_state=packet.secondary_state,
            secondary_state_team=packet.secondary_state_info[0],
            set_piece_mode=packet.set_piece_mode,
            first_half=packet.first_half == 1,
            kick_off_team=packet.kick_off_team,
            own_kick_off=None if packet.dropped_ball else packet.kick_off_team == self.config.team_number,
            own_score=own.score,
            opponent_score=opponent.score,
            own_team_colour=own.team_colour,
            penalty=robot.penalty,
            goalkeeper=robot.goalkeeper == 1,
            penalty_since_s=new_penalty_since,
            unpenalised_at_s=unpenalised_at,
            secs_till_unpenalised=robot.secs_till_unpenalised,
            secs_remaining=packet.secs_remaining,
            secondary_time=packet.secondary_time,
            last_packet_time_s=time_s,
            packet_number=packet.packet_number,
        )
        self.last_packet = packet

    # --- output ------------------------------------------------------------------------------
    def return_packet_due(self, time_s: float, message: int = ReturnMessage.ALIVE) -> bytes | None:
        """The RGrt packet to send now (into `ActuatorCommand.send`), or None: one per period.

        `message` is ALIVE, or what the robot has to tell: GOALKEEPER while it keeps goal but is
        not flagged as the goalkeeper, READY_TO_EXECUTE while its team's set piece can be taken
        (repeated every period until the GameController acts: UDP may lose one)."""
        if not self._state.heard:
            return None
        if self._last_return_s is not None and time_s - self._last_return_s < self.config.return_period_s - 1e-9:
            return None
        self._last_return_s = time_s
        return encode_return_data(ReturnData(self.config.team_number, self.config.player_number, message))

    def state(self, time_s: float) -> TrackedGameState:
        """The tracked state, with `connected` evaluated at `time_s`."""
        s = self._state
        connected = s.last_packet_time_s is not None and time_s - s.last_packet_time_s <= self.config.connection_timeout_s
        if connected == s.connected:
            return s
        return replace(s, connected=connected)

    @property
    def accepted(self) -> int:
        return self._decoder.accepted - sum(self._own_rejections.values())

    @property
    def rejections(self) -> dict[str, int]:
        """Dropped packets by reason: decoding reasons plus foreign, unknown_value, stale."""
        return dict(self._decoder.rejections + self._own_rejections)
