"""Bad input: actions outside the space name their key (or are clipped), stepping a finished
episode raises Gymnasium's ResetNeeded, unknown or bad keyword arguments name themselves."""

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.error import ResetNeeded

import robotstadium.envs  # noqa: F401


def _action(**override):
    action = {"walk": np.zeros(3, np.float32), "head": np.zeros(2, np.float32), "camera": 0, "kick": 0}
    action.update(override)
    return action


@pytest.fixture(scope="module")
def env():
    env = gym.make("robotstadium/NaoSoccer-v0", robot_pose=(-1.0, 0.0, 0.0), ball_xy=(0.0, 0.5))
    env.reset(seed=0)
    yield env
    env.close()


@pytest.mark.parametrize("override, words", [
    ({"walk": np.array([1.5, 0, 0], np.float32)}, ["'walk'", "[0]", "1.5", "[-1, 1]", "clip_actions"]),
    ({"head": np.array([0, -3], np.float32)}, ["'head'", "[1]", "-3"]),
    ({"walk": np.array([0, 0], np.float32)}, ["'walk'", "shape (3,)"]),
    ({"walk": np.array([np.nan, 0, 0])}, ["'walk'", "not finite"]),
    ({"camera": 2}, ["'camera'", "2", "[0, 1]"]),
    ({"kick": -1}, ["'kick'", "-1", "[0, 4]"]),
    ({"kick": 1.5}, ["'kick'", "integer"]),
    ({"jump": 1}, ["unknown action key 'jump'"]),
])
def test_an_action_outside_the_space_is_refused_naming_the_key(env, override, words):
    with pytest.raises(ValueError) as info:
        env.step(_action(**override))
    for word in words:
        assert word in str(info.value)


def test_a_missing_key_is_named(env):
    action = _action()
    del action["head"]
    with pytest.raises(ValueError, match="no 'head'"):
        env.step(action)


def test_clip_actions_clips_instead(env):
    clipped = gym.make("robotstadium/NaoSoccer-v0", clip_actions=True, robot_pose=(-1.0, 0.0, 0.0), ball_xy=(0.0, 0.5))
    clipped.reset(seed=0)
    obs, *_ = clipped.step(_action(walk=np.array([5.0, 0, 0]), head=np.array([0.0, 9.0]), camera=7, kick=0))
    assert obs["camera_id"] == 1  # camera 7 clipped to the last one, the bottom camera
    with pytest.raises(ValueError, match="not finite"):  # a NaN is not a number to clip
        clipped.step(_action(walk=np.array([np.nan, 0, 0])))
    clipped.close()


def test_step_after_the_end_raises_reset_needed():
    env = gym.make("robotstadium/NaoSoccer-v0", time_limit_s=0.2)
    for unwrapped in (env, env.unwrapped):  # gymnasium's order check and the environment's own
        with pytest.raises(ResetNeeded):
            unwrapped.step(_action())
    assert env.reset(seed=0)[1] == {}
    *_, between = env.step(_action())
    assert between == {}  # the statistics come with the episode's end (or on request)
    assert env.unwrapped.episode_info()["sim_time_s"] == 0.1
    *_, terminated, truncated, info = env.step(_action())
    assert truncated and not terminated and info["outcome"] == "timeout"
    assert info == env.unwrapped.episode_info() and info["sim_time_s"] == 0.2 and info["falls"] == 0
    with pytest.raises(ResetNeeded):
        env.step(_action())
    env.reset(seed=0)
    env.step(_action())  # after a reset it plays again
    env.close()


def test_info_every_step_gives_the_statistics_on_every_step():
    env = gym.make("robotstadium/NaoSoccer-v0", time_limit_s=0.2, info_every_step=True)
    _, info = env.reset(seed=0)
    assert info["sim_time_s"] == 0.0 and info["outcome"] is None
    *_, info = env.step(_action())
    assert info == env.unwrapped.episode_info() and info["sim_time_s"] == 0.1 and info["outcome"] is None
    *_, truncated, info = env.step(_action())
    assert truncated and info["outcome"] == "timeout"
    env.close()


@pytest.mark.parametrize("ball_vx, reward, outcome", [(1.0, 1.0, "goal"), (-1.0, -1.0, "own_goal")])
def test_a_goal_terminates_with_its_reward(ball_vx, reward, outcome):
    env = gym.make("robotstadium/NaoSoccer-v0", robot_pose=(0.0, 1.5, 0.0), ball_xy=(0.0, 0.0))
    env.reset(seed=0)
    env.unwrapped.sim.place_ball(2.9 * np.sign(ball_vx), 0.0, vx_mps=ball_vx)  # the test's hand
    total, terminated = 0.0, False
    for _ in range(10):
        _, r, terminated, truncated, info = env.step(_action())
        total += r
        if terminated:
            break
    assert terminated and total == reward and info["outcome"] == outcome
    with pytest.raises(ResetNeeded):
        env.step(_action())
    env.close()


@pytest.mark.parametrize("kwargs, words", [
    ({"decision_period": 0.1}, ["'decision_period'", "did you mean 'decision_period_s'"]),
    ({"foo": 1}, ["'foo'", "known:"]),
    ({"decision_period_s": 0.015}, ["decision_period_s", "0.015"]),
    ({"decision_period_s": "fast"}, ["decision_period_s", "'fast'"]),
    ({"time_limit_s": -5}, ["time limit", "-5"]),
    ({"robot_pose": (9.0, 0.0, 0.0)}, ["robot position", "9.0"]),
    ({"robot_pose": (1.0, 0.0)}, ["robot_pose", "3 numbers"]),
    ({"attack": "red"}, ["attack", "'red'"]),
    ({"start_fallen": "side"}, ["start-fallen", "'side'"]),
    ({"reward_shaping": {"speed": 1.0}}, ["reward_shaping", "'speed'", "robot_to_ball"]),
    ({"push_every_s": 0.1}, ["push-every", "0.1"]),
    ({"clip_actions": "yes"}, ["clip_actions", "'yes'"]),
    ({"info_every_step": 1}, ["info_every_step", "1"]),
    ({"render_mode": "ansi"}, ["render_mode", "'ansi'"]),
])
def test_bad_keyword_arguments_name_themselves(kwargs, words):
    with pytest.raises((TypeError, ValueError)) as info:
        gym.make("robotstadium/NaoSoccer-v0", **kwargs)
    for word in words:
        assert word in str(info.value), str(info.value)


def test_the_skills_environment_has_no_camera_argument():
    with pytest.raises(TypeError, match="'camera'"):
        gym.make("robotstadium/NaoSoccer-v0", camera="CameraBottom")


def test_a_skill_refused_during_a_stumble_is_asked_for_anew():
    from robotstadium.envs.skills import SkillCommand, SkillDriver
    from robotstadium.representations import MotionStatus

    driver = SkillDriver()
    walk = SkillCommand(0.1, 0.0, 0.0, False, 0.0, 0.0, "CameraTop", "none")
    first = driver.next_request(walk, MotionStatus(motion="stand", done=True))
    same = driver.next_request(walk, MotionStatus(motion="walk", done=False, request_id=first.request_id))
    assert same.request_id == first.request_id and same.kind == "walk"
    refused = MotionStatus(motion="stand", done=False, request_id=first.request_id, refused="refused: robot is falling")
    again = driver.next_request(walk, refused)
    assert again.kind == "walk" and again.request_id != first.request_id
