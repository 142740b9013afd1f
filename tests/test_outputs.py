"""Output folders: checked before any work, never mixed, files written whole (outputs.py)."""

from __future__ import annotations

import json
import os

import pytest

from robotstadium.errors import BadInput
from robotstadium import outputs


def test_a_file_a_system_folder_and_an_unwritable_folder_are_refused(tmp_path, monkeypatch):
    blocker = tmp_path / "a_file"
    blocker.write_text("x")
    with pytest.raises(BadInput, match="--out .*a_file: exists and is a file"):
        outputs.check_folder(blocker)
    with pytest.raises(BadInput, match="a_file is a file, not a folder"):
        outputs.check_folder(blocker / "sub")
    with pytest.raises(BadInput, match="inside the system folder /proc"):
        outputs.check_folder(outputs.Path("/proc/results"))
    with pytest.raises(BadInput, match="OUT /dev/null.bin: inside the system folder /dev"):
        outputs.check_file(outputs.Path("/dev/null.bin"), "OUT")
    # root writes anywhere, so the refusal is shown with os.access saying no, as for any other user
    monkeypatch.setattr(os, "access", lambda path, mode: False)
    with pytest.raises(BadInput, match="is not writable"):
        outputs.check_folder(tmp_path / "new")


def test_default_folders_differ_between_invocations():
    names = {outputs.default_folder("eval") for _ in range(20)}
    assert len(names) == 20 and all(n.name.startswith("eval-") for n in names)


def test_a_folder_with_results_needs_overwrite_which_clears_it(tmp_path):
    out = tmp_path / "run"
    outputs.prepare_folder(out)  # new: used
    (out / "video.mp4").write_bytes(b"old")
    with pytest.raises(BadInput, match="already holds results \\(video.mp4\\); give --overwrite"):
        outputs.prepare_folder(out)
    outputs.prepare_folder(out, overwrite=True)
    assert list(out.iterdir()) == []


def test_overwrite_never_clears_the_working_folder_or_a_project(tmp_path, monkeypatch):
    (tmp_path / "pyproject.toml").write_text("")
    with pytest.raises(BadInput, match="holds pyproject.toml"):
        outputs.prepare_folder(tmp_path, overwrite=True)
    monkeypatch.chdir(tmp_path / "..")
    with pytest.raises(BadInput, match="working, home or root folder"):
        outputs.prepare_folder(outputs.Path("."), overwrite=True)
    assert (tmp_path / "pyproject.toml").exists()


def test_resume_requires_the_same_manifest_and_names_the_difference(tmp_path):
    out = tmp_path / "eval"
    first = {"seed": 1, "episodes": 4, "time_limit_s": 60.0, "disturb": False}
    outputs.prepare_folder(out, manifest=first)
    (out / "episodes.sqlite").write_bytes(b"")
    outputs.prepare_folder(out, resume=True, manifest=first)
    with pytest.raises(BadInput, match="seed: stored 1, now 2; time_limit_s: stored 60.0, now 30.0"):
        outputs.prepare_folder(out, resume=True, manifest=dict(first, seed=2, time_limit_s=30.0))
    assert json.loads((out / outputs.MANIFEST_NAME).read_text()) == first
    (out / outputs.MANIFEST_NAME).unlink()
    with pytest.raises(BadInput, match="has no manifest.json"):
        outputs.prepare_folder(out, resume=True, manifest=first)


def test_an_interrupted_write_leaves_the_old_file_whole(tmp_path):
    path = tmp_path / "summary.json"
    outputs.write_text(path, "old")
    with pytest.raises(KeyboardInterrupt):
        with outputs.atomic_path(path) as tmp:
            tmp.write_text("half")
            raise KeyboardInterrupt
    assert path.read_text() == "old" and [p.name for p in tmp_path.iterdir()] == ["summary.json"]


def test_reads_are_capped(tmp_path):
    assert outputs.read_capped(outputs.Path("/dev/null"), 10, "FILE") == b""
    with pytest.raises(BadInput, match="FILE /dev/zero: longer than 688 bytes"):
        outputs.read_capped(outputs.Path("/dev/zero"), 688, "FILE")
    with pytest.raises(BadInput, match="cannot read it: no such file"):
        outputs.read_capped(tmp_path / "none", 10, "--config")
