"""A short recorded run read back through Rerun's own reader, and its video's size and rate."""

import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from rerun.chunk import RrdReader

from robotstadium.experiments.episode import EpisodeConfig, run_episode
from robotstadium.experiments.video import VideoConfig

SIM_S = 3.0


@pytest.fixture(scope="module")
def recorded_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("run")
    cfg = EpisodeConfig(seed=4, time_limit_s=SIM_S, out_dir=out, record=True, video=True,
                        video_config=VideoConfig(size_px=(1280, 720), fps=25.0))
    summary = run_episode(cfg)
    return summary, out


def _chunks(path):
    return list(RrdReader(path).stream())


def _rows(path, entity: str, component: str | None = None, timeline: str = "sim_time"):
    """(times in s, values of one component) of an entity, read chunk by chunk with Rerun's reader."""
    times, values = [], []
    for chunk in _chunks(path):
        if chunk.entity_path != entity or chunk.is_static:
            continue
        batch = chunk.to_record_batch()
        times += [t / 1e9 for t in batch.column(timeline).cast("int64").to_pylist()]  # ns
        if component is not None:
            values += batch.column(component).to_pylist()
    order = np.argsort(times, kind="stable")
    return [times[k] for k in order], [values[k] for k in order] if values else []


def test_the_recording_has_the_scene_every_camera_and_the_minds(recorded_run):
    summary, out = recorded_run
    entities = {c.entity_path for c in _chunks(out / "replay.rrd")}
    for path in ("/world/field/green_carpet", "/world/field/cylinders", "/world/ball", "/world/robots/r0/torso",
                 "/world/robots/r0/head", "/world/robots/r0/belief/pose", "/cameras/r0/CameraTop",
                 "/robots/r0/state", "/robots/r0/motion", "/game/score/yellow_goal"):
        assert path in entities, f"{path} missing from {sorted(entities)}"


def test_frames_and_time_range_are_the_runs(recorded_run):
    summary, out = recorded_run
    times, _ = _rows(out / "replay.rrd", "/world/ball")
    # one scene frame every 1/25 s of simulated time, from the first tick to the last
    assert len(times) == summary["replay"]["scene_frames"]
    assert len(times) == math.floor(summary["sim_time_s"] * 25 + 1e-6) + 1
    assert min(times) == pytest.approx(0.01, abs=1e-6)
    assert max(times) == pytest.approx(summary["sim_time_s"], abs=1e-6)
    assert summary["replay"]["time_range_s"] == [pytest.approx(0.01), pytest.approx(summary["sim_time_s"])]
    cam_times, _ = _rows(out / "replay.rrd", "/cameras/r0/CameraTop")
    bottom_times, _ = _rows(out / "replay.rrd", "/cameras/r0/CameraBottom")
    images = len(cam_times) + len(bottom_times)
    assert images == summary["replay"]["camera_images"]
    # the robot's cameras at their own rate (30 frames a second), not the scene's
    assert abs(images - 30 * summary["sim_time_s"]) <= 3


def test_the_state_timeline_starts_in_E1_and_holds_only_automaton_states(recorded_run):
    _, out = recorded_run
    times, values = _rows(out / "replay.rrd", "/robots/r0/state", "StateChange:state")
    states = [v[0] for v in values if v]
    assert states[0] == "E1" and set(states) <= {f"E{k}" for k in range(1, 9)}
    assert times == sorted(times)


def test_the_video_is_1280x720_at_25_fps_with_a_frame_per_scene_frame(recorded_run):
    import imageio.v2 as imageio

    summary, out = recorded_run
    reader = imageio.get_reader(out / "video.mp4")
    meta = reader.get_meta_data()
    assert tuple(meta["size"]) == (1280, 720) and meta["fps"] == pytest.approx(25.0)
    assert reader.count_frames() == summary["replay"]["scene_frames"]
    frame = reader.get_data(reader.count_frames() - 1)
    # the side panel is dark, the field is the carpet's green: the panel is beside the field, not on it
    field, panel = frame[:, :960], frame[:, 960:]
    green = (field[:, :, 1] > 100) & (field[:, :, 1] > field[:, :, 0] + 40)
    assert green.mean() > 0.4 and panel[600:].mean() < 40


def _cli(*args, env=None):
    program = Path(sys.executable).with_name("robotstadium")
    return subprocess.run([str(program), *args], capture_output=True, text=True, timeout=120, env=env)


@pytest.mark.parametrize("option, value", [("--video-size", "1280x"), ("--video-size", "100x100"),
                                           ("--video-fps", "0"), ("--video-fps", "1000")])
def test_bad_video_options_exit_2_naming_the_value(option, value):
    res = _cli("run", option, value)
    assert res.returncode == 2 and option in res.stderr and value.split("x")[0] in res.stderr
    assert "Traceback" not in res.stderr


def test_replay_of_a_missing_cut_or_foreign_file_exits_2_naming_it(recorded_run, tmp_path):
    _, out = recorded_run
    data = (out / "replay.rrd").read_bytes()
    cut, foreign = tmp_path / "cut.rrd", tmp_path / "foreign.rrd"
    cut.write_bytes(data[: len(data) // 2])
    foreign.write_bytes(b"not a recording\n" * 10)
    for path in (tmp_path / "missing.rrd", cut, foreign):
        res = _cli("replay", str(path), "--web")
        assert res.returncode == 2 and str(path) in res.stderr and "Traceback" not in res.stderr


def test_viewer_without_a_screen_exits_2_saying_so():
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    res = _cli("run", "--viewer", "--time-limit", "1", env=env)
    assert res.returncode == 2 and "--viewer" in res.stderr and "screen" in res.stderr
