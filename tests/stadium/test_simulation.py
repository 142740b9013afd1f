"""The Simulation under physics: standing, collapsing, rolling, seeing, repeating, refusing."""

import mujoco
import numpy as np
import pytest

from robotstadium import nao
from robotstadium.motion.poses import STAND_POSE_RAD
from robotstadium.representations import ActuatorCommand
from robotstadium.stadium.simulation import PhysicsError, Placement, Simulation, StadiumConfig


@pytest.fixture(scope="module")
def sim():
    return Simulation(StadiumConfig())


def _cmd(stiffness=1.0, q=None, cameras=()):
    return ActuatorCommand(STAND_POSE_RAD.copy() if q is None else q, np.full(nao.JOINT_COUNT, stiffness), cameras)


def test_a_stiff_robot_stands_for_10_s(sim):
    sim.reset(1, [Placement(0.0, 0.0, 0.3)])
    heights = []
    for _ in range(1000):
        sim.step([_cmd()])
        heights.append(sim.truth().robots[0].torso_height_m)
    heights = np.array(heights[50:])
    assert heights.max() - heights.min() < 0.02
    assert sim.truth().robots[0].upright


def test_a_limp_robot_collapses(sim):
    frames = sim.reset(1, [Placement(0.0, 0.0, 0.0)])
    start = sim.truth().robots[0].torso_height_m
    for _ in range(300):
        frames = sim.step([_cmd(stiffness=0.0)])
    assert sim.truth().robots[0].torso_height_m < start - 0.12


def test_sensors_read_gravity_and_weight(sim):
    frames = sim.reset(2, [Placement(0.0, 0.0, 0.0)])
    for _ in range(250):  # the drop onto the feet rocks the robot for about 2 s
        frames = sim.step([_cmd()])
    f = frames[0]
    assert f.accelerometer_mps2[2] == pytest.approx(9.81, abs=0.3)
    assert np.abs(f.gyro_radps).max() < 0.05
    assert f.foot_pressure_n.sum() == pytest.approx(nao.TOTAL_MASS_KG * 9.81, rel=0.1)
    assert f.joint("LKneePitch") == pytest.approx(STAND_POSE_RAD[nao.JOINT_INDEX["LKneePitch"]], abs=0.05)


def test_the_ball_rolls_a_few_metres_and_stops(sim):
    sim.reset(3, [Placement(-2.5, 1.5, 0.0)], ball_xy_m=(-2.0, 0.0))
    sim.place_ball(-2.0, 0.0, vx_mps=2.0)
    for _ in range(1000):
        sim.step([_cmd()])
    ball = sim.truth().ball
    assert ball.speed_mps < 0.02
    assert 1.0 < ball.x_m + 2.0 < 5.0
    assert abs(ball.y_m) < 0.1


def test_a_robot_in_front_of_the_yellow_goal_sees_its_post(sim):
    yaw = np.radians(22.0)  # the left post is 27 deg off the axis from 1.5 m: turn the head
    q = STAND_POSE_RAD.copy()
    q[nao.JOINT_INDEX["HeadYaw"]] = yaw
    sim.reset(4, [Placement(1.5, 0.0, 0.0)], joint_angles_rad=q)
    frames = []
    for _ in range(10):
        frames = sim.step([_cmd(q=q, cameras=("CameraTop",))])
        if frames[0].images:
            break
    img = frames[0].images["CameraTop"].pixels_rgb
    # project the true post axis (field point at 0.4 m height) through MuJoCo's camera pose
    cam = mujoco.mj_name2id(sim.model, mujoco.mjtObj.mjOBJ_CAMERA, "r0_CameraTop")
    pos, rot = sim.data.cam_xpos[cam], sim.data.cam_xmat[cam].reshape(3, 3)
    p = rot.T @ (np.array([3.05, 0.80, 0.4]) - pos)  # camera frame: x right, y up, -z forward
    f = (img.shape[1] / 2) / np.tan(nao.CAMERA_HFOV_RAD / 2)
    u, v = int(img.shape[1] / 2 + f * p[0] / -p[2]), int(img.shape[0] / 2 - f * p[1] / -p[2])
    patch = img[v - 2: v + 3, u - 2: u + 3].reshape(-1, 3).astype(int)
    yellow = (patch[:, 0] > 150) & (patch[:, 1] > 130) & (patch[:, 2] < 90)
    assert yellow.mean() > 0.8, (u, v, patch[:3])
    # and the projection of a point between the posts is not yellow
    p = rot.T @ (np.array([3.05, 0.0, 0.4]) - pos)
    u2 = int(img.shape[1] / 2 + f * p[0] / -p[2])
    assert not (0 <= u2 < img.shape[1]) or img[v, u2, 2] > 90


def test_the_same_seed_gives_the_same_trajectory():
    def run(seed):
        sim = Simulation(StadiumConfig(perturbation=__import__("robotstadium.stadium.simulation", fromlist=["x"]).Perturbation()))
        sim.reset(seed, [Placement(0.0, 0.0, 0.0)])
        for k in range(100):
            q = STAND_POSE_RAD.copy()
            q[nao.JOINT_INDEX["LShoulderPitch"]] = 0.5 * np.sin(k / 10)
            frames = sim.step([_cmd(q=q)])
        return sim.data.qpos.copy(), frames[0].gyro_radps

    a, b, c = run(5), run(5), run(6)
    assert np.array_equal(a[0], b[0]) and np.array_equal(a[1], b[1])
    assert not np.array_equal(a[0], c[0])


def test_bad_input_is_refused_with_the_value_named(sim):
    with pytest.raises(ValueError, match="outside the carpet"):
        sim.reset(0, [Placement(9.0, 0.0, 0.0)])
    sim.reset(0, [Placement(0.0, 0.0, 0.0)])
    q = STAND_POSE_RAD.copy()
    q[nao.JOINT_INDEX["LKneePitch"]] = np.nan
    with pytest.raises(ValueError, match="LKneePitch"):
        sim.step([_cmd(q=q)])
    q[nao.JOINT_INDEX["LKneePitch"]] = 3.0
    with pytest.raises(ValueError, match="3.0"):
        sim.step([_cmd(q=q)])
    with pytest.raises(KeyError, match="LKnee"):
        ActuatorCommand.from_dicts({"LKnee": 0.1})


def test_a_physics_blow_up_is_reported(sim):
    sim.reset(0, [Placement(0.0, 0.0, 0.0)])
    sim.push(0, force_n=(1e12, 0.0, 1e12), duration_s=0.05)
    with pytest.raises(PhysicsError):
        for _ in range(20):
            sim.step([_cmd()])
