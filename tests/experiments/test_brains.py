"""Players in worker processes give the same commands as players in this one."""

import numpy as np
import pytest

from robotstadium.experiments.brains import BrainPool
from robotstadium.experiments.match import MatchConfig, make_team_player, run_match, start_placements
from robotstadium.experiments.referee import RefereeConfig
from robotstadium.stadium.simulation import Simulation, StadiumConfig
from robotstadium.team_player import TeamPlayerConfig


def _descriptions(placements):
    return [TeamPlayerConfig(team_number=[5, 9][r // 2], player_number=r % 2 + 1, team_index=r // 2, players_per_team=2,
                             start_pose=(p.x_m, p.y_m, p.theta_rad)) for r, p in enumerate(placements)]


def test_a_worker_process_steps_players_exactly_as_this_process_does():
    placements = start_placements(2)
    sim = Simulation(StadiumConfig.for_robots(4, camera_fps=15.0))
    frames = sim.reset(4, placements)
    descriptions = _descriptions(placements)
    local = BrainPool(make_team_player, descriptions, worker_processes=0)
    with BrainPool(make_team_player, descriptions, worker_processes=1) as split:
        assert split.worker_processes == 1
        for _ in range(60):  # camera frames, walking starts: the players' whole chain runs
            a, b = local.step(frames), split.step(frames)
            for ca, cb in zip(a, b):
                assert np.array_equal(ca.joint_targets_rad, cb.joint_targets_rad)
                assert np.array_equal(ca.stiffness, cb.stiffness) and ca.cameras == cb.cameras and ca.send == cb.send
            frames = sim.step(a)


def test_a_failing_worker_is_reported_with_its_traceback():
    with pytest.raises(RuntimeError, match="worker process"):
        BrainPool(_broken_player, [0, 1], worker_processes=1)


def _broken_player(description):
    if description == 1:
        raise ValueError("no brain")
    return None


def test_a_short_match_with_a_worker_process_completes(tmp_path):
    referee = RefereeConfig(initial_s=0.5, ready_s=2.0, set_s=0.5)
    summary = run_match(MatchConfig(half_s=1.0, seed=1, video=False, out_dir=tmp_path, players_per_team=1,
                                    referee=referee, brain_processes=1))
    assert summary["completed"] and summary["brain_processes"] == 1
