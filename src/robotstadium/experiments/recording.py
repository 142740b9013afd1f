"""What an episode leaves behind, written as it goes: trace.jsonl, video.mp4, field.png, summary.json."""

from __future__ import annotations

import json
from pathlib import Path

import cv2
import numpy as np

from robotstadium.behavior.roles import state_colours
from robotstadium.field import FieldConfig

VIDEO_FPS = 10.0
VIDEO_SIZE = (640, 480)
#: every registered role's states, each with its colour in the plots
STATE_COLOURS = state_colours()


def draw_detections(image_rgb: np.ndarray, percepts) -> np.ndarray:
    """The robot's camera image with what its vision found drawn on top (for people, not the robot)."""
    img = image_rgb.copy()
    if percepts is None:
        return img
    for post in getattr(percepts, "posts", ()):
        x = int(round(post.image_x_px))
        colour = (255, 255, 0) if post.colour == "yellow" else (0, 80, 255)
        cv2.line(img, (x, 0), (x, img.shape[0] - 1), colour, 1)
        cv2.putText(img, post.side[0].upper(), (max(0, x - 4), 10), cv2.FONT_HERSHEY_PLAIN, 0.8, (255, 0, 0), 1)
    for beacon in getattr(percepts, "beacons", ()):
        x = int(round(beacon.image_x_px))
        cv2.line(img, (x, 0), (x, img.shape[0] - 1), (255, 255, 255), 1)
    ball = getattr(percepts, "ball", None)
    if ball is not None:
        cv2.circle(img, (int(ball.image_x_px), int(ball.image_y_px)), max(2, int(ball.radius_px)), (255, 0, 255), 1)
    return img


class _NoDebug:
    state = ""
    motion = ""
    pose = None
    percepts = None
    last_image = None
    transitions: tuple = ()


_NO_DEBUG = _NoDebug()


class EpisodeRecorder:
    def __init__(self, out_dir: Path | None, video: bool = True, field: FieldConfig | None = None) -> None:
        self.out_dir = Path(out_dir) if out_dir is not None else None
        self.field = field or FieldConfig()
        self.path: list[tuple] = []  # (t, true x, y, est x, y, valid, ball x, y, state)
        self._next_sample_s = 0.0
        self._writer = None
        self._trace = None
        self._seen_transitions = 0
        if self.out_dir is None:
            return
        self.out_dir.mkdir(parents=True, exist_ok=True)
        self._trace = open(self.out_dir / "trace.jsonl", "w", buffering=1)
        if video:
            import imageio.v2 as imageio

            self._writer = imageio.get_writer(self.out_dir / "video.mp4", fps=VIDEO_FPS, codec="libx264",
                                              quality=6, macro_block_size=16, ffmpeg_log_level="error")

    def event(self, kind: str, time_s: float, data: dict) -> None:
        if self._trace:
            self._trace.write(json.dumps({"t": round(time_s, 3), "event": kind, **data}) + "\n")

    def tick(self, sim, player, truth, force_frame: bool = False) -> None:
        """A player without `debug` is recorded too: its path and the ball, with no state shown."""
        debug = getattr(player, "debug", None) or _NO_DEBUG
        log = debug.transitions
        if self._trace:
            for rec in log[self._seen_transitions:]:
                self._trace.write(json.dumps({"transition": rec.to_json()} if hasattr(rec, "to_json") else {"transition": str(rec)}) + "\n")
        self._seen_transitions = len(log)
        if truth.time_s + 1e-9 < self._next_sample_s and not force_frame:
            return
        self._next_sample_s += 1.0 / VIDEO_FPS
        r, b, pose = truth.robots[0], truth.ball, debug.pose
        est = (pose.x_m, pose.y_m, pose.valid) if pose is not None else (float("nan"), float("nan"), False)
        self.path.append((truth.time_s, r.x_m, r.y_m, *est, b.x_m, b.y_m, debug.state))
        if self._writer is not None:
            self._writer.append_data(self._video_frame(sim, debug, truth))

    def _video_frame(self, sim, debug, truth) -> np.ndarray:
        frame = sim.render_overview(*VIDEO_SIZE)
        image = debug.last_image
        if image is not None:
            inset = draw_detections(image, debug.percepts)
            inset = cv2.resize(inset, (inset.shape[1] * 3 // 2, inset.shape[0] * 3 // 2), interpolation=cv2.INTER_NEAREST)
            h, w = inset.shape[:2]
            frame[8:8 + h, -8 - w:-8] = inset
            cv2.rectangle(frame, (VIDEO_SIZE[0] - 9 - w, 7), (VIDEO_SIZE[0] - 8, 8 + h), (255, 255, 255), 1)
        text = f"t={truth.time_s:6.1f}s  state {debug.state}  {debug.motion}" if debug.state else f"t={truth.time_s:6.1f}s"
        cv2.rectangle(frame, (4, 6), (12 + int(len(text) * 10.5 * 0.6), 32), (20, 20, 20), -1)
        cv2.putText(frame, text, (10, 24), cv2.FONT_HERSHEY_SIMPLEX, 0.6, (255, 255, 255), 1, cv2.LINE_AA)
        return frame

    def close(self, summary: dict) -> None:
        if self._writer is not None:
            self._writer.close()
            self._writer = None
        if self.out_dir is None:
            return
        if self._trace:
            self._trace.close()
            self._trace = None
        (self.out_dir / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")
        if self.path:
            plot_field(self.out_dir / "field.png", self.path, self.field, summary)


def plot_field(path: Path, samples: list[tuple], f: FieldConfig, summary: dict) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(8, 5.6))
    ax.set_facecolor("#2f8f2f")
    hl, hw = f.half_length_m, f.half_width_m
    ax.plot([-hl, hl, hl, -hl, -hl], [-hw, -hw, hw, hw, -hw], "w-", lw=1.5)
    ax.plot([0, 0], [-hw, hw], "w-", lw=1)
    ax.add_patch(plt.Circle((0, 0), f.centre_circle_diameter_m / 2, fill=False, color="w"))
    for colour in ("yellow", "blue"):
        for p in f.goal_posts(colour).values():
            ax.add_patch(plt.Circle(p, 0.06, color="gold" if colour == "yellow" else "royalblue"))
    s = np.array([row[:8] for row in samples], dtype=float)
    states = [row[8] for row in samples]
    for k in range(len(s) - 1):
        ax.plot(s[k:k + 2, 1], s[k:k + 2, 2], "-", color=STATE_COLOURS.get(states[k], "grey"), lw=2)
    valid = s[:, 5] > 0
    ax.plot(np.where(valid, s[:, 3], np.nan), np.where(valid, s[:, 4], np.nan), "--", color="white", lw=1, label="estimated pose")
    ax.plot(s[:, 6], s[:, 7], ":", color="orange", lw=2, label="ball")
    ax.plot(s[0, 1], s[0, 2], "ks", label="robot start")
    ax.plot(s[0, 6], s[0, 7], "o", color="orange", mec="k", label="ball start")
    for state, colour in STATE_COLOURS.items():
        if state in states:  # a legend for the states this robot was in
            ax.plot([], [], "-", color=colour, lw=2, label=f"true path in {state}")
    ax.set_xlim(-hl - 0.7, hl + 0.7)
    ax.set_ylim(-hw - 0.7, hw + 0.7)
    ax.set_aspect("equal")
    ax.legend(loc="upper left", fontsize=6, ncol=2, framealpha=0.7)
    ax.set_title(f"outcome {summary.get('outcome')}  t={summary.get('sim_time_s')} s  seed {summary.get('seed')}")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
