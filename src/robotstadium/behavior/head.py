"""Where the field player points its head: sweeps to search, tracking to keep the ball in view.

Tracking sends the ball's offset from the image centre with the time of the image, so the neck
corrects from the head angles of that moment (motion.head_control). When the ball should be seen
by the other camera (near the feet only the bottom camera sees it), or a frame came without the
ball, the head is pointed at where the ball is believed to be instead.
"""

from __future__ import annotations

import math

from robotstadium import nao
from robotstadium.behavior.field_player_config import FieldPlayerConfig
from robotstadium.behavior.geometry import Point
from robotstadium.behavior.situation import BehaviorMemory, Situation
from robotstadium.representations import HeadRequest

#: camera height above the ground when standing with bent knees; a pointing aid only, the ball's
#: position itself comes from perception's exact camera geometry
CAMERA_HEIGHT_M = {"CameraTop": 0.50, "CameraBottom": 0.46}


def sweep(pitch_rad: float, camera: str = "CameraTop", elevation_step_rad: float | None = None) -> HeadRequest:
    return HeadRequest(kind="sweep", pitch_rad=pitch_rad, camera=camera, sweep_elevation_step_rad=elevation_step_rad)


def ball_sweep(c: FieldPlayerConfig) -> HeadRequest:
    """E3's sweep: the paper's (45 deg down through the bottom camera, then 30 deg up) or ours."""
    if c.ball_search == "paper":
        pitch = c.paper_ball_axis_down_rad - nao.CAMERA_TILT_RAD["CameraBottom"]
        return sweep(pitch, "CameraBottom", -c.paper_ball_elevation_step_rad)
    return sweep(c.ball_sweep_pitch_rad)


def goal_sweep(c: FieldPlayerConfig) -> HeadRequest:
    """E1's sweep, level: without body turns pass follows pass, and every pass stays level
    (the motion would look 30 deg down on every second one, where no post is seen)."""
    return sweep(c.goal_sweep_pitch_rad, elevation_step_rad=None if c.goal_search_body_turn else 0.0)


def look_at(point: Point, camera: str) -> HeadRequest:
    """Point `camera` at a ground point given in the robot frame."""
    x, y = point
    distance = max(math.hypot(x, y), 0.05)
    yaw = math.atan2(y, x)
    pitch = math.atan2(CAMERA_HEIGHT_M[camera], distance) - nao.CAMERA_TILT_RAD[camera]
    return HeadRequest(kind="fixed", yaw_rad=yaw, pitch_rad=pitch, camera=camera)


def ball_camera_for(distance_m: float, m: BehaviorMemory, c: FieldPlayerConfig) -> str:
    if m.bottom_camera_ok is False or distance_m >= c.bottom_camera_below_m:
        return "CameraTop"
    return "CameraBottom"


def _note_camera(s: Situation, m: BehaviorMemory, wanted: str, c: FieldPlayerConfig) -> None:
    """A player that never delivers the bottom camera when asked: fall back to the top one."""
    if wanted != "CameraBottom" or m.bottom_camera_ok is not None or not s.frame_arrived:
        return
    if m.bottom_asked_since_s is None:
        m.bottom_asked_since_s = s.time_s
    elif s.time_s - m.bottom_asked_since_s > c.camera_switch_timeout_s:
        m.bottom_camera_ok = False


def follow_ball(s: Situation, m: BehaviorMemory, c: FieldPlayerConfig) -> HeadRequest:
    """Keep the ball in view; between camera frames repeat the last head request unchanged."""
    if not s.frame_arrived:
        return m.last_head
    if s.ball_rel is None:
        request = HeadRequest(kind="keep", camera=m.last_head.camera)
    else:
        wanted = ball_camera_for(math.hypot(*s.ball_rel), m, c)
        _note_camera(s, m, wanted, c)
        p = s.ball_percept
        if p is not None and s.ball_camera == wanted:
            # Pixel centres at integer indices: the image centre is ((w - 1) / 2, (h - 1) / 2).
            half_w, half_h = c.image_width_px / 2.0, c.image_height_px / 2.0
            request = HeadRequest(kind="track", target_image_x=(p.image_x_px - (half_w - 0.5)) / half_w,
                                  target_image_y=(p.image_y_px - (half_h - 0.5)) / half_h, camera=wanted,
                                  target_image_time_s=s.frame_time_s)
        else:
            request = look_at(s.ball_rel, wanted)
    m.last_head = request
    return request
