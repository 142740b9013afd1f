"""camera_pose and the ground projection against the stadium's own rendering of the ball.

The true ball (sim.truth()) is projected with the robot's geometry (joint angles + IMU) and
compared with where the renderer put the orange pixels (its segmentation image).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from robotstadium.localization import camera_geometry as cg
from robotstadium.localization.frames import field_to_robot
from robotstadium.motion.poses import STAND_POSE_RAD
from robotstadium.nao import JOINT_INDEX
from robotstadium.representations import ActuatorCommand, RobotPose


@pytest.fixture(scope="module")
def sim():
    from robotstadium.stadium.simulation import Simulation

    return Simulation()


def _orange_blob(sim, camera):
    from robotstadium.stadium import world

    seg = sim.render_camera(0, camera, segmentation=True)
    vs, us = np.nonzero(seg == world.LABELS.index("orange"))
    h, w = seg.shape
    if len(us) == 0 or us.min() == 0 or vs.min() == 0 or us.max() == w - 1 or vs.max() == h - 1:
        return None  # cut by the image border: its centroid is not the ball's
    return float(us.mean()), float(vs.mean()), math.sqrt(len(us) / math.pi)


def _check(sim, q, roll, pitch, camera):
    truth = sim.truth()
    robot, ball = truth.robots[0], truth.ball
    pose = cg.camera_pose(q, roll, pitch, camera)
    bx, by = field_to_robot(RobotPose(robot.x_m, robot.y_m, robot.theta_rad), ball.x_m, ball.y_m)
    projected = cg.point_to_pixel(pose, (bx, by, ball.z_m))
    blob = _orange_blob(sim, camera)
    assert blob is not None, f"ball not fully in the {camera} image"
    assert projected == pytest.approx(blob[:2], abs=0.5)
    depth = float(np.linalg.norm(np.array([bx, by, ball.z_m]) - pose.position_m))
    assert blob[2] == pytest.approx(pose.focal_px * 0.0325 / depth, rel=0.12)
    ground = cg.pixel_to_ground(pose, blob[0], blob[1], ball.z_m)
    assert math.hypot(ground[0] - bx, ground[1] - by) < 0.01 + 0.01 * math.hypot(bx, by)
    return robot


def test_ball_projection_matches_the_render_for_posed_robots(sim):
    from robotstadium.stadium.simulation import Placement

    rng = np.random.default_rng(11)
    for k in range(6):
        camera = "CameraTop" if k % 2 == 0 else "CameraBottom"
        x, y, th = rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-3, 3)
        q = STAND_POSE_RAD.copy()
        q[JOINT_INDEX["HeadYaw"]], q[JOINT_INDEX["HeadPitch"]] = rng.uniform(-0.6, 0.6), rng.uniform(0.25, 0.45)
        # put the ball where this geometry says a random pixel of the image's middle looks
        pose = cg.camera_pose(q, 0.0, 0.0, camera)
        u, v = rng.uniform(30, 130), rng.uniform(max(30, cg.horizon_y_px(pose) + 15), 90)
        gx, gy, _ = cg.pixel_to_ground(pose, u, v, 0.0325)
        c, s = math.cos(th), math.sin(th)
        sim.reset(seed=k, placements=[Placement(x, y, th)], ball_xy_m=(x + c * gx - s * gy, y + s * gx + c * gy),
                  joint_angles_rad=q)
        robot = sim.truth().robots[0]
        _check(sim, q, robot.roll_rad, robot.pitch_rad, camera)
        # the legs alone give the torso height the simulator has
        assert cg.torso_height_m(q, robot.roll_rad, robot.pitch_rad) == pytest.approx(robot.torso_height_m, abs=0.003)


def test_ball_projection_after_standing_under_physics_with_the_imu(sim):
    from robotstadium.stadium.simulation import Placement

    q = STAND_POSE_RAD.copy()
    q[JOINT_INDEX["HeadYaw"]], q[JOINT_INDEX["HeadPitch"]] = 0.2, 0.4
    sim.reset(seed=3, placements=[Placement(0.3, -0.2, 0.5)], ball_xy_m=(0.3 + 0.9 * math.cos(0.7), -0.2 + 0.9 * math.sin(0.7)),
              joint_angles_rad=q)
    command = ActuatorCommand(q, np.ones(len(q)), cameras=())
    for _ in range(30):  # 0.3 s: the servos settle, the torso leans a little
        frame = sim.step([command])[0]
    robot = _check(sim, frame.joint_angles_rad, frame.inertial_roll_rad, frame.inertial_pitch_rad, "CameraTop")
    assert robot.upright
