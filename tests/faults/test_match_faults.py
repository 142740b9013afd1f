"""A short match with half of the GameController's packets lost: every robot follows every state
change, from the packets it hears and the copies its teammates relay."""

from __future__ import annotations

import json

from robotstadium.experiments.match import MatchConfig, run_match
from robotstadium.experiments.referee import RefereeConfig
from robotstadium.faults import FaultsConfig


def test_half_the_packets_lost_every_robot_follows_every_state_change(tmp_path):
    referee = RefereeConfig(initial_s=0.5, ready_s=3.0, set_s=1.0)
    summary = run_match(MatchConfig(half_s=3.0, seed=5, video=False, out_dir=tmp_path, players_per_team=2,
                                    referee=referee, faults=FaultsConfig(gc_loss_fraction=0.5), trace_game_states=True))
    states = summary["game_states"]
    assert states["state_changes_missed"] == 0 and states["state_changes_followed"] >= 4 * 6
    assert states["state_lag_s_max"] <= 2.0
    assert 0.4 < summary["faults"]["gc_packets_lost"] / (summary["faults"]["gc_packets_lost"]
                                                         + summary["faults"]["gc_packets_passed"]) < 0.6
    assert summary["relayed_gamecontroller_packets"] > 0
    lines = [json.loads(line) for line in (tmp_path / "game_states.jsonl").read_text().splitlines()]
    assert {line["robot"] for line in lines} == {-1, 0, 1, 2, 3}
