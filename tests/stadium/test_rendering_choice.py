"""The headless backend's choice: when no backend works, every later call says why, not something else."""

from __future__ import annotations

import subprocess
import sys

# A child process, so this test's own interpreter keeps its real backend. The probe is made to fail
# (as a starved one times out); the import-time choice in mujoco_gl swallows the failure so physics
# can go on, and mujoco is then imported. The camera's later call must give the probe's reason.
_CHILD = """
import os
os.environ.pop("MUJOCO_GL", None); os.environ.pop("ROBOTSTADIUM_GL_CHECKED", None)
from robotstadium.stadium import rendering
rendering._probe = lambda backend: f"{backend} timed out creating a context"
import robotstadium.stadium.mujoco_gl as gl
import mujoco
try:
    rendering.choose_backend()
except rendering.RenderingUnavailable as exc:
    print("first:", gl.BACKEND_ERROR is not None, "later:", exc)
"""


def test_a_failed_choice_is_reported_with_its_reason_after_mujoco_is_imported():
    res = subprocess.run([sys.executable, "-c", _CHILD], capture_output=True, text=True, timeout=120)
    assert res.returncode == 0, res.stderr
    out = res.stdout.strip()
    assert out.startswith("first: True later: no headless OpenGL backend works."), out
    assert "egl timed out creating a context" in out and "osmesa timed out" in out
    assert "imported before" not in out
