"""A small GameController for the tests, on 127.0.0.1 only: packets out on UDP, return packets in,
automatic-referee commands in on TCP with the real one's manners (SPEC 7a): a command is answered
only after the next line arrives, and state changes follow the commands."""

from __future__ import annotations

import socket
import threading
import time
from dataclasses import replace

from robotstadium.gamecontroller.codec import decode_return_data
from robotstadium.gamecontroller.constants import GameState, Penalty, ReturnMessage, SecondaryState
from robotstadium.gamecontroller.sender import MatchSetup, PacketBuilder

WORDS = {"THROWIN": SecondaryState.THROW_IN, "GOALKICK": SecondaryState.GOAL_KICK,
         "CORNERKICK": SecondaryState.CORNER_KICK}
STEPS = {"READY": 1, "PREPARE": 2}


def free_port(kind=socket.SOCK_DGRAM) -> int:
    with socket.socket(socket.AF_INET, kind) as probe:
        probe.bind(("127.0.0.1", 0))
        return int(probe.getsockname()[1])


class FakeGameController:
    def __init__(self, team_numbers=(7, 9), goalkeepers=(2, 2), players_per_team=2, answer=True):
        self.setup = MatchSetup(team_numbers=team_numbers, players_per_team=players_per_team, goalkeepers=goalkeepers)
        self.builder = PacketBuilder(self.setup)
        self.data_port, self.return_port = free_port(), free_port()
        self.referee_port = free_port(socket.SOCK_STREAM)
        self.answer = answer
        self.state, self.first_half, self.scores = GameState.INITIAL, True, [0, 0]
        self.secondary = (SecondaryState.NORMAL, 0, 0)
        self.penalties: dict[tuple[int, int], tuple[int, int]] = {}
        self.lines: list[tuple[float, str]] = []  # (wall time, line) as received
        self.returns: list[tuple[int, int, int]] = []  # (team, player, message)
        self.clock_ms = 0
        self._stop = threading.Event()
        self._lock = threading.Lock()
        self._server = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
        self._server.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        self._server.bind(("127.0.0.1", self.referee_port))
        self._server.listen(1)
        self._returns = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self._returns.bind(("127.0.0.1", self.return_port))
        self._returns.settimeout(0.05)
        self._threads = [threading.Thread(target=f, daemon=True) for f in (self._broadcast, self._serve, self._listen)]

    def __enter__(self):
        for thread in self._threads:
            thread.start()
        return self

    def __exit__(self, *exc):
        self.stop()

    def stop(self) -> None:
        """Gone at once: no more packets, the TCP connection closed."""
        self._stop.set()
        for thread in self._threads:
            thread.join(timeout=3)
        self._server.close()
        self._returns.close()

    @property
    def commands(self) -> list[str]:
        texts = [line.split(":", 1)[1] for _, line in self.lines]
        return [text for text in texts if not text.startswith("CLOCK:")]

    def _packet(self) -> bytes:
        with self._lock:
            kind, team, mode = self.secondary
            info = (self.setup.team_numbers[team], mode, 0, 0) if kind else (0, 0, 0, 0)
            return self.builder.build(self.state, first_half=self.first_half, secondary_state=kind,
                                      secondary_state_info=info, scores=tuple(self.scores), penalties=dict(self.penalties))

    def _broadcast(self) -> None:
        with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as out:
            while not self._stop.wait(0.5):
                out.sendto(self._packet(), ("127.0.0.1", self.data_port))

    def _listen(self) -> None:
        while not self._stop.is_set():
            try:
                data, _ = self._returns.recvfrom(64)
            except (socket.timeout, OSError):
                continue
            r = decode_return_data(data)
            with self._lock:
                self.returns.append((r.team, r.player, r.message))
                if r.message == ReturnMessage.GOALKEEPER:
                    index = self.setup.team_numbers.index(r.team)
                    keepers = list(self.setup.goalkeepers)
                    keepers[index] = r.player
                    self.setup = replace(self.setup, goalkeepers=tuple(keepers))
                    self.builder.setup = self.setup

    def _serve(self) -> None:
        self._server.settimeout(0.1)
        conn = None
        while conn is None and not self._stop.is_set():
            try:
                conn, _ = self._server.accept()
            except socket.timeout:
                continue
        if conn is None:
            return
        conn.settimeout(0.1)
        buffer, previous = b"", None
        with conn:
            while not self._stop.is_set():
                try:
                    chunk = conn.recv(4096)
                except socket.timeout:
                    continue
                if not chunk:
                    return
                buffer += chunk
                *lines, buffer = buffer.split(b"\n")
                for raw in lines:
                    line = raw.decode("ascii")
                    self.lines.append((time.monotonic(), line))
                    if previous is not None and self.answer:  # the answer waits for the next line
                        conn.sendall(f"{previous.split(':', 1)[0]}:OK\n".encode())
                    previous = line
                    self._apply(line.split(":", 1)[1])

    def _apply(self, command: str) -> None:
        parts = command.split(":")
        with self._lock:
            if parts[0] == "CLOCK":
                self.clock_ms = int(parts[1])
            elif parts[0] == "STATE":
                to = {"READY": GameState.READY, "SET": GameState.SET, "PLAY": GameState.PLAYING,
                      "FINISH": GameState.FINISHED, "SECOND-HALF": GameState.INITIAL}[parts[1]]
                if parts[1] == "SECOND-HALF":
                    self.first_half = False
                if to == GameState.PLAYING:
                    self.penalties.clear()
                self.state = to
            elif parts[0] == "SCORE":
                self.scores[self.setup.team_numbers.index(int(parts[1]))] += 1
            elif parts[0] == "PENALTY":
                index = self.setup.team_numbers.index(int(parts[1]))
                self.penalties[(index, int(parts[2]))] = (Penalty.PICKUP_OR_INCAPABLE, 30)
            elif parts[0] in WORDS:
                index = self.setup.team_numbers.index(int(parts[1]))
                if len(parts) == 2:
                    self.secondary = (WORDS[parts[0]], index, 0)
                elif parts[2] in STEPS:
                    self.secondary = (WORDS[parts[0]], index, STEPS[parts[2]])
                else:
                    self.secondary = (SecondaryState.NORMAL, 0, 0)
