"""MP4s and contact sheets of a motion, from the stadium's spectator view (benchmarks only)."""

from __future__ import annotations

from pathlib import Path

# The stadium first: it picks the headless OpenGL backend, which must happen before mujoco loads.
from robotstadium.stadium.simulation import Simulation  # isort: skip

import imageio.v2 as imageio  # noqa: E402
import mujoco  # noqa: E402
import numpy as np  # noqa: E402


def follow_camera(sim: Simulation, robot: int = 0, distance_m: float = 1.1, azimuth_deg: float = 135.0,
                  elevation_deg: float = -15.0) -> mujoco.MjvCamera:
    """A spectator camera looking at the robot from the front-right, close enough to see the feet."""
    t = sim.truth().robots[robot]
    cam = mujoco.MjvCamera()
    cam.type = mujoco.mjtCamera.mjCAMERA_FREE
    cam.lookat[:] = (t.x_m, t.y_m, 0.18)
    cam.distance, cam.azimuth, cam.elevation = distance_m, azimuth_deg, elevation_deg
    return cam


class Video:
    """Captures one frame every `every_ticks` control ticks (25 fps at 10 ms ticks) into an MP4."""

    def __init__(self, path: Path, width_px: int = 480, height_px: int = 360, every_ticks: int = 4,
                 azimuth_deg: float = 135.0) -> None:
        self.path = path
        self.size = (width_px, height_px)
        self.every_ticks = every_ticks
        self.azimuth_deg = azimuth_deg
        self._tick = 0
        self._writer = imageio.get_writer(str(path), fps=100.0 / every_ticks, macro_block_size=8)
        self.frames_written = 0

    def capture(self, sim: Simulation) -> None:
        self._tick += 1
        if self._tick % self.every_ticks:
            return
        image = sim.render_overview(*self.size, camera=follow_camera(sim, azimuth_deg=self.azimuth_deg))
        self._writer.append_data(image)
        self.frames_written += 1

    def close(self) -> None:
        self._writer.close()


def contact_sheet(images: list[np.ndarray], columns: int = 3) -> np.ndarray:
    """Images side by side in rows (for looking at a motion as one PNG)."""
    h, w = images[0].shape[:2]
    rows = []
    for i in range(0, len(images), columns):
        row = list(images[i:i + columns]) + [np.zeros_like(images[0])] * (columns - len(images[i:i + columns]))
        rows.append(np.concatenate(row, axis=1))
    return np.concatenate(rows, axis=0) if rows else np.zeros((h, w, 3), np.uint8)
