"""Videos that show the play: the field on the left, a side panel on the right with what the
robots see and think, the clock and (in a match) the score and the GameController's state.

The panel sits beside the field, never over it, so it cannot hide a robot or the ball. Frames are
rendered and encoded in a thread of its own, with its own copy of the model and its own MjData
(the simulation changes colours and gains in its model while it runs): MuJoCo and ffmpeg leave
Python's lock while they work, so on a machine with a free core the video costs little wall time.

The file grows under a temporary name (outputs.partial_name) and takes its own name when it is
closed whole: a run killed outright leaves no half-written `video.mp4`; an interrupted run
(Ctrl-C, SIGTERM) closes the writer on its way out and keeps the video of what was played.
"""

from __future__ import annotations

import copy
import math
import os
import queue
import threading
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from robotstadium.outputs import partial_name

MIN_SIZE_PX = (320, 240)
MAX_SIZE_PX = (3840, 2160)
MIN_FPS, MAX_FPS = 1.0, 60.0


@dataclass(frozen=True)
class VideoConfig:
    size_px: tuple[int, int] = (1280, 720)
    fps: float = 25.0
    #: the field is rendered at this share of its pixels' size and scaled up: llvmpipe's cost
    #: grows with the pixel count (960x720 took 30-33 ms a frame, 640x480 14-20 ms)
    render_scale: float = 2.0 / 3.0
    panel_share: float = 0.25  # of the width
    #: x264's fastest preset: 7 ms of CPU a 1280x720 frame against 10 ms for veryfast, for a file
    #: about three times larger (2-3 MB a minute)
    encoder_preset: str = "ultrafast"


def parse_video_size(text: str) -> tuple[int, int]:
    """'1280x720' -> (1280, 720); ValueError naming the option and the value otherwise."""
    parts = text.lower().split("x")
    try:
        w, h = (int(p) for p in parts)
    except ValueError:
        raise ValueError(f"--video-size must be WIDTHxHEIGHT in pixels (e.g. 1280x720), got {text!r}") from None
    validate_video(VideoConfig(size_px=(w, h)))
    return w, h


def validate_video(cfg: VideoConfig) -> None:
    w, h = cfg.size_px
    if not (MIN_SIZE_PX[0] <= w <= MAX_SIZE_PX[0] and MIN_SIZE_PX[1] <= h <= MAX_SIZE_PX[1]) or w % 2 or h % 2:
        raise ValueError(f"--video-size must be even numbers from {MIN_SIZE_PX[0]}x{MIN_SIZE_PX[1]} to "
                         f"{MAX_SIZE_PX[0]}x{MAX_SIZE_PX[1]}, got {w}x{h}")
    if not (math.isfinite(cfg.fps) and MIN_FPS <= cfg.fps <= MAX_FPS):
        raise ValueError(f"--video-fps must be in [{MIN_FPS:g}, {MAX_FPS:g}], got {cfg.fps}")


@dataclass(frozen=True)
class Panel:
    """What the side panel shows in one frame."""

    title_lines: tuple[str, ...]
    images: tuple[np.ndarray, ...] = ()  # robot camera images (RGB), detections drawn
    image_labels: tuple[str, ...] = ()
    lines: tuple[str, ...] = ()


class VideoWriter:
    def __init__(self, path: Path, model, config: VideoConfig = VideoConfig()) -> None:
        validate_video(config)
        self.config = config
        self.path = Path(path)
        self._partial = partial_name(self.path)
        self.frames = 0
        self._next_s = 0.0
        self._model = copy.deepcopy(model)
        self._queue: queue.Queue = queue.Queue(maxsize=8)
        self._error: BaseException | None = None
        self._summary: dict | None = None
        self._thread = threading.Thread(target=self._run, name="video", daemon=True)
        self._thread.start()

    def due(self, time_s: float) -> bool:
        if time_s + 1e-9 < self._next_s:
            return False
        self._next_s += 1.0 / self.config.fps
        return True

    def add(self, data, panel: Panel) -> None:
        if self._error is not None:
            raise RuntimeError(f"the video writer failed: {self._error}") from self._error
        self._queue.put((data.qpos.copy(), panel))  # blocks when the renderer is behind
        self.frames += 1

    def close(self) -> dict:
        """Ends the file; it takes its name only if every frame was encoded (else it stays under
        its temporary name, which the returned summary gives). Returns what was written."""
        if self._summary is not None:
            return self._summary
        if self._thread.is_alive():
            self._queue.put(None)
            self._thread.join()
        whole = self._error is None and self._partial.exists()
        if whole:
            os.replace(self._partial, self.path)
        written = self.path if whole else self._partial if self._partial.exists() else None
        self._summary = {"path": str(written) if written else None, "frames": self.frames, "complete": whole,
                         "size_bytes": written.stat().st_size if written else 0}
        if self._error is not None:
            self._summary["error"] = f"{type(self._error).__name__}: {self._error}"
        return self._summary

    # --- the video thread --------------------------------------------------------------------
    def _run(self) -> None:
        import imageio.v2 as imageio
        import mujoco

        from robotstadium.stadium.camera_render import sized_renderer
        from robotstadium.stadium.rendering import choose_backend
        from robotstadium.stadium.simulation import overview_camera

        writer = None
        try:
            choose_backend()
            w, h = self.config.size_px
            panel_w = int(round(w * self.config.panel_share)) // 2 * 2
            field_w = w - panel_w
            rw, rh = int(field_w * self.config.render_scale) // 2 * 2, int(h * self.config.render_scale) // 2 * 2
            renderer = sized_renderer(self._model, rh, rw)
            data = mujoco.MjData(self._model)
            camera = overview_camera()
            camera.distance *= max(1.0, (4 / 3) / (field_w / h))  # a narrower field area: step back
            writer = imageio.get_writer(self._partial, fps=self.config.fps, codec="libx264", quality=6,
                                        macro_block_size=16, ffmpeg_log_level="error",
                                        output_params=["-preset", self.config.encoder_preset])
            while True:
                item = self._queue.get()
                if item is None:
                    break
                qpos, panel = item
                data.qpos[:] = qpos
                mujoco.mj_kinematics(self._model, data)
                mujoco.mj_camlight(self._model, data)
                renderer.update_scene(data, camera=camera)
                field = cv2.resize(renderer.render(), (field_w, h), interpolation=cv2.INTER_LINEAR)
                frame = np.empty((h, w, 3), np.uint8)
                frame[:, :field_w] = field
                frame[:, field_w:] = draw_panel(panel, panel_w, h)
                writer.append_data(frame)
        except BaseException as exc:  # reported to the simulation's thread at its next add()
            self._error = exc
            while True:  # drain so that add() never blocks on a dead thread
                try:
                    if self._queue.get(timeout=0.5) is None:
                        break
                except queue.Empty:
                    break
        finally:
            if writer is not None:
                writer.close()


def _text(img: np.ndarray, text: str, y: int, scale: float = 0.5, colour=(235, 235, 235)) -> None:
    cv2.putText(img, text, (8, y), cv2.FONT_HERSHEY_SIMPLEX, scale, colour, 1, cv2.LINE_AA)


def draw_panel(panel: Panel, width_px: int, height_px: int) -> np.ndarray:
    img = np.full((height_px, width_px, 3), 28, np.uint8)
    y = 24
    for k, line in enumerate(panel.title_lines):
        _text(img, line, y, 0.6 if k == 0 else 0.5, (255, 255, 255))
        y += 24 if k == 0 else 20
    y += 4
    if panel.images:
        columns = 1 if len(panel.images) == 1 else 2
        tile_w = (width_px - 8 * (columns + 1)) // columns
        for k, (image, label) in enumerate(zip(panel.images, panel.image_labels or [""] * len(panel.images))):
            tile_h = int(round(tile_w * image.shape[0] / image.shape[1]))
            row, col = divmod(k, columns)
            x0 = 8 + col * (tile_w + 8)
            y0 = y + row * (tile_h + 20)
            if y0 + tile_h + 16 > height_px:
                break
            img[y0 + 14: y0 + 14 + tile_h, x0: x0 + tile_w] = cv2.resize(image, (tile_w, tile_h), interpolation=cv2.INTER_NEAREST)
            cv2.putText(img, label, (x0, y0 + 11), cv2.FONT_HERSHEY_SIMPLEX, 0.4, (220, 220, 220), 1, cv2.LINE_AA)
        rows = math.ceil(len(panel.images) / columns)
        y += rows * (tile_h + 20) + 8
    for line in panel.lines:
        if y > height_px - 6:
            break
        _text(img, line, y, 0.45)
        y += 18
    return img
