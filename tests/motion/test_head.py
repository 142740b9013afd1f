"""The neck: sweep positions, elevation change, tracking within the joint limits (no physics)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from robotstadium import nao
from robotstadium.motion.head_control import HeadConfig, HeadController, sweep_positions_rad
from robotstadium.motion.poses import STAND_POSE_RAD
from robotstadium.representations import HeadRequest, SensorFrame

YAW, PITCH = nao.JOINTS["HeadYaw"], nao.JOINTS["HeadPitch"]


class _Neck:
    """A neck that follows its targets at the joint speed limit, 10 ms ticks."""

    def __init__(self, yaw_rad=0.0, pitch_rad=0.0):
        self.q = STAND_POSE_RAD.copy()
        self.q[nao.JOINT_INDEX["HeadYaw"]] = yaw_rad
        self.q[nao.JOINT_INDEX["HeadPitch"]] = pitch_rad
        self.t = 0.0

    def frame(self) -> SensorFrame:
        return SensorFrame(self.t, self.q.copy(), np.array([0, 0, 9.81]), np.zeros(3), 0.0, 0.0, np.zeros(8))

    def follow(self, yaw_rad, pitch_rad):
        for name, target in (("HeadYaw", yaw_rad), ("HeadPitch", pitch_rad)):
            i = nao.JOINT_INDEX[name]
            step = nao.JOINTS[name].max_speed_radps * 0.01
            self.q[i] += float(np.clip(target - self.q[i], -step, step))
        self.t += 0.01


def _run(head, neck, request, seconds):
    out = []
    for _ in range(int(round(seconds / 0.01))):
        yaw, pitch, index = head.step(neck.frame(), request, neck.t)
        assert YAW.lower_rad <= yaw <= YAW.upper_rad and PITCH.lower_rad <= pitch <= PITCH.upper_rad
        neck.follow(yaw, pitch)
        out.append((yaw, pitch, index))
    return out


def test_sweep_positions_are_40_degrees_apart_and_inside_the_limits():
    pos = sweep_positions_rad()
    assert len(pos) == 7
    steps = np.degrees(np.diff(pos))
    assert np.allclose(steps[1:-1], 40.0)
    assert all(36.0 <= s <= 40.0 + 1e-9 for s in steps)  # the ends are clamped to +-119.5 deg
    assert min(pos) >= YAW.lower_rad and max(pos) <= YAW.upper_rad
    # 46 deg images overlap when the step is 40 deg
    assert math.degrees(nao.CAMERA_HFOV_RAD) > max(steps)


def test_sweep_visits_every_position_then_changes_elevation_by_30_degrees():
    head, neck = HeadController(), _Neck(yaw_rad=math.radians(-100))
    out = _run(head, neck, HeadRequest(kind="sweep", pitch_rad=math.radians(-10)), 8.0)
    indices = [o[2] for o in out]
    assert indices == sorted(indices) and indices[-1] >= 9
    first_pass = [o for o in out if o[2] < 7]
    yaws = sorted({round(math.degrees(o[0]), 1) for o in first_pass})
    assert yaws == pytest.approx([-119.5, -80.0, -40.0, 0.0, 40.0, 80.0, 119.5])
    # started at the end nearer to the head (-100 deg), then swept the other way
    assert math.degrees(first_pass[0][0]) == pytest.approx(-119.5)
    pitches = sorted({round(math.degrees(o[1]), 1) for o in out})
    assert pitches == pytest.approx([-10.0, 20.0])
    second_pass = [o for o in out if 7 <= o[2] < 14]
    assert math.degrees(second_pass[0][1]) == pytest.approx(20.0)
    assert math.degrees(second_pass[0][0]) == pytest.approx(119.5)  # comes back from the same end


@pytest.mark.parametrize("base_deg, second_deg", [(15.0, 29.5), (25.0, -5.0)])
def test_the_second_pass_looks_as_far_down_as_the_neck_goes_or_else_up(base_deg, second_deg):
    # 15 deg + 30 is past the neck's 29.5 deg: still 14.5 deg further down, a real change of
    # view. From 25 deg only 4.5 deg would be left, so the second pass looks 30 deg up instead.
    head, neck = HeadController(), _Neck(yaw_rad=math.radians(-100))
    out = _run(head, neck, HeadRequest(kind="sweep", pitch_rad=math.radians(base_deg)), 8.0)
    second_pass = [o for o in out if 7 <= o[2] < 14]
    assert second_pass and math.degrees(second_pass[0][1]) == pytest.approx(second_deg, abs=0.1)


def test_each_sweep_step_is_held_long_enough_for_a_camera_frame():
    config = HeadConfig()
    head, neck = HeadController(config), _Neck()
    out = _run(head, neck, HeadRequest(kind="sweep", pitch_rad=0.0), 4.0)
    changes = [i for i in range(1, len(out)) if out[i][2] != out[i - 1][2]]
    gaps_s = np.diff(changes) * 0.01
    assert np.all(gaps_s >= config.dwell_s) and np.all(gaps_s >= 1.0 / nao.CAMERA_FPS)


def test_a_new_sweep_request_restarts_the_counter():
    head, neck = HeadController(), _Neck()
    _run(head, neck, HeadRequest(kind="sweep"), 2.0)
    assert head.sweep_index > 0
    _run(head, neck, HeadRequest(kind="fixed", yaw_rad=0.0, pitch_rad=0.3), 0.2)
    out = _run(head, neck, HeadRequest(kind="sweep"), 0.05)
    assert out[-1][2] == 0


def test_tracking_centres_a_target_seen_off_centre():
    head, neck = HeadController(HeadConfig(track_gain=1.0)), _Neck()
    # a target at +0.5 of the half-width (right) and -0.5 of the half-height (up)
    yaw, pitch, _ = head.step(neck.frame(), HeadRequest(kind="track", target_image_x=0.5, target_image_y=-0.5), 0.0)
    assert yaw == pytest.approx(-math.atan(0.5 * math.tan(nao.CAMERA_HFOV_RAD / 2)))
    assert pitch == pytest.approx(-math.atan(0.5 * math.tan(nao.vertical_fov_rad() / 2)))


def test_a_stale_offset_repeated_every_tick_does_not_wind_the_head_up():
    head, neck = HeadController(), _Neck()
    request = HeadRequest(kind="track", target_image_x=0.4)
    out = _run(head, neck, request, 1.0)
    assert out[-1][0] == pytest.approx(out[0][0])  # one correction, held


def test_tracking_with_image_time_uses_the_head_angle_of_that_moment():
    head, neck = HeadController(HeadConfig(track_gain=1.0)), _Neck()
    _run(head, neck, HeadRequest(kind="fixed", yaw_rad=0.5), 0.3)  # the head moves to 0.5 rad
    yaw, _, _ = head.step(neck.frame(), HeadRequest(kind="track", target_image_x=0.0, target_image_time_s=0.0), neck.t)
    assert yaw == pytest.approx(0.0, abs=1e-9)  # the image at t=0 was taken looking straight ahead


def test_tracking_is_clamped_to_the_joint_limits():
    head, neck = HeadController(HeadConfig(track_gain=1.0)), _Neck(yaw_rad=YAW.upper_rad - 0.05, pitch_rad=PITCH.upper_rad)
    yaw, pitch, _ = head.step(neck.frame(), HeadRequest(kind="track", target_image_x=-1.0, target_image_y=1.0), 0.0)
    assert yaw == pytest.approx(YAW.upper_rad) and pitch == pytest.approx(PITCH.upper_rad)
    yaw, pitch, _ = head.step(neck.frame(), HeadRequest(kind="fixed", yaw_rad=-9.0, pitch_rad=-9.0), 0.01)
    assert yaw == pytest.approx(YAW.lower_rad) and pitch == pytest.approx(PITCH.lower_rad)
