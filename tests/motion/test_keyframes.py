"""Keyframe data files, mirroring and the smooth player (no physics)."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from robotstadium import nao
from robotstadium.motion.keyframes import (
    MOTIONS_DIR, KeyframePlayer, load_motion, mirror_angles, motion_from_dict,
)
from robotstadium.motion.kicks import kick_geometry, kick_motion
from robotstadium.motion.poses import STAND_POSE_RAD, pose_from_degrees
from robotstadium.representations import SensorFrame

J = nao.JOINT_INDEX


def _frame(t_s: float, q=STAND_POSE_RAD) -> SensorFrame:
    return SensorFrame(t_s, np.asarray(q, float), np.array([0, 0, 9.81]), np.zeros(3), 0.0, 0.0, np.zeros(8))


@pytest.mark.parametrize("path", sorted(MOTIONS_DIR.glob("*.json")), ids=lambda p: p.stem)
def test_every_motion_file_loads_inside_the_joint_limits(path):
    motion = load_motion(path.stem)
    assert motion.name == path.stem
    assert motion.duration_s > 0.5
    for k in motion.keyframes:
        assert np.all(k.angles_rad >= nao.JOINT_LOWER_RAD - 1e-9) and np.all(k.angles_rad <= nao.JOINT_UPPER_RAD + 1e-9)
        assert np.all((k.stiffness >= 0) & (k.stiffness <= 1))


def test_the_motions_the_robot_needs_exist():
    names = {p.stem for p in MOTIONS_DIR.glob("*.json")}
    assert {"kick_forward_right", "kick_side_right", "get_up_back", "roll_over_front"} <= names


def test_mirroring_swaps_sides_and_negates_rolls_and_yaws():
    q = pose_from_degrees(HeadYaw=30, HeadPitch=10, LShoulderPitch=40, LShoulderRoll=20, LElbowYaw=-50,
                          LElbowRoll=-60, LHipYawPitch=-20, LHipRoll=15, LHipPitch=-30, LKneePitch=60,
                          LAnklePitch=-25, LAnkleRoll=-10, RKneePitch=5)
    m = mirror_angles(q)
    assert math.degrees(m[J["HeadYaw"]]) == pytest.approx(-30)
    assert math.degrees(m[J["HeadPitch"]]) == pytest.approx(10)
    assert math.degrees(m[J["RShoulderPitch"]]) == pytest.approx(40)
    assert math.degrees(m[J["RShoulderRoll"]]) == pytest.approx(-20)
    assert math.degrees(m[J["RElbowYaw"]]) == pytest.approx(50)
    assert math.degrees(m[J["RElbowRoll"]]) == pytest.approx(60)
    assert math.degrees(m[J["LHipYawPitch"]]) == pytest.approx(-20)  # one motor, kept
    assert math.degrees(m[J["RHipRoll"]]) == pytest.approx(-15)
    assert math.degrees(m[J["RHipPitch"]]) == pytest.approx(-30)
    assert math.degrees(m[J["RAnkleRoll"]]) == pytest.approx(10)
    assert math.degrees(m[J["LKneePitch"]]) == pytest.approx(5)
    assert np.allclose(mirror_angles(m), q)


def test_the_symmetric_stand_pose_is_its_own_mirror():
    # A check of the sign table against the Nao's mirrored limits: the stand pose is symmetric.
    assert np.allclose(mirror_angles(STAND_POSE_RAD), STAND_POSE_RAD)


def test_mirrored_limits_map_onto_each_other():
    lo, hi = mirror_angles(nao.JOINT_LOWER_RAD), mirror_angles(nao.JOINT_UPPER_RAD)
    assert np.allclose(np.minimum(lo, hi), nao.JOINT_LOWER_RAD) and np.allclose(np.maximum(lo, hi), nao.JOINT_UPPER_RAD)


@pytest.mark.parametrize("style", ["forward", "side"])
def test_the_left_kick_is_the_right_kick_mirrored_joint_by_joint(style):
    right, left = kick_motion("right", style), kick_motion("left", style)
    assert left.name == f"kick_{style}_left"
    assert len(left.keyframes) == len(right.keyframes)
    for kr, kl in zip(right.keyframes, left.keyframes):
        assert kl.duration_s == kr.duration_s and kl.interpolation == kr.interpolation
        for name in nao.JOINT_NAMES:
            other = name if name in ("HeadPitch", "HeadYaw", "LHipYawPitch") else ("R" if name[0] == "L" else "L") + name[1:]
            sign = -1.0 if any(name.endswith(s) for s in ("Yaw", "ShoulderRoll", "ElbowRoll", "HipRoll", "AnkleRoll")) else 1.0
            if name == "LHipYawPitch":
                sign = 1.0
            assert kl.angles_rad[J[name]] == pytest.approx(sign * kr.angles_rad[J[other]], abs=1e-12), (kr.name, name)
    g_r, g_l = kick_geometry("right", style), kick_geometry("left", style)
    assert g_l.ball_y_m == -g_r.ball_y_m and g_l.direction_rad == -g_r.direction_rad


def test_a_right_kick_stands_on_the_left_foot():
    # While the right foot swings, the weight is shifted left: both hip rolls negative.
    lift = next(k for k in kick_motion("right").keyframes if k.name == "lift")
    assert lift.angles_rad[J["LHipRoll"]] < 0 and lift.angles_rad[J["RHipRoll"]] < 0
    assert lift.angles_rad[J["RKneePitch"]] > lift.angles_rad[J["LKneePitch"]] + math.radians(40)


def test_the_player_starts_from_the_measured_angles_and_ends_on_the_last_keyframe():
    motion = motion_from_dict({"name": "t", "keyframes": [
        {"name": "a", "duration_s": 1.0, "joints_deg": {"LKneePitch": 90}},
        {"name": "b", "duration_s": 0.5, "interpolation": "linear", "joints_deg": {"LKneePitch": 60}},
    ]})
    start = STAND_POSE_RAD.copy()
    start[J["LKneePitch"]] = math.radians(10)  # not where the file's base pose is
    player = KeyframePlayer(motion, _frame(2.0, start))
    knee = lambda t: math.degrees(player.targets(t)[0][J["LKneePitch"]])  # noqa: E731
    assert knee(2.0) == pytest.approx(10)
    assert knee(2.5) == pytest.approx(50)  # minimum jerk is half-way at half time
    assert knee(2.1) < 10 + 0.1 * 80  # and starts gently
    assert knee(3.0) == pytest.approx(90)
    assert knee(3.25) == pytest.approx(75)  # linear segment
    assert knee(9.0) == pytest.approx(60)
    assert not player.done(3.4) and player.done(3.5)
    samples = [knee(2.0 + 0.01 * i) for i in range(101)]
    assert all(b >= a - 1e-9 for a, b in zip(samples, samples[1:]))


def test_bad_motion_files_are_rejected_with_the_reason():
    with pytest.raises(ValueError, match="unknown joint 'LKnee'"):
        motion_from_dict({"name": "x", "keyframes": [{"duration_s": 1, "joints_deg": {"LKnee": 3}}]})
    with pytest.raises(ValueError, match="outside the joint limits: LKneePitch=150.0deg"):
        motion_from_dict({"name": "x", "keyframes": [{"duration_s": 1, "joints_deg": {"LKneePitch": 150}}]})
    with pytest.raises(ValueError, match="duration_s"):
        motion_from_dict({"name": "x", "keyframes": [{"duration_s": 0}]})
    with pytest.raises(FileNotFoundError, match="known:"):
        load_motion("no_such_motion")


def test_data_files_are_plain_json_with_degrees():
    raw = json.loads((MOTIONS_DIR / "kick_forward_right.json").read_text())
    assert all("joints_deg" in k or k.get("duration_s") for k in raw["keyframes"])
