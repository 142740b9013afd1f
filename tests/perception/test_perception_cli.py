"""`robotstadium calibrate` and `robotstadium perception-bench`: outputs, JSON line, bad input."""

from __future__ import annotations

import json

import numpy as np
import pytest
from typer.testing import CliRunner

from robotstadium import cli
from robotstadium.perception import colour_table as ct


@pytest.fixture(scope="module")
def runner():
    cli._register()
    return CliRunner()


def test_calibrate_writes_a_loadable_table(runner, tmp_path):
    out = tmp_path / "table.npz"
    res = runner.invoke(cli.app, ["calibrate", "--out", str(out), "--images", "4", "--json"])
    assert res.exit_code == 0, res.output
    summary = json.loads(res.stdout.strip().splitlines()[-1])
    assert summary["images"] == 4 and summary["pixel_recall"]["green"] > 0.95
    table = ct.load_table(out)
    assert table.classify(np.array([[[40, 140, 40]]], np.uint8))[0, 0] == ct.GREEN


def test_calibrate_rejects_bad_counts(runner, tmp_path):
    res = runner.invoke(cli.app, ["calibrate", "--out", str(tmp_path / "t.npz"), "--images", "0"])
    assert res.exit_code == 2 and "error: --images" in res.stderr


def test_bench_names_a_missing_table(runner, tmp_path):
    res = runner.invoke(cli.app, ["perception-bench", "--out", str(tmp_path), "--table", str(tmp_path / "nope.npz")])
    assert res.exit_code == 2 and "error:" in res.stderr and "nope.npz" in res.stderr


def test_bench_prints_its_figures_as_the_last_line(runner, tmp_path):
    res = runner.invoke(cli.app, ["perception-bench", "--out", str(tmp_path), "--samples", "3", "--pictures", "1", "--walks", "0",
                                  "--robot-samples", "3", "--json"])
    assert res.exit_code == 0, res.output
    figures = json.loads(res.stdout.strip().splitlines()[-1])
    for key in ("samples", "ball_recall", "ball_precision", "post_recall", "post_precision", "ball_error_rel_median",
                "triangulation_error_m_median", "triangulation_error_deg_median", "filter_error_m_median",
                "frame_ms_median", "robot_recall", "robot_precision", "robot_distance_error_rel_median"):
        assert key in figures
    assert figures["samples"] == 3
    assert len((tmp_path / "samples.jsonl").read_text().splitlines()) == 3
    assert list(tmp_path.glob("sample_*.png"))


@pytest.mark.parametrize("option, value", [("--samples", "0"), ("--walks", "-1"), ("--pixel-noise", "100"),
                                           ("--robot-samples", "-1")])
def test_bench_rejects_bad_options(runner, tmp_path, option, value):
    res = runner.invoke(cli.app, ["perception-bench", "--out", str(tmp_path), option, value])
    assert res.exit_code == 2 and f"error: {option}" in res.stderr


def test_perception_view_writes_the_picture_and_percepts(runner, tmp_path):
    res = runner.invoke(cli.app, ["perception-view", "--out", str(tmp_path), "--x", "0.5", "--json"])
    assert res.exit_code == 0, res.output
    percepts = json.loads(res.stdout.strip().splitlines()[-1])
    assert [(p["colour"], p["side"]) for p in percepts["posts"]] == [("yellow", "left"), ("yellow", "right")]
    assert (tmp_path / "perception.png").stat().st_size > 0
    bad = runner.invoke(cli.app, ["perception-view", "--out", str(tmp_path), "--x", "9"])
    assert bad.exit_code == 2 and "--x 9.0" in bad.stderr and "placement (9.00, 0.00) m is outside" in bad.stderr
