"""Camera pose from joints + IMU, and the pixel <-> ray <-> ground round trips."""

from __future__ import annotations

import math

import numpy as np
import pytest

from robotstadium import kinematics, nao
from robotstadium.localization import camera_geometry as cg


def _angles(**named: float) -> np.ndarray:
    q = np.zeros(nao.JOINT_COUNT)
    for name, value in named.items():
        q[nao.JOINT_INDEX[name]] = value
    return q


def _crouch(knee_rad: float = 0.6, **extra: float) -> np.ndarray:
    legs = {}
    for s in "LR":
        legs[f"{s}HipPitch"] = -knee_rad / 2
        legs[f"{s}KneePitch"] = knee_rad
        legs[f"{s}AnklePitch"] = -knee_rad / 2
    return _angles(**legs, **extra)


def test_zero_pose_top_camera_height_is_0527():
    pose = cg.camera_pose(np.zeros(nao.JOINT_COUNT), 0.0, 0.0, "CameraTop")
    assert pose.height_m == pytest.approx(0.5275, abs=0.001)
    # straight ahead, level: the optical axis is the robot's x axis
    np.testing.assert_allclose(pose.rotation[:, 0], [1, 0, 0], atol=1e-12)
    bottom = cg.camera_pose(np.zeros(nao.JOINT_COUNT), 0.0, 0.0, "CameraBottom")
    assert bottom.height_m == pytest.approx(0.333 + 0.1265 + 0.0238, abs=0.001)
    assert bottom.rotation[2, 0] == pytest.approx(-math.sin(math.radians(40)), abs=1e-9)


def test_bent_knees_lower_the_camera_and_torso_pitch_tilts_it():
    straight = cg.camera_pose(np.zeros(nao.JOINT_COUNT)).height_m
    crouched = cg.camera_pose(_crouch(0.8)).height_m
    drop = (nao.THIGH_LENGTH_M + nao.TIBIA_LENGTH_M) * (1 - math.cos(0.4))  # both shanks at 0.4 rad
    assert straight - crouched == pytest.approx(drop, abs=1e-9)
    # the IMU reports a forward lean: the optical axis points down by that much
    leaned = cg.camera_pose(np.zeros(nao.JOINT_COUNT), 0.0, 0.1)
    assert math.asin(-leaned.rotation[2, 0]) == pytest.approx(0.1, abs=1e-9)


def test_lower_sole_is_the_support_sole():
    # left leg lifted (knee bent, hip forward): the robot stands on the straight right leg
    q = _angles(LHipPitch=-0.5, LKneePitch=1.0, LAnklePitch=-0.5)
    assert cg.torso_height_m(q) == pytest.approx(nao.TORSO_HEIGHT_ZERO_POSE_M, abs=1e-9)


def test_unknown_camera_and_bad_shape_raise():
    with pytest.raises(ValueError, match="CameraMiddle"):
        cg.camera_pose(np.zeros(nao.JOINT_COUNT), camera="CameraMiddle")
    with pytest.raises(ValueError, match="shape"):
        cg.camera_pose(np.zeros(5))


@pytest.mark.parametrize("camera", nao.CAMERA_NAMES)
@pytest.mark.parametrize("size", [(160, 120), (640, 480), (80, 60)])
def test_pixel_ground_pixel_round_trip(camera, size):
    rng = np.random.default_rng(3)
    for _ in range(20):
        q = _crouch(rng.uniform(0.0, 1.0), HeadYaw=rng.uniform(-1.5, 1.5), HeadPitch=rng.uniform(0.0, 0.5))
        pose = cg.camera_pose(q, rng.uniform(-0.05, 0.05), rng.uniform(-0.1, 0.1), camera, *size)
        u = rng.uniform(0, size[0] - 1)
        horizon = cg.horizon_y_px(pose, u)
        v = rng.uniform(max(0.0, horizon + 2.0), size[1] - 1) if horizon < size[1] - 3 else None
        if v is None:
            continue
        z = rng.choice([0.0, 0.0325])
        ground = cg.pixel_to_ground(pose, u, v, z)
        assert ground is not None and ground[2] == pytest.approx(z)
        back = cg.ground_to_pixel(pose, ground[0], ground[1], z)
        assert back == pytest.approx((u, v), abs=1e-6)


def test_ground_point_ahead_and_above_horizon():
    pose = cg.camera_pose(_angles(HeadPitch=0.4))
    pixel = cg.ground_to_pixel(pose, 1.0, 0.2)
    assert cg.in_image(pose, pixel)
    assert pixel[0] < pose.centre_px[0]  # left of the robot is left in the image
    ground = cg.pixel_to_ground(pose, *pixel)
    np.testing.assert_allclose(ground[:2], [1.0, 0.2], atol=1e-9)
    # a pixel above the horizon never meets the ground; a point behind has no pixel
    assert cg.pixel_to_ground(pose, 80, cg.horizon_y_px(pose) - 5) is None
    assert cg.ground_to_pixel(pose, -1.0, 0.0) is None


def test_bearing_of_a_vertical_post_is_independent_of_the_row():
    q = _crouch(0.5, HeadYaw=0.7, HeadPitch=0.3)
    pose = cg.camera_pose(q, 0.02, 0.05)
    post = np.array([2.0, 1.5])
    cam_xy = pose.position_m[:2]
    expected = math.atan2(post[1] - cam_xy[1], post[0] - cam_xy[0])
    for z in (0.0, 0.3, 0.6):
        u, v = cg.point_to_pixel(pose, (post[0], post[1], z))
        assert cg.pixel_bearing_rad(pose, u, v) == pytest.approx(expected, abs=1e-9)


def test_camera_ground_offset_matches_forward_kinematics():
    for yaw, pitch in [(0.0, 0.0), (1.2, 0.3), (-0.8, -0.4)]:
        pose = cg.camera_pose(_angles(HeadYaw=yaw, HeadPitch=pitch))
        assert cg.camera_ground_offset_m(yaw, pitch) == pytest.approx(tuple(pose.position_m[:2]), abs=1e-9)


def test_camera_transform_axes_are_orthonormal():
    pose = cg.camera_pose(_crouch(0.7, HeadYaw=0.3), 0.03, -0.04, "CameraBottom")
    np.testing.assert_allclose(pose.rotation.T @ pose.rotation, np.eye(3), atol=1e-12)
    assert np.linalg.det(pose.rotation) == pytest.approx(1.0)
    assert kinematics.camera_transform(np.zeros(nao.JOINT_COUNT)).shape == (4, 4)


def test_partial_chains_agree_with_the_full_forward_kinematics():
    rng = np.random.default_rng(8)
    tilt = cg.tilt_rotation(0.05, -0.08)
    np.testing.assert_allclose(tilt, kinematics.rotation_about((0, 1, 0), -0.08) @ kinematics.rotation_about((1, 0, 0), 0.05), atol=1e-12)
    for _ in range(10):
        q = rng.uniform(nao.JOINT_LOWER_RAD, nao.JOINT_UPPER_RAD) * 0.5
        for camera in nao.CAMERA_NAMES:
            full = kinematics.camera_transform(q, camera)
            soles = kinematics.sole_transforms(q)
            height = -min(float((tilt @ t[:3, 3])[2]) for t in soles.values())
            pose = cg.camera_pose(q, 0.05, -0.08, camera)
            np.testing.assert_allclose(pose.rotation, tilt @ full[:3, :3], atol=1e-12)
            np.testing.assert_allclose(pose.position_m, tilt @ full[:3, 3] + [0, 0, height], atol=1e-12)
