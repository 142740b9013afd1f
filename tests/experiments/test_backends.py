"""The local backend: a worker process that dies loses only its own episode; tasks are plain data."""

from __future__ import annotations

import json
import pickle
from pathlib import Path

import pytest

from robotstadium.config.schema import to_data
from robotstadium.errors import BadInput
from robotstadium.experiments.backends import EpisodeTask, LocalBackend, make_backend
from robotstadium.experiments.episode_config import EpisodeConfig

#: a player whose worker process dies when it attacks the blue goal
DYING_PLAYER = f"{Path(__file__).parent / 'dying_player.py'}:make"


def _task(key, player: str, attack: str) -> EpisodeTask:
    return EpisodeTask(key, EpisodeConfig(seed=11, player=player, attack=attack, time_limit_s=1.0, video=False))


def test_a_task_is_plain_data_the_configuration_and_the_seed():
    task = _task(3, "paper", "yellow")
    json.dumps(to_data(task))  # numbers, strings, lists: nothing else
    assert len(pickle.dumps(task)) < 20_000


def test_a_dead_worker_loses_only_its_episode_and_the_others_go_on():
    results: dict = {}
    LocalBackend(jobs=2).run([_task(0, DYING_PLAYER, "blue"), _task(1, DYING_PLAYER, "yellow"),
                              _task(2, DYING_PLAYER, "yellow")], results.__setitem__)
    assert sorted(results) == [0, 1, 2]
    assert results[0]["outcome"] == "error" and "worker process died" in results[0]["error"]
    assert [results[k]["outcome"] for k in (1, 2)] == ["timeout", "timeout"]
    assert results[1]["sim_time_s"] == 1.0 and results[0]["seed"] == 11


def test_bad_backend_choices_are_bad_input():
    with pytest.raises(BadInput, match="--backend"):
        make_backend("slurm", 2)
    with pytest.raises(BadInput, match="--address"):
        make_backend("local", 2, "127.0.0.1:6379")
    assert isinstance(make_backend("local", 2), LocalBackend)
