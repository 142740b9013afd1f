"""The soak's entry point with tiny halves: two matches in a row leave no descriptor or child
process behind (the 2 x 600 s figures come from `robotstadium soak-bench`)."""

from __future__ import annotations

from robotstadium.experiments.referee import RefereeConfig
from robotstadium.tools.soak import SoakConfig, run_soak


def test_two_matches_in_a_row_leave_nothing_behind(tmp_path):
    result = run_soak(SoakConfig(half_s=1.0, matches=2, players_per_team=1, brain_processes=1, out_dir=tmp_path,
                                 referee=RefereeConfig(initial_s=0.5, ready_s=1.0, set_s=0.5)))
    assert result["all_completed"]
    assert result["open_descriptors_growth_after_first"] <= 0 and result["child_processes_left"] == 0
    assert [p.name for p in sorted(tmp_path.iterdir())] == ["match_0", "match_1"]
    assert all(a["resident_mb"] > 0 for a in result["after_each_match"])
