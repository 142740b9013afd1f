"""The GameController's side: building the 688-byte packets from game state values, and sending them.

`PacketBuilder` is pure (the simulated referee hands its bytes to the robots through the
simulator); `GameControllerSender` puts the same bytes on a UDP socket and reads the robots'
return packets, so a real robot could be refereed by this code, and our robots by the real one.
"""

from __future__ import annotations

import socket
from dataclasses import dataclass, replace
from typing import Mapping

from robotstadium.gamecontroller.codec import PacketDecoder, decode_return_data, encode_game_control_data
from robotstadium.gamecontroller.constants import (
    GAMECONTROLLER_DATA_PORT,
    GAMECONTROLLER_RETURN_PORT,
    HL_MAX_PLAYERS,
    GameState,
    GameType,
    Penalty,
    SecondaryState,
    TeamColour,
)
from robotstadium.gamecontroller.packets import GameControlData, ReturnData, RobotInfo, TeamInfo

#: (team index 0 or 1, 1-based player number) -> (penalty, seconds till unpenalised)
Penalties = Mapping[tuple[int, int], tuple[int, int]]


@dataclass(frozen=True)
class MatchSetup:
    """What does not change during a match."""

    team_numbers: tuple[int, int] = (1, 2)
    team_colours: tuple[int, int] = (TeamColour.BLUE, TeamColour.RED)  # cyan against magenta
    players_per_team: int = 3
    goalkeepers: tuple[int, int] = (1, 1)  # player number of each team's goalkeeper
    game_type: int = GameType.ROUNDROBIN

    def __post_init__(self) -> None:
        if self.team_numbers[0] == self.team_numbers[1]:
            raise ValueError("the two teams need different team numbers")
        if not 1 <= self.players_per_team <= HL_MAX_PLAYERS:
            raise ValueError(f"players per team must be 1..{HL_MAX_PLAYERS}")


class PacketBuilder:
    """Makes one packet per call from the referee's values; the packet number counts up mod 256."""

    def __init__(self, setup: MatchSetup = MatchSetup(), packet_number: int = 0) -> None:
        self.setup = setup
        self._packet_number = packet_number % 256

    def game_control_data(
        self,
        state: int = GameState.INITIAL,
        *,
        first_half: bool = True,
        kick_off_team: int | None = None,
        secondary_state: int = SecondaryState.NORMAL,
        secondary_state_info: tuple[int, int, int, int] = (0, 0, 0, 0),
        secs_remaining: int = 600,
        secondary_time: int = 0,
        scores: tuple[int, int] = (0, 0),
        penalties: Penalties | None = None,
        drop_in_team: int = 0,
        drop_in_time: int | None = None,
    ) -> GameControlData:
        """`kick_off_team` is a team number, 128 for a dropped ball, None for the first team;
        `drop_in_time` None is "no drop-in yet", as the real GameController sends it."""
        penalties = penalties or {}
        for team_index, player in penalties:
            if team_index not in (0, 1) or not 1 <= player <= HL_MAX_PLAYERS:
                raise ValueError(f"no such player for a penalty: team index {team_index}, player {player}")
        teams = tuple(self._team(i, scores[i], penalties) for i in (0, 1))
        packet = GameControlData(
            packet_number=self._packet_number,
            players_per_team=self.setup.players_per_team,
            game_type=self.setup.game_type,
            state=state,
            first_half=1 if first_half else 0,
            kick_off_team=self.setup.team_numbers[0] if kick_off_team is None else kick_off_team,
            secondary_state=secondary_state,
            secondary_state_info=secondary_state_info,
            drop_in_team=drop_in_team,
            drop_in_time=drop_in_time,
            secs_remaining=secs_remaining,
            secondary_time=secondary_time,
            teams=teams,  # type: ignore[arg-type]
        )
        self._packet_number = (self._packet_number + 1) % 256
        return packet

    def build(self, state: int = GameState.INITIAL, **values: object) -> bytes:
        """The 688 bytes; same keywords as `game_control_data`."""
        return encode_game_control_data(self.game_control_data(state, **values))  # type: ignore[arg-type]

    def _team(self, index: int, score: int, penalties: Penalties) -> TeamInfo:
        players = []
        for number in range(1, HL_MAX_PLAYERS + 1):
            robot = RobotInfo(goalkeeper=1 if number == self.setup.goalkeepers[index] else 0)
            if number > self.setup.players_per_team:
                # slots beyond the team's size: not on the field, as the GameController marks them
                robot = replace(robot, penalty=Penalty.SUBSTITUTE, goalkeeper=0)
            if (index, number) in penalties:
                penalty, secs = penalties[(index, number)]
                # the field is 8 bits: a longer removal (a service, 60 s, fits) reads as 255 s
                robot = replace(robot, penalty=penalty, secs_till_unpenalised=max(0, min(255, int(secs))))
            players.append(robot)
        return TeamInfo(
            team_number=self.setup.team_numbers[index],
            team_colour=self.setup.team_colours[index],
            score=score,
            players=tuple(players),
        )


class GameControllerSender:
    """Sends packets to `address:port` (loopback by default) and reads return packets."""

    def __init__(
        self,
        address: str = "127.0.0.1",
        port: int = GAMECONTROLLER_DATA_PORT,
        return_bind_address: str = "127.0.0.1",
        return_port: int = GAMECONTROLLER_RETURN_PORT,
    ) -> None:
        self.destination = (address, port)
        self._out = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        if address.endswith(".255") or address == "<broadcast>":
            self._out.setsockopt(socket.SOL_SOCKET, socket.SO_BROADCAST, 1)
        self._returns = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self._returns.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        self._returns.bind((return_bind_address, return_port))
        self._returns.setblocking(False)
        self.return_decoder: PacketDecoder[ReturnData] = PacketDecoder(decode_return_data)
        self.sent = 0

    @property
    def return_port(self) -> int:
        """The port return packets are read on (useful when bound to port 0)."""
        return int(self._returns.getsockname()[1])

    def send(self, packet: bytes) -> None:
        self._out.sendto(packet, self.destination)
        self.sent += 1

    def poll_returns(self) -> list[tuple[ReturnData, tuple[str, int]]]:
        """Every return packet waiting, with its sender; bad ones are counted in `return_decoder`."""
        out = []
        while True:
            try:
                data, address = self._returns.recvfrom(4096)
            except (BlockingIOError, InterruptedError):
                return out
            packet = self.return_decoder.decode(data)
            if packet is not None:
                out.append((packet, address))

    def close(self) -> None:
        self._out.close()
        self._returns.close()

    def __enter__(self) -> "GameControllerSender":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
