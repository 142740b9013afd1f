"""The one loop of the episode and the match: who ends a run, and what follows each tick."""

from __future__ import annotations

import inspect

from robotstadium.experiments import episode, match, stadium_loop
from robotstadium.experiments.stadium_loop import OnePlayer, TickTimes, play


class _Sim:
    def __init__(self) -> None:
        self.time_s = 0.0
        self.commands: list = []

    def step(self, commands):
        self.commands.append(list(commands))
        self.time_s += 0.01
        return [f"frame@{self.time_s:.2f}"]


class _NoFaults:
    def frames(self, frames):
        return frames


class _Task:
    def __init__(self, limit_s: float, end_at_s: float | None = None) -> None:
        self.limit_s, self.end_at_s = limit_s, end_at_s
        self.seen: list = []

    def over(self, sim) -> bool:
        return sim.time_s >= self.limit_s - 1e-9

    def after_step(self, sim, frames) -> bool:
        self.seen.append(frames[0])
        return self.end_at_s is not None and sim.time_s >= self.end_at_s - 1e-9


class _Echo:
    def step(self, frame):
        return ("command for", frame)


def test_the_loop_runs_until_the_task_is_over_and_feeds_each_tick_frames_to_the_players():
    sim, task, ticks = _Sim(), _Task(0.05), []
    times = play(sim, ["frame@0"], OnePlayer(_Echo(), on_error=lambda exc: None), task, _NoFaults(), ticks.append)
    assert times.ticks == 5 and len(ticks) == 5
    assert sim.commands[0] == [("command for", "frame@0")]
    assert sim.commands[1] == [("command for", "frame@0.01")]  # the frame of the step before
    assert task.seen == ["frame@0.01", "frame@0.02", "frame@0.03", "frame@0.04", "frame@0.05"]


def test_a_task_that_ends_the_run_gets_no_progress_tick_after_it():
    sim, task, ticks = _Sim(), _Task(1.0, end_at_s=0.03), []
    times = TickTimes()
    play(sim, ["f"], OnePlayer(_Echo(), on_error=lambda exc: None), task, _NoFaults(), ticks.append, times)
    assert times.ticks == 3 and len(ticks) == 2 and len(sim.commands) == 3


def test_a_failing_player_stops_the_run_before_the_stadium_steps_again():
    class Fails:
        def __init__(self) -> None:
            self.calls = 0

        def step(self, frame):
            self.calls += 1
            if self.calls == 3:
                raise RuntimeError("boom")
            return "ok"

    errors: list = []
    sim, task = _Sim(), _Task(1.0)
    play(sim, ["f"], OnePlayer(Fails(), on_error=errors.append), task, _NoFaults())
    assert len(sim.commands) == 2 and len(task.seen) == 2
    assert [str(e) for e in errors] == ["boom"]


def test_the_episode_and_the_match_both_run_through_the_one_loop():
    for module in (episode, match):
        source = inspect.getsource(module)
        assert "play(sim, frames," in source and "sim.step(" not in source, module.__name__
    assert inspect.getsource(stadium_loop).count("sim.step(") == 1
