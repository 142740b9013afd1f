"""A match refereed by a real GameController (`robotstadium match --gamecontroller external`).

The GameController's UDP packets (port 3838) reach every robot through the simulator, as the
built-in referee's do, and the robots' return packets go to its port 3939. The built-in referee
still watches the match (goals, balls out, falls, pushing) and still places the ball and lifts
robots itself, but it no longer broadcasts: each of its decisions becomes an automatic-referee
command on the GameController's TCP port 8750. The simulation is paced to real time at most:
the GameController ticks, sends and times out in wall time.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

from robotstadium.gamecontroller.auto_referee import (
    AUTO_REFEREE_PORT, AutoRefereeLink, GameControllerLost, GameControllerUnavailable, LinkConfig,
)
from robotstadium.gamecontroller.client import ClientConfig, GameControllerClient
from robotstadium.gamecontroller.codec import PacketDecoder, decode_game_control_data
from robotstadium.gamecontroller.constants import GAMECONTROLLER_DATA_PORT, GAMECONTROLLER_RETURN_PORT

__all__ = ["ExternalGameController", "ExternalGcConfig", "GameControllerLost", "GameControllerUnavailable"]


@dataclass(frozen=True)
class ExternalGcConfig:
    host: str = "127.0.0.1"
    data_port: int = GAMECONTROLLER_DATA_PORT  # its packets arrive here (we listen)
    return_port: int = GAMECONTROLLER_RETURN_PORT  # the robots' answers go to this port of host
    referee_port: int = AUTO_REFEREE_PORT
    bind_address: str = "0.0.0.0"  # a broadcast is heard only when bound to every address
    #: the start: a TCP answer and a first packet within this (the whole check stays under 10 s)
    handshake_s: float = 5.0
    connect_timeout_s: float = 2.0
    #: no packet for this long (wall time) mid-match: the GameController is gone
    silence_lost_s: float = 5.0


class ExternalGameController:
    def __init__(self, config: ExternalGcConfig = ExternalGcConfig()) -> None:
        self.config = config
        self.link = AutoRefereeLink(LinkConfig(host=config.host, port=config.referee_port,
                                               connect_timeout_s=config.connect_timeout_s))
        self._client: GameControllerClient | None = None
        self._decoder = PacketDecoder(decode_game_control_data)
        self.team_numbers: tuple[int, int] | None = None
        self.packets_delivered = 0
        self.returns_forwarded = 0
        self._last_packet_s = time.monotonic()
        self._commands_taken = 0

    def start(self) -> tuple[int, int]:
        """Connect, see an answer and a packet; the two team numbers the GameController runs.
        GameControllerUnavailable (naming the host) when it does not answer in time."""
        cfg = self.config
        self.link.connect()
        try:
            self._client = GameControllerClient(ClientConfig(None, cfg.bind_address, cfg.data_port, cfg.return_port))
        except OSError as exc:
            self.link.close()
            raise GameControllerUnavailable(f"cannot listen for the GameController's packets on "
                                            f"{cfg.bind_address}:{cfg.data_port} ({exc.strerror or exc})") from exc
        deadline = time.monotonic() + cfg.handshake_s
        try:
            while self.link.answered == 0 or self.team_numbers is None:
                if time.monotonic() > deadline:
                    missing = "no answer on TCP" if self.link.answered == 0 else "no packet on UDP"
                    port = cfg.referee_port if self.link.answered == 0 else cfg.data_port
                    raise GameControllerUnavailable(f"the GameController at {cfg.host} gave {missing} port {port} "
                                                    f"within {cfg.handshake_s:.0f} s")
                self.link.tick(0)
                for data in self._packets():
                    packet = self._decoder.decode(data)
                    self.team_numbers = (packet.teams[0].team_number, packet.teams[1].team_number)
                time.sleep(0.02)
        except GameControllerLost as exc:
            self.close()
            raise GameControllerUnavailable(f"the GameController at {cfg.host} closed the connection") from exc
        except GameControllerUnavailable:
            self.close()
            raise
        return self.team_numbers

    def _packets(self) -> list[bytes]:
        assert self._client is not None
        good = []
        for data, _address in self._client.poll_datagrams():
            if self._decoder.decode(data) is not None:
                good.append(data)
        return good

    def pump(self, sim, referee) -> None:
        """Once a control tick: the GameController's packets to every robot, the referee's new
        decisions to the GameController, CLOCK. Raises GameControllerLost."""
        now = time.monotonic()
        packets = self._packets()
        if packets:
            self._last_packet_s = now
        elif now - self._last_packet_s > self.config.silence_lost_s:
            raise GameControllerLost(f"no packet from the GameController at {self.config.host} "
                                     f"for {self.config.silence_lost_s:.0f} s")
        for data in packets:
            for r in range(sim.robot_count):
                sim.deliver(r, data)
            self.packets_delivered += 1
        for command in referee.gc_commands[self._commands_taken:]:
            self.link.queue(command)
        self._commands_taken = len(referee.gc_commands)
        self.link.tick(int(round(sim.time_s * 1000)), now)

    def forward_return(self, data: bytes) -> None:
        """A robot's return packet, to port 3939 of the GameController's host."""
        assert self._client is not None
        self._client.send_to(data, (self.config.host, self.config.return_port))
        self.returns_forwarded += 1

    def summary(self) -> dict:
        return {
            "mode": "external", "host": self.config.host, "team_numbers": list(self.team_numbers or ()),
            "packets_delivered": self.packets_delivered, "returns_forwarded": self.returns_forwarded,
            "commands_sent": len(self.link.sent), "commands_pending": self.link.pending,
            "clock_lines": self.link.clock_lines,
            "refused": [f"{n}:{c} -> {a}" for n, c, a in self.link.refused],
        }

    def close(self) -> None:
        self.link.close()
        if self._client is not None:
            self._client.close()
            self._client = None
