"""async_vector_env: gymnasium's AsyncVectorEnv, its workers polling before they sleep, each kept on one core when asked."""

from __future__ import annotations

import multiprocessing
import os
import threading

import numpy as np
import pytest

from robotstadium.envs.vector import (DEFAULT_POLL_S, PollingWorker, _PollingPipe, async_vector_env, pinned_factories,
                                      usable_cpus)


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


@pytest.mark.parametrize("bad", [-0.001, 1.0, float("nan"), "5ms", None])
def test_a_bad_polling_time_names_itself(bad):
    with pytest.raises(ValueError, match="poll_s"):
        async_vector_env(2, poll_s=bad)


def test_the_workers_poll_by_default_and_poll_s_0_is_gymnasiums_own_worker():
    polling, plain = async_vector_env(1, time_limit_s=5.0), async_vector_env(1, poll_s=0, time_limit_s=5.0)
    try:
        assert isinstance(polling.worker, PollingWorker) and polling.worker.poll_s == DEFAULT_POLL_S
        assert plain.worker is None
        for envs in (polling, plain):
            envs.reset(seed=2)
        action = polling.action_space.sample()
        a, b = polling.step(action)[0], plain.step(action)[0]
        assert all(np.array_equal(a[k], b[k]) for k in a)  # the same environment either way
    finally:
        polling.close()
        plain.close()


def test_a_polling_pipe_gives_what_was_sent_whether_it_came_in_time_or_after_the_poll():
    ours, theirs = multiprocessing.Pipe()
    pipe = _PollingPipe(ours, poll_s=0.01)
    theirs.send("now")
    assert pipe.recv() == "now"
    timer = threading.Timer(0.05, theirs.send, args=("later",))  # after the poll: recv blocks
    timer.start()
    assert pipe.recv() == "later"
    pipe.send("back")  # everything else is the connection's own
    assert theirs.recv() == "back" and pipe.fileno() == ours.fileno()
    timer.join()
