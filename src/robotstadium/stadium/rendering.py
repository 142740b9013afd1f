"""Headless OpenGL for MuJoCo's renderer: EGL first, then OSMesa; a clear error when neither works."""

from __future__ import annotations

import os
import subprocess
import sys

_CHOSEN: str | None = None
_FAILED: str | None = None  # why the first choice found no backend: a later call says that, not what followed
_PROBE_TIMEOUT_S = 180.0  # a starved probe (nice 19 beside a loaded machine) took over 60 s to make its context
_PACKAGES = {"egl": "libegl1 libegl-mesa0 libgl1-mesa-dri", "osmesa": "libosmesa6"}


class RenderingUnavailable(RuntimeError):
    pass


def _probe(backend: str) -> str | None:
    """Try to create a context in a child process (a failed GL init can poison this one)."""
    code = (
        "import mujoco\n"
        "m = mujoco.MjModel.from_xml_string('<mujoco><worldbody><geom size=\"1\"/></worldbody></mujoco>')\n"
        "r = mujoco.Renderer(m, 8, 8); r.render()\n"
    )
    env = dict(os.environ, MUJOCO_GL=backend, PYOPENGL_PLATFORM=backend)
    try:
        res = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                             timeout=_PROBE_TIMEOUT_S)
    except subprocess.TimeoutExpired:
        return f"timed out creating a context ({_PROBE_TIMEOUT_S:g} s)"
    if res.returncode == 0:
        return None
    lines = (res.stderr or res.stdout).strip().splitlines()
    return lines[-1] if lines else f"exit code {res.returncode}"


def choose_backend() -> str:
    """Pick and export MUJOCO_GL before mujoco's renderer is first used. Cached per process."""
    global _CHOSEN, _FAILED
    if _CHOSEN:
        return _CHOSEN
    if _FAILED is not None:  # mujoco_gl's import-time choice failed and let physics go on: its reason
        raise RenderingUnavailable(_FAILED)
    if "mujoco" in sys.modules and os.environ.get("MUJOCO_GL") is None:
        raise RenderingUnavailable("mujoco was imported before robotstadium.stadium: set MUJOCO_GL=egl or osmesa")
    wanted = os.environ.get("MUJOCO_GL")
    candidates = [wanted] if wanted in ("egl", "osmesa", "glfw") else ["egl", "osmesa"]
    reasons = []
    for backend in candidates:
        if backend in ("egl", "osmesa") and os.environ.get("ROBOTSTADIUM_GL_CHECKED") != backend:
            why = _probe(backend)
            if why is not None:
                reasons.append(f"{backend}: {why} (Debian package(s): {_PACKAGES.get(backend, '?')})")
                continue
        os.environ["MUJOCO_GL"] = backend
        os.environ["PYOPENGL_PLATFORM"] = backend
        os.environ["ROBOTSTADIUM_GL_CHECKED"] = backend  # child processes need not probe again
        # llvmpipe rasterising in the calling thread (0) beats handing each small image to a
        # worker thread (1 took 3.3 ms an image against 2.8 ms for 0, measured at 160x120)
        os.environ.setdefault("LP_NUM_THREADS", "0")
        _CHOSEN = backend
        return backend
    _FAILED = "no headless OpenGL backend works. " + "; ".join(reasons) + ". Run `make setup` as root to install them."
    raise RenderingUnavailable(_FAILED)
