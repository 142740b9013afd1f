"""The one loop of every refereed run in the stadium: the paper's experiment and the match.

Each control tick the players' software gets the robots' sensor frames and returns their
commands (`Players.step`), the stadium steps with the faults between it and the robots, and the
task acts on what happened: the episode's rules (episode.py) or the match's referee with its
network (match_task.py). The task also measures and records; the loop knows nothing of goals,
game states or files, so the episode and the match differ only in their task and players.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Callable, Protocol, Sequence

from robotstadium.representations import ActuatorCommand, SensorFrame


class Players(Protocol):
    """The robots' software, one command per sensor frame (a BrainPool, or `OnePlayer`)."""

    def step(self, frames: Sequence[SensorFrame]) -> list[ActuatorCommand]: ...


class Task(Protocol):
    """What the referee does around the players: when the run is over and what follows each tick."""

    def over(self, sim) -> bool:
        """Checked before each tick: the time limit or the final whistle."""

    def after_step(self, sim, frames: Sequence[SensorFrame]) -> bool:
        """After the stadium's step: the rules, measurements and records; True ends the run now."""


class PlayerStopped(Exception):
    """Raised by `Players.step` when a player's failure ends the run (the episode's rule: its one
    robot has no software left); the stadium is not stepped again."""


class OnePlayer:
    """The episode's single robot as `Players`: a player that raises stops the run, and
    `on_error(exc)` says why before the loop ends."""

    def __init__(self, player, on_error: Callable[[Exception], None]) -> None:
        self.player = player
        self.on_error = on_error

    def step(self, frames: Sequence[SensorFrame]) -> list[ActuatorCommand]:
        try:
            return [self.player.step(frames[0])]
        except Exception as exc:  # the player's failure ends its run, never the evaluation
            self.on_error(exc)
            raise PlayerStopped from exc


@dataclass
class TickTimes:
    """Wall time by part of the tick: the robots' software, the stadium (physics and cameras),
    the task (referee, logs and video)."""

    players_s: float = 0.0
    stadium_s: float = 0.0
    task_s: float = 0.0
    ticks: int = field(default=0)


def play(sim, frames: Sequence[SensorFrame], players: Players, task: Task, faults,
         on_tick: Callable[[float], None] | None = None, times: TickTimes | None = None) -> TickTimes:
    """Run ticks until `task.over(sim)`, `task.after_step` ends the run or a player stops it.

    `frames` are the robots' frames after the reset; `faults` (FaultInjector) stands between the
    stadium and the robots; `on_tick(sim_time_s)` follows every tick the task did not end (a
    progress bar). `times`, when given, is filled as the loop goes (an interrupted run keeps it)."""
    times = times if times is not None else TickTimes()
    while not task.over(sim):
        t0 = time.perf_counter()
        try:
            commands = players.step(frames)
        except PlayerStopped:
            break
        t1 = time.perf_counter()
        frames = faults.frames(sim.step(commands))
        t2 = time.perf_counter()
        ended = task.after_step(sim, frames)
        times.players_s += t1 - t0
        times.stadium_s += t2 - t1
        times.task_s += time.perf_counter() - t2
        times.ticks += 1
        if ended:
            break
        if on_tick is not None:
            on_tick(sim.time_s)
    return times


__all__ = ["OnePlayer", "PlayerStopped", "Players", "Task", "TickTimes", "play"]
