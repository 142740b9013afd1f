"""The robots' software, spread over processes: each Nao has a computer of its own.

In a match the six players' code costs more than the physics and the cameras together. A real
team runs each robot's program on its robot; here the players are split between this process
and worker processes, which step their share while this one steps its own. The split changes
no result: a player is a deterministic function of the frames it receives, wherever it runs
(tests/experiments/test_brains.py checks that a match gives the same commands either way).

A worker gets only what a robot gets (its sensor frames) and returns only actuator commands;
the simulation, the referee and the truth stay here.
"""

from __future__ import annotations

import multiprocessing as mp
import traceback
from typing import Callable, Sequence

from robotstadium.representations import ActuatorCommand, SensorFrame

#: builds a player from its (picklable) description; must be a module-level function
PlayerFactory = Callable[[object], object]


def _worker(conn, factory: PlayerFactory, descriptions: list, probe=None) -> None:
    try:
        players = [factory(d) for d in descriptions]
        conn.send(("ready", None))
        while True:
            message = conn.recv()
            if message is None:
                return
            if message == "errors":
                conn.send(("ok", [player_error(p) for p in players]))
                continue
            commands = [p.step(f) for p, f in zip(players, message)]
            conn.send(("ok", (commands, None if probe is None else [probe(p) for p in players])))
    except (EOFError, KeyboardInterrupt):
        return
    except Exception:  # the main process re-raises it with the worker's traceback
        conn.send(("error", traceback.format_exc()))


def player_error(player) -> dict | None:
    """What a guarded player (player_registry.CrashGuard) recorded when it raised, else None."""
    error = getattr(player, "error", None)
    return None if error is None else {"error": error, "time_s": getattr(player, "error_time_s", None)}


class BrainPool:
    """Steps a list of players; `worker_processes` of them share the work with this process."""

    def __init__(self, factory: PlayerFactory, descriptions: Sequence, worker_processes: int = 0,
                 probe: Callable[[object], object] | None = None) -> None:
        """`probe(player)`, when given, reads each player after its step (for replays, never fed
        back); its results are in `minds`, in player order. Each worker gets its own copy."""
        n = len(descriptions)
        self._probe = probe
        self.minds: list = [None] * n
        worker_processes = max(0, min(worker_processes, n - 1))
        # this process keeps the first share: it also runs the physics, so it takes the smaller one
        shares = [n // (worker_processes + 1)] * (worker_processes + 1)
        for k in range(n - sum(shares)):
            shares[-1 - k] += 1
        self._local_count = shares[0]
        self.worker_processes = worker_processes
        self.local = [factory(d) for d in descriptions[: shares[0]]]
        self._workers: list[tuple[mp.Process, object, int]] = []
        ctx = mp.get_context("spawn")  # no fork of a process that holds GL contexts
        start = shares[0]
        for share in shares[1:]:
            parent, child = ctx.Pipe()
            proc = ctx.Process(target=_worker, args=(child, factory, list(descriptions[start: start + share]), probe),
                               daemon=True)
            proc.start()
            child.close()
            self._workers.append((proc, parent, share))
            start += share
        for proc, conn, _ in self._workers:
            self._receive(conn)

    @staticmethod
    def _receive(conn):
        try:
            kind, payload = conn.recv()
        except EOFError:
            raise RuntimeError("a robot's worker process died") from None
        if kind == "error":
            raise RuntimeError(f"a robot's software failed in its worker process:\n{payload}")
        return payload

    def step(self, frames: Sequence[SensorFrame]) -> list[ActuatorCommand]:
        start = self._local_count
        for _, conn, share in self._workers:
            conn.send(list(frames[start: start + share]))
            start += share
        commands = [p.step(f) for p, f in zip(self.local, frames[: self._local_count])]
        minds = None if self._probe is None else [self._probe(p) for p in self.local]
        for _, conn, _ in self._workers:
            theirs, their_minds = self._receive(conn)
            commands.extend(theirs)
            if minds is not None:
                minds.extend(their_minds)
        if minds is not None:
            self.minds = minds
        return commands

    def errors(self) -> list[dict | None]:
        """Per robot, in order: the exception its player raised and when, or None."""
        out = [player_error(p) for p in self.local]
        for _, conn, _ in self._workers:
            conn.send("errors")
            out.extend(self._receive(conn))
        return out

    def close(self) -> None:
        for proc, conn, _ in self._workers:
            try:
                conn.send(None)
            except (BrokenPipeError, OSError):
                pass
        for proc, conn, _ in self._workers:
            proc.join(timeout=5)
            if proc.is_alive():
                proc.terminate()
            conn.close()
        self._workers = []

    def __enter__(self) -> "BrainPool":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
