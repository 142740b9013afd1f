"""`robotstadium motion-tune`: collects lying starts, searches, and writes a motion file that loads."""

import json

from typer.testing import CliRunner

from robotstadium.cli import _register, app
from robotstadium.motion.keyframes import load_motion
from robotstadium.tools.motion_tuning import duration_groups

_register()


def test_tunes_a_roll_and_writes_a_motion_file_the_player_can_load(tmp_path):
    result = CliRunner().invoke(app, ["motion-tune", "--motion", "roll_over_back", "--starts", "1",
                                      "--iterations", "1", "--out", str(tmp_path), "--json"])
    assert result.exit_code == 0, result.output
    figures = json.loads(result.output.strip().splitlines()[-1])
    assert figures["starts"] == 1 and figures["cost_s_before"] > 0
    tuned = load_motion("roll_over_back", tmp_path)
    original = load_motion("roll_over_back")
    assert [k.name for k in tuned.keyframes] == [k.name for k in original.keyframes]
    assert abs(tuned.duration_s - figures["duration_s_after"]) < 1e-2


def test_the_rise_steps_of_the_front_get_up_scale_as_one_group():
    groups = duration_groups(load_motion("get_up_front"))
    names = [k.name for k in load_motion("get_up_front").keyframes]
    rise = [g for g in groups if len(g) > 1]
    assert len(rise) == 1 and [names[i] for i in rise[0]][0] == "r70"


def test_an_unknown_motion_is_bad_input(tmp_path):
    result = CliRunner().invoke(app, ["motion-tune", "--motion", "kick_forward_right", "--out", str(tmp_path)])
    assert result.exit_code == 2 and "kick_forward_right" in result.output
