"""The robot detector on images the stadium renders: team band, where the robot stands."""

from __future__ import annotations

import math

import numpy as np
import pytest

from robotstadium.motion.poses import STAND_POSE_RAD
from robotstadium.nao import JOINT_INDEX
from robotstadium.perception.colour_table import load_default_table
from robotstadium.perception.perceptor import perceive_image
from robotstadium.representations import CameraImage, SensorFrame


@pytest.fixture(scope="module")
def sim():
    from robotstadium.stadium.simulation import Simulation, StadiumConfig

    return Simulation(StadiumConfig.for_robots(4))  # robots 0-2 cyan, robot 3 magenta


def _percepts(sim, others, pitch_deg=10.0):
    from robotstadium.stadium.simulation import Placement

    q = STAND_POSE_RAD.copy()
    q[JOINT_INDEX["HeadPitch"]] = math.radians(pitch_deg)
    sim.reset(seed=0, placements=[Placement(0.0, 0.0, 0.0)] + [Placement(*o) for o in others],
              ball_xy_m=(0.0, -2.6), joint_angles_rad=q)
    image = CameraImage("CameraTop", sim.render_camera(0, "CameraTop"), 0.0, q)
    frame = SensorFrame(0.0, q, np.array([0, 0, 9.81]), np.zeros(3), 0.0, 0.0, np.zeros(8), {"CameraTop": image})
    return perceive_image(image, frame, load_default_table()).percepts


def test_robots_in_front_are_found_with_their_team_and_where_they_stand(sim):
    percepts = _percepts(sim, [(2.4, -0.5, 2.0), (-2.0, 1.0, 0.0), (1.3, 0.3, -2.5)])
    found = [(p.team_colour, round(p.x_m, 2), round(p.y_m, 2)) for p in percepts.robots]
    assert [colour for colour, _, _ in found] == ["magenta", "cyan"], found  # nearest first; the one behind unseen
    for p, (x, y) in zip(percepts.robots, [(1.3, 0.3), (2.4, -0.5)]):
        assert math.dist((p.x_m, p.y_m), (x, y)) < 0.1 * math.hypot(x, y), (p, x, y)


def test_no_robot_in_view_no_robot_percept(sim):
    assert _percepts(sim, [(-1.5, 0.0, 0.0), (-2.0, 1.0, 0.0), (-2.5, -1.0, 0.0)]).robots == ()
