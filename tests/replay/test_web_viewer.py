"""A short recording opened by `robotstadium replay --web` in headless Chromium (Debian's package):
a screenshot of the web viewer shows the field, the carpet's green in the stadium's 3D view.

`make test` installs Chromium when run as root; where it is missing this test fails saying so."""

import re
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from robotstadium import nao
from robotstadium.motion.poses import STAND_POSE_RAD
from robotstadium.replay.layout import replay_blueprint
from robotstadium.replay.recorder import ReplayRecorder
from robotstadium.representations import ActuatorCommand
from robotstadium.stadium.simulation import Placement, Simulation, StadiumConfig

CHROMIUM, CHROMEDRIVER = "/usr/bin/chromium", "/usr/bin/chromedriver"
#: the flags that work on this kind of machine (no GPU, no network beyond loopback)
CHROMIUM_FLAGS = ("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                  "--disable-background-networking", "--disable-component-update", "--disable-sync",
                  "--window-size=1280,800")


def _short_recording(path: Path) -> None:
    sim = Simulation(StadiumConfig())
    frames = sim.reset(1, [Placement(-1.0, 0.3, 0.0)], ball_xy_m=(0.0, 0.0))
    recorder = ReplayRecorder(path, sim, ["r0"], blueprint=replay_blueprint(1))
    stand = ActuatorCommand(STAND_POSE_RAD.copy(), np.ones(nao.JOINT_COUNT), ("CameraTop",))
    while sim.time_s < 1.0:
        frames = sim.step([stand])
        recorder.tick(sim, frames, [None])
    recorder.close()


def _green_share(png: bytes) -> float:
    """Share of the stadium view's pixels (the layout's left three fifths, below the title bar,
    above the timelines) that are the carpet's green."""
    import cv2

    img = cv2.imdecode(np.frombuffer(png, np.uint8), cv2.IMREAD_COLOR)[:, :, ::-1].astype(int)
    h, w = img.shape[:2]
    view = img[int(0.12 * h): int(0.65 * h), : int(0.58 * w)]
    r, g, b = view[:, :, 0], view[:, :, 1], view[:, :, 2]
    return float(((g > 90) & (g > r + 40) & (g > b + 40)).mean())


def test_web_viewer_shows_the_field(tmp_path):
    if not (Path(CHROMIUM).exists() and Path(CHROMEDRIVER).exists()):
        pytest.fail(f"Chromium is not installed ({CHROMIUM}, {CHROMEDRIVER}): run `make test` as root, or "
                    "apt-get install chromium chromium-driver")
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    recording = tmp_path / "replay.rrd"
    _short_recording(recording)
    program = Path(sys.executable).with_name("robotstadium")
    server = subprocess.Popen([str(program), "replay", str(recording), "--web"], stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, text=True)
    driver = None
    try:
        line = server.stdout.readline()
        match = re.search(r"(http://127\.0\.0\.1:\d+/\S+)", line)
        assert match, f"no address printed: {line!r} {server.stderr.read() if server.poll() is not None else ''}"
        options = webdriver.ChromeOptions()
        options.binary_location = CHROMIUM
        for flag in CHROMIUM_FLAGS + (f"--user-data-dir={tmp_path / 'chromium-profile'}",):
            options.add_argument(flag)
        driver = webdriver.Chrome(options=options, service=Service(CHROMEDRIVER))
        driver.get(match.group(1))
        share, deadline = 0.0, time.monotonic() + 120
        while time.monotonic() < deadline:  # the viewer is WebAssembly: it loads, then streams the file
            time.sleep(2)
            png = driver.get_screenshot_as_png()
            share = _green_share(png)
            if share > 0.15:
                break
        (tmp_path / "web_viewer.png").write_bytes(png)
        assert share > 0.15, f"the stadium view shows {share:.1%} carpet green (screenshot {tmp_path / 'web_viewer.png'})"
    finally:
        if driver is not None:
            driver.quit()
        server.terminate()
        server.wait(timeout=20)
