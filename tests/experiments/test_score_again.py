"""Score again (issue 19): an episode plays on after a goal until N goals; E2's fixes are scored."""

from __future__ import annotations

import math
import subprocess
import sys
from types import SimpleNamespace

import pytest

from robotstadium.experiments.episode_config import EpisodeConfig
from robotstadium.experiments.episode_rules import EpisodeRules
from robotstadium.experiments.evaluation import aggregate
from robotstadium.experiments.play_metrics import PlayMetrics
from robotstadium.representations import RobotPose
from robotstadium.stadium.truth import BallTruth, RobotTruth, WorldTruth


class FakeSim:
    """Stands in for the Simulation: a clock, and the referee's hand on the ball."""

    def __init__(self) -> None:
        self.time_s = 0.0
        self.placed: list[tuple[float, float]] = []

    def place_ball(self, x_m: float, y_m: float) -> None:
        self.placed.append((x_m, y_m))


class Events:
    def __init__(self) -> None:
        self.events: list[tuple[str, float, dict]] = []

    def event(self, kind: str, time_s: float, data: dict) -> None:
        self.events.append((kind, time_s, data))


def _truth(t: float, ball_x_m: float, robot=(0.0, 0.0, 0.0)) -> WorldTruth:
    r = RobotTruth(*robot, torso_height_m=0.3, roll_rad=0.0, pitch_rad=0.0, upright=True, body_on_ground=False)
    return WorldTruth(t, (r,), BallTruth(ball_x_m, 0.0, 0.05, 0.0, 0.0, 0.0))


def _play(goals: int, goal_at_s: tuple[float, ...], seed: int = 3) -> tuple[EpisodeRules, FakeSim, Events, list[bool]]:
    """Ticks with the ball in play, but inside the yellow goal at the times given."""
    cfg = EpisodeConfig(seed=seed, goals=goals, video=False)
    sim, events = FakeSim(), Events()
    rules = EpisodeRules(cfg, events)
    ended = []
    for t in (1.0, *goal_at_s, max(goal_at_s) + 1.0):
        sim.time_s = t
        x = cfg.field.half_length_m + 0.2 if t in goal_at_s else 1.0
        ended.append(rules.after_step(sim, _truth(t, x)))
        if ended[-1]:
            break
    return rules, sim, events, ended


def test_one_goal_ends_the_episode_as_before():
    rules, sim, _, ended = _play(1, (5.0, 9.0))
    assert ended == [False, True] and rules.outcome == "goal" and rules.goal_times_s == [5.0]
    assert rules.goal_time_s == 5.0 and sim.placed == []


def test_n_goals_put_the_ball_on_a_new_seeded_spot_after_each_but_the_last():
    rules, sim, events, ended = _play(3, (5.0, 9.0, 14.0))
    assert ended == [False, False, False, True]
    assert rules.outcome == "goal" and rules.goal_times_s == [5.0, 9.0, 14.0] and rules.goal_time_s == 5.0
    assert len(sim.placed) == 2 and sim.placed[0] != sim.placed[1]
    cfg = EpisodeConfig()
    for x, y in sim.placed:  # inside the lines, away from the robot at the centre
        assert abs(x) < cfg.field.half_length_m and abs(y) < cfg.field.half_width_m
        assert math.hypot(x, y) > cfg.ball_move_clearance_m
    assert [kind for kind, _, _ in events.events].count("ball_respotted") == 2
    again = _play(3, (5.0, 9.0, 14.0))[1]
    assert again.placed == sim.placed  # seeded
    assert _play(3, (5.0, 9.0, 14.0), seed=4)[1].placed != sim.placed


def test_fewer_goals_than_asked_is_a_timeout_with_the_goals_counted():
    rules, sim, _, ended = _play(3, (5.0,))
    assert not any(ended) and rules.outcome == "timeout" and rules.goal_times_s == [5.0]


def test_each_e2_fix_is_scored_against_the_truth_once():
    metrics, events = PlayMetrics(), Events()
    fix = RobotPose(1.0, 0.5, 0.1)
    player = SimpleNamespace(debug=SimpleNamespace(triangulation=None, replans=0))
    metrics.tick(player, _truth(0.5, 0.0, (1.0, 0.2, 0.0)), events)
    player.debug.triangulation = fix
    for t in (1.0, 1.01, 1.02):  # the same fix on three ticks: one score
        metrics.tick(player, _truth(t, 0.0, (1.0, 0.2, 0.0)), events)
    player.debug = SimpleNamespace(triangulation=RobotPose(1.0, 0.3, 0.0), replans=2)
    metrics.tick(player, _truth(2.0, 0.0, (1.0, 0.2, 0.0)), events)
    summary = metrics.summary()
    assert summary["triangulation_errors_m"] == pytest.approx([0.3, 0.1])
    assert summary["triangulation_error_m_median"] == pytest.approx(0.2) and summary["replans"] == 2
    fixes = [data for kind, _, data in events.events if kind == "e2_fix"]
    assert len(fixes) == 2 and fixes[0]["error_m"] == pytest.approx(0.3) and fixes[0]["true_y_m"] == 0.2


def test_eval_pools_fixes_and_averages_replans_and_goals():
    episodes = [{"outcome": "goal", "time_to_goal_s": 10.0, "replans": 1, "goals": 2, "triangulation_errors_m": [0.1, 0.3]},
                {"outcome": "timeout", "replans": 3, "goals": 1, "triangulation_errors_m": [0.2]},
                {"outcome": "error", "replans": None, "goals": None}]
    result = aggregate(episodes, 10.0)
    assert result["replans_per_episode"] == 2.0 and result["goals_per_episode"] == 1.5
    assert result["triangulation_error_m_median"] == 0.2 and result["triangulation_fixes"] == 3


@pytest.mark.parametrize("command", ["run", "eval"])
def test_goals_below_one_exit_2_naming_the_option(command):
    result = subprocess.run([sys.executable, "-c", "from robotstadium.cli import main; main()", command, "--goals", "0"],
                            capture_output=True, text=True, timeout=120)
    assert result.returncode == 2 and "--goals" in result.stderr and "0" in result.stderr
    assert "Traceback" not in result.stderr
