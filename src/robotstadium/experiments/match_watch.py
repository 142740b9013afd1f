"""What a match shows while and after it runs: video.mp4, replay.rrd and MuJoCo's live viewer,
fed once per control tick by the match loop (each only when asked for)."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Sequence

import cv2
import numpy as np

from robotstadium.experiments.video import Panel, VideoConfig, VideoWriter
from robotstadium.gamecontroller.constants import GameState, SecondaryState
from robotstadium.replay.minds import Detections, MindSnapshot

TEAM_NAMES = ("cyan", "magenta")


@dataclass(frozen=True)
class WatchConfig:
    video: bool = True
    video_config: VideoConfig = field(default_factory=VideoConfig)
    record: bool = False
    viewer: bool = False


def _name(enum, value) -> str:
    try:
        return enum(value).name
    except ValueError:
        return f"UNKNOWN({value})"


def game_view(referee, time_s: float):
    """The GameController's state as the replay and the video show it."""
    from robotstadium.replay.recorder import GameView

    piece = referee.set_piece  # as the referee's packets tell it (Referee.packet)
    secondary = piece.kind if piece is not None else SecondaryState.NORMAL
    half = "1st" if referee.first_half else "2nd"
    return GameView(f"{half} half {_name(GameState, referee.state)}", _name(SecondaryState, secondary),
                    tuple(referee.score))


def draw_detections(image_rgb: np.ndarray, d: Detections | None) -> np.ndarray:
    """A robot's camera image with what its vision found (from a mind snapshot) drawn on it."""
    img = image_rgb.copy()
    if d is None:
        return img
    for colour, side, x, top, bottom, width in d.posts:
        c = (255, 255, 0) if colour == "yellow" else (0, 80, 255)
        cv2.line(img, (int(x), int(top or 0)), (int(x), int(bottom if bottom is not None else img.shape[0] - 1)), c, 1)
    for _name_, x in d.beacons:
        cv2.line(img, (int(x), 0), (int(x), img.shape[0] - 1), (255, 255, 255), 1)
    if d.ball is not None:
        x, y, radius = d.ball
        cv2.circle(img, (int(x), int(y)), max(2, int(radius)), (255, 0, 255), 1)
    return img


class MatchWatch:
    def __init__(self, out: Path | None, sim, config: WatchConfig, robot_labels: Sequence[str]) -> None:
        self.config = config
        self.labels = list(robot_labels)
        self._images: list[np.ndarray | None] = [None] * sim.robot_count
        self._detections: list[Detections | None] = [None] * sim.robot_count
        self._writer = self._replay = self._viewer = None
        self._events_seen = 0
        self.replay_summary: dict | None = None
        self.video_summary: dict | None = None
        if config.viewer:
            from robotstadium.replay.live_viewer import LiveViewer

            self._viewer = LiveViewer(sim.model, sim.data)
        if out is None:
            return
        if config.video:
            self._writer = VideoWriter(Path(out) / "video.mp4", sim.model, config.video_config)
        if config.record:
            from robotstadium.replay.layout import replay_blueprint
            from robotstadium.replay.recorder import ReplayRecorder

            colours = [TEAM_NAMES[0] if k < sim.robot_count // 2 else TEAM_NAMES[1] for k in range(sim.robot_count)]
            self._replay = ReplayRecorder(Path(out) / "replay.rrd", sim, self.labels, team_names=TEAM_NAMES,
                                          robot_colours=colours, blueprint=replay_blueprint(sim.robot_count, labels=tuple(self.labels)))

    @property
    def wants_minds(self) -> bool:
        return self._replay is not None or self._writer is not None

    def tick(self, sim, referee, frames: Sequence, minds: Sequence[MindSnapshot | None]) -> None:
        for e in referee.events[self._events_seen:]:
            if self._replay is not None:
                detail = {k: v for k, v in e.detail.items()}
                self._replay.event(e.time_s, e.kind, detail)
        self._events_seen = len(referee.events)
        if self._replay is not None:
            self._replay.tick(sim, frames, minds, game_view(referee, sim.time_s))
        if self._viewer is not None:
            self._viewer.sync()
        if self._writer is None:
            return
        for r, frame in enumerate(frames):
            for image in frame.images.values():
                self._images[r] = image.pixels_rgb
            if r < len(minds) and minds[r] is not None and minds[r].detections is not None:
                self._detections[r] = minds[r].detections
        if self._writer.due(sim.time_s):
            self._writer.add(sim.data, self._panel(sim, referee, minds))

    def _panel(self, sim, referee, minds) -> Panel:
        game = game_view(referee, sim.time_s)
        title = (f"{TEAM_NAMES[0]} {game.score[0]} : {game.score[1]} {TEAM_NAMES[1]}", game.state,
                 f"{game.secondary_state}  {referee.secs_remaining()} s left  t = {sim.time_s:.1f} s")
        shown = [(self._images[r], self._detections[r], self.labels[r]) for r in range(len(self._images))
                 if self._images[r] is not None]
        images = tuple(draw_detections(img, d) for img, d, _ in shown)
        lines = []
        for r, mind in enumerate(minds):
            if mind is not None:
                role = f" {mind.role}" if mind.role else ""
                doing = f"{mind.state} {mind.motion}" if mind.game_action in (None, "play") else \
                    f"{mind.game_action} {mind.motion}"
                lines.append(f"{self.labels[r]}{role}: {doing}")
        return Panel(title, images, tuple(label for _, _, label in shown), tuple(lines))

    def close(self) -> None:
        if self._writer is not None:
            self.video_summary = self._writer.close()
            self._writer = None
        if self._viewer is not None:
            self._viewer.close()
            self._viewer = None
        if self._replay is not None:
            self.replay_summary = self._replay.close()
            self._replay = None
