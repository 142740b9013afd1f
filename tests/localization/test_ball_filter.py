"""The ball filter: a rolling ball tracked, predicted and stopped; a moved ball told from noise."""

from __future__ import annotations

import math

import numpy as np
import pytest

from robotstadium.localization.ball_filter import DEFAULT_BALL_FILTER, BallFilter
from robotstadium.localization.frames import field_to_robot, robot_to_field
from robotstadium.representations import BallPercept, RobotPose

ROBOT = RobotPose(-1.0, -0.5, 0.4, 0.03, 0.02, True)
DECEL = DEFAULT_BALL_FILTER.deceleration_mps2


def _true_roll(p0, v0, t):
    """A ball decelerating at DECEL until it stops."""
    speed = math.hypot(*v0)
    u = (v0[0] / speed, v0[1] / speed)
    t_stop = speed / DECEL
    tt = min(t, t_stop)
    d = speed * tt - 0.5 * DECEL * tt * tt
    return p0[0] + u[0] * d, p0[1] + u[1] * d, max(0.0, speed - DECEL * t)


def _observe(rng, field_xy, noise_rel=0.03):
    x, y = field_to_robot(ROBOT, *field_xy)
    d = math.hypot(x, y) * (1 + rng.normal(0, noise_rel))
    b = math.atan2(y, x) + rng.normal(0, math.radians(1.0))
    return d * math.cos(b), d * math.sin(b)


def test_frame_conversions_round_trip():
    for x, y in [(1.0, 0.0), (0.3, -2.0), (-1.5, 0.7)]:
        assert field_to_robot(ROBOT, *robot_to_field(ROBOT, x, y)) == pytest.approx((x, y))
    assert robot_to_field(RobotPose(1.0, 2.0, math.pi / 2), 1.0, 0.0) == pytest.approx((1.0, 3.0))


def test_rolling_ball_is_tracked_predicted_and_stops():
    rng = np.random.default_rng(0)
    ball = BallFilter()
    p0, v0 = (-0.5, 0.0), (1.2, 0.4)
    for k in range(int(5.0 * 30)):
        t = k / 30
        x, y, _ = _true_roll(p0, v0, t)
        ball.update(t, BallPercept(*_observe(rng, (x, y)), 80, 60, 5, 0.0), ROBOT)
        if abs(t - 1.0) < 1e-9:
            est = ball.estimate()
            _, _, speed = _true_roll(p0, v0, t)
            assert math.hypot(est.vx_mps, est.vy_mps) == pytest.approx(speed, abs=0.15)
            ahead = ball.predict_position(1.0)
            truth = _true_roll(p0, v0, 2.0)
            assert math.hypot(ahead[0] - truth[0], ahead[1] - truth[1]) < 0.15
            rest = ball.rest_position()
            final = _true_roll(p0, v0, 10.0)
            assert math.hypot(rest[0] - final[0], rest[1] - final[1]) < 0.25
    est = ball.estimate()
    final = _true_roll(p0, v0, 10.0)
    assert est.valid and ball.jumps == 0
    assert math.hypot(est.x_m - final[0], est.y_m - final[1]) < 0.08
    assert math.hypot(est.vx_mps, est.vy_mps) < 0.1  # it stopped, in the model too
    # friction: predicting far ahead never moves a resting ball, and never reverses a rolling one
    assert ball.predict_position(100.0) == pytest.approx(ball.predict_position(20.0), abs=1e-9)


def test_moved_ball_is_detected():
    rng = np.random.default_rng(1)
    ball = BallFilter()
    for k in range(90):
        ball.observe(k / 30, _observe(rng, (0.5, 0.2)), ROBOT)
    assert ball.jumps == 0
    moved_at = None
    for k in range(90, 120):
        accepted = ball.observe(k / 30, _observe(rng, (1.6, 1.1)), ROBOT)
        if accepted and moved_at is None:
            moved_at = k
    assert ball.jumps == 1 and moved_at == 91  # the second agreeing observation resets
    est = ball.estimate()
    assert math.hypot(est.x_m - 1.6, est.y_m - 1.1) < 0.1


def test_noise_and_single_false_detections_are_not_a_jump():
    rng = np.random.default_rng(2)
    ball = BallFilter()
    truth = (0.8, -0.3)
    for k in range(300):
        if k % 15 == 7:  # a false ball (a robot's marker, a reflection) somewhere else
            obs = _observe(rng, (truth[0] + rng.uniform(-2, 2), truth[1] + rng.choice([-1.5, 1.5])))
        else:
            obs = _observe(rng, truth, noise_rel=0.05)
        ball.observe(k / 30, obs, ROBOT)
    est = ball.estimate()
    assert ball.jumps == 0
    assert ball.rejected >= 15
    assert math.hypot(est.x_m - truth[0], est.y_m - truth[1]) < 0.06
    assert math.hypot(est.vx_mps, est.vy_mps) < 0.1


def test_an_unseen_ball_is_lost():
    ball = BallFilter()
    assert not ball.estimate().valid
    ball.observe(0.0, (1.0, 0.0), ROBOT)
    assert ball.estimate().valid
    ball.update(4.0, None, ROBOT)
    assert not ball.estimate().valid
    # and the next sighting starts afresh wherever the ball is
    ball.observe(4.1, (0.2, 0.9), ROBOT)
    est = ball.estimate()
    assert (est.x_m, est.y_m) == pytest.approx(robot_to_field(ROBOT, 0.2, 0.9))


def test_non_finite_observation_is_rejected():
    ball = BallFilter()
    assert not ball.observe(0.0, (math.nan, 0.2), ROBOT)
    assert not ball.observe(0.0, (1.0, 0.2), RobotPose(math.inf, 0.0, 0.0))
    assert not ball.estimate().valid and ball.rejected == 2
