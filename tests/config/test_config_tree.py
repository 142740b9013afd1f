"""One configuration tree: built from the stages' dataclasses, validated, round-tripped through TOML."""

from __future__ import annotations

import json
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest
import typer
from typer.testing import CliRunner

from robotstadium.config import ConfigError, DEFAULT_CONFIGURATION, config_hash, load, to_toml
from robotstadium.config import commands as config_commands

REPO = Path(__file__).resolve().parents[2]


def _show(*args: str):
    app = typer.Typer()

    @app.callback()
    def _root() -> None:
        """A stand-in root."""

    config_commands.register(app)
    return CliRunner().invoke(app, ["config", "show", *args])


def test_show_prints_toml_that_config_reads_back_unchanged(tmp_path):
    first = _show("--set", "experiment.time_limit_s=60", "--set", "behavior.goalkeeper.guard_radius_m=0.5")
    assert first.exit_code == 0, first.output
    path = tmp_path / "c.toml"
    path.write_text(first.stdout)
    again = _show("--config", str(path))
    assert again.exit_code == 0 and again.stdout == first.stdout
    data = tomllib.loads(first.stdout)
    assert data["experiment"]["time_limit_s"] == 60.0 and data["behavior"]["goalkeeper"]["guard_radius_m"] == 0.5


def test_every_section_is_there_with_the_stages_own_defaults():
    from robotstadium.behavior.roles import ROLES
    from robotstadium.experiments.episode_config import EpisodeConfig
    from robotstadium.experiments.match import MatchConfig
    from robotstadium.field import DEFAULT_FIELD
    from robotstadium.motion.kicks import RIGHT_KICK_GEOMETRY
    from robotstadium.motion.walk import WalkConfig

    data = tomllib.loads(to_toml(DEFAULT_CONFIGURATION))
    assert {"field", "perception", "localization", "behavior", "motion", "experiment", "match"} <= set(data)
    assert set(ROLES) | {"team"} == set(data["behavior"])
    c = DEFAULT_CONFIGURATION
    assert c.field == DEFAULT_FIELD and c.motion.walk == WalkConfig()
    assert c.motion.kicks.forward == RIGHT_KICK_GEOMETRY["forward"]
    assert all(getattr(c.behavior, name) == spec.default_config for name, spec in ROLES.items())
    episode = EpisodeConfig()
    for key in ("time_limit_s", "robot_start_margin_m", "ball_start_margin_m", "push_force_n", "attack"):
        assert getattr(c.experiment, key) == getattr(episode, key)
    assert c.experiment.disturb == "none"
    assert (c.match.half_s, c.match.players_per_team) == (MatchConfig().half_s, MatchConfig().players_per_team)
    assert c.referee() == __import__("robotstadium.experiments.referee", fromlist=["RefereeConfig"]).RefereeConfig()
    # the perceptor's map is the field section's, not a second copy
    assert "field" not in data["perception"]["perceptor"]
    assert load(sets=["field.width_m=4.4"]).perception.perceptor.field.width_m == 4.4


@pytest.mark.parametrize("item, words", [
    ("behavior.field_player.no_such_threshold=1", ["unknown configuration key behavior.field_player.no_such_threshold", "1"]),
    ("behavior.striker.ball_close_m=1", ["unknown configuration key behavior.striker"]),
    ("motion.walk.step_duration_s=fast", ["motion.walk.step_duration_s", "'fast'"]),
    ("experiment.time_limit_s=7200", ["experiment.time_limit_s", "7200"]),
    ("localization.self_locator.particle_count=-5", ["localization.self_locator.particle_count", "-5"]),
    ("experiment.attack=red", ["experiment.attack", "'red'"]),
    ("match.players_per_team=4", ["match.players_per_team", "4"]),
])
def test_bad_keys_types_and_ranges_exit_2_naming_key_and_value(item, words):
    result = _show("--set", item)
    assert result.exit_code == 2
    for word in words:
        assert word in result.output, result.output
    with pytest.raises(ConfigError):
        load(sets=[item])


def test_the_settings_reach_every_stage_of_the_player():
    from robotstadium.player import Player, PlayerConfig

    c = load(sets=["localization.self_locator.particle_count=50", "localization.ball_filter.lost_after_s=2.5",
                   "behavior.field_player.ball_close_m=0.3", "motion.walk.step_duration_s=0.4"])
    player = Player(PlayerConfig(settings=c.player_settings))
    assert player.self_locator.config.particle_count == 50
    assert player.ball_filter.config.lost_after_s == 2.5
    assert player.behavior.config.ball_close_m == 0.3
    assert player.motion.config.walk.step_duration_s == 0.4


def test_the_hash_follows_the_values():
    assert config_hash(load()) == config_hash(DEFAULT_CONFIGURATION)
    assert config_hash(load(sets=["match.half_s=300"])) != config_hash(DEFAULT_CONFIGURATION)


def test_a_flag_and_its_key_are_the_same_setting(tmp_path):
    code = "from robotstadium.cli import main; main()"
    summaries = []
    for k, extra in enumerate((["--time-limit", "0.3"], ["--set", "experiment.time_limit_s=0.3"])):
        out = tmp_path / str(k)
        result = subprocess.run([sys.executable, "-c", code, "run", "--seed", "2", "--no-video", "--out", str(out),
                                 "--json", *extra], cwd=REPO, capture_output=True, text=True, timeout=300)
        assert result.returncode == 0, result.stderr
        summaries.append(json.loads(result.stdout.strip().splitlines()[-1]))
        assert tomllib.loads((out / "config.toml").read_text())["experiment"]["time_limit_s"] == 0.3
    assert summaries[0]["config_hash"] == summaries[1]["config_hash"]
    assert summaries[0]["sim_time_s"] == summaries[1]["sim_time_s"] == 0.3
    assert summaries[0]["config"]["experiment"]["seed"] == 2


def test_the_kick_spots_have_one_home_in_motion_kicks():
    c = load(sets=["motion.kicks.forward.ball_x_m=0.16"])
    assert c.behavior.field_player.kicks.forward.ball_x_m == 0.16
    assert c.behavior.goalkeeper.common.kicks.forward.ball_x_m == 0.16
    data = tomllib.loads(to_toml(c))
    assert "kicks" not in data["behavior"]["field_player"] and data["motion"]["kicks"]["forward"]["ball_x_m"] == 0.16
