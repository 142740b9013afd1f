"""A short refereed match in physics, one robot a side: it completes and logs as it goes."""

import json

import pytest

from robotstadium.experiments.match import MatchConfig, run_match, start_placements
from robotstadium.experiments.referee import RefereeConfig
from robotstadium.field import DEFAULT_FIELD


@pytest.fixture(scope="module")
def short_match(tmp_path_factory):
    out = tmp_path_factory.mktemp("match")
    # both halves with every state, shortened: about 12 s simulated
    referee = RefereeConfig(initial_s=0.5, ready_s=3.0, set_s=0.5)
    summary = run_match(MatchConfig(half_s=2.0, seed=3, video=False, out_dir=out, players_per_team=1, referee=referee))
    return summary, out


def test_short_match_completes_with_every_state_in_the_events_log(short_match):
    summary, out = short_match
    assert summary["completed"] is True and summary["robots"] == 2
    assert summary["sim_time_s"] >= 2 * 2.0 + 2 * (3.0 + 0.5) + 0.5 - 0.05
    events = [json.loads(line) for line in (out / "events.jsonl").read_text().splitlines()]
    states = [e["state"] for e in events if e["event"] == "state"]
    assert states[:3] == ["READY", "SET", "PLAYING"] and states[-1] == "FINISHED"
    assert states.count("PLAYING") == 2 + len(summary["goals"])  # two halves, and a kick-off per goal
    assert any(e["event"] == "half_time" for e in events) and events[-1]["event"] == "finished"
    assert json.loads((out / "score.json").read_text())["score"] == summary["score"]
    assert json.loads((out / "summary.json").read_text())["completed"] is True


def test_robots_talked_to_the_referee_and_each_other_within_the_budget(short_match):
    summary, _ = short_match
    assert summary["return_packets"] > 0  # ALIVE answers to the GameController
    assert summary["team_messages"] > 0 and summary["team_message_bitrate_bps"] < 1e6
    assert summary["rtf"] > 0 and set(summary["falls_by_state"]) <= {"INITIAL", "READY", "SET", "PLAYING", "FINISHED"}
    assert summary["falls_per_robot_minute"] == round(len(summary["falls"]) / (2 * summary["sim_time_s"] / 60), 3)
    for key in ("collisions", "pushing_fouls", "own_goals", "localization_valid_share"):
        assert key in summary
    # the robots told their poses in PLAYING: the errors are measured, not assumed
    assert summary["localization_samples"] > 0
    if summary["localization_error_m_median"] is not None:
        assert 0.0 <= summary["localization_error_m_median"] <= summary["localization_error_m_p95"]
    assert summary["gamecontroller"] == {"mode": "builtin"} and summary["interrupted"] is None


def test_start_placements_are_on_own_touch_lines():
    placements = start_placements(3)
    assert [p.x_m < 0 for p in placements] == [True] * 3 + [False] * 3
    assert all(DEFAULT_FIELD.inside_field(p.x_m, p.y_m) and abs(p.y_m) > 1.5 for p in placements)


def test_bad_match_configuration_is_refused():
    with pytest.raises(ValueError):
        run_match(MatchConfig(half_s=0.5))
    with pytest.raises(ValueError):
        run_match(MatchConfig(half_s=10.0, players_per_team=4))


def test_a_match_is_played_on_the_field_its_referee_judges(monkeypatch, tmp_path):
    from robotstadium.experiments import match
    from robotstadium.field import FieldConfig

    built = []

    class Recorded(match.Simulation):
        def __init__(self, config):
            super().__init__(config)
            built.append(self)

        def reset(self, seed, placements=None, **kw):
            self.placements = placements
            return super().reset(seed, placements, **kw)

    monkeypatch.setattr(match, "Simulation", Recorded)
    big = FieldConfig(length_m=7.0, width_m=5.0)
    referee = RefereeConfig(initial_s=0.3, ready_s=0.5, set_s=0.2, field=big)
    summary = run_match(MatchConfig(half_s=1.0, seed=1, video=False, out_dir=tmp_path, players_per_team=1,
                                    referee=referee))
    assert summary["completed"]
    sim = built[0]
    assert sim.config.world.field == big
    assert [(p.x_m, p.y_m) for p in sim.placements] == [(p.x_m, p.y_m) for p in start_placements(1, big)]
    assert all(abs(p.y_m) == pytest.approx(2.5 - 0.15) for p in sim.placements)
