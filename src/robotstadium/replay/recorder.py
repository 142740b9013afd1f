"""`replay.rrd`: the hook the episode and the match loops call once per control tick.

Time is the simulated clock (timeline `sim_time`). What is written:

    world/...                       the stadium (scene.py): shapes once, body poses per frame
    world/robots/r<k>/belief/pose   where the robot believes it stands (arrow), .../truth/pose where it does
    world/robots/r<k>/belief/ball   where it believes the ball is
    cameras/r<k>/<camera>           every image the robot got, at its camera's own rate (JPEG),
                                    with .../ball, .../posts, .../beacons: what its vision found
    robots/r<k>/state, motion, role, game_action   state timelines; robots/r<k>/transitions: the events
    robots/r<k>/localization/pose_error_m, ball_error_m
    game/state, game/secondary_state, game/score/<team>, game/events

Everything is buffered and sent as columns every `flush_every_s` of simulated time (columns.py).
The file grows under a temporary name (outputs.partial_name) and takes its own when closed, so a
`replay.rrd` is always a whole recording (a run killed outright leaves only the temporary file,
which `rerun` still opens).
"""

from __future__ import annotations

import math
import os
import uuid
from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

import cv2
import numpy as np
import rerun as rr

from robotstadium.field import COLOURS_RGBA
from robotstadium.outputs import partial_name
from robotstadium.replay.columns import TIMELINE, ColumnBuffer
from robotstadium.replay.minds import MindSnapshot
from robotstadium.replay.scene import BodyPoses, log_static_scene

APPLICATION_ID = "robotstadium"
_ARROW = ("origins", "vectors")
_ELLIPSE = ("centers", "half_sizes")


@dataclass(frozen=True)
class ReplayConfig:
    scene_hz: float = 25.0  # body poses and beliefs per simulated second
    jpeg_quality: int = 70  # a 160x120 camera image is about 2.6 kB
    #: a send costs about 0.7 ms whatever its rows (measured): rarely, but not so rarely that a
    #: killed run loses much
    flush_every_s: float = 5.0


@dataclass(frozen=True)
class GameView:
    """What the GameController says, as the replay shows it."""

    state: str  # e.g. "1st half PLAYING"
    secondary_state: str
    score: tuple[int, ...]


def _colour(name: str) -> list[int]:
    return [int(round(255 * c)) for c in COLOURS_RGBA[name][:3]]


class ReplayRecorder:
    def __init__(self, path: Path, sim, robot_labels: Sequence[str], team_names: Sequence[str] = (),
                 robot_colours: Sequence[str] | None = None, config: ReplayConfig = ReplayConfig(),
                 blueprint=None) -> None:
        self.path = Path(path)
        self._partial = partial_name(self.path)
        self.config = config
        self.stream = rr.RecordingStream(APPLICATION_ID, recording_id=str(uuid.uuid4()))
        self.stream.save(self._partial, default_blueprint=blueprint)
        self.stream.set_time(TIMELINE, duration=0.0)
        log_static_scene(self.stream, sim.model)
        self.poses = BodyPoses(self.stream, sim.model)
        self.team_names = list(team_names)
        n = sim.robot_count
        colours = list(robot_colours or ["white"] * n)
        self._buffers: dict[str, ColumnBuffer] = {}
        for r in range(n):
            base = f"world/robots/r{r}"
            label = robot_labels[r]
            self._buffer(f"{base}/belief/pose", rr.Arrows3D, _ARROW, colors=_colour(colours[r]), labels=label,
                         radii=0.015)
            self._buffer(f"{base}/truth/pose", rr.Arrows3D, _ARROW, colors=[30, 30, 30], radii=0.01)
            self._buffer(f"{base}/belief/ball", rr.Points3D, ("positions",), colors=_colour(colours[r]), radii=0.035)
        self._last: dict[str, str] = {}
        self._image_height_px: dict[tuple[int, str], int] = {}
        self._next_scene_s = 0.0
        self._next_flush_s = config.flush_every_s
        self.camera_images = 0
        self.first_time_s: float | None = None
        self.last_time_s = 0.0
        self._closed = False
        self.first_time_s = float(sim.time_s)  # the start, before the first tick
        self._scene_frame(sim, [None] * n, self.first_time_s)
        # then on the grid of 1/scene_hz (as the video's frames), the first tick at or after each
        self._next_scene_s = (math.floor(self.first_time_s * config.scene_hz + 1e-6) + 1) / config.scene_hz

    def _buffer(self, path: str, archetype: type, fields: tuple[str, ...] = (), **constant) -> ColumnBuffer:
        if path not in self._buffers:
            self._buffers[path] = ColumnBuffer(self.stream, path, archetype, fields, **constant)
        return self._buffers[path]

    # --- per tick -------------------------------------------------------------------------------
    def tick(self, sim, frames: Sequence, minds: Sequence[MindSnapshot | None], game: GameView | None = None,
             force_frame: bool = False, truth=None) -> None:
        """`truth`: this tick's `sim.truth()` when the caller has it already (it is read again
        otherwise, at each scene frame)."""
        t = float(sim.time_s)
        self.last_time_s = t
        for r, frame in enumerate(frames):
            for camera, image in frame.images.items():
                self._image(r, camera, image.time_s, image.pixels_rgb)
        for r, mind in enumerate(minds):
            if mind is not None:
                self._mind(r, mind, t)
        if game is not None:
            self._game(game, t)
        if force_frame or t + 1e-9 >= self._next_scene_s:
            self._next_scene_s = max(self._next_scene_s + 1.0 / self.config.scene_hz, t)
            self._scene_frame(sim, minds, t, truth)
        if t >= self._next_flush_s:
            self._next_flush_s = t + self.config.flush_every_s
            self.flush()

    def _image(self, robot: int, camera: str, time_s: float, pixels_rgb: np.ndarray) -> None:
        # cvtColor, not a reversed view: imencode copies a view with negative strides slowly (3x)
        bgr = cv2.cvtColor(pixels_rgb, cv2.COLOR_RGB2BGR)
        ok, jpeg = cv2.imencode(".jpg", bgr, [cv2.IMWRITE_JPEG_QUALITY, self.config.jpeg_quality])
        self._image_height_px[(robot, camera)] = pixels_rgb.shape[0]
        if ok:
            self._buffer(f"cameras/r{robot}/{camera}", rr.EncodedImage, media_type="image/jpeg").add(
                time_s, blob=[jpeg.tobytes()])
            self.camera_images += 1

    def _changed(self, path: str, value: str | None, t: float) -> None:
        if value is not None and self._last.get(path) != value:
            self._last[path] = value
            self._buffer(path, rr.StateChange).add(t, state=[value])

    def _mind(self, r: int, mind: MindSnapshot, t: float) -> None:
        base = f"robots/r{r}"
        self._changed(f"{base}/state", mind.state, t)
        self._changed(f"{base}/motion", mind.motion, t)
        self._changed(f"{base}/role", mind.role, t)
        self._changed(f"{base}/game_action", mind.game_action, t)
        for time_s, before, event, after in mind.transitions:
            self._buffer(f"{base}/transitions", rr.TextLog, level="INFO").add(time_s, text=[f"{before} -{event}-> {after}"])
        d = mind.detections
        if d is None:
            return
        cam = f"cameras/r{r}/{d.camera}"
        if d.ball is None:
            self._buffer(f"{cam}/ball", rr.Ellipses2D, _ELLIPSE, colors=[255, 0, 255], line_radii=1.0).add_empty(d.time_s)
        else:
            x, y, radius = d.ball
            self._buffer(f"{cam}/ball", rr.Ellipses2D, _ELLIPSE, colors=[255, 0, 255], line_radii=1.0).add(
                d.time_s, centers=[[x, y]], half_sizes=[[radius, radius]])
        posts = self._buffer(f"{cam}/posts", rr.Boxes2D, ("centers", "half_sizes", "colors", "labels"), radii=0.8)
        height = float(self._image_height_px.get((r, d.camera), 120))
        if d.posts:
            centres, halves, colours, labels = [], [], [], []
            for colour, side, x, top, bottom, width in d.posts:
                top = 0.0 if top is None else top
                bottom = height if bottom is None else bottom
                half_w = max(1.0, (width or 2.0) / 2)
                centres.append([x, (top + bottom) / 2])
                halves.append([half_w, max(1.0, (bottom - top) / 2)])
                colours.append(_colour(colour))
                labels.append(f"{colour} {side}")
            posts.add(d.time_s, centers=centres, half_sizes=halves, colors=colours, labels=labels)
        else:
            posts.add_empty(d.time_s)
        beacons = self._buffer(f"{cam}/beacons", rr.LineStrips2D, ("strips", "labels"), colors=[255, 255, 255], radii=0.6)
        if d.beacons:
            beacons.add(d.time_s, strips=[[[x, 0.0], [x, height - 1]] for _, x in d.beacons],
                        labels=[name for name, _ in d.beacons])
        else:
            beacons.add_empty(d.time_s)

    def _game(self, game: GameView, t: float) -> None:
        self._changed("game/state", game.state, t)
        self._changed("game/secondary_state", game.secondary_state, t)
        self.set_score(t, {self.team_names[k] if k < len(self.team_names) else f"team{k}": goals
                           for k, goals in enumerate(game.score)})

    def set_score(self, time_s: float, goals: dict[str, int]) -> None:
        for name, count in goals.items():
            self._changed_scalar(f"game/score/{name}", float(count), time_s)

    def _changed_scalar(self, path: str, value: float, t: float) -> None:
        if self._last.get(path) != repr(value):
            self._last[path] = repr(value)
            self._buffer(path, rr.Scalars).add(t, scalars=[value])

    def _scene_frame(self, sim, minds: Sequence[MindSnapshot | None], t: float, truth=None) -> None:
        self.poses.sample(sim.data, t)
        truth = truth if truth is not None else sim.truth()
        b = truth.ball
        for r, mind in enumerate(minds):
            true = truth.robots[r]
            base = f"world/robots/r{r}"
            self._buffers[f"{base}/truth/pose"].add(t, origins=[[true.x_m, true.y_m, 0.01]],
                                                    vectors=[[0.3 * math.cos(true.theta_rad), 0.3 * math.sin(true.theta_rad), 0]])
            if mind is None:
                continue
            x, y, theta, valid = mind.pose
            arrow = self._buffers[f"{base}/belief/pose"]
            if valid:
                arrow.add(t, origins=[[x, y, 0.02]], vectors=[[0.3 * math.cos(theta), 0.3 * math.sin(theta), 0]])
                self._buffer(f"robots/r{r}/localization/pose_error_m", rr.Scalars).add(
                    t, scalars=[math.hypot(x - true.x_m, y - true.y_m)])
            else:
                arrow.add_empty(t)
            bx, by, ball_valid = mind.ball
            ball = self._buffers[f"{base}/belief/ball"]
            if ball_valid:
                ball.add(t, positions=[[bx, by, 0.0325]])
                self._buffer(f"robots/r{r}/localization/ball_error_m", rr.Scalars).add(
                    t, scalars=[math.hypot(bx - b.x_m, by - b.y_m)])
            else:
                ball.add_empty(t)

    # --- events and the end -----------------------------------------------------------------------
    def event(self, time_s: float, kind: str, detail: dict | None = None) -> None:
        words = " ".join(f"{k}={v}" for k, v in (detail or {}).items())
        self._buffer("game/events", rr.TextLog, level="INFO").add(time_s, text=[f"{kind} {words}".strip()])

    def flush(self) -> None:
        self.poses.flush()
        for buffer in self._buffers.values():
            buffer.flush()

    def close(self) -> dict:
        """Sends what is left, ends the file; returns what was written."""
        if not self._closed:
            self._closed = True
            self.flush()
            self.stream.flush()
            self.stream.disconnect()  # the file is closed, with its footer
            if self._partial.exists():
                os.replace(self._partial, self.path)
        size = self.path.stat().st_size if self.path.exists() else 0
        return {"path": str(self.path), "scene_frames": self.poses.frames, "camera_images": self.camera_images,
                "time_range_s": [round(self.first_time_s or 0.0, 3), round(self.last_time_s, 3)],
                "size_bytes": size}
