"""The player's UDP client: hears the GameController on 3838 and answers on 3939 of the sender.

Non-blocking: `poll()` returns at once with whatever arrived. It works unchanged with the real
RoboCup GameController (same bytes); to hear its broadcasts on a real network bind to 0.0.0.0,
the default is loopback. In the simulator the player is fed the same bytes through
`SensorFrame.received` and uses `GameStateTracker` directly, without this socket.
"""

from __future__ import annotations

import socket
from dataclasses import dataclass

from robotstadium.gamecontroller.codec import PacketDecoder, decode_game_control_data, encode_return_data
from robotstadium.gamecontroller.constants import (
    GAMECONTROLLER_DATA_PORT,
    GAMECONTROLLER_RETURN_PORT,
    ReturnMessage,
)
from robotstadium.gamecontroller.packets import GameControlData, ReturnData

MAX_DATAGRAM_BYTES = 65535


@dataclass(frozen=True)
class ClientConfig:
    team_number: int | None = None  # None: accept packets for any team (a listening tool)
    bind_address: str = "127.0.0.1"
    port: int = GAMECONTROLLER_DATA_PORT  # 0 picks a free port (tests)
    return_port: int = GAMECONTROLLER_RETURN_PORT


class GameControllerClient:
    """Counts: `received` datagrams, `foreign` (valid, other teams), `decoder.rejections`."""

    def __init__(self, config: ClientConfig = ClientConfig()) -> None:
        self.config = config
        self._socket = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        # several robots on one machine may each bind 3838 to hear the broadcast
        self._socket.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        try:
            self._socket.bind((config.bind_address, config.port))
        except OSError:
            self._socket.close()
            raise
        self._socket.setblocking(False)
        self.port = int(self._socket.getsockname()[1])  # the real one when bound to port 0
        self.decoder: PacketDecoder[GameControlData] = PacketDecoder(decode_game_control_data)
        self.received = 0
        self.foreign = 0
        self.returns_sent = 0
        self.last_sender: tuple[str, int] | None = None

    def poll_datagrams(self) -> list[tuple[bytes, tuple[str, int]]]:
        """Every datagram waiting, undecoded, with its sender address."""
        out = []
        while True:
            try:
                data, address = self._socket.recvfrom(MAX_DATAGRAM_BYTES)
            except (BlockingIOError, InterruptedError):
                return out
            self.received += 1
            out.append((data, address))

    def poll(self) -> list[GameControlData]:
        """The valid packets for our team that arrived since the last call, oldest first."""
        packets = []
        for data, address in self.poll_datagrams():
            packet = self.decoder.decode(data)
            if packet is None:
                continue
            if self.config.team_number is not None and packet.team(self.config.team_number) is None:
                self.foreign += 1
                continue
            # the return packet goes to whoever sends us valid packets: the GameController
            self.last_sender = address
            packets.append(packet)
        return packets

    def send_return(self, team: int, player: int, message: int = ReturnMessage.ALIVE) -> bool:
        """An RGrt packet to port 3939 of the last GameController heard; False if none heard yet."""
        if self.last_sender is None:
            return False
        data = encode_return_data(ReturnData(team=team, player=player, message=message))
        self._socket.sendto(data, (self.last_sender[0], self.config.return_port))
        self.returns_sent += 1
        return True

    def send_to(self, data: bytes, address: tuple[str, int]) -> None:
        """Any datagram to any address from this socket (a relay of other robots' return packets)."""
        self._socket.sendto(data, address)
        self.returns_sent += 1

    def close(self) -> None:
        self._socket.close()

    def __enter__(self) -> "GameControllerClient":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
