"""MuJoCo's interactive viewer beside a running simulation (`run --viewer`, `match --viewer`).

It needs a screen: where there is none the command stops before the simulation starts, with a
message saying why, instead of failing deep inside GLFW.
"""

from __future__ import annotations

import os
import subprocess
import sys
import time

#: the viewer is shown at most this often (it copies the whole model and data each time)
SYNC_HZ = 30.0

_PROBE = (
    "import sys, glfw\n"
    "if not glfw.init(): sys.exit(3)\n"
    "glfw.window_hint(glfw.VISIBLE, glfw.FALSE)\n"
    "w = glfw.create_window(64, 64, 'probe', None, None)\n"
    "sys.exit(0 if w else 4)\n"
)


class ViewerUnavailable(RuntimeError):
    pass


def check_display() -> None:
    """Raises ViewerUnavailable unless a GLFW window can be opened here."""
    if not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        raise ViewerUnavailable("--viewer needs a screen, and there is none here (DISPLAY is not set); "
                                "record a replay instead and open it with `robotstadium replay FILE --web`")
    try:
        res = subprocess.run([sys.executable, "-c", _PROBE], capture_output=True, text=True, timeout=30)
    except subprocess.TimeoutExpired:
        raise ViewerUnavailable(f"--viewer: opening a window on display {os.environ.get('DISPLAY')!r} timed out") from None
    if res.returncode != 0:
        why = (res.stderr.strip().splitlines() or [f"exit code {res.returncode}"])[-1]
        raise ViewerUnavailable(f"--viewer: no OpenGL window can be opened on display "
                                f"{os.environ.get('DISPLAY') or os.environ.get('WAYLAND_DISPLAY')!r} ({why})")


class LiveViewer:
    def __init__(self, model, data) -> None:
        import mujoco.viewer

        from robotstadium.stadium.simulation import overview_camera

        self._handle = mujoco.viewer.launch_passive(model, data, show_left_ui=False, show_right_ui=False)
        view = overview_camera()  # the videos' view of the whole field, to start from
        with self._handle.lock():
            cam = self._handle.cam
            cam.lookat[:] = view.lookat
            cam.distance, cam.azimuth, cam.elevation = view.distance, view.azimuth, view.elevation
        self._next_wall_s = 0.0

    def sync(self) -> None:
        """Shows the current state, at most SYNC_HZ times a wall-clock second; a window the user
        closed stays closed and the simulation goes on."""
        if self._handle is None:
            return
        now = time.monotonic()
        if now < self._next_wall_s:
            return
        self._next_wall_s = now + 1.0 / SYNC_HZ
        if not self._handle.is_running():
            self._handle = None
            return
        self._handle.sync()

    def close(self) -> None:
        if self._handle is not None:
            self._handle.close()
            self._handle = None
