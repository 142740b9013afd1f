"""The automatic referee's link to a real GameController over TCP (port 8750, SPEC 7a).

One text command a line, prefixed by a message number that the answer repeats (`17:STATE:READY`
-> `17:OK`). The GameController answers a command only after the next line arrives, and runs one
command per GUI tick (500 ms): so the link ticks every 500 ms of wall time, sends `CLOCK:<ms>`
(the simulated time: the GameController's clock advances only with these) after at most one
queued command. Non-blocking: `tick` returns at once. `GameControllerLost` says the
GameController closed the connection or stopped answering.
"""

from __future__ import annotations

import socket
import time
from collections import deque
from dataclasses import dataclass

AUTO_REFEREE_PORT = 8750


#: an answer line is a few dozen bytes: more without a line end is not the GameController
MAX_ANSWER_BYTES = 65536

class GameControllerUnavailable(RuntimeError):
    """No GameController answers at the address given (at the start)."""


class GameControllerLost(RuntimeError):
    """The GameController went away during the match."""


@dataclass(frozen=True)
class LinkConfig:
    host: str = "127.0.0.1"
    port: int = AUTO_REFEREE_PORT
    tick_s: float = 0.5  # the GameController's GUI tick: one command per tick
    connect_timeout_s: float = 3.0
    #: a line left unanswered this long (while later lines were sent) means the GameController is gone
    answer_timeout_s: float = 5.0


class AutoRefereeLink:
    def __init__(self, config: LinkConfig = LinkConfig()) -> None:
        self.config = config
        self._socket: socket.socket | None = None
        self._buffer = b""
        self._number = 0
        self._queue: deque[str] = deque()
        self._unanswered: dict[int, tuple[str, float]] = {}  # number -> (line, wall time sent)
        self.answers: list[tuple[int, str, str]] = []  # (number, command, answer) but CLOCK's
        self.answered = 0  # every answer, CLOCK's too
        self.sent: list[tuple[float, str]] = []  # (wall time, line) of every command but CLOCK
        self.clock_lines = 0
        self._last_tick_s = -1e9

    # --- connection --------------------------------------------------------------------------
    def connect(self) -> None:
        """Open the connection; GameControllerUnavailable (naming host and port) if refused."""
        try:
            self._socket = socket.create_connection((self.config.host, self.config.port),
                                                    timeout=self.config.connect_timeout_s)
        except OSError as exc:
            raise GameControllerUnavailable(f"no GameController answers at {self.where} "
                                            f"({exc.strerror or exc})") from exc
        self._socket.setblocking(False)

    @property
    def where(self) -> str:
        return f"{self.config.host}:{self.config.port}"

    def close(self) -> None:
        if self._socket is not None:
            self._socket.close()
            self._socket = None

    # --- commands ----------------------------------------------------------------------------
    def queue(self, command: str) -> None:
        self._queue.append(command)

    @property
    def pending(self) -> int:
        return len(self._queue)

    def tick(self, clock_ms: int, now_s: float | None = None) -> bool:
        """Every 500 ms: CLOCK and at most one command. True if a tick was due. Raises GameControllerLost."""
        now = time.monotonic() if now_s is None else now_s
        self.poll()
        self._check_answers(now)
        if now - self._last_tick_s < self.config.tick_s:
            return False
        self._last_tick_s = now
        if self._queue:
            command = self._queue.popleft()
            self._send_line(command, now)
            self.sent.append((now, command))
        self._send_line(f"CLOCK:{clock_ms}", now)
        self.clock_lines += 1
        return True

    def _send_line(self, text: str, now: float) -> None:
        assert self._socket is not None, "connect first"
        self._number += 1
        line = f"{self._number}:{text}\n".encode("ascii")
        try:
            self._socket.sendall(line)
        except OSError as exc:
            raise GameControllerLost(f"cannot send to the GameController: {exc.strerror or exc}") from exc
        self._unanswered[self._number] = (text, now)

    def poll(self) -> None:
        """Read the answers that arrived. Raises GameControllerLost on a closed connection."""
        assert self._socket is not None, "connect first"
        while True:
            try:
                chunk = self._socket.recv(4096)
            except (BlockingIOError, InterruptedError):
                break
            except OSError as exc:
                raise GameControllerLost(f"the GameController's connection broke: {exc.strerror or exc}") from exc
            if not chunk:
                raise GameControllerLost("the GameController closed the connection")
            self._buffer += chunk
            if len(self._buffer) > MAX_ANSWER_BYTES and b"\n" not in self._buffer:
                raise GameControllerLost(f"the GameController sent more than {MAX_ANSWER_BYTES} bytes without a line end")
        *lines, self._buffer = self._buffer.split(b"\n")
        for raw in lines:
            number_text, _, answer = raw.decode("ascii", "replace").strip().partition(":")
            if not number_text.isdigit():
                continue
            number = int(number_text)
            command = self._unanswered.pop(number, ("?", 0.0))[0]
            self.answered += 1
            if not command.startswith("CLOCK:"):
                self.answers.append((number, command, answer))

    def _check_answers(self, now: float) -> None:
        # the newest line is never answered until the next one: only older lines count
        older = [(n, sent) for n, (_, sent) in self._unanswered.items() if n < self._number]
        if older and now - min(sent for _, sent in older) > self.config.answer_timeout_s:
            raise GameControllerLost(f"the GameController has not answered for {self.config.answer_timeout_s:.0f} s")

    @property
    def refused(self) -> list[tuple[int, str, str]]:
        """Answers other than OK: commands the GameController did not take."""
        return [a for a in self.answers if a[2] != "OK"]
