"""A ball taken away is noticed by its absence from images that should have shown it (T8 soon)."""

from __future__ import annotations

import math
from dataclasses import replace

from robotstadium import nao
from robotstadium.behavior.field_player_config import DEFAULT_FIELD_PLAYER
from robotstadium.behavior.field_player_guards import leave_e5
from robotstadium.behavior.inputs import BehaviorInputs
from robotstadium.behavior.situation import BehaviorMemory, observe, should_show_ball
from robotstadium.localization.camera_geometry import camera_pose, ground_to_pixel
from robotstadium.motion.poses import STAND_POSE_RAD
from robotstadium.representations import BallEstimate, BallPercept, MotionStatus, Percepts, RobotPose

C = DEFAULT_FIELD_PLAYER


def _view(yaw_deg: float = 0.0, pitch_deg: float = 15.0, camera: str = "CameraTop"):
    q = STAND_POSE_RAD.copy()
    q[nao.JOINT_INDEX["HeadYaw"]] = math.radians(yaw_deg)
    q[nao.JOINT_INDEX["HeadPitch"]] = math.radians(pitch_deg)
    return camera_pose(q, camera=camera)


def _inputs(t: float, view, ball_rel: tuple[float, float] | None) -> BehaviorInputs:
    ball = None
    if ball_rel is not None:
        u, v = ground_to_pixel(view, *ball_rel, z_m=C.ball_radius_m)
        ball = BallPercept(ball_rel[0], ball_rel[1], u, v, 6.0, math.atan2(ball_rel[1], ball_rel[0]))
    percepts = Percepts(time_s=t, camera=view.camera, ball=ball, view=view)
    return BehaviorInputs(t, percepts, RobotPose(0.0, 0.0, 0.0), BallEstimate(0.0, 0.0),
                          MotionStatus(motion="walk", done=False))


def test_a_ball_in_the_middle_of_the_image_should_be_seen_and_one_outside_should_not():
    view = _view()
    assert should_show_ball(view, (1.0, 0.0), C)
    assert not should_show_ball(view, (1.0, 1.5), C)  # 56 deg to the left: outside the 46 deg image
    assert not should_show_ball(view, (-1.0, 0.0), C)  # behind
    assert not should_show_ball(view, (0.3, 0.0), C)  # below the top camera's image at 15 deg
    assert should_show_ball(_view(pitch_deg=25.0, camera="CameraBottom"), (0.25, 0.0), C)
    assert not should_show_ball(view, (C.ball_missed_max_m + 0.5, 0.0), C)  # too far to be sure
    # beside the robot, with the head turned to it: the shoulder may hide it
    beside = _view(yaw_deg=90.0, pitch_deg=20.0, camera="CameraBottom")
    assert not should_show_ball(beside, (-0.06, 0.35), C)
    assert should_show_ball(beside, (-0.06, 0.35), replace(C, ball_missed_max_bearing_rad=math.pi))  # in the image


def test_a_ball_gone_from_where_it_should_be_is_lost_after_the_missed_time():
    memory, view, t = BehaviorMemory(), _view(), 0.0
    s = observe(_inputs(t, view, (1.0, 0.0)), memory, "E5", 0.0, C)
    assert s.ball_missed_s == 0.0 and leave_e5(s, memory, C, None) is None
    fired = None
    while fired is None and t < 3.0:  # the ball is taken away: images of the same spot, empty
        t += 1.0 / 15.0
        s = observe(_inputs(t, view, None), memory, "E5", 0.0, C)
        fired = leave_e5(s, memory, C, None)
    assert fired is not None and fired[0] == "T8"
    assert C.ball_missed_lost_s < fired[1]["missed_in_view_s"] < C.ball_missed_lost_s + 0.1
    assert t < C.ball_lost_s  # far sooner than waiting for the sighting to age


def test_looking_away_is_not_missing_the_ball():
    memory, t = BehaviorMemory(), 0.0
    observe(_inputs(t, _view(), (1.0, 0.0)), memory, "E5", 0.0, C)
    away = _view(yaw_deg=90.0)
    for _ in range(10):
        t += 0.1
        s = observe(_inputs(t, away, None), memory, "E5", 0.0, C)
        assert s.ball_missed_s == 0.0
    s = observe(_inputs(t + 0.1, _view(), (1.0, 0.0)), memory, "E5", 0.0, C)  # seen again
    assert s.ball_missed_s == 0.0 and memory.ball_missed_since_s is None
