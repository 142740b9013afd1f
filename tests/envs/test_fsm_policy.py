"""FsmPolicy: the paper's automaton plays NaoSoccer-v0 through the environment's own spaces,
its perception running on the observation's image."""

from pathlib import Path

import gymnasium as gym
import numpy as np

import robotstadium.envs  # noqa: F401
from robotstadium.envs import fsm_policy, skills_motion
from robotstadium.envs.fsm_policy import FsmPolicy


def test_the_policy_never_reaches_into_the_stadium(module_imports):
    for module in (fsm_policy, skills_motion):
        for name in module_imports(Path(module.__file__)):
            assert not name.startswith(("robotstadium.stadium", "robotstadium.experiments", "mujoco")), name


def test_the_automaton_scores_from_the_camera_image():
    env = gym.make("robotstadium/NaoSoccer-v0", robot_pose=(1.0, -0.5, 30.0), ball_xy=(1.8, 0.0), time_limit_s=70.0)
    policy = FsmPolicy.for_env(env)
    obs, _ = env.reset(seed=1)
    policy.reset()
    states, ball_seen, info = set(), 0, {}
    for _ in range(700):
        action = policy(obs)
        assert env.action_space.contains(action)
        debug = policy.player.debug
        states.add(debug.state)
        if debug.percepts is not None and debug.percepts.ball is not None:
            ball_seen += 1
            # the percepts came from this very observation's image
            assert np.array_equal(debug.last_image, obs["camera"])
        obs, reward, terminated, truncated, info = env.step(action)
        if terminated or truncated:
            break
    assert info["outcome"] == "goal" and reward == 1.0, info
    # it looked for the goal, localised, found the ball and walked to it (the goal may come from a
    # kick in E7 or from walking the ball in: which one depends on the walk)
    assert {"E1", "E2", "E3", "E5"} <= states
    assert ball_seen > 20
