"""run: an interrupted episode says so and keeps its files; a given start is used exactly; an old
folder is never mixed with a new run."""

from __future__ import annotations

import json
import math

import pytest
from typer.testing import CliRunner

from robotstadium import cli
from robotstadium.experiments.episode import run_episode
from robotstadium.experiments.episode_config import EpisodeConfig, draw_start

cli._register()


def test_an_interrupted_run_says_interrupted_and_keeps_its_files(tmp_path):
    def stop(t: float) -> None:
        if t > 0.3:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        run_episode(EpisodeConfig(seed=3, video=False, out_dir=tmp_path), on_tick=stop)
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["outcome"] == "interrupted" and 0.3 <= summary["sim_time_s"] < 1.0
    assert (tmp_path / "trace.jsonl").exists() and not [p for p in tmp_path.iterdir() if p.name.startswith(".partial")]


def test_video_and_replay_grow_under_a_temporary_name_and_an_interrupted_run_keeps_them_whole(tmp_path):
    from robotstadium.experiments.video import VideoConfig
    from robotstadium.replay.files import check_recording

    seen_while_running = []

    def stop(t: float) -> None:
        if t > 0.5:
            seen_while_running.append(sorted(p.name for p in tmp_path.iterdir()))
            raise KeyboardInterrupt

    cfg = EpisodeConfig(seed=3, out_dir=tmp_path, video=True, record=True, video_config=VideoConfig(size_px=(320, 240)))
    with pytest.raises(KeyboardInterrupt):
        run_episode(cfg, on_tick=stop)
    running = seen_while_running[0]
    assert "video.mp4" not in running and "replay.rrd" not in running
    assert any(n.startswith(".partial") and n.endswith("video.mp4") for n in running)
    assert any(n.startswith(".partial") and n.endswith("replay.rrd") for n in running)
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["outcome"] == "interrupted" and summary["video"]["complete"]
    assert summary["video"]["path"] == str(tmp_path / "video.mp4") and summary["video"]["frames"] >= 12
    import imageio.v2 as imageio

    assert imageio.get_reader(tmp_path / "video.mp4").count_frames() == summary["video"]["frames"]
    assert check_recording(tmp_path / "replay.rrd")["chunks"] > 0
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".partial")]


@pytest.mark.parametrize("seed", range(30))
def test_a_given_ball_is_used_exactly_even_near_the_drawn_robot(seed):
    ball = (0.1, -0.2)
    robot, placed = draw_start(EpisodeConfig(seed=seed, ball_xy_m=ball))
    assert placed == ball and math.hypot(robot[0] - ball[0], robot[1] - ball[1]) >= 0.4
    given_robot = (0.0, 0.0, 0.0)
    assert draw_start(EpisodeConfig(seed=seed, robot_pose=given_robot, ball_xy_m=(0.2, 0.0))) == (given_robot, (0.2, 0.0))


def test_no_video_into_a_folder_with_a_video_is_refused_or_cleared(tmp_path):
    (tmp_path / "video.mp4").write_bytes(b"an earlier run's video")
    args = ["run", "--no-video", "--no-record", "--time-limit", "0.2", "--out", str(tmp_path)]
    refused = CliRunner().invoke(cli.app, args)
    assert refused.exit_code == 2 and "already holds results (video.mp4)" in refused.stderr
    cleared = CliRunner().invoke(cli.app, [*args, "--overwrite"])
    assert cleared.exit_code == 0, cleared.output
    assert not (tmp_path / "video.mp4").exists() and (tmp_path / "summary.json").exists()
