"""The walk without physics: preview control, footstep rules, the gait rule, a kinematic walk."""

from __future__ import annotations

import math

import numpy as np
import pytest

from robotstadium import kinematics, nao
from robotstadium.motion import footsteps as fs
from robotstadium.motion.odometry import OdometryConfig, OdometryEstimator
from robotstadium.motion.poses import STAND_POSE_RAD
from robotstadium.motion.preview_control import PreviewConfig, PreviewController
from robotstadium.motion.walk import WalkConfig, WalkGenerator
from robotstadium.representations import SensorFrame


def test_preview_control_follows_a_zmp_step_before_it_happens():
    pc = PreviewController(PreviewConfig(com_height_m=0.26), np.zeros(2))
    ref = np.zeros((600, 2))
    ref[150:, 0] = 0.05  # the ZMP moves 5 cm at t = 1.5 s
    com = []
    for k in range(400):
        com.append(pc.step(ref[k: k + 161])[0])
    com = np.array(com)
    assert com[140] > 0.005  # it moves before the step: that is the preview
    assert abs(com[-1] - 0.05) < 1e-3
    assert abs(pc.zmp_xy_m[0] - 0.05) < 1e-3


def test_sideways_and_turns_open_with_the_foot_on_their_side():
    limits = fs.StepLimits()
    wanted = fs.StepSize(0.0, 0.04, math.radians(10))
    left, _ = fs.limit_step(wanted, "left", limits)
    right, _ = fs.limit_step(wanted, "right", limits)
    assert left.sy_m > 0.0 and left.stheta_rad > 0.0
    assert right.sy_m == 0.0  # the right foot only closes up
    assert 0.0 < right.stheta_rad <= limits.closing_turn_rad + 1e-12


def test_step_budget_and_speed_change_are_limited():
    limits = fs.StepLimits()
    big = fs.StepSize(1.0, 0.0, 0.0)
    size, cut = fs.limit_step(big, "left", limits, previous_sx_m=0.0)
    assert cut and size.sx_m == pytest.approx(limits.speed_change_m)
    size, cut = fs.limit_step(fs.StepSize(1.0, 0.0, 1.0), "left", limits, previous_sx_m=limits.forward_m)
    budget = (size.sx_m / limits.forward_m) ** 2 + (size.stheta_rad / limits.turn_rad) ** 2
    assert cut and budget == pytest.approx(1.0)


def _frame(t_s: float, q: np.ndarray) -> SensorFrame:
    return SensorFrame(t_s, np.asarray(q), np.array([0, 0, 9.81]), np.zeros(3), 0.0, 0.0, np.full(8, 10.0))


def _kinematic_walk(setup, seconds: float, config: WalkConfig = WalkConfig(), gyro: bool = True):
    """The walk driving a perfect robot: the measured angles are the commanded ones."""
    walker = WalkGenerator(config)
    odometry = OdometryEstimator(OdometryConfig(use_gyro_heading=gyro))
    frame = _frame(0.0, STAND_POSE_RAD)
    odometry.reset(frame)
    walker.start(frame.joint_angles_rad, odometry.pose)
    setup(walker, odometry)
    outputs = []
    for k in range(int(seconds / config.dt_s)):
        out = walker.step(frame, odometry.pose)
        frame = _frame((k + 1) * config.dt_s, out.joint_targets_rad)
        support = None if out.swing_side is None else fs.other_side(out.swing_side)
        odometry.update(frame, support)
        outputs.append(out)
        if out.done:
            break
    return walker, odometry, outputs


def test_walk_to_follows_the_gait_rule_and_stops_square():
    config = WalkConfig()
    distance = 0.5
    walker, odometry, outputs = _kinematic_walk(lambda w, o: w.set_target(fs.Pose2D(distance, 0.0, 0.0)), 20.0)
    assert outputs[-1].done
    step = config.limits.forward_m
    full_steps = int(distance / step)  # the paper's rule: distance / step length, truncated
    assert outputs[-1].steps_taken >= full_steps
    assert outputs[-1].steps_taken <= full_steps + 6  # plus the ramp-up, the remainder and the closing step
    assert odometry.pose.x_m == pytest.approx(distance, abs=0.02)
    assert abs(odometry.pose.y_m) < 0.02
    soles = kinematics.sole_transforms(outputs[-1].joint_targets_rad)
    gap = soles["left"][:3, 3] - soles["right"][:3, 3]
    assert abs(gap[0]) < 2e-3 and gap[1] == pytest.approx(config.limits.stance_width_m, abs=2e-3)


@pytest.mark.parametrize("velocity", [(0.1, 0.0, 0.0), (0.0, 0.0, 0.4), (0.0, 0.04, 0.0)])
def test_joint_targets_stay_in_limits_and_within_the_motor_speeds(velocity):
    _, _, outputs = _kinematic_walk(lambda w, o: w.set_velocity(*velocity), 6.0)
    q = np.array([o.joint_targets_rad for o in outputs])
    assert np.all(q >= nao.JOINT_LOWER_RAD - 1e-9) and np.all(q <= nao.JOINT_UPPER_RAD + 1e-9)
    speed = np.abs(np.diff(q, axis=0)).max(axis=0) / WalkConfig().dt_s
    assert np.all(speed <= nao.JOINT_MAX_SPEED_RADPS)
    assert all(not o.clamped_joints for o in outputs)


def test_full_speed_swing_asks_the_motors_for_at_most_three_quarters_again_their_speed():
    # A known limit, and a departure from the real Nao: at 0.22 m/s and more the quick, high swing
    # (4 cm lift for long steps, against scuffing) asks the knee for up to 1.7 times its 6.4 rad/s
    # (2.6 times at the full 0.32 m/s); the simulated servos have no speed limit, a real Nao's
    # would shape the swing. This guards against it getting worse.
    _, _, outputs = _kinematic_walk(lambda w, o: w.set_velocity(0.22, 0.0, 0.0), 6.0)
    q = np.array([o.joint_targets_rad for o in outputs])
    ratio = (np.abs(np.diff(q, axis=0)) / WalkConfig().dt_s / nao.JOINT_MAX_SPEED_RADPS).max()
    assert 1.0 < ratio < 1.75


def test_turn_in_place_reaches_the_angle_kinematically():
    target = math.radians(90)
    # the fake frames have no gyro: this odometry takes its heading from the joint angles
    _, odometry, outputs = _kinematic_walk(lambda w, o: w.set_target(fs.Pose2D(0.0, 0.0, target)), 20.0, gyro=False)
    assert outputs[-1].done
    assert odometry.pose.theta_rad == pytest.approx(target, abs=math.radians(1.5))
    assert math.hypot(odometry.pose.x_m, odometry.pose.y_m) < 0.03


def test_a_request_during_the_closing_steps_keeps_the_walk_going():
    config = WalkConfig()
    walker = WalkGenerator(config)
    odometry = OdometryEstimator(OdometryConfig(use_gyro_heading=False))
    frame = _frame(0.0, STAND_POSE_RAD)
    odometry.reset(frame)
    walker.start(frame.joint_angles_rad, odometry.pose)
    walker.set_velocity(0.1, 0.0, 0.0)
    done_at = None
    for k in range(1000):
        if k == 200:
            walker.stop()
        if k == 260:  # the stop is still being carried out
            assert walker.timeline.terminal
            walker.set_velocity(0.1, 0.0, 0.0)
        out = walker.step(frame, odometry.pose)
        frame = _frame((k + 1) * config.dt_s, out.joint_targets_rad)
        odometry.update(frame, out.support_side)
        if out.done:
            done_at = k
            break
    assert done_at is None  # it walked on instead of standing still
    assert odometry.pose.x_m > 0.6


def test_a_walk_to_below_the_tolerance_finishes_without_stepping():
    walker, odometry, outputs = _kinematic_walk(lambda w, o: w.set_target(fs.Pose2D(0.004, 0.0, 0.0)), 5.0)
    assert outputs[-1].done
    assert outputs[-1].steps_taken == 0


def test_a_target_behind_is_turned_to_first_and_reached():
    walker, odometry, outputs = _kinematic_walk(lambda w, o: w.set_target(fs.Pose2D(-0.8, 0.3, 0.0)), 40.0, gyro=False)
    assert outputs[-1].done
    assert odometry.pose.x_m == pytest.approx(-0.8, abs=0.03)
    assert odometry.pose.y_m == pytest.approx(0.3, abs=0.03)
    assert abs(odometry.pose.theta_rad) < math.radians(2)
