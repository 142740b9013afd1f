"""What an episode leaves behind, written as it goes: trace.jsonl, video.mp4, replay.rrd, field.png,
summary.json."""

from __future__ import annotations

import json
import math
import os
from pathlib import Path

import cv2
import numpy as np

from robotstadium.behavior.roles import state_colours
from robotstadium.experiments.video import Panel, VideoConfig, VideoWriter
from robotstadium.field import FieldConfig
from robotstadium.outputs import atomic_path, partial_name, write_json
from robotstadium.replay.minds import MindProbe

#: how often the path of the field plot is sampled (per simulated second)
PATH_SAMPLE_HZ = 10.0
GOAL_EVENTS = ("goal_yellow", "goal_blue")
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
    ball = None
    percepts = None
    last_image = None
    transitions: tuple = ()


_NO_DEBUG = _NoDebug()


class EpisodeRecorder:
    """Everything an episode leaves behind, fed once per control tick: the trace, the path for
    the field plot, the video, the Rerun replay and the live viewer (each only when asked for)."""

    def __init__(self, out_dir: Path | None, video: bool = True, field: FieldConfig | None = None,
                 record: bool = False, viewer: bool = False, video_config: VideoConfig = VideoConfig()) -> None:
        self.out_dir = Path(out_dir) if out_dir is not None else None
        self.field = field or FieldConfig()
        self.path: list[tuple] = []  # (t, true x, y, est x, y, valid, ball x, y, state)
        self._next_sample_s = 0.0
        self._video = video
        self._video_config = video_config
        self._record = record
        self._viewer_wanted = viewer
        self._writer: VideoWriter | None = None
        self._replay = None
        self._viewer = None
        self._probe = MindProbe()
        self._started = False
        self._trace = None
        self._seen_transitions = 0
        self.replay_summary: dict | None = None
        self._goals = {kind: 0 for kind in GOAL_EVENTS}
        if self.out_dir is None:
            return
        self.out_dir.mkdir(parents=True, exist_ok=True)
        self._trace = open(partial_name(self.out_dir / "trace.jsonl"), "w", buffering=1)

    def _start(self, sim) -> None:
        """The video, replay and viewer need the stadium's model: opened at the first tick."""
        self._started = True
        if self._viewer_wanted:
            from robotstadium.replay.live_viewer import LiveViewer

            self._viewer = LiveViewer(sim.model, sim.data)
        if self.out_dir is None:
            return
        if self._video:
            self._writer = VideoWriter(self.out_dir / "video.mp4", sim.model, self._video_config)
        if self._record:
            from robotstadium.replay.layout import replay_blueprint
            from robotstadium.replay.recorder import ReplayRecorder

            self._replay = ReplayRecorder(self.out_dir / "replay.rrd", sim, ["r0"],
                                          blueprint=replay_blueprint(sim.robot_count))
            self._replay.set_score(sim.time_s, {f"{k[5:]}_goal": v for k, v in self._goals.items()})

    def event(self, kind: str, time_s: float, data: dict) -> None:
        if self._trace:
            self._trace.write(json.dumps({"t": round(time_s, 3), "event": kind, **data}) + "\n")
        if self._replay is not None:
            self._replay.event(time_s, kind, data)
            if kind in GOAL_EVENTS:
                self._goals[kind] += 1
                self._replay.set_score(time_s, {f"{k[5:]}_goal": v for k, v in self._goals.items()})

    def tick(self, sim, player, truth, force_frame: bool = False, frames=None) -> None:
        if not self._started:
            self._start(sim)
        # a player without `debug` is recorded too: its path and the ball, with no state shown
        debug = getattr(player, "debug", None) or _NO_DEBUG
        log = debug.transitions
        if self._trace:
            for rec in log[self._seen_transitions:]:
                self._trace.write(json.dumps({"transition": rec.to_json()} if hasattr(rec, "to_json") else {"transition": str(rec)}) + "\n")
        self._seen_transitions = len(log)
        if self._replay is not None:
            self._replay.tick(sim, frames or [], [self._probe(player)], force_frame=force_frame, truth=truth)
        if self._viewer is not None:
            self._viewer.sync()
        if self._writer is not None and (self._writer.due(truth.time_s) or force_frame):
            self._writer.add(sim.data, self._panel(debug, truth))
        if truth.time_s + 1e-9 < self._next_sample_s and not force_frame:
            return
        self._next_sample_s += 1.0 / PATH_SAMPLE_HZ
        r, b, pose = truth.robots[0], truth.ball, debug.pose
        est = (pose.x_m, pose.y_m, pose.valid) if pose is not None else (float("nan"), float("nan"), False)
        self.path.append((truth.time_s, r.x_m, r.y_m, *est, b.x_m, b.y_m, debug.state))

    def _panel(self, debug, truth) -> Panel:
        r, pose = truth.robots[0], debug.pose
        lines = [f"motion  {debug.motion}"]
        if pose is None:
            lines.append("believes: (this player tells nothing)")
        elif pose.valid:
            lines.append(f"believes ({pose.x_m:+.2f}, {pose.y_m:+.2f}) m, off by {math.hypot(pose.x_m - r.x_m, pose.y_m - r.y_m):.2f} m")
        else:
            lines.append("believes: not located yet")
        ball = debug.ball
        if ball is not None:
            lines.append(f"ball at ({ball.x_m:+.2f}, {ball.y_m:+.2f}) m" if ball.valid else "ball: not seen")
        images = ()
        if debug.last_image is not None:
            camera = debug.percepts.camera if debug.percepts is not None else "camera"
            images, labels = (draw_detections(debug.last_image, debug.percepts),), (f"robot's {camera}",)
        else:
            labels = ()
        return Panel((f"t = {truth.time_s:6.1f} s", f"state {debug.state}"), images, labels, tuple(lines))

    def close(self, summary: dict) -> None:
        if self._writer is not None:
            summary["video"] = self._writer.close()
            self._writer = None
        if self._viewer is not None:
            self._viewer.close()
            self._viewer = None
        if self._replay is not None:
            self.replay_summary = self._replay.close()
            summary["replay"] = self.replay_summary
            self._replay = None
        if self.out_dir is None:
            return
        if self._trace:
            self._trace.close()
            os.replace(self._trace.name, self.out_dir / "trace.jsonl")
            self._trace = None
        write_json(self.out_dir / "summary.json", summary)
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
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=100)
    plt.close(fig)
