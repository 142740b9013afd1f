"""The Nao V3.3 (RoboCup edition H21) as published: names, link offsets, joints, masses, sensors.

This is the robot's own description of its body. The stadium builds the physical model from it and
the player's kinematics use it, exactly as a real Nao's software knows its own dimensions. It holds
no simulator state and imports nothing from the stadium.

Aldebaran convention: x forward, y left, z up; zero pose = legs straight, arms forward.
Lengths in metres, angles in radians, masses in kg.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

MM = 1e-3
DEG = math.pi / 180.0

# --- link offsets (m) -------------------------------------------------------------------------
NECK_OFFSET_Z_M = 126.5 * MM
SHOULDER_OFFSET_Y_M = 98.0 * MM
SHOULDER_OFFSET_Z_M = 100.0 * MM
UPPER_ARM_LENGTH_M = 105.0 * MM
ELBOW_OFFSET_Y_M = 15.0 * MM
LOWER_ARM_LENGTH_M = 55.95 * MM
HAND_OFFSET_X_M = 57.75 * MM
HIP_OFFSET_Z_M = 85.0 * MM
HIP_OFFSET_Y_M = 50.0 * MM
THIGH_LENGTH_M = 100.0 * MM
TIBIA_LENGTH_M = 102.9 * MM
FOOT_HEIGHT_M = 45.19 * MM
SOLE_LENGTH_M = 0.15
SOLE_WIDTH_M = 0.08
SOLE_CENTER_X_M = 0.02  # sole centre ahead of the ankle
TORSO_HEIGHT_ZERO_POSE_M = HIP_OFFSET_Z_M + THIGH_LENGTH_M + TIBIA_LENGTH_M + FOOT_HEIGHT_M

# --- joints -----------------------------------------------------------------------------------
SQRT_HALF = math.sqrt(0.5)


@dataclass(frozen=True)
class JointSpec:
    name: str
    parent_link: str
    link: str
    axis: tuple[float, float, float]
    lower_rad: float
    upper_rad: float
    max_speed_radps: float
    max_torque_nm: float


def _j(name, parent, link, axis, lo_deg, hi_deg, speed, torque) -> JointSpec:
    return JointSpec(name, parent, link, axis, lo_deg * DEG, hi_deg * DEG, speed, torque)


# Torques: geared stall torque per SPEC section 3 (leg roll and hip yaw-pitch ~12, leg pitch ~7.8,
# arms and head 2.3-2.6). The right-side roll limits are the mirror of the left (axes kept equal,
# limits mirrored, as Aldebaran does). The right HipYawPitch axis is the mirror image of the
# left one, (0, +0.7071, +0.7071), so that equal angles move both legs symmetrically.
_JOINTS: tuple[JointSpec, ...] = (
    _j("HeadYaw", "torso", "neck", (0, 0, 1), -119.5, 119.5, 8.27, 2.5),
    _j("HeadPitch", "neck", "head", (0, 1, 0), -38.5, 29.5, 7.19, 2.5),
    _j("LShoulderPitch", "torso", "LShoulder", (0, 1, 0), -119.5, 119.5, 8.27, 2.6),
    _j("LShoulderRoll", "LShoulder", "LBicep", (0, 0, 1), -18.0, 76.0, 7.19, 2.3),
    _j("LElbowYaw", "LBicep", "LElbow", (1, 0, 0), -119.5, 119.5, 8.27, 2.6),
    _j("LElbowRoll", "LElbow", "LForeArm", (0, 0, 1), -88.5, -2.0, 7.19, 2.3),
    _j("LHipYawPitch", "torso", "LPelvis", (0, SQRT_HALF, -SQRT_HALF), -65.62, 42.44, 4.16, 12.0),
    _j("LHipRoll", "LPelvis", "LHip", (1, 0, 0), -21.74, 45.29, 4.16, 12.0),
    _j("LHipPitch", "LHip", "LThigh", (0, 1, 0), -88.0, 27.73, 6.40, 7.8),
    _j("LKneePitch", "LThigh", "LTibia", (0, 1, 0), -5.29, 121.04, 6.40, 7.8),
    _j("LAnklePitch", "LTibia", "LAnkle", (0, 1, 0), -68.15, 52.86, 6.40, 7.8),
    _j("LAnkleRoll", "LAnkle", "LFoot", (1, 0, 0), -22.79, 44.06, 4.16, 12.0),
    _j("RHipRoll", "RPelvis", "RHip", (1, 0, 0), -45.29, 21.74, 4.16, 12.0),
    _j("RHipPitch", "RHip", "RThigh", (0, 1, 0), -88.0, 27.73, 6.40, 7.8),
    _j("RKneePitch", "RThigh", "RTibia", (0, 1, 0), -5.29, 121.04, 6.40, 7.8),
    _j("RAnklePitch", "RTibia", "RAnkle", (0, 1, 0), -68.15, 52.86, 6.40, 7.8),
    _j("RAnkleRoll", "RAnkle", "RFoot", (1, 0, 0), -44.06, 22.79, 4.16, 12.0),
    _j("RShoulderPitch", "torso", "RShoulder", (0, 1, 0), -119.5, 119.5, 8.27, 2.6),
    _j("RShoulderRoll", "RShoulder", "RBicep", (0, 0, 1), -76.0, 18.0, 7.19, 2.3),
    _j("RElbowYaw", "RBicep", "RElbow", (1, 0, 0), -119.5, 119.5, 8.27, 2.6),
    _j("RElbowRoll", "RElbow", "RForeArm", (0, 0, 1), 2.0, 88.5, 7.19, 2.3),
)
# The slaved joint: physically present, driven by the LHipYawPitch motor through a constraint.
R_HIP_YAW_PITCH = _j(
    "RHipYawPitch", "torso", "RPelvis", (0, SQRT_HALF, SQRT_HALF), -65.62, 42.44, 4.16, 12.0
)

JOINTS: dict[str, JointSpec] = {j.name: j for j in _JOINTS}
#: The 21 independently driven joints, in the order used by every joint array in the project.
JOINT_NAMES: tuple[str, ...] = tuple(j.name for j in _JOINTS)
JOINT_INDEX: dict[str, int] = {n: i for i, n in enumerate(JOINT_NAMES)}
JOINT_COUNT = len(JOINT_NAMES)
JOINT_LOWER_RAD = np.array([j.lower_rad for j in _JOINTS])
JOINT_UPPER_RAD = np.array([j.upper_rad for j in _JOINTS])
JOINT_MAX_SPEED_RADPS = np.array([j.max_speed_radps for j in _JOINTS])

LEFT_LEG = ("LHipYawPitch", "LHipRoll", "LHipPitch", "LKneePitch", "LAnklePitch", "LAnkleRoll")
RIGHT_LEG = ("LHipYawPitch", "RHipRoll", "RHipPitch", "RKneePitch", "RAnklePitch", "RAnkleRoll")
HEAD = ("HeadYaw", "HeadPitch")

# --- where each joint sits in its parent link (m) ---------------------------------------------
JOINT_OFFSETS_M: dict[str, tuple[float, float, float]] = {
    "HeadYaw": (0, 0, NECK_OFFSET_Z_M),
    "HeadPitch": (0, 0, 0),
    "LShoulderPitch": (0, SHOULDER_OFFSET_Y_M, SHOULDER_OFFSET_Z_M),
    "LShoulderRoll": (0, 0, 0),
    "LElbowYaw": (UPPER_ARM_LENGTH_M, ELBOW_OFFSET_Y_M, 0),
    "LElbowRoll": (0, 0, 0),
    "LHipYawPitch": (0, HIP_OFFSET_Y_M, -HIP_OFFSET_Z_M),
    "LHipRoll": (0, 0, 0),
    "LHipPitch": (0, 0, 0),
    "LKneePitch": (0, 0, -THIGH_LENGTH_M),
    "LAnklePitch": (0, 0, -TIBIA_LENGTH_M),
    "LAnkleRoll": (0, 0, 0),
}
for _name in list(JOINT_OFFSETS_M):
    _x, _y, _z = JOINT_OFFSETS_M[_name]
    _mirror = "R" + _name[1:]
    if _name.startswith("L"):
        JOINT_OFFSETS_M[_mirror] = (_x, -_y, _z)

# --- masses (kg) and centres of mass (m, in the link's joint frame), left side ----------------
_LEFT_MASSES = {
    "LShoulder": (0.0700, (-1.78, -24.96, 0.18)),
    "LBicep": (0.1231, (18.85, 5.77, 0.65)),
    "LElbow": (0.0597, (-25.6, 0.0, -0.19)),
    "LForeArm": (0.185, (65.36, 0.34, 0.0)),
    "LPelvis": (0.0712, (-7.66, -12.0, 27.17)),
    "LHip": (0.1353, (-16.49, 0.29, -4.75)),
    "LThigh": (0.398, (1.31, 2.01, -53.86)),
    "LTibia": (0.2916, (4.22, 2.52, -48.68)),
    "LAnkle": (0.1389, (1.42, 0.28, 6.38)),
    "LFoot": (0.1618, (25.4, 3.32, -32.41)),
}
LINK_MASSES: dict[str, tuple[float, tuple[float, float, float]]] = {
    "torso": (1.0395, (-4.15 * MM, 0.0, 42.58 * MM)),
    "neck": (0.0593, (0.0, 0.0, -25.56 * MM)),
    "head": (0.5207, (1.2 * MM, 0.0, 53.53 * MM)),
}
for _link, (_m, (_cx, _cy, _cz)) in _LEFT_MASSES.items():
    LINK_MASSES[_link] = (_m, (_cx * MM, _cy * MM, _cz * MM))
    LINK_MASSES["R" + _link[1:]] = (_m, (_cx * MM, -_cy * MM, _cz * MM))
TOTAL_MASS_KG = sum(m for m, _ in LINK_MASSES.values())

# --- sensors ----------------------------------------------------------------------------------
CAMERA_NAMES = ("CameraTop", "CameraBottom")
#: camera position in the head-pitch frame (m) and its downward tilt (rad)
CAMERA_OFFSETS_M = {"CameraTop": (53.9 * MM, 0.0, 67.9 * MM), "CameraBottom": (48.8 * MM, 0.0, 23.8 * MM)}
CAMERA_TILT_RAD = {"CameraTop": 0.0, "CameraBottom": 40.0 * DEG}
CAMERA_HFOV_RAD = 46.4 * DEG
CAMERA_WIDTH_PX = 160
CAMERA_HEIGHT_PX = 120
CAMERA_FPS = 30.0
#: the Nao's own control rate: one sensor frame in, one actuator command out, 100 times a second
CONTROL_PERIOD_S = 0.01

#: foot pressure sensors: (name, x, y) in the ankle-roll frame of the LEFT foot; right mirrors y.
#: Order in every pressure array: LFsrFL, LFsrFR, LFsrRL, LFsrRR, RFsrFL, RFsrFR, RFsrRL, RFsrRR.
FSR_POSITIONS_M = (("FL", 0.070, 0.025), ("FR", 0.070, -0.025), ("RL", -0.030, 0.025), ("RR", -0.030, -0.025))
FSR_NAMES = tuple(f"{side}Fsr{c}" for side in "LR" for c, _, _ in FSR_POSITIONS_M)
FSR_MAX_N = 25.0
ACCELEROMETER_RANGE_MPS2 = 2.0 * 9.81
GYRO_RANGE_RADPS = 500.0 * DEG


def vertical_fov_rad(width_px: int = CAMERA_WIDTH_PX, height_px: int = CAMERA_HEIGHT_PX) -> float:
    """Vertical field of view from the 46.4 deg horizontal one and the image aspect."""
    return 2.0 * math.atan(math.tan(CAMERA_HFOV_RAD / 2.0) * height_px / width_px)


def clamp_to_limits(angles_rad: np.ndarray) -> np.ndarray:
    """Joint angles clipped into the published limits (array in JOINT_NAMES order)."""
    return np.asarray(angles_rad).clip(JOINT_LOWER_RAD, JOINT_UPPER_RAD)  # np.clip's work, half its call's cost


def pose_from_degrees(**angles_deg: float) -> np.ndarray:
    """Joint array (JOINT_NAMES order) from name=degrees keywords; unspecified joints are 0."""
    q = np.zeros(JOINT_COUNT)
    for name, value in angles_deg.items():
        if name not in JOINT_INDEX:
            raise KeyError(f"unknown joint name {name!r}")
        q[JOINT_INDEX[name]] = value * DEG
    return q


#: The ready stance: knees bent 30 deg (SPEC 4a: stands with default contacts), arms down and
#: slightly out so that they clear the hips when the torso sways.
STAND_POSE_RAD = pose_from_degrees(
    HeadPitch=0.0,
    LShoulderPitch=90.0, RShoulderPitch=90.0,
    LShoulderRoll=10.0, RShoulderRoll=-10.0,
    LElbowYaw=-90.0, RElbowYaw=90.0,
    LElbowRoll=-30.0, RElbowRoll=30.0,
    LHipPitch=-15.0, RHipPitch=-15.0,
    LKneePitch=30.0, RKneePitch=30.0,
    LAnklePitch=-15.0, RAnklePitch=-15.0,
)
