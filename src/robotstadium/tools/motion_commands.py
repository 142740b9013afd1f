"""`robotstadium motion-bench`: the motion layer's measured figures, as one JSON line.

The bench is a list of sections, each a function (out_dir, seed, trials, log) -> dict of keys;
their dicts are merged in order. The walk section is here; the keyframe section (kicks, get-ups,
fall detection) comes from `tools.motion_bench_keyframes`, how hard a push topples the robot from
`tools.motion_bench_pushes`, get-ups after shoves from any side from `tools.motion_bench_getups`. A new section is one more entry in
`BENCH_SECTIONS`.
"""

from __future__ import annotations

import json
import math
import sys
import time
from pathlib import Path
from typing import Callable, Optional

import typer

from robotstadium.config.options import OVERWRITE_OPTION
from robotstadium.outputs import check_folder, default_folder, prepare_folder, write_json
from robotstadium.seeds import check_seed

Section = Callable[[Path | None, int, int, Callable[[str], None]], dict]


def _walk_section(out_dir: Path | None, seed: int, trials: int, log: Callable[[str], None]) -> dict:
    from robotstadium.tools.motion_bench_walk import bench_walk

    return bench_walk(trials=trials, seed=seed, out_dir=out_dir, log=log)


def _keyframe_section(out_dir: Path | None, seed: int, trials: int, log: Callable[[str], None]) -> dict:
    from robotstadium.tools.motion_bench_keyframes import KeyframeBenchConfig, bench_keyframes

    # 10 kicks of each kind and 10 falls from each side, fewer when asked
    config = KeyframeBenchConfig(kicks_per_kind=min(10, trials), falls_per_side=min(10, trials))
    return bench_keyframes(out_dir, seed, config, log=log)


def _push_section(out_dir: Path | None, seed: int, trials: int, log: Callable[[str], None]) -> dict:
    from robotstadium.tools.motion_bench_pushes import bench_pushes

    return bench_pushes(seed, min(8, trials), log=log)


def _getup_section(out_dir: Path | None, seed: int, trials: int, log: Callable[[str], None]) -> dict:
    from robotstadium.tools.motion_bench_getups import bench_getups

    def video_for(k: int):
        if out_dir is None:
            return None
        from robotstadium.tools.motion_bench_video import Video

        return Video(out_dir / f"getup_after_shove_{'walking' if k % 2 == 0 else 'standing'}.mp4", azimuth_deg=120.0)

    return bench_getups(seed, max(24, trials), log=log, video_for=video_for)


def _velocity_section(out_dir: Path | None, seed: int, trials: int, log: Callable[[str], None]) -> dict:
    from robotstadium.tools.motion_bench_velocity import bench_velocities

    return bench_velocities(seed, min(6, trials), log=log)


def _push_survival_section(out_dir: Path | None, seed: int, trials: int, log: Callable[[str], None]) -> dict:
    from robotstadium.tools.motion_bench_push_survival import PushSurvivalConfig, bench_push_survival

    def video_for(kind: str):
        if out_dir is None:
            return None
        from robotstadium.tools.motion_bench_video import Video

        return Video(out_dir / f"push_{kind}.mp4", azimuth_deg=120.0)

    return bench_push_survival(seed, PushSurvivalConfig(trials_per_kind=max(40, trials)), log=log, video_for=video_for)


BENCH_SECTIONS: dict[str, Section] = {"walk": _walk_section, "velocity": _velocity_section,
                                      "keyframes": _keyframe_section, "pushes": _push_section,
                                      "push_survival": _push_survival_section, "getups": _getup_section}


def _clean(value):
    """JSON has no inf/nan: such figures are reported as null."""
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def motion_bench(
    out: Optional[Path] = typer.Option(None, "--out", help="folder for the MP4s (default runs/motion-bench-<time>-<suffix>)"),
    overwrite: bool = OVERWRITE_OPTION,
    trials: int = typer.Option(20, "--trials", help="straight 2 m walks (each with its own perturbed model)"),
    seed: int = typer.Option(0, "--seed"),
    sections: str = typer.Option(",".join(BENCH_SECTIONS), "--sections", help="comma-separated: " + ", ".join(BENCH_SECTIONS)),
    as_json: bool = typer.Option(False, "--json", help="print the figures as one JSON object on the last line"),
) -> None:
    """Seeded walk, turn, kick, get-up and fall-detection trials in the stadium, through the motors."""
    out = check_folder(out or default_folder("motion-bench"))
    check_seed(seed)
    if not 1 <= trials <= 1000:
        typer.echo(f"error: --trials must be 1..1000, got {trials}", err=True)
        raise typer.Exit(2)
    chosen = [s.strip() for s in sections.split(",") if s.strip()]
    unknown = [s for s in chosen if s not in BENCH_SECTIONS]
    if unknown or not chosen:
        typer.echo(f"error: --sections: unknown section(s) {unknown or sections!r}; known: {', '.join(BENCH_SECTIONS)}", err=True)
        raise typer.Exit(2)
    prepare_folder(out, overwrite=overwrite)

    def log(message: str) -> None:
        print(message, file=sys.stderr if as_json else sys.stdout, flush=True)

    result: dict = {"seed": seed}
    for name in chosen:
        started = time.time()
        figures = BENCH_SECTIONS[name](out, seed, trials, log)
        result.update(figures)
        log(f"section {name}: {time.time() - started:.0f} s wall")
        # Written as it goes, so that a long bench leaves its figures even when interrupted.
        write_json(out / "motion_bench.json", {k: _clean(v) for k, v in result.items()})
    result = {k: _clean(v) for k, v in result.items()}
    if as_json:
        print(json.dumps(result))
    else:
        for key, value in result.items():
            print(f"{key}: {value}")


def register(app: typer.Typer) -> None:
    app.command("motion-bench")(motion_bench)
