"""The match's side of the stadium loop (stadium_loop.py): the referee, the network and the logs.

After each step the referee judges the truth, what the robots sent is routed (team messages to
teammates, return packets to the referee), an external GameController is pumped, falls are
counted and events.jsonl, the game-state trace and the video are fed. The players never see any
of it but through the packets `Simulation.deliver` hands them.
"""

from __future__ import annotations

import json
import time
from pathlib import Path
from typing import Callable

from robotstadium.experiments.external_gc import GameControllerLost
from robotstadium.experiments.match_metrics import FallCounter, GameStateTrace, LocalizationErrors
from robotstadium.experiments.referee import Referee
from robotstadium.gamecontroller.constants import RETURN_HEADER, GameState
from robotstadium.gamecontroller.relay import RELAY_HEADER
from robotstadium.gamecontroller.team_message import TEAM_MESSAGE_HEADER
from robotstadium.outputs import write_json


def route_datagrams(sim, referee: Referee, players_per_team: int, counters: dict,
                    forward_return: Callable[[bytes], None] | None = None,
                    localization: LocalizationErrors | None = None) -> None:
    for robot, data in sim.take_sent():
        head = data[:4]
        if head == RELAY_HEADER:  # a GameController packet a robot forwards to its teammates
            team = robot // players_per_team
            for mate in range(team * players_per_team, (team + 1) * players_per_team):
                if mate != robot:
                    sim.deliver(mate, data)
            counters["relayed_packets"] += 1
        elif head == TEAM_MESSAGE_HEADER:
            if localization is not None:
                localization.message(sim, referee, robot, data)
            team = robot // players_per_team
            for mate in range(team * players_per_team, (team + 1) * players_per_team):
                if mate != robot:
                    sim.deliver(mate, data)
            counters["team_messages"] += 1
            counters["team_bytes"] += len(data)
        elif head == RETURN_HEADER:
            referee.receive_return(robot, data)
            if forward_return is not None:
                forward_return(data)
            counters["returns"] += 1
        else:
            counters["dropped"] += 1


def write_score(out: Path, referee: Referee, sim) -> None:
    write_json(out / "score.json", {"score": referee.score, "goals": referee.goals, "sim_time_s": round(sim.time_s, 2)})


class MatchTask:
    """`over(sim)` at the final whistle; `after_step` runs the referee, the network and the logs.

    `brains` is read for what the players' probe saw (`minds`), `events_file` (or None) gets every
    referee event as it comes; `interrupted` says why a lost GameController ended the match."""

    def __init__(self, referee: Referee, players_per_team: int, brains, watch, gc=None, events_file=None,
                 out: Path | None = None, states: GameStateTrace | None = None, wall0: float = 0.0) -> None:
        self.referee = referee
        self.players_per_team = players_per_team
        self.brains = brains
        self.watch = watch
        self.gc = gc
        self.events_file = events_file
        self.out = out
        self.states = states
        self.wall0 = wall0
        self.counters = {"team_messages": 0, "team_bytes": 0, "returns": 0, "dropped": 0, "relayed_packets": 0}
        self.falls = FallCounter(2 * players_per_team)
        self.localization = LocalizationErrors()
        self.written_events = 0
        self.interrupted: str | None = None

    def over(self, sim) -> bool:
        return self.referee.finished

    def after_step(self, sim, frames) -> bool:
        referee, gc = self.referee, self.gc
        referee.tick(sim)
        route_datagrams(sim, referee, self.players_per_team, self.counters, gc.forward_return if gc else None,
                        self.localization)
        if gc is not None:
            try:
                gc.pump(sim, referee)
            except GameControllerLost as exc:
                self.interrupted = f"{exc} (at {sim.time_s:.1f} s simulated)"
                referee._event(sim.time_s, "interrupted", why=str(exc))
                return True
            ahead_s = sim.time_s - (time.perf_counter() - self.wall0)
            if ahead_s > 0.02:
                time.sleep(ahead_s)  # never faster than the GameController's wall clock
        self.falls.update(sim, referee)
        if self.events_file:
            for e in referee.events[self.written_events:]:
                self.events_file.write(json.dumps(e.to_json()) + "\n")
                if e.kind in ("goal", "finished"):
                    write_score(self.out, referee, sim)
        self.written_events = len(referee.events)
        minds = self.brains.minds
        if self.states is not None:
            broadcast = (None if referee.last_packet_state is None or self.gc is not None
                         else GameState(referee.last_packet_state).name)
            self.states.update(sim.time_s, GameState(referee.state).name, [s for _, s in minds],
                               broadcast_state=broadcast)
            minds = [m for m, _ in minds]
        self.watch.tick(sim, referee, frames, minds)
        return False

    def flush_events(self) -> None:
        """What the loop did not write yet (an interruption's event)."""
        if self.events_file:
            for e in self.referee.events[self.written_events:]:
                self.events_file.write(json.dumps(e.to_json()) + "\n")
            self.written_events = len(self.referee.events)


__all__ = ["MatchTask", "route_datagrams", "write_score"]
