"""The last touch from the physics contacts, the own-goal flag from it, and the pushing foul."""

from __future__ import annotations

from dataclasses import replace
from types import SimpleNamespace

import numpy as np
import pytest

from robotstadium import nao
from robotstadium.experiments.fouls import PushingJudge
from robotstadium.experiments.referee import Referee, RefereeConfig
from robotstadium.gamecontroller.constants import GameState, Penalty
from robotstadium.motion.poses import STAND_POSE_RAD
from robotstadium.representations import ActuatorCommand
from robotstadium.stadium.simulation import Placement, Simulation, StadiumConfig
from robotstadium.stadium.truth import BallTruth, RobotTruth, WorldTruth

STAND = ActuatorCommand(STAND_POSE_RAD.copy(), np.ones(nao.JOINT_COUNT), ())


@pytest.fixture(scope="module")
def sim():
    return Simulation(StadiumConfig.for_robots(2))


def _steps(sim, ref=None, n=1):
    for _ in range(n):
        sim.step([STAND, STAND])
        if ref is not None:
            ref.tick(sim)


def test_a_ball_rolled_into_a_robot_is_touched_by_that_robot_and_no_other(sim):
    sim.reset(0, [Placement(-1.0, 1.0, 0.0), Placement(1.0, -1.0, 0.0)])
    assert sim.truth().ball_last_touch is None
    sim.place_ball(0.4, -1.0, vx_mps=1.2)  # towards robot 1's feet, 0.6 m away
    _steps(sim, n=150)
    touch = sim.truth().ball_last_touch
    assert touch is not None and touch.robot == 1 and 0.2 < touch.time_s <= sim.time_s
    assert sim.truth().ball.vx_mps < 1.0  # it really hit something


def test_own_goal_when_the_defender_touched_last_even_far_from_the_ball(sim):
    sim.reset(0, [Placement(-1.0, 1.0, 0.0), Placement(2.0, 0.0, 0.0)])
    ref = Referee(RefereeConfig(initial_s=0.05, ready_s=0.05, set_s=0.05, players_per_team=1))
    _steps(sim, ref, 20)
    assert ref.state == GameState.PLAYING
    sim.place_ball(1.4, 0.0, vx_mps=1.2)  # bounces off robot 1 (team 1, defends yellow)
    _steps(sim, ref, 100)
    assert ref._last_touch_robot == 1
    sim.place_ball(3.2, 0.1)  # then the ball is in the yellow goal: team 0 scores, an own goal
    _steps(sim, ref, 3)
    goal = ref.goals[-1]
    assert goal["team"] == 0 and goal["touched_last_by_robot"] == 1 and goal["own_goal"] is True
    assert goal["last_touch_from"] == "contacts"
    # where the touch was (in front of robot 1) and where the conceding team stood
    assert abs(goal["last_touch_xy_m"][0] - 1.8) < 0.2 and abs(goal["last_touch_xy_m"][1]) < 0.2
    (defender,) = goal["defenders"]
    assert defender["robot"] == 1 and abs(defender["x_m"] - 2.0) < 0.1 and defender["upright"]


def _robot(x, y, vx=0.0, upright=True):
    return RobotTruth(x, y, 0.0, 0.3, 0.0, 0.0, upright, not upright, vx, 0.0)


def _truth(t, robots, contacts=()):
    return WorldTruth(t, tuple(robots), BallTruth(0, 0, 0.03, 0, 0, 0), None, frozenset(contacts))


def _push_then_fall(judge, pusher_vx, victim_vx, teams_differ=True):
    robots = [_robot(0.0, 0.0, pusher_vx), _robot(0.2, 0.0, victim_vx)]
    fouls = []
    for k in range(10):
        fouls += judge.update(_truth(k * 0.01, robots, [(0, 1)]))
    robots[1] = _robot(0.25, 0.0, upright=False)
    fouls += judge.update(_truth(0.8, robots))
    return fouls


def test_walking_into_an_opponent_that_falls_is_pushing():
    judge = PushingJudge(team_of=lambda r: r)
    fouls = _push_then_fall(judge, pusher_vx=0.15, victim_vx=0.0)
    assert [(f.pusher, f.victim) for f in fouls] == [(0, 1)] and judge.collisions == 1


@pytest.mark.parametrize("pusher_vx, victim_vx, team_of", [
    (0.15, -0.2, lambda r: r),  # the one that fell walked in faster
    (0.0, 0.0, lambda r: r),  # nobody walked: they just stood together
    (0.15, 0.0, lambda r: 0),  # teammates: a collision, never a foul
])
def test_no_pushing_when_the_faller_walked_in_nobody_walked_or_teammates(pusher_vx, victim_vx, team_of):
    judge = PushingJudge(team_of=team_of)
    assert _push_then_fall(judge, pusher_vx, victim_vx) == [] and judge.collisions == 1


def test_a_fall_long_after_the_contact_is_not_pushing_and_contacts_apart_are_two_collisions():
    judge = PushingJudge(team_of=lambda r: r)
    robots = [_robot(0.0, 0.0, 0.15), _robot(0.2, 0.0)]
    judge.update(_truth(0.0, robots, [(0, 1)]))
    judge.update(_truth(1.0, robots, [(0, 1)]))  # 1 s later: a second collision
    robots[1] = _robot(0.2, 0.0, upright=False)
    assert judge.update(_truth(5.0, robots)) == [] and judge.collisions == 2


class ScriptedSim:
    """What the referee reads of a stadium, with scripted ground truth."""

    def __init__(self):
        self.time_s = 0.0
        self.config = SimpleNamespace(control_timestep_s=0.01)
        self.robot_count = 2
        self.placed = []
        self.world = _truth(0.0, [_robot(-1.0, 0.0), _robot(1.0, 0.0)])

    def truth(self):
        return replace(self.world, time_s=self.time_s)

    def place_ball(self, x, y):
        pass

    def place_robot(self, r, placement, stand_up=False):
        self.placed.append(r)

    def deliver(self, r, data):
        pass


def test_the_referee_removes_the_pusher_for_physical_contact():
    sim = ScriptedSim()
    ref = Referee(RefereeConfig(initial_s=0.05, ready_s=0.05, set_s=0.05, players_per_team=1))
    for _ in range(20):
        sim.time_s += 0.01
        ref.tick(sim)
    assert ref.state == GameState.PLAYING
    sim.world = _truth(0.0, [_robot(0.0, 0.0, 0.15), _robot(0.2, 0.0)], [(0, 1)])
    for _ in range(10):
        sim.time_s += 0.01
        ref.tick(sim)
    sim.world = _truth(0.0, [_robot(0.0, 0.0), _robot(0.3, 0.0, upright=False)])
    sim.time_s += 0.01
    ref.tick(sim)
    assert ref.penalties[0][0] == Penalty.PHYSICAL_CONTACT and sim.placed == []  # heard first, then lifted
    for _ in range(round(ref.config.pickup_after_s / 0.01) + 1):
        sim.time_s += 0.01
        ref.tick(sim)
    assert sim.placed == [0]
    assert any(e.kind == "pushing" and e.detail["pusher"] == 0 for e in ref.events)
    assert "PENALTY:1:1:PHYSICAL_CONTACT" in ref.gc_commands and len(ref.pushing.fouls) == 1


def test_at_half_time_the_hand_carries_every_robot_to_its_start_spot_of_the_new_half():
    from robotstadium import team_setup

    sim = ScriptedSim()
    sim.placed_at = {}
    sim.place_robot = lambda r, p, stand_up=False: sim.placed_at.__setitem__(r, (p.x_m, p.y_m, p.theta_rad))
    cfg = RefereeConfig(initial_s=0.05, ready_s=0.05, set_s=0.05, half_s=0.1, players_per_team=1)
    ref = Referee(cfg)
    while not (ref.state == GameState.INITIAL and not ref.first_half):
        sim.time_s += 0.01
        ref.tick(sim)
    half_time_s = sim.time_s
    assert sim.placed_at == {}  # the robots hear it first
    while ref.state == GameState.INITIAL:
        sim.time_s += 0.01
        ref.tick(sim)
    assert sim.time_s - half_time_s == pytest.approx(cfg.half_time_s, abs=0.02) and ref.state == GameState.READY
    # team 0 attacks blue (-x) now: it walks in from the touch line of the +x half
    assert sim.placed_at == {0: team_setup.start_spot(1, 1, False), 1: team_setup.start_spot(1, 1, True)}
    assert sim.placed_at[0][0] > 0 > sim.placed_at[1][0]
