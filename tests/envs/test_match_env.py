"""The refereed match as a PettingZoo ParallelEnv."""

import numpy as np
import pytest
from gymnasium.error import ResetNeeded
from pettingzoo.test import parallel_api_test

from robotstadium.envs import match_parallel_env
from robotstadium.experiments.referee import RefereeConfig

QUICK = RefereeConfig(initial_s=0.2, ready_s=0.3, set_s=0.2)


def _stand():
    return {"walk": np.zeros(3, np.float32), "head": np.zeros(2, np.float32), "camera": 0, "kick": 0}


def test_parallel_api_test_passes():
    env = match_parallel_env(players_per_team=1, half_s=2.0, referee=QUICK)
    parallel_api_test(env, num_cycles=40)


def test_three_a_side_agents_see_the_game_controller_and_a_goal_rewards_the_team():
    env = match_parallel_env(players_per_team=3, referee=QUICK)
    assert env.possible_agents == ["cyan_1", "cyan_2", "cyan_3", "magenta_1", "magenta_2", "magenta_3"]
    obs, infos = env.reset(seed=1)
    assert set(obs) == set(env.possible_agents) and obs["cyan_1"]["camera"].shape == (120, 160, 3)
    assert all(int(o["game_state"]) == 0 for o in obs.values())  # INITIAL
    for _ in range(20):  # INITIAL, READY and SET of the quick referee, then a packet (every 0.5 s)
        obs, rewards, terms, truncs, infos = env.step({a: _stand() for a in env.agents})
        if all(int(o["game_state"]) == 3 for o in obs.values()):  # from the packets each robot received
            break
    assert infos["cyan_1"]["state"] == "PLAYING"
    assert all(int(o["game_state"]) == 3 for o in obs.values())
    np.testing.assert_array_equal(obs["magenta_2"]["game"][2:4], [0, 0])
    env.sim.place_ball(3.1, 0.0, vx_mps=1.0)  # the test's hand: into the yellow goal, cyan's target
    for _ in range(5):
        obs, rewards, terms, truncs, infos = env.step({a: _stand() for a in env.agents})
        if any(rewards.values()):
            break
    assert rewards["cyan_1"] == rewards["cyan_3"] == 1.0 and rewards["magenta_1"] == -1.0
    assert infos["cyan_2"]["score"] == [1, 0]
    for _ in range(6):  # the next packets carry the score
        obs, *_ = env.step({a: _stand() for a in env.agents})
    np.testing.assert_array_equal(obs["cyan_1"]["game"][2:4], [1, 0])
    np.testing.assert_array_equal(obs["magenta_1"]["game"][2:4], [0, 1])


def test_bad_input_names_itself():
    with pytest.raises(ValueError, match="players_per_team"):
        match_parallel_env(players_per_team=0)
    with pytest.raises(TypeError, match="'speed'"):
        match_parallel_env(speed=2)
    env = match_parallel_env(players_per_team=1, referee=QUICK)
    with pytest.raises(ResetNeeded):
        env.step({"cyan_1": _stand()})
    env.reset(seed=0)
    with pytest.raises(ValueError, match="unknown or finished agent 'cyan_9'"):
        env.step({"cyan_9": _stand()})
    bad = _stand()
    bad["kick"] = 9
    with pytest.raises(ValueError, match=r"magenta_1: action\['kick'\] = 9"):
        env.step({"cyan_1": _stand(), "magenta_1": bad})


def test_out_of_space_actions_are_clipped_on_request_and_a_finished_match_needs_a_reset():
    env = match_parallel_env(players_per_team=1, half_s=1.0, referee=QUICK, clip_actions=True)
    env.reset(seed=0)
    wild = {"walk": np.array([3.0, 0.0, -2.0], np.float32), "head": np.array([0.0, 5.0], np.float32), "camera": 4,
            "kick": 0}
    obs, *_ = env.step({"cyan_1": wild, "magenta_1": _stand()})
    assert int(obs["cyan_1"]["camera_id"]) == 1  # camera 4 clipped to the last one, the bottom camera
    for _ in range(200):  # two 1 s halves of the quick referee
        if not env.agents:
            break
        *_, terms, _, infos = env.step({a: _stand() for a in env.agents})
    assert not env.agents and all(terms.values()) and infos["cyan_1"]["state"] == "FINISHED"
    with pytest.raises(ResetNeeded):
        env.step({"cyan_1": _stand()})
    obs, _ = env.reset(seed=0)
    assert set(obs) == {"cyan_1", "magenta_1"}
