"""Where the camera is and where its pixels look: the one geometry interface the detectors use.

A thin adapter over the localization stage's camera geometry
(`robotstadium.localization.camera_geometry`), which owns the camera pose from the joint angles
and the inertial unit. The detectors talk to `CameraView` only, so the geometry behind it can be
changed in one place.

Robot frame: origin on the ground below the torso, x forward, y left, z up.
Image coordinates: pixel centres at integer indices (column i is x = i), principal point at the
image centre, as camera_geometry defines them.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np

from robotstadium.localization import camera_geometry as geo
from robotstadium.representations import CameraImage


@dataclass(frozen=True, eq=False)
class CameraView:
    """A camera pose with the pixel <-> ray <-> ground operations the detectors need."""

    pose: geo.CameraPose

    @property
    def focal_px(self) -> float:
        return self.pose.focal_px

    @property
    def position_m(self) -> np.ndarray:
        return self.pose.position_m

    def ray(self, u_px: float, v_px: float) -> np.ndarray:
        """Unit direction (robot frame) of the ray through image point (u, v)."""
        return geo.pixel_to_ray(self.pose, u_px, v_px)

    def bearing_rad(self, u_px: float, v_px: float) -> float:
        """Azimuth of the ray through (u, v) from the camera centre, CCW from the robot's x."""
        return geo.pixel_bearing_rad(self.pose, u_px, v_px)

    def intersect_height(self, u_px: float, v_px: float, height_m: float = 0.0) -> np.ndarray | None:
        """Robot-frame point where the ray through (u, v) meets z = height_m (None: never)."""
        return geo.pixel_to_ground(self.pose, u_px, v_px, height_m)

    def project(self, point_m) -> tuple[float, float] | None:
        """Image point of a robot-frame point (may lie outside the image); None when behind."""
        return geo.point_to_pixel(self.pose, point_m)

    def horizon_row_px(self, u_px: float) -> float | None:
        """Row of the horizon at column u: where points at the camera's own height appear.

        The goal-post band follows this line. A vertical post crosses the camera's height
        (about 0.5 m; posts are 0.9 m tall) whatever the head pitch, so this is the paper's
        image-centre band when the head is level, and still finds posts when the head is not.
        """
        return geo.horizon_y_px(self.pose, u_px)

    def distance_to_camera_m(self, point_m) -> float:
        return float(np.linalg.norm(np.asarray(point_m, dtype=float) - self.pose.position_m))

    def ground_distance_m(self, point_m) -> float:
        """Horizontal distance of a robot-frame point from the robot origin."""
        return math.hypot(float(point_m[0]), float(point_m[1]))


def camera_view(image: CameraImage, inertial_roll_rad: float = 0.0, inertial_pitch_rad: float = 0.0) -> CameraView:
    """The view of `image`'s camera from the joint angles it was taken with and the torso's tilt."""
    q = np.ascontiguousarray(image.joint_angles_rad, dtype=float)
    return _cached_view(q.tobytes(), float(inertial_roll_rad), float(inertial_pitch_rad), image.camera,
                        image.width_px, image.height_px, float(image.hfov_rad))


# The forward kinematics behind a camera pose cost about a millisecond; the same image's pose is
# asked for by several stages of one tick, so the last few are kept.
@functools.lru_cache(maxsize=8)
def _cached_view(q_bytes: bytes, roll: float, pitch: float, camera: str, width: int, height: int, hfov: float) -> CameraView:
    q = np.frombuffer(q_bytes, dtype=float)
    pose = geo.camera_pose(q, roll, pitch, camera, width, height)
    if abs(pose.hfov_rad - hfov) > 1e-12:
        pose = geo.CameraPose(pose.camera, pose.position_m, pose.rotation, pose.width_px, pose.height_px, hfov)
    return CameraView(pose)
