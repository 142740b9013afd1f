"""The ball filter on the stadium's own rolling ball: it predicts where the ball comes to rest."""

from __future__ import annotations

import math

import numpy as np
import pytest

from robotstadium.localization.ball_filter import BallFilter
from robotstadium.localization.frames import field_to_robot
from robotstadium.motion.poses import STAND_POSE_RAD
from robotstadium.representations import ActuatorCommand, RobotPose


@pytest.fixture(scope="module")
def sim():
    from robotstadium.stadium.simulation import Simulation

    return Simulation()


@pytest.mark.parametrize("speed_mps", [1.0, 1.8])
def test_rest_position_of_a_pushed_ball(sim, speed_mps):
    from robotstadium.stadium.simulation import Placement

    robot = RobotPose(-2.0, -1.0, 0.3, 0.02, 0.01, True)
    sim.reset(seed=0, placements=[Placement(robot.x_m, robot.y_m, robot.theta_rad)], ball_xy_m=(-1.5, 0.0),
              joint_angles_rad=STAND_POSE_RAD)
    stand = ActuatorCommand(STAND_POSE_RAD, np.ones(len(STAND_POSE_RAD)), cameras=())
    sim.place_ball(-1.5, 0.0, speed_mps * math.cos(0.2), speed_mps * math.sin(0.2))
    rng = np.random.default_rng(4)
    ball = BallFilter()
    for k in range(81):  # the robot watches the first 0.8 s at 33 Hz, then looks away
        sim.step([stand])
        if k % 3 == 0:
            truth = sim.truth().ball
            x, y = field_to_robot(robot, truth.x_m, truth.y_m)
            d = math.hypot(x, y) * (1 + rng.normal(0, 0.02))
            b = math.atan2(y, x) + rng.normal(0, math.radians(0.5))
            ball.observe(sim.time_s, (d * math.cos(b), d * math.sin(b)), robot)
    predicted = ball.rest_position()
    for k in range(600):
        sim.step([stand])
        if k % 20 == 0 and sim.truth().ball.speed_mps < 1e-3:
            break
    rest = sim.truth().ball
    travelled = math.hypot(rest.x_m + 1.5, rest.y_m)
    assert travelled > 0.5  # it really rolled
    # the rest position, predicted while the ball still rolled, within 20 % of the way it went
    # (measured: 12 % at 1.0 m/s, 14 % at 1.8 m/s; mostly the speed read from 0.8 s of noisy sightings)
    assert math.hypot(predicted[0] - rest.x_m, predicted[1] - rest.y_m) < 0.20 * travelled
    assert ball.jumps == 0
