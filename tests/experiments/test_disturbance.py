"""Disturbance profiles: named in one place, overridden field by field, the paper's approach move."""

from __future__ import annotations

import math
import subprocess
import sys
from dataclasses import dataclass, field
from pathlib import Path

import pytest

from robotstadium.behavior.field_player_table import STATES
from robotstadium.errors import BadInput
from robotstadium.experiments import state_times
from robotstadium.experiments.disturbance import APPROACH_STATE, PROFILES, resolve
from robotstadium.experiments.episode_config import EpisodeConfig
from robotstadium.experiments.episode_rules import EpisodeRules

REPO = Path(__file__).resolve().parents[2]


def test_the_profiles_are_the_issues():
    assert set(PROFILES) == {"none", "paper", "storm"}
    paper, storm, none = PROFILES["paper"], PROFILES["storm"], PROFILES["none"]
    assert (paper.time_limit_s, paper.push_every_s, paper.move_ball_every_s) == (300.0, 30.0, None)
    a = paper.approach_move
    assert (a.trigger_distance_m, a.move_distance_m, a.margin_m, a.max_moves) == ((1.0, 2.0), (0.5, 1.5), 0.3, 3)
    assert APPROACH_STATE == a.state and APPROACH_STATE in STATES
    assert (storm.time_limit_s, storm.move_ball_every_s, storm.push_every_s, storm.approach_move) == (180.0, 20.0, 30.0, None)
    assert (none.time_limit_s, none.move_ball_every_s, none.push_every_s, none.approach_move) == (180.0, None, None, None)


def test_an_override_replaces_only_what_it_gives_and_the_summary_says_so():
    p = resolve("paper", push_every_s=10.0)
    assert (p.push_every_s, p.time_limit_s, p.approach_move) == (10.0, 300.0, PROFILES["paper"].approach_move)
    assert p.summary == {"disturb": "paper", "disturb_overrides": {"push_every_s": 10.0}}
    periodic = resolve("paper", move_ball_every_s=25.0)
    assert periodic.approach_move is None and periodic.move_ball_every_s == 25.0
    assert resolve("storm").summary == {"disturb": "storm", "disturb_overrides": {}}
    assert EpisodeConfig(disturb="storm", time_limit_s=60.0).disturbance().time_limit_s == 60.0


def test_an_unknown_profile_names_the_known_ones():
    with pytest.raises(BadInput, match="none, paper, storm.*'gale'"):
        resolve("gale")
    for command in ("run", "eval"):
        result = subprocess.run([sys.executable, "-c", "from robotstadium.cli import main; main()", command,
                                 "--disturb", "gale", "--out", "/nonexistent/never"], cwd=REPO,
                                capture_output=True, text=True, timeout=120)
        assert result.returncode == 2 and "none, paper, storm" in result.stderr and "gale" in result.stderr
        assert "Traceback" not in result.stderr


@dataclass
class _Xy:
    x_m: float
    y_m: float
    z_m: float = 0.05
    upright: bool = True


@dataclass
class _Truth:
    robots: list
    ball: _Xy


@dataclass
class _Sim:
    time_s: float = 0.0
    placed: list = field(default_factory=list)

    def place_ball(self, x, y):
        self.placed.append((x, y))

    def push(self, *args):
        pass


class _Recorder:
    def __init__(self):
        self.events = []

    def event(self, kind, t, data):
        self.events.append((kind, t, data))


def _walk(rules, sim, ball, state, steps=400, speed_mps=0.3, dt=0.02, notices=True):
    """The robot walks straight at the ball from 3 m; the ball stays where the referee put it.
    A robot that `notices` a moved ball searches it for a tick (E3) and approaches it anew from 3 m."""
    robot, searching = [ball[0] - 3.0, ball[1]], False
    for k in range(steps):
        sim.time_s += dt
        d = math.dist(robot, ball)
        if d > 0.3:
            robot = [robot[0] + (ball[0] - robot[0]) / d * speed_mps * dt, robot[1] + (ball[1] - robot[1]) / d * speed_mps * dt]
        rules.after_step(sim, _Truth([_Xy(*robot)], _Xy(*ball)), "E3" if searching else state)
        searching = False
        if sim.placed and tuple(ball) != sim.placed[-1]:
            yield robot, tuple(ball), sim.placed[-1]
            ball = list(sim.placed[-1])
            if notices:
                robot, searching = [ball[0] - 3.0, ball[1]], state is not None


def test_the_paper_moves_the_ball_once_per_approach_as_the_robot_comes_near():
    cfg = EpisodeConfig(disturb="paper", seed=5)
    rules, sim = EpisodeRules(cfg, _Recorder()), _Sim()
    moves = list(_walk(rules, sim, [1.0, 0.0], "E5", steps=3000))
    assert len(moves) == 3 and rules.stats["ball_moves"] == 3  # at most 3 an episode
    f = cfg.field
    for robot, old, new in moves:
        assert 1.0 - 0.01 <= math.dist(robot, old) <= 2.0
        assert 0.5 <= math.dist(old, new) <= 1.5
        assert abs(new[0]) <= f.half_length_m - 0.3 and abs(new[1]) <= f.half_width_m - 0.3
    assert all(e[2]["reason"] == "approach" for e in rules.recorder.events if e[0] == "ball_moved")


def test_the_paper_leaves_the_ball_alone_outside_the_approach_state():
    rules, sim = EpisodeRules(EpisodeConfig(disturb="paper", seed=5), _Recorder()), _Sim()
    assert list(_walk(rules, sim, [1.0, 0.0], "E6")) == []
    assert list(_walk(EpisodeRules(EpisodeConfig(disturb="none"), _Recorder()), _Sim(), [1.0, 0.0], "E5")) == []


def test_one_move_per_stay_in_e5_and_a_player_without_a_state_always_approaches():
    stays = EpisodeRules(EpisodeConfig(disturb="paper", seed=5), _Recorder())
    assert len(list(_walk(stays, _Sim(), [1.0, 0.0], "E5", steps=3000, notices=False))) == 1
    stateless = EpisodeRules(EpisodeConfig(disturb="paper", seed=5), _Recorder())
    assert len(list(_walk(stateless, _Sim(), [1.0, 0.0], None, steps=3000))) == 3


def test_state_times_count_every_state_of_the_role_and_each_visit():
    times = state_times.StateTimes()
    for state in ["E1"] * 10 + ["E6"] * 5 + ["E7"] * 2 + ["E6"] * 3:
        times.tick(state, "field_player", 0.1)
    s = times.summary()
    assert list(s["time_in_state_s"]) == list(STATES)  # the role's table, in its order
    assert s["time_in_state_s"]["E1"] == 1.0 and s["time_in_state_s"]["E8"] == 0.0
    assert s["state_visits_s"]["E6"] == [0.5, 0.3]
    agg = state_times.aggregate([s, {"time_in_state_s": {}}, s])
    assert agg["time_in_state_s_median"]["E6"] == 0.8 and agg["e6_time_s_median"] == 0.4 and agg["e6_visits"] == 4
    assert state_times.StateTimes().summary() == {}
