"""async_vector_env: gymnasium's AsyncVectorEnv, each worker kept on one core when asked."""

from __future__ import annotations

import os

import numpy as np
import pytest

from robotstadium.envs.vector import async_vector_env, pinned_factories, usable_cpus


def test_workers_take_the_usable_cores_in_turn_or_none_unpinned():
    cpus = usable_cpus()
    makers = [dict] * (len(cpus) + 1)
    assert [f.cpu for f in pinned_factories(makers)] == cpus + cpus[:1]
    assert [f.cpu for f in pinned_factories(makers, pin_workers=False)] == [None] * len(makers)


@pytest.mark.parametrize("bad", [0, -1, 1.5, True, "2"])
def test_a_bad_number_of_environments_names_itself(bad):
    with pytest.raises(ValueError, match="num_envs"):
        async_vector_env(bad)


@pytest.mark.skipif(not hasattr(os, "sched_getaffinity"), reason="no CPU affinity on this platform")
def test_two_pinned_workers_step_the_soccer_environment_each_on_its_own_core():
    envs = async_vector_env(2, pin_workers=True, time_limit_s=5.0)
    try:
        obs, _ = envs.reset(seed=3)
        assert obs["camera"].shape == (2, 120, 160, 3)
        cpus = usable_cpus()
        assert [os.sched_getaffinity(p.pid) for p in envs.processes] == [{cpus[0]}, {cpus[1 % len(cpus)]}]
        obs, reward, terminated, truncated, _ = envs.step(envs.action_space.sample())
        assert obs["camera"].dtype == np.uint8 and reward.shape == (2,)
        assert not terminated.any() and not truncated.any()
    finally:
        envs.close()


def test_the_main_process_keeps_its_cores_when_the_vectoriser_makes_its_dummy_environment():
    before = os.sched_getaffinity(0) if hasattr(os, "sched_getaffinity") else None
    made = pinned_factories([dict, dict])[0]()
    assert made == {}
    if before is not None:
        assert os.sched_getaffinity(0) == before
