"""What a policy observes: only what the robot senses and what its own motion layer knows.

    camera     uint8 (120, 160, 3): the latest image of the camera the last action chose
    camera_id  0 CameraTop, 1 CameraBottom: which camera `camera` came from
    joints     the 21 joint angles (rad, JOINT_NAMES order), clipped into the joint limits
    imu        accelerometer x, y, z (m/s^2), gyro x, y, z (rad/s), inertial roll, pitch (rad)
    fsr        the eight foot pressures (N), LFsrFL .. RFsrRR
    odometry   the motion layer's own dead reckoning x_m, y_m (within +-100 m), theta_rad
               (wrapped to [-pi, pi]), never ground truth: the robot knows how far it walked,
               and the paper's automaton needs it
    motion     what the motion layer is doing, an index into MOTION_STATES: a policy must know
               that the robot is lying or getting up (the get-up runs on its own)

The skills environment has all of these; the joints environment (no motion layer) has no
`odometry` and `motion`. Nothing here comes from `Simulation.truth()`.
"""

from __future__ import annotations

import math

import numpy as np
from gymnasium import spaces

from robotstadium import nao
from robotstadium.representations import MotionStatus, SensorFrame
from robotstadium.geometry import wrap_rad

MOTION_STATES = ("stand", "walk", "kick", "falling", "fallen_front", "fallen_back", "getting_up")
CAMERA_IDS = nao.CAMERA_NAMES  # the index is the camera's id
IMAGE_SHAPE = (nao.CAMERA_HEIGHT_PX, nao.CAMERA_WIDTH_PX, 3)

_JOINT_LOW = nao.JOINT_LOWER_RAD.astype(np.float32)
_JOINT_HIGH = nao.JOINT_UPPER_RAD.astype(np.float32)
#: dead reckoning drifts but stays far inside this within an episode; the heading is wrapped
_ODOMETRY_HIGH = np.array([100.0, 100.0, math.pi], np.float32)
_IMU_HIGH = np.array([nao.ACCELEROMETER_RANGE_MPS2] * 3 + [nao.GYRO_RANGE_RADPS] * 3 + [math.pi] * 2, np.float32)


def motion_state(status: MotionStatus) -> str:
    """The engine's status as one of MOTION_STATES."""
    if status.motion.startswith("get_up"):
        return "getting_up"
    if status.motion == "falling" or status.fallen == "falling":
        return "falling"
    if status.motion == "fallen" or status.fallen in ("fallen_front", "fallen_back"):
        return status.fallen if status.fallen in ("fallen_front", "fallen_back") else "falling"
    if status.motion.startswith("kick"):
        return "kick"
    return "walk" if status.motion == "walk" else "stand"


def observation_space(skills: bool = True, camera: bool = True) -> spaces.Dict:
    parts: dict[str, spaces.Space] = {}
    if camera:
        parts["camera"] = spaces.Box(0, 255, IMAGE_SHAPE, np.uint8)
        parts["camera_id"] = spaces.Discrete(len(CAMERA_IDS))
    parts["joints"] = spaces.Box(_JOINT_LOW, _JOINT_HIGH, dtype=np.float32)
    parts["imu"] = spaces.Box(-_IMU_HIGH, _IMU_HIGH, dtype=np.float32)
    parts["fsr"] = spaces.Box(0.0, nao.FSR_MAX_N, (len(nao.FSR_NAMES),), np.float32)
    if skills:
        parts["odometry"] = spaces.Box(-_ODOMETRY_HIGH, _ODOMETRY_HIGH, dtype=np.float32)
        parts["motion"] = spaces.Discrete(len(MOTION_STATES))
    return spaces.Dict(parts)


class ObservationBuilder:
    """Keeps the last image of each camera: a camera delivers at its own rate, the obs keeps the
    newest frame of the chosen camera (black until that camera delivered its first)."""

    def __init__(self, skills: bool = True, camera: bool = True) -> None:
        self.skills, self.camera = skills, camera
        self.reset()

    def reset(self) -> None:
        self._images = {name: np.zeros(IMAGE_SHAPE, np.uint8) for name in CAMERA_IDS}

    def put_image(self, camera: str, pixels_rgb: np.ndarray) -> None:
        self._images[camera] = pixels_rgb

    def take_images(self, frame: SensorFrame) -> None:
        for name, image in frame.images.items():
            self._images[name] = image.pixels_rgb

    def build(self, frame: SensorFrame, camera: str, status: MotionStatus | None = None) -> dict:
        self.take_images(frame)
        obs: dict = {}
        if self.camera:
            obs["camera"] = np.array(self._images[camera], dtype=np.uint8, copy=True)
            obs["camera_id"] = np.int64(CAMERA_IDS.index(camera))
        obs["joints"] = np.clip(np.asarray(frame.joint_angles_rad, np.float32), _JOINT_LOW, _JOINT_HIGH)
        imu = np.concatenate([frame.accelerometer_mps2, frame.gyro_radps, [frame.inertial_roll_rad, frame.inertial_pitch_rad]])
        obs["imu"] = np.clip(imu.astype(np.float32), -_IMU_HIGH, _IMU_HIGH)
        obs["fsr"] = np.clip(np.asarray(frame.foot_pressure_n, np.float32), 0.0, nao.FSR_MAX_N)
        if self.skills:
            status = status or MotionStatus(motion="stand", done=True)
            odo = status.odometry
            heading = wrap_rad(odo.theta_rad)
            obs["odometry"] = np.clip(np.array([odo.x_m, odo.y_m, heading], np.float32), -_ODOMETRY_HIGH, _ODOMETRY_HIGH)
            obs["motion"] = np.int64(MOTION_STATES.index(motion_state(status)))
        return obs


__all__ = ["MOTION_STATES", "CAMERA_IDS", "IMAGE_SHAPE", "observation_space", "ObservationBuilder", "motion_state"]
