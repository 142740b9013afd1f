"""Where a camera is and where it looks, from the robot's own joint angles and inertial unit.

Robot frame: origin on the ground under the torso origin, x along the torso's heading projected on
the ground, y left, z up. The torso's tilt comes from the inertial unit (roll about x, then pitch
about y, yaw removed: R = Ry(pitch) Rx(roll)); its height comes from the legs, the support sole
being the lower sole once the body is turned into that gravity-aligned frame. Using the IMU for the
tilt and the legs for the height is what a real Nao can do: the joints know nothing of how the
feet meet the ground, the IMU knows nothing of how high the torso is.

Image convention: pinhole camera, square pixels, x to the right, y down, pixel centres at integer
indices, principal point at the exact image centre ((w - 1) / 2, (h - 1) / 2), which is where an
OpenGL renderer (MuJoCo) puts it. Camera frame: x along the optical axis, y left, z up.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from robotstadium import kinematics, nao


@dataclass(frozen=True, eq=False)
class CameraPose:
    """A camera in the robot frame, plus the intrinsics needed to map pixels to rays."""

    camera: str
    position_m: np.ndarray  # (3,) camera centre in the robot frame; position_m[2] is the height
    rotation: np.ndarray  # (3, 3) camera axes (columns) in the robot frame
    width_px: int = nao.CAMERA_WIDTH_PX
    height_px: int = nao.CAMERA_HEIGHT_PX
    hfov_rad: float = nao.CAMERA_HFOV_RAD

    @property
    def height_m(self) -> float:
        return float(self.position_m[2])

    @property
    def focal_px(self) -> float:
        return (self.width_px / 2.0) / math.tan(self.hfov_rad / 2.0)

    @property
    def centre_px(self) -> tuple[float, float]:
        return ((self.width_px - 1) / 2.0, (self.height_px - 1) / 2.0)

    def with_image_size(self, width_px: int, height_px: int) -> "CameraPose":
        return CameraPose(self.camera, self.position_m, self.rotation, width_px, height_px, self.hfov_rad)


def tilt_rotation(roll_rad: float, pitch_rad: float) -> np.ndarray:
    """Torso orientation in the gravity-aligned, yaw-free frame: Ry(pitch) @ Rx(roll)."""
    cr, sr, cp, sp = math.cos(roll_rad), math.sin(roll_rad), math.cos(pitch_rad), math.sin(pitch_rad)
    return np.array([[cp, sp * sr, sp * cr], [0.0, cr, -sr], [-sp, cp * sr, cp * cr]])


# Only the head and the legs matter here: walking just these chains (not the arms, and once,
# not once per query) keeps the camera pose cheap enough for every frame.
_HEAD_CHAIN = tuple(nao.JOINTS[n] for n in nao.HEAD)
_LEG_CHAINS = {
    "left": tuple(nao.JOINTS[n] for n in nao.LEFT_LEG),
    "right": (nao.R_HIP_YAW_PITCH,) + tuple(nao.JOINTS[n] for n in nao.RIGHT_LEG[1:]),
}


def _rodrigues_terms(axis) -> tuple[np.ndarray, np.ndarray]:
    a = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    k = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return k, k @ k


#: per joint: angle index (RHipYawPitch is driven by LHipYawPitch), offset, Rodrigues terms
_STEPS = {
    j.name: (nao.JOINT_INDEX["LHipYawPitch" if j.name == "RHipYawPitch" else j.name],
             np.asarray(nao.JOINT_OFFSETS_M[j.name], dtype=float), *_rodrigues_terms(j.axis))
    for j in _HEAD_CHAIN + _LEG_CHAINS["left"] + _LEG_CHAINS["right"]
}
_EYE3 = np.eye(3)


def _chain_end(joint_angles_rad: np.ndarray, chain, tip_m) -> tuple[np.ndarray, np.ndarray]:
    """Rotation and position, in the torso frame, of a point fixed in a chain's last link."""
    rotation, position = _EYE3, np.zeros(3)
    for j in chain:
        index, offset, k, k2 = _STEPS[j.name]
        angle = float(joint_angles_rad[index])
        position = position + rotation @ offset
        rotation = rotation @ (_EYE3 + math.sin(angle) * k + (1.0 - math.cos(angle)) * k2)
    return rotation, position + rotation @ np.asarray(tip_m, dtype=float)


def torso_height_m(joint_angles_rad: np.ndarray, inertial_roll_rad: float = 0.0, inertial_pitch_rad: float = 0.0) -> float:
    """Height of the torso origin above the ground, standing on the lower sole."""
    tilt = tilt_rotation(inertial_roll_rad, inertial_pitch_rad)
    q = np.asarray(joint_angles_rad, dtype=float)
    soles_z = [float((tilt @ _chain_end(q, chain, (0.0, 0.0, -nao.FOOT_HEIGHT_M))[1])[2]) for chain in _LEG_CHAINS.values()]
    return -min(soles_z)


def camera_pose(
    joint_angles_rad: np.ndarray,
    inertial_roll_rad: float = 0.0,
    inertial_pitch_rad: float = 0.0,
    camera: str = "CameraTop",
    width_px: int = nao.CAMERA_WIDTH_PX,
    height_px: int = nao.CAMERA_HEIGHT_PX,
) -> CameraPose:
    """The camera's position (height = position_m[2]) and orientation in the robot frame."""
    if camera not in nao.CAMERA_OFFSETS_M:
        raise ValueError(f"unknown camera {camera!r} (known: {', '.join(nao.CAMERA_NAMES)})")
    q = np.asarray(joint_angles_rad, dtype=float)
    if q.shape != (nao.JOINT_COUNT,):
        raise ValueError(f"joint_angles_rad must have shape ({nao.JOINT_COUNT},), got {q.shape}")
    tilt = tilt_rotation(inertial_roll_rad, inertial_pitch_rad)
    head_rotation, cam_position = _chain_end(q, _HEAD_CHAIN, nao.CAMERA_OFFSETS_M[camera])
    cam_rotation = head_rotation @ kinematics.rotation_about((0, 1, 0), nao.CAMERA_TILT_RAD[camera])
    height = torso_height_m(q, inertial_roll_rad, inertial_pitch_rad)
    position = tilt @ cam_position + np.array([0.0, 0.0, height])
    return CameraPose(camera, position, tilt @ cam_rotation, width_px, height_px)


def camera_ground_offset_m(head_yaw_rad: float, head_pitch_rad: float, camera: str = "CameraTop") -> tuple[float, float]:
    """Camera centre's (x, y) in the robot frame for an upright torso: where bearings are taken from.

    Analytic (neck straight above the torso origin), so filters can afford it per percept; it
    ignores the few millimetres that torso tilt adds.
    """
    cx, _, cz = nao.CAMERA_OFFSETS_M[camera]
    forward = cx * math.cos(head_pitch_rad) + cz * math.sin(head_pitch_rad)
    return forward * math.cos(head_yaw_rad), forward * math.sin(head_yaw_rad)


# --- pixels <-> rays ---------------------------------------------------------------------------
def pixel_to_ray_camera(pose: CameraPose, image_x_px: float, image_y_px: float) -> np.ndarray:
    """Unit ray in the camera frame (x forward, y left, z up) through a pixel."""
    u0, v0 = pose.centre_px
    ray = np.array([pose.focal_px, u0 - image_x_px, v0 - image_y_px], dtype=float)
    return ray / np.linalg.norm(ray)


def pixel_to_ray(pose: CameraPose, image_x_px: float, image_y_px: float) -> np.ndarray:
    """Unit ray in the robot frame through a pixel (from pose.position_m)."""
    return pose.rotation @ pixel_to_ray_camera(pose, image_x_px, image_y_px)


def camera_point_to_pixel(pose: CameraPose, point_camera_m: np.ndarray) -> tuple[float, float] | None:
    """Pixel of a point in the camera frame; None when it is not in front of the camera."""
    x, y, z = (float(c) for c in point_camera_m)
    if x <= 1e-9:
        return None
    u0, v0 = pose.centre_px
    return u0 - pose.focal_px * y / x, v0 - pose.focal_px * z / x


def point_to_pixel(pose: CameraPose, point_robot_m) -> tuple[float, float] | None:
    """Pixel where a robot-frame point appears (may lie outside the image); None if behind."""
    local = pose.rotation.T @ (np.asarray(point_robot_m, dtype=float) - pose.position_m)
    return camera_point_to_pixel(pose, local)


def in_image(pose: CameraPose, pixel: tuple[float, float] | None, margin_px: float = 0.0) -> bool:
    """Whether a pixel lies inside the image (pixel centres span -0.5 .. w - 0.5)."""
    if pixel is None:
        return False
    u, v = pixel
    return -0.5 + margin_px <= u <= pose.width_px - 0.5 - margin_px and -0.5 + margin_px <= v <= pose.height_px - 0.5 - margin_px


def ray_to_plane(pose: CameraPose, ray_robot: np.ndarray, plane_z_m: float = 0.0) -> np.ndarray | None:
    """Where a robot-frame ray from the camera meets the horizontal plane z = plane_z_m."""
    dz = float(ray_robot[2])
    drop = plane_z_m - pose.height_m
    if abs(dz) < 1e-9 or drop / dz <= 0.0:
        return None  # parallel to the plane, or pointing away from it (above the horizon)
    return pose.position_m + (drop / dz) * np.asarray(ray_robot, dtype=float)


def pixel_to_ground(pose: CameraPose, image_x_px: float, image_y_px: float, plane_z_m: float = 0.0) -> np.ndarray | None:
    """Robot-frame point (x, y, plane_z) seen at a pixel; plane_z = ball radius for a ball centre."""
    return ray_to_plane(pose, pixel_to_ray(pose, image_x_px, image_y_px), plane_z_m)


def ground_to_pixel(pose: CameraPose, x_m: float, y_m: float, z_m: float = 0.0) -> tuple[float, float] | None:
    """Pixel of a robot-frame ground point (or of a point at height z_m)."""
    return point_to_pixel(pose, (x_m, y_m, z_m))


def pixel_bearing_rad(pose: CameraPose, image_x_px: float, image_y_px: float | None = None) -> float:
    """Azimuth (CCW from the robot's x) of the ray through a pixel, seen from the camera centre.

    For a vertical post this is the post's bearing from the camera's foot point whatever the row,
    provided the row is one where the post is seen; the default row is the image centre, where
    the paper's scan band lies. Filters add camera_ground_offset_m to use it from the robot origin.
    """
    if image_y_px is None:
        image_y_px = pose.centre_px[1]
    ray = pixel_to_ray(pose, image_x_px, image_y_px)
    return math.atan2(float(ray[1]), float(ray[0]))


def horizon_y_px(pose: CameraPose, image_x_px: float | None = None) -> float | None:
    """Image row of the horizon at a column (None when the camera looks straight up or down)."""
    if image_x_px is None:
        image_x_px = pose.centre_px[0]
    # the horizon is the image of far points: directions d with d_z = 0 in the robot frame
    r = pose.rotation
    u0, v0 = pose.centre_px
    a = u0 - image_x_px
    # ray_robot_z = r[2,0] f + r[2,1] a + r[2,2] (v0 - v) = 0
    if abs(r[2, 2]) < 1e-9:
        return None
    return v0 + (r[2, 0] * pose.focal_px + r[2, 1] * a) / r[2, 2]
