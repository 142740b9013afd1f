"""examples/ppo_walk_to_ball.py: its environment wrapper plays (the training itself is not run here)."""

import importlib.util
from pathlib import Path

import numpy as np

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "ppo_walk_to_ball.py"


def _load():
    spec = importlib.util.spec_from_file_location("ppo_walk_to_ball", EXAMPLE)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_wrapped_environment_steps_with_box_actions_and_shaped_rewards():
    example = _load()
    env = example.make_env()
    obs, _ = env.reset(seed=0)
    assert set(obs) == set(example.OBS_KEYS) and env.observation_space.contains(obs)
    rewards = []
    for _ in range(15):
        obs, reward, terminated, truncated, _ = env.step(np.array([1.0, 0.0, 0.0, 0.0, 0.5], np.float32))
        assert env.observation_space.contains(obs)
        rewards.append(reward)
    assert any(r != 0.0 for r in rewards)  # the robot_to_ball shaping is on
    env.close()


def test_bad_arguments_exit_2():
    assert _load().main(["--timesteps", "10"]) == 2
