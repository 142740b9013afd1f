"""Camera images rendered by the stadium for the vision tests (no physics: a reset poses the robot)."""

from __future__ import annotations

import math

import numpy as np

from robotstadium.motion.poses import STAND_POSE_RAD
from robotstadium.nao import JOINT_INDEX
from robotstadium.representations import CameraImage, SensorFrame


def posed_frame(sim, x_m: float, y_m: float, theta_deg: float, ball_xy_m=(0.0, -2.6),
                head_yaw_deg: float = 0.0, head_pitch_deg: float = 0.0, camera: str = "CameraTop"):
    """(frame, image) of robot 0 standing at a pose with the given head angles."""
    from robotstadium.stadium.simulation import Placement

    q = STAND_POSE_RAD.copy()
    q[JOINT_INDEX["HeadYaw"]] = math.radians(head_yaw_deg)
    q[JOINT_INDEX["HeadPitch"]] = math.radians(head_pitch_deg)
    sim.reset(seed=0, placements=[Placement(x_m, y_m, math.radians(theta_deg))], ball_xy_m=ball_xy_m, joint_angles_rad=q)
    truth = sim.truth().robots[0]
    image = CameraImage(camera, sim.render_camera(0, camera), 0.0, q)
    frame = SensorFrame(0.0, q, np.array([0, 0, 9.81]), np.zeros(3), truth.roll_rad, truth.pitch_rad, np.zeros(8),
                        {camera: image})
    return frame, image


def to_robot(x_m: float, y_m: float, robot_x_m: float, robot_y_m: float, theta_deg: float) -> tuple[float, float]:
    th = math.radians(theta_deg)
    dx, dy = x_m - robot_x_m, y_m - robot_y_m
    return math.cos(th) * dx + math.sin(th) * dy, -math.sin(th) * dx + math.cos(th) * dy
