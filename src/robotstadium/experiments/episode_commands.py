"""The run and eval commands' inputs that need parsing or checking: numbers, video, viewer, disturbance."""

from __future__ import annotations

import math

import typer

from robotstadium.errors import fail as _fail
from robotstadium.experiments.disturbance import PROFILES


def floats(text: str, count: int, name: str) -> tuple[float, ...]:
    try:
        values = tuple(float(v) for v in text.split(","))
    except ValueError:
        _fail(f"{name} must be {count} comma-separated numbers, got {text!r}")
    if len(values) != count or not all(math.isfinite(v) for v in values):
        _fail(f"{name} must be {count} comma-separated finite numbers, got {text!r}")
    return values


DISTURB_OPTION = typer.Option(None, "--disturb", help="PROFILE (experiment.disturb, default none): " + "; ".join(
    f"{name}: {p.description}" for name, p in PROFILES.items()))
MOVE_BALL_OPTION = typer.Option(None, "--move-ball-every", help="move the ball anywhere every S s (over the profile's)")
PUSH_OPTION = typer.Option(None, "--push-every", help="shove the robot every S s (over the profile's)")


def video_config_from(size: str, fps: float):
    from robotstadium.experiments.video import VideoConfig, parse_video_size, validate_video

    try:
        cfg = VideoConfig(size_px=parse_video_size(size), fps=fps)
        validate_video(cfg)
    except ValueError as exc:
        _fail(str(exc))
    return cfg


def check_viewer(wanted: bool) -> None:
    if not wanted:
        return
    from robotstadium.replay.live_viewer import ViewerUnavailable, check_display

    try:
        check_display()
    except ViewerUnavailable as exc:
        _fail(str(exc))


__all__ = ["floats", "video_config_from", "check_viewer", "DISTURB_OPTION", "MOVE_BALL_OPTION", "PUSH_OPTION"]
