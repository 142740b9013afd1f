"""`run --viewer` on a screen: a virtual one (Debian's Xvfb), on which MuJoCo's viewer opens a
window beside the simulation and the run ends normally. `make test` installs Xvfb when run as
root; where it is missing this test fails saying so."""

import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest


def _free_display() -> int:
    for n in range(90, 200):
        if not Path(f"/tmp/.X11-unix/X{n}").exists() and not Path(f"/tmp/.X{n}-lock").exists():
            return n
    raise RuntimeError("no free X display number")


def test_run_with_the_viewer_on_a_screen_completes(tmp_path):
    xvfb = shutil.which("Xvfb")
    if xvfb is None:
        pytest.fail("Xvfb is not installed: run `make test` as root, or apt-get install xvfb")
    display = _free_display()
    screen = subprocess.Popen([xvfb, f":{display}", "-screen", "0", "1280x800x24", "-nolisten", "tcp"],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 20
        while not Path(f"/tmp/.X11-unix/X{display}").exists() and time.monotonic() < deadline:
            time.sleep(0.2)
        env = dict(os.environ, DISPLAY=f":{display}")
        program = Path(sys.executable).with_name("robotstadium")
        res = subprocess.run([str(program), "run", "--viewer", "--time-limit", "2", "--no-video", "--no-record",
                              "--out", str(tmp_path / "run"), "--json"], capture_output=True, text=True, env=env,
                             timeout=300)
        assert res.returncode == 0, res.stderr[-2000:]
        assert '"sim_time_s": 2.0' in res.stdout.splitlines()[-1]
    finally:
        screen.terminate()
        screen.wait(timeout=10)
