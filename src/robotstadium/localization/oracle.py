"""OraclePerceptProvider: Percepts from ground truth plus configurable noise .

For testing the behaviour and the filters without vision. It is never the default: the player
uses it only when a configuration names it. It is given the truth as plain numbers by its caller
(a test, a benchmark) and never imports the stadium itself.

It reports what the paper's vision reports, with its limits: a post only where it crosses the
scan band at the image's centre row, a beacon when its middle segment is in the image (it is
lower than the camera: a level head's band passes above it), a distance only when the foot is
in the image, the ball when its centre is in the image and close enough. Robots hiding landmarks are not
modelled.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from robotstadium import nao
from robotstadium.field import DEFAULT_FIELD, FieldConfig
from robotstadium.localization import camera_geometry as cg
from robotstadium.localization.frames import field_to_robot
from robotstadium.localization.landmarks import Landmark, field_landmarks
from robotstadium.representations import BallPercept, BeaconPercept, GoalPostPercept, Percepts, RobotPose


@dataclass(frozen=True)
class OracleConfig:
    camera: str = "CameraTop"
    width_px: int = nao.CAMERA_WIDTH_PX
    height_px: int = nao.CAMERA_HEIGHT_PX
    bearing_std_rad: float = math.radians(1.5)
    distance_std_rel: float = 0.05
    ball_distance_std_rel: float = 0.03
    detection_probability: float = 1.0
    side_known_probability: float = 1.0  # otherwise the post's side is "unknown"
    #: per frame: a post of either colour at a random column (a shirt, a beacon's segment read as
    #: a post), and a ball on a random ground pixel (a robot's orange part, a reflection)
    false_post_probability: float = 0.0
    false_ball_probability: float = 0.0
    max_landmark_distance_m: float = 7.0
    max_ball_distance_m: float = 4.0
    band_half_height_px: float = 4.0  # the scan band, 5-11 pixels high at the image centre


def head_joint_angles(head_yaw_rad: float, head_pitch_rad: float, base: np.ndarray | None = None) -> np.ndarray:
    """Joint angles (JOINT_NAMES order) with the head set; the body from `base` or straight."""
    q = np.zeros(nao.JOINT_COUNT) if base is None else np.array(base, dtype=float)
    q[nao.JOINT_INDEX["HeadYaw"]] = head_yaw_rad
    q[nao.JOINT_INDEX["HeadPitch"]] = head_pitch_rad
    return q


def to_robot_frame(robot_xy_theta: tuple[float, float, float], x_m: float, y_m: float) -> tuple[float, float]:
    return field_to_robot(RobotPose(*robot_xy_theta), x_m, y_m)


class OraclePerceptProvider:
    """Seeded: the same truth and seed give the same percepts."""

    def __init__(self, config: OracleConfig = OracleConfig(), field_config: FieldConfig = DEFAULT_FIELD, seed: int = 0) -> None:
        self.config = config
        self.field = field_config
        self._marks = field_landmarks(field_config)
        self._rng = np.random.default_rng(seed)

    def percepts(
        self,
        time_s: float,
        robot_xy_theta: tuple[float, float, float],
        joint_angles_rad: np.ndarray,
        ball_xy_m: tuple[float, float] | None = None,
        inertial_roll_rad: float = 0.0,
        inertial_pitch_rad: float = 0.0,
    ) -> Percepts:
        cfg = self.config
        pose = cg.camera_pose(joint_angles_rad, inertial_roll_rad, inertial_pitch_rad, cfg.camera, cfg.width_px, cfg.height_px)
        posts, beacons = [], []
        for mark in self._marks.values():
            seen = self._landmark(pose, robot_xy_theta, mark)
            if seen is None:
                continue
            u, bearing, distance = seen
            if mark.kind == "post":
                side = mark.side if self._rng.random() < cfg.side_known_probability else "unknown"
                posts.append(GoalPostPercept(mark.colour, side, bearing, u, distance))
            else:
                beacons.append(BeaconPercept(mark.name, bearing, u, distance))
        ball = None if ball_xy_m is None else self._ball(pose, robot_xy_theta, ball_xy_m)
        if self._rng.random() < cfg.false_post_probability:
            u = self._rng.uniform(0, pose.width_px - 1)
            colour, side = self._rng.choice(["yellow", "blue"]), self._rng.choice(["left", "right", "unknown"])
            posts.append(GoalPostPercept(str(colour), str(side), cg.pixel_bearing_rad(pose, u), u))
        if self._rng.random() < cfg.false_ball_probability:
            ball = self._false_ball(pose) or ball
        yaw = float(joint_angles_rad[nao.JOINT_INDEX["HeadYaw"]])
        pitch = float(joint_angles_rad[nao.JOINT_INDEX["HeadPitch"]])
        return Percepts(time_s, cfg.camera, tuple(posts), tuple(beacons), ball, yaw, pitch, view=pose)

    def _landmark(self, pose: cg.CameraPose, robot, mark: Landmark):
        """(image x, bearing, distance or None) of a pole crossing the scan band, else None."""
        cfg = self.config
        lx, ly = to_robot_frame(robot, mark.x_m, mark.y_m)
        if math.hypot(lx, ly) > cfg.max_landmark_distance_m or self._rng.random() > cfg.detection_probability:
            return None
        foot = cg.point_to_pixel(pose, (lx, ly, 0.0))
        top = cg.point_to_pixel(pose, (lx, ly, mark.height_m))
        if foot is None or top is None:
            return None
        if mark.kind == "beacon":
            middle = cg.point_to_pixel(pose, (lx, ly, mark.height_m / 2))
            if not cg.in_image(pose, middle):
                return None
            u = middle[0]
        else:
            v0 = pose.centre_px[1]
            lo, hi = sorted((foot[1], top[1]))
            if not (lo <= v0 + cfg.band_half_height_px and hi >= v0 - cfg.band_half_height_px):
                return None
            t = 0.5 if abs(foot[1] - top[1]) < 1e-9 else float(np.clip((v0 - foot[1]) / (top[1] - foot[1]), 0.0, 1.0))
            u = foot[0] + t * (top[0] - foot[0])
            if not -0.5 <= u <= pose.width_px - 0.5:
                return None
        bearing = math.atan2(ly - pose.position_m[1], lx - pose.position_m[0]) + self._rng.normal(0.0, cfg.bearing_std_rad)
        distance = None
        if cg.in_image(pose, foot):
            distance = math.hypot(lx, ly) * (1.0 + self._rng.normal(0.0, cfg.distance_std_rel))
        return float(u), float(bearing), distance

    def _false_ball(self, pose: cg.CameraPose) -> BallPercept | None:
        u, v = self._rng.uniform(0, pose.width_px - 1), self._rng.uniform(0, pose.height_px - 1)
        ground = cg.pixel_to_ground(pose, u, v, self.field.ball.radius_m)
        if ground is None:
            return None
        return BallPercept(float(ground[0]), float(ground[1]), u, v, 3.0, math.atan2(ground[1], ground[0]))

    def _ball(self, pose: cg.CameraPose, robot, ball_xy_m) -> BallPercept | None:
        cfg = self.config
        radius = self.field.ball.radius_m
        bx, by = to_robot_frame(robot, *ball_xy_m)
        distance = math.hypot(bx, by)
        if distance > cfg.max_ball_distance_m or self._rng.random() > cfg.detection_probability:
            return None
        pixel = cg.point_to_pixel(pose, (bx, by, radius))
        if not cg.in_image(pose, pixel):
            return None
        depth = float((pose.rotation.T @ (np.array([bx, by, radius]) - pose.position_m))[0])
        noisy_d = distance * (1.0 + self._rng.normal(0.0, cfg.ball_distance_std_rel))
        bearing = math.atan2(by, bx) + self._rng.normal(0.0, cfg.bearing_std_rad)
        return BallPercept(
            noisy_d * math.cos(bearing), noisy_d * math.sin(bearing), pixel[0], pixel[1],
            pose.focal_px * radius / depth, bearing,
        )
