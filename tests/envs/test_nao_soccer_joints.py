"""NaoSoccerJoints-v0: 21 joint targets at 50 Hz, Gymnasium's checker, replay and bad input."""

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.error import ResetNeeded
from gymnasium.utils.env_checker import check_env

import robotstadium.envs  # noqa: F401
from robotstadium import nao
from robotstadium.envs.nao_soccer_joints import STAND_ACTION, joint_targets_rad
from robotstadium.motion.poses import STAND_POSE_RAD


def test_check_env_passes():
    env = gym.make("robotstadium/NaoSoccerJoints-v0", time_limit_s=2.0)
    check_env(env.unwrapped)
    assert env.unwrapped.decision_period_s == 0.02 and env.action_space.shape == (21,)
    env.close()


def test_the_stand_action_stands_and_a_limp_one_does_not():
    np.testing.assert_allclose(joint_targets_rad(STAND_ACTION), STAND_POSE_RAD, atol=1e-6)
    env = gym.make("robotstadium/NaoSoccerJoints-v0", robot_pose=(-1.0, 0.0, 0.0), ball_xy=(0.5, 0.5))
    obs, _ = env.reset(seed=1)
    for _ in range(100):  # 2 s
        obs, *_ = env.step(STAND_ACTION)
    assert abs(obs["imu"][6]) < 0.2 and abs(obs["imu"][7]) < 0.2  # roll and pitch: upright
    np.testing.assert_allclose(obs["joints"][nao.JOINT_INDEX["LKneePitch"]],
                               STAND_POSE_RAD[nao.JOINT_INDEX["LKneePitch"]], atol=0.05)
    knees_straight = STAND_ACTION.copy()
    for name in ("LKneePitch", "RKneePitch"):
        knees_straight[nao.JOINT_INDEX[name]] = -1.0  # -5 deg: the knees overstretch
    for _ in range(10):
        obs, *_ = env.step(knees_straight)
    assert obs["joints"][nao.JOINT_INDEX["LKneePitch"]] < STAND_POSE_RAD[nao.JOINT_INDEX["LKneePitch"]] - 0.2
    env.close()


def test_replay_is_exact_and_the_camera_can_be_switched_off():
    env = gym.make("robotstadium/NaoSoccerJoints-v0", camera=None)
    assert "camera" not in env.observation_space.spaces
    rng = np.random.default_rng(0)
    actions = [np.clip(STAND_ACTION + rng.normal(0, 0.05, 21), -1, 1).astype(np.float32) for _ in range(100)]
    runs = []
    for _ in range(2):
        obs, _ = env.reset(seed=3)
        trace = [obs["joints"]]
        for a in actions:
            obs, r, *_ = env.step(a)
            trace.append(np.concatenate([obs["joints"], obs["imu"], obs["fsr"], [r]]))
        runs.append(np.concatenate(trace))
    np.testing.assert_array_equal(runs[0], runs[1])
    env.close()


def test_bad_joint_actions_name_the_joint():
    env = gym.make("robotstadium/NaoSoccerJoints-v0", camera=None, time_limit_s=0.04)
    env.reset(seed=0)
    bad = STAND_ACTION.copy()
    bad[nao.JOINT_INDEX["LHipRoll"]] = 1.2
    with pytest.raises(ValueError, match=r"action\[\d+\] \(LHipRoll\) = 1.2 is outside"):
        env.step(bad)
    with pytest.raises(ValueError, match="shape"):
        env.step(np.zeros(20))
    env.step(STAND_ACTION)
    env.step(STAND_ACTION)
    with pytest.raises(ResetNeeded):
        env.step(STAND_ACTION)
    clipped = gym.make("robotstadium/NaoSoccerJoints-v0", camera=None, clip_actions=True)
    clipped.reset(seed=0)
    clipped.step(bad)  # clipped into the limits
    with pytest.raises(TypeError, match="'walk'"):
        gym.make("robotstadium/NaoSoccerJoints-v0", walk=1)
