"""The match's fall records: when, where, near whom, and near the ball (from ground truth)."""

from __future__ import annotations

from types import SimpleNamespace as NS

from robotstadium.experiments.match_metrics import FallCounter
from robotstadium.stadium.contacts import BallTouch


class _Sim:
    def __init__(self):
        self.time_s = 0.0
        self.upright = [True, True]
        self.touch = None

    def truth(self):
        robots = (NS(x_m=1.0, y_m=0.0, upright=self.upright[0]), NS(x_m=-2.0, y_m=1.0, upright=self.upright[1]))
        return NS(robots=robots, ball=NS(x_m=1.1, y_m=0.0), ball_last_touch=self.touch)


def test_a_fall_records_the_ball_near_the_feet_and_who_touched_it_last():
    sim, referee = _Sim(), NS(state=3, penalties={}, pushing=NS(_contacts={}))
    falls = FallCounter(2, every_ticks=1)
    for k in range(300):  # upright for 3 s, then robot 0 topples just after touching the ball
        sim.time_s = 0.01 * k
        if k == 250:
            sim.upright[0], sim.touch = False, BallTouch(robot=0, time_s=2.3)
        falls.update(sim, referee)
    assert len(falls.falls) == 1
    fall = falls.falls[0]
    assert fall["robot"] == 0 and fall["state"] == "PLAYING" and fall["cause"] == "no_contact"
    assert fall["ball_m"] == 0.1 and fall["ball_touched_s_ago"] == 0.2
    assert fall["nearest_robot_m"] == 3.16


def test_a_ball_touched_last_by_another_robot_is_not_this_fall_s():
    sim, referee = _Sim(), NS(state=3, penalties={}, pushing=NS(_contacts={}))
    falls = FallCounter(2, every_ticks=1)
    for k in range(300):
        sim.time_s = 0.01 * k
        if k == 250:
            sim.upright[0], sim.touch = False, BallTouch(robot=1, time_s=2.3)
        falls.update(sim, referee)
    assert falls.falls[0]["ball_touched_s_ago"] is None
