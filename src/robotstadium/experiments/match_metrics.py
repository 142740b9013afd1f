"""What a match measures beyond the score: how well the robots know where they are in play, their
falls, and how soon each robot follows the GameController's state."""

from __future__ import annotations

import math

import numpy as np

from robotstadium.gamecontroller.constants import GameState
from robotstadium.gamecontroller.team_message import decode_team_message


class LocalizationErrors:
    """Each robot's own pose, as it tells its teammates (twice a second), against the truth, while
    the game is PLAYING and the robot is in it: how well robots know where they are in play."""

    def __init__(self) -> None:
        self.errors_m: list[float] = []
        self.invalid = 0
        self._truth_at: tuple[float, object] | None = None

    def message(self, sim, referee, robot: int, data: bytes) -> None:
        if referee.state != GameState.PLAYING or robot in referee.penalties:
            return
        try:
            told = decode_team_message(data)
        except ValueError:
            return
        if not told.pose_valid:
            self.invalid += 1
            return
        if self._truth_at is None or self._truth_at[0] != sim.time_s:
            self._truth_at = (sim.time_s, sim.truth())
        me = self._truth_at[1].robots[robot]
        self.errors_m.append(math.hypot(told.pose_x_m - me.x_m, told.pose_y_m - me.y_m))

    def summary(self) -> dict:
        e = np.array(self.errors_m)
        told = len(self.errors_m) + self.invalid
        return {"localization_error_m_median": round(float(np.median(e)), 3) if e.size else None,
                "localization_error_m_p95": round(float(np.percentile(e, 95)), 3) if e.size else None,
                "localization_valid_share": round(len(self.errors_m) / told, 3) if told else None,
                "localization_samples": told}


class FallCounter:
    """Falls seen in the ground truth (upright for a while -> not upright), by the game state they
    began in, each with where it happened and how near the nearest other robot was (a collision or
    not): the measure of whether robots walk in, position and play without falling. A get-up
    attempt that rises and falls back is part of the same fall."""

    def __init__(self, robots: int, every_ticks: int = 10, up_for_s: float = 2.0) -> None:
        self.upright = [True] * robots
        self.up_since = [0.0] * robots
        self.up_for_s = up_for_s
        self.by_state: dict[str, int] = {}
        self.by_cause: dict[str, int] = {}  # opponent_contact, teammate_contact, no_contact
        self.falls: list[dict] = []
        self.every_ticks = every_ticks
        self._tick = 0

    def update(self, sim, referee) -> None:
        self._tick += 1
        if self._tick % self.every_ticks:
            return  # a fall lasts far longer than 0.1 s: sampling keeps truth() off the hot path
        truth = sim.truth()
        robots, ball, touch = truth.robots, truth.ball, truth.ball_last_touch
        for r, robot in enumerate(robots):
            if robot.upright and not self.upright[r]:
                self.up_since[r] = sim.time_s
            if self.upright[r] and not robot.upright and sim.time_s - self.up_since[r] >= self.up_for_s:
                state = ["INITIAL", "READY", "SET", "PLAYING", "FINISHED"][referee.state]
                self.by_state[state] = self.by_state.get(state, 0) + 1
                nearest = min((math.hypot(o.x_m - robot.x_m, o.y_m - robot.y_m) for k, o in enumerate(robots) if k != r),
                              default=math.inf)
                touched = _touched(referee, r, sim.time_s)
                cause = "no_contact" if not touched else ("opponent_contact" if any(not m for _, m, _ in touched) else "teammate_contact")
                self.by_cause[cause] = self.by_cause.get(cause, 0) + 1
                self.falls.append({"t": round(sim.time_s, 2), "robot": r, "state": state, "penalised": r in referee.penalties,
                                   "x_m": round(robot.x_m, 2), "y_m": round(robot.y_m, 2), "nearest_robot_m": round(nearest, 2),
                                   "cause": cause, "touched": [{"robot": o, "teammate": m, "s_ago": a} for o, m, a in touched],
                                   # a fall with no robot near may be a step onto the ball
                                   "ball_m": round(math.hypot(ball.x_m - robot.x_m, ball.y_m - robot.y_m), 2),
                                   "ball_touched_s_ago": (round(sim.time_s - touch.time_s, 2)
                                                          if touch is not None and touch.robot == r else None)})
            self.upright[r] = robot.upright


def _touched(referee, robot: int, time_s: float, within_s: float = 2.0) -> list[tuple[int, bool, float]]:
    """(other robot, teammate?, seconds since the contact ended) for every robot that touched
    `robot` within `within_s` before its fall, from the referee's physics contacts."""
    out = []
    for (a, b), contact in getattr(referee.pushing, "_contacts", {}).items():
        if robot in (a, b) and time_s - contact.last_s <= within_s:
            other = b if robot == a else a
            out.append((other, referee.team_of(other) == referee.team_of(robot), round(time_s - contact.last_s, 2)))
    return out


class _StateProbe:
    """Reads a team player's game state (what its packets told it) after each step; with `inner`
    (the replay's MindProbe) returns both."""

    def __init__(self, inner=None) -> None:
        self.inner = inner

    def __call__(self, player) -> tuple[object, tuple | None]:
        """(the inner probe's snapshot, (game state, role, game action) or None without a decision)."""
        me = getattr(player, "player", player)
        decision = getattr(me, "decision", None)
        view = None if decision is None else (getattr(decision, "state_name", None), getattr(me, "role", None),
                                                str(getattr(decision, "action", "")))
        return None if self.inner is None else self.inner(player), view


def state_probe(trace: bool, inner):
    """The probe a match's BrainPool runs: the replay's, or it and the game state, or none."""
    return _StateProbe(inner) if trace else inner


class GameStateTrace:
    """Every change of each robot's game state and of the referee's, with the time; the lag of each
    robot behind each referee change is measured from it (game_states.jsonl beside events.jsonl)."""

    def __init__(self, robots: int) -> None:
        self.robot_states: list[str | None] = [None] * robots
        self.changes: list[tuple[float, int, str]] = []  # (t, robot, state); robot -1: the referee
        self._referee: str | None = None
        self.roles = StrikerAgreement(robots)
        #: the referee changes (their index among the referee's) some packet carried; None: not known
        self.broadcast: set[int] | None = None
        self._referee_changes = 0

    def update(self, time_s: float, referee_state: str, states: list, broadcast_state: str | None = None) -> None:
        """`states`: each robot's game state, or its (game state, role, game action), or None;
        `broadcast_state`: what the referee's last packet said (None: not known)."""
        if referee_state != self._referee:
            self._referee = referee_state
            self._referee_changes += 1
            self.changes.append((time_s, -1, referee_state))
        if broadcast_state is not None:
            self.broadcast = self.broadcast if self.broadcast is not None else set()
            if broadcast_state == referee_state:
                self.broadcast.add(self._referee_changes - 1)
        views = [s if isinstance(s, tuple) or s is None else (s, None, None) for s in states]
        for r, view in enumerate(views):
            state = view[0] if view is not None else None
            if state is not None and state != self.robot_states[r]:
                self.robot_states[r] = state
                self.changes.append((time_s, r, state))
        if referee_state == "PLAYING":
            self.roles.update(views)

    def not_broadcast(self) -> list[int]:
        """The referee changes no packet carried (the referee left the state before its next
        packet, as the real GameController's 500 ms sender would): no robot can follow them."""
        count = self._referee_changes - (1 if self._referee == "FINISHED" else 0)
        return [] if self.broadcast is None else [k for k in range(1, count) if k not in self.broadcast]

    def lags_s(self) -> list[float]:
        """For each referee change a packet carried and each robot, the time until the robot was
        in the new state (it may come after the referee moved on: a short SET is still followed
        late), inf if it never was before the referee returned to that state."""
        referee = [(t, s) for t, r, s in self.changes if r < 0]
        if referee and referee[-1][1] == "FINISHED":
            referee = referee[:-1]  # the match stops at its final whistle: no robot can follow it
        robots = sorted({r for _, r, _ in self.changes if r >= 0})
        unheard = set(self.not_broadcast())
        lags = []
        for k, (t0, state) in enumerate(referee[1:], start=1):
            if k in unheard:
                continue
            t_again = next((t for t, s in referee[k + 1:] if s == state), math.inf)
            for robot in robots:
                before = [s for t, r, s in self.changes if r == robot and t < t0]
                if before and before[-1] == state:  # already there (it never heard the state between)
                    lags.append(0.0)
                    continue
                hit = next((t for t, r, s in self.changes if r == robot and s == state and t0 <= t < t_again), None)
                lags.append(math.inf if hit is None else hit - t0)
        return lags

    def summary(self) -> dict:
        lags = self.lags_s()
        finite = [x for x in lags if math.isfinite(x)]
        return {"state_changes_followed": len(finite), "state_changes_missed": len(lags) - len(finite),
                "state_lag_s_max": round(max(lags), 2) if lags and all(math.isfinite(x) for x in lags) else None,
                "state_lag_s_median": round(float(np.median(finite)), 2) if finite else None,
                "state_changes_not_broadcast": len(self.not_broadcast()), **self.roles.summary()}


class StrikerAgreement:
    """Whether a team's field players agree on one striker (team_roles.py: agreed over team
    messages): of the PLAYING ticks on which a team has two or more field players in play, the
    share with exactly one striker among them. Lost team messages show here as two strikers (each
    robot plays alone when it hears nobody) or none."""

    FIELD_ROLES = ("striker", "supporter")

    def __init__(self, robots: int, every_ticks: int = 10) -> None:
        self.per_team = max(1, robots // 2)
        self.samples = self.agreed = self.two_or_more = 0
        self.every_ticks, self._tick = every_ticks, 0

    def update(self, views: list) -> None:
        self._tick += 1
        if self._tick % self.every_ticks:
            return
        for first in range(0, len(views), self.per_team):
            playing = [v[1] for v in views[first:first + self.per_team]
                       if v is not None and v[1] in self.FIELD_ROLES and v[2] == "play"]
            if len(playing) < 2:
                continue
            strikers = playing.count("striker")
            self.samples += 1
            self.agreed += strikers == 1
            self.two_or_more += strikers >= 2

    def summary(self) -> dict:
        n = self.samples
        return {"striker_agreement_share": round(self.agreed / n, 3) if n else None,
                "two_strikers_share": round(self.two_or_more / n, 3) if n else None, "striker_samples": n}
