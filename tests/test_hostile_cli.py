"""Hostile command lines exit 2 naming the option and the value, before any work, no traceback."""

from __future__ import annotations

import pytest
from typer.testing import CliRunner

from robotstadium import cli

cli._register()


@pytest.mark.parametrize("args, words", [
    (["gc", "decode", "/dev/zero"], ["FILE /dev/zero", "longer than 688 bytes"]),
    (["gc", "listen", "--timeout", "nan"], ["--timeout", "nan"]),
    (["gc", "listen", "--team", "300"], ["--team", "300"]),
    (["gc", "sample", "/proc/packet.bin"], ["OUT /proc/packet.bin", "system folder /proc"]),
    (["run", "--out", "/proc/x"], ["--out /proc/x", "system folder /proc"]),
    (["eval", "--out", "/sys/x"], ["--out /sys/x", "system folder /sys"]),
    (["match", "--out", "/dev/x"], ["--out /dev/x", "system folder /dev"]),
    (["view", "--out", "/etc/x"], ["--out /etc/x", "system folder /etc"]),
    (["perception-view", "--out", "/usr/x"], ["--out /usr/x", "system folder /usr"]),
    (["tournament", "--resume"], ["--resume needs --out"]),
    (["eval", "--seed", "-1"], ["--seed", "-1"]),
    (["match", "--seed", str(2**63)], ["--seed", str(2**63)]),
    (["run", "--config", "/dev/zero"], ["--config /dev/zero", "not a regular file"]),
    (["config", "show", "--set", "faults.weak_joint=Knee"], ["faults.weak_joint", "'Knee'"]),
    (["faults-bench", "--faults", "nope"], ["--faults", "nope"]),
    (["soak-bench", "--matches", "1"], ["--matches", "1"]),
    # a flag that goes through the configuration tree is named as typed, with its key
    (["run", "--time-limit", "nan"], ["--time-limit nan", "experiment.time_limit_s"]),
    (["eval", "--push-every", "-1"], ["--push-every -1.0", "experiment.push_every_s"]),
    (["run", "--set", "experiment.time_limit_s=nan"], ["configuration key experiment.time_limit_s", "nan"]),
    # the bench-type commands and replay
    (["env-bench", "--seed", "-1"], ["--seed", "-1"]),
    (["env-bench", "--seed", str(2**64)], ["--seed", str(2**64)]),
    (["motion-tune", "--out", "/proc/x"], ["--out /proc/x", "system folder /proc"]),
    (["motion-bench", "--sections", ","], ["--sections", "','"]),
    (["bench", "--sim-seconds", "nan"], ["--sim-seconds", "nan"]),
    (["faults-bench", "--faults", ","], ["--faults ','", "names no fault"]),
    (["ablation", "--seed", "-1"], ["--seed", "-1"]),
    (["ablation", "--disturb", "nope"], ["--disturb", "'nope'"]),
    (["ablation", "--out", "/proc/x"], ["--out /proc/x", "system folder /proc"]),
    (["perception-view", "--x", "nan"], ["--x", "nan"]),
    (["perception-view", "--yaw-deg", "inf"], ["--yaw-deg", "inf"]),
    (["perception-bench", "--table", "/nonexistent.npz"], ["--table /nonexistent.npz"]),
    (["perception-bench", "--table", "/dev/zero"], ["--table /dev/zero", "not a regular file"]),
    (["replay", "/nonexistent.rrd"], ["FILE /nonexistent.rrd", "no such file"]),
    (["replay", "/dev/zero"], ["FILE /dev/zero", "not a file"]),
    (["replay", "/nonexistent.rrd", "--port", "70000"], ["--port", "70000"]),
])
def test_bad_input_names_option_and_value(args, words):
    result = CliRunner().invoke(cli.app, args)
    assert result.exit_code == 2, result.output
    for word in words:
        assert word in result.stderr, result.stderr
    assert "Traceback" not in result.output


def test_an_existing_file_as_out_is_refused_and_kept(tmp_path):
    target = tmp_path / "results"
    target.write_text("keep me")
    for command in (["run"], ["eval"], ["match"], ["view"], ["tournament"], ["perception-bench"]):
        result = CliRunner().invoke(cli.app, [*command, "--out", str(target)])
        assert result.exit_code == 2 and "exists and is a file, not a folder" in result.stderr, (command, result.stderr)
    assert target.read_text() == "keep me"


def test_motion_tune_never_overwrites_a_tuned_motion_without_overwrite(tmp_path):
    (tmp_path / "get_up_front.json").write_text("an earlier tuning")
    result = CliRunner().invoke(cli.app, ["motion-tune", "--out", str(tmp_path)])
    assert result.exit_code == 2 and "already holds get_up_front.json" in result.stderr, result.stderr
    assert (tmp_path / "get_up_front.json").read_text() == "an earlier tuning"
