"""NaoSoccer-v0: Gymnasium's checker, and the same seed with the same actions replays exactly."""

import subprocess
import sys

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import robotstadium.envs  # noqa: F401  (registers the ids)


def test_check_env_passes():
    env = gym.make("robotstadium/NaoSoccer-v0", time_limit_s=5.0)
    check_env(env.unwrapped, skip_render_check=False)
    env.close()


def _play(env, seed: int, actions) -> tuple[list, list]:
    obs, _ = env.reset(seed=seed)
    observations, rewards = [obs], []
    for action in actions:
        obs, reward, terminated, truncated, _ = env.step(action)
        observations.append(obs)
        rewards.append(reward)
        assert not (terminated or truncated)
    return observations, rewards


def test_same_seed_and_actions_give_identical_observations_and_rewards_for_200_steps():
    env = gym.make("robotstadium/NaoSoccer-v0", reward_shaping={"robot_to_ball": 1.0})
    env.action_space.seed(4)
    actions = [env.action_space.sample() for _ in range(200)]
    first = _play(env, 11, actions)
    second = _play(env, 11, actions)
    assert first[1] == second[1]
    assert any(r != 0.0 for r in first[1])  # the shaping moved: the rewards carry information
    for a, b in zip(first[0], second[0]):
        assert a.keys() == b.keys()
        for key in a:
            np.testing.assert_array_equal(a[key], b[key], err_msg=key)
    # the robot moved and saw something: equal observations are not equal because nothing happened
    assert not np.array_equal(first[0][0]["joints"], first[0][-1]["joints"])
    assert first[0][-1]["camera"].std() > 1.0
    other, _ = env.reset(seed=12)
    assert not np.array_equal(other["camera"], first[0][0]["camera"])  # another seed, another start
    env.close()


def test_make_by_module_id_in_a_fresh_interpreter():
    """Gymnasium 1.x imports the module named before the colon itself: no import of ours first."""
    code = ("import gymnasium as gym; env = gym.make('robotstadium.envs:robotstadium/NaoSoccer-v0', "
            "time_limit_s=1.0); obs, _ = env.reset(seed=0); print(sorted(obs))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    assert "camera" in out.stdout and "odometry" in out.stdout


def test_entry_point_is_declared_and_registers():
    from importlib.metadata import entry_points

    (point,) = [p for p in entry_points(group="gymnasium.envs") if p.value.startswith("robotstadium")]
    point.load()()
    assert "robotstadium/NaoSoccer-v0" in gym.registry and "robotstadium/NaoSoccerJoints-v0" in gym.registry


@pytest.mark.parametrize("shaping", [None, {"fall": 1.0}])
def test_render_gives_the_overview(shaping):
    env = gym.make("robotstadium/NaoSoccer-v0", render_mode="rgb_array", reward_shaping=shaping)
    env.reset(seed=0)
    image = env.render()
    assert image.shape == (480, 640, 3) and image.dtype == np.uint8 and image.std() > 5
    env.close()
