"""Commands of the vision stage: `calibrate` (the colour table) and `perception-bench` (its figures)."""

from __future__ import annotations

import json
from pathlib import Path

from typing import Optional

import numpy as np
import typer

from robotstadium.config.options import OVERWRITE_OPTION
from robotstadium.outputs import atomic_path, check_file, check_folder, default_folder, prepare_folder, write_json
from robotstadium.seeds import check_seed


def _error(message: str) -> None:
    typer.echo(f"error: {message}", err=True)
    raise typer.Exit(2)


def _progress(total: int, label: str):
    """A Rich progress bar on stderr; returns (context manager, advance-to(n) callback)."""
    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn

    progress = Progress(TextColumn(label), BarColumn(), MofNCompleteColumn(), TimeRemainingColumn(),
                        console=Console(stderr=True), transient=True)
    task = progress.add_task(label, total=total)
    return progress, lambda n: progress.update(task, completed=n)


def calibrate_command(
    out: Path = typer.Option(None, "--out", help="table file to write (default: the package's colour_table.npz)"),
    overwrite: bool = typer.Option(False, "--overwrite", help="--out may name an existing table: replace it"),
    images: int = typer.Option(400, "--images", help="rendered images to calibrate on"),
    seed: int = typer.Option(1, "--seed", help="seed of the scenes"),
    robots: int = typer.Option(6, "--robots", help="robots in the scenes (markers of both teams), 1-6"),
    json_out: bool = typer.Option(False, "--json", help="print a JSON summary as the last line"),
) -> None:
    """Build the colour table from rendered camera images labelled by the simulator's segmentation."""
    from robotstadium.perception import colour_table as ct
    from robotstadium.tools import calibrate as cal

    if images < 1:
        _error(f"--images must be at least 1, got {images}")
    if not 1 <= robots <= 6:
        _error(f"--robots must be 1..6, got {robots}")
    check_seed(seed)
    target = check_file(Path(out) if out is not None else ct.default_table_path())
    if out is not None and target.suffix != ".npz":
        _error(f"--out {target}: a colour table's file name ends in .npz")
    if out is not None and target.exists() and not overwrite:
        _error(f"--out {target} exists; give --overwrite to replace it, or another file name")
    config = cal.CalibrationConfig(images=images, seed=seed, robots=robots)
    progress, advance = _progress(images, "calibrating")
    with progress:
        counts = cal.collect_counts(config, advance)
    table = ct.table_from_counts(counts, min_count=config.min_count, min_share=config.min_share)
    with atomic_path(target) as tmp:
        table.save(tmp)
    recall = cal.pixel_accuracy(table, counts)
    summary = {"out": str(target), "images": images, "seed": seed, "pixel_recall": recall}
    typer.echo(f"colour table written to {target} ({images} images)")
    for name, value in recall.items():
        typer.echo(f"  {name:8s} {value:.4f} of its pixels classified right")
    if json_out:
        typer.echo(json.dumps(summary))


def perception_bench_command(
    out: Optional[Path] = typer.Option(None, "--out", help="folder for results and pictures "
                                       "(default runs/perception-bench-<time>-<suffix>)"),
    overwrite: bool = OVERWRITE_OPTION,
    samples: int = typer.Option(200, "--samples", help="seeded robot poses and head angles"),
    seed: int = typer.Option(0, "--seed"),
    table: Path = typer.Option(None, "--table", help="colour table file (default: the committed one)"),
    pictures: int = typer.Option(6, "--pictures", help="segmented frames with detections to write as PNG"),
    walks: int = typer.Option(3, "--walks", help="10 s walks under physics for the self-locator's error"),
    pixel_noise: float = typer.Option(0.0, "--pixel-noise", help="std of Gaussian noise added to each pixel (0-255)"),
    robot_samples: int = typer.Option(100, "--robot-samples", help="scenes with six robots for the robot detector"),
    json_out: bool = typer.Option(False, "--json", help="print the figures as one JSON object, last line"),
) -> None:
    """Vision and triangulation figures on images rendered by the stadium."""
    from robotstadium.perception import colour_table as ct
    from robotstadium.tools import perception_bench as bench

    if samples < 1:
        _error(f"--samples must be at least 1, got {samples}")
    if pictures < 0:
        _error(f"--pictures must be 0 or more, got {pictures}")
    if walks < 0:
        _error(f"--walks must be 0 or more, got {walks}")
    if robot_samples < 0:
        _error(f"--robot-samples must be 0 or more, got {robot_samples}")
    if not 0.0 <= pixel_noise <= 64.0:
        _error(f"--pixel-noise must be in [0, 64], got {pixel_noise}")
    out = check_folder(out or default_folder("perception-bench"))
    check_seed(seed)
    try:
        colour_table = ct.load_table(table) if table is not None else ct.load_default_table()
    except ct.ColourTableError as exc:
        _error(f"--table {table}: {exc}")
    prepare_folder(out, overwrite=overwrite)
    progress, advance = _progress(samples + walks, "perception bench")
    config = bench.BenchConfig(samples=samples, seed=seed, pictures=pictures, walks=walks, pixel_noise_std=pixel_noise,
                               robot_samples=robot_samples)
    with progress:
        figures = bench.run_bench(config, colour_table, out, advance)
    for key, value in figures.items():
        if not isinstance(value, (dict, list)):
            typer.echo(f"{key:32s} {value}")
    typer.echo(f"results in {out}")
    if json_out:
        typer.echo(json.dumps(figures))


def perception_view_command(
    out: Optional[Path] = typer.Option(None, "--out", help="folder for the picture and percepts "
                                       "(default runs/perception-view-<time>-<suffix>)"),
    overwrite: bool = OVERWRITE_OPTION,
    x: float = typer.Option(0.0, "--x", help="robot x (m)"),
    y: float = typer.Option(0.0, "--y", help="robot y (m)"),
    theta_deg: float = typer.Option(0.0, "--theta-deg", help="robot heading (deg)"),
    ball_x: float = typer.Option(1.0, "--ball-x", help="ball x (m)"),
    ball_y: float = typer.Option(0.0, "--ball-y", help="ball y (m)"),
    yaw_deg: float = typer.Option(0.0, "--yaw-deg", help="HeadYaw (deg)"),
    pitch_deg: float = typer.Option(0.0, "--pitch-deg", help="HeadPitch (deg)"),
    camera: str = typer.Option("CameraTop", "--camera"),
    json_out: bool = typer.Option(False, "--json", help="print the percepts as one JSON object, last line"),
) -> None:
    """One camera image of a posed robot, segmented, with what the vision finds drawn on it."""
    import dataclasses
    import math

    from robotstadium import nao
    from robotstadium.motion.poses import STAND_POSE_RAD
    from robotstadium.perception import colour_table as ct
    from robotstadium.perception.perceptor import perceive_image
    from robotstadium.representations import CameraImage, SensorFrame
    from robotstadium.tools.perception_scoring import write_picture

    out = check_folder(out or default_folder("perception-view"))
    if camera not in nao.CAMERA_NAMES:
        _error(f"--camera must be one of {', '.join(nao.CAMERA_NAMES)}, got {camera!r}")
    given = {"--x": x, "--y": y, "--theta-deg": theta_deg, "--ball-x": ball_x, "--ball-y": ball_y,
             "--yaw-deg": yaw_deg, "--pitch-deg": pitch_deg}
    for option, value in given.items():
        if not math.isfinite(value):
            _error(f"{option} must be a finite number, got {value}")
    q = STAND_POSE_RAD.copy()
    q[nao.JOINT_INDEX["HeadYaw"]], q[nao.JOINT_INDEX["HeadPitch"]] = math.radians(yaw_deg), math.radians(pitch_deg)
    bad = (q < nao.JOINT_LOWER_RAD) | (q > nao.JOINT_UPPER_RAD)
    if bad.any():
        name = nao.JOINT_NAMES[int(np.flatnonzero(bad)[0])]
        _error(f"{name} angle is outside its limits (--yaw-deg {yaw_deg}, --pitch-deg {pitch_deg})")
    from robotstadium.stadium.simulation import Placement, Simulation

    sim = Simulation()
    try:
        sim.reset(seed=0, placements=[Placement(x, y, math.radians(theta_deg))], ball_xy_m=(ball_x, ball_y), joint_angles_rad=q)
    except ValueError as exc:
        _error(f"--x {x}, --y {y}, --theta-deg {theta_deg}, --ball-x {ball_x}, --ball-y {ball_y}: {exc}")
    prepare_folder(out, overwrite=overwrite)
    me = sim.truth().robots[0]
    image = CameraImage(camera, sim.render_camera(0, camera), 0.0, q)
    frame = SensorFrame(0.0, q, np.array([0.0, 0.0, 9.81]), np.zeros(3), me.roll_rad, me.pitch_rad, np.zeros(8), {camera: image})
    result = perceive_image(image, frame, ct.load_default_table())
    with atomic_path(out / "perception.png") as tmp:
        write_picture(tmp, image.pixels_rgb, result)
    percepts = dataclasses.asdict(dataclasses.replace(result.percepts, view=None))  # a camera pose is no JSON
    percepts.pop("view")
    write_json(out / "percepts.json", percepts)
    p = result.percepts
    typer.echo(f"posts {[(q.colour, q.side, round(q.distance_m or 0, 2)) for q in p.posts]}  beacons {[b.name for b in p.beacons]}  "
               f"ball {None if p.ball is None else (round(p.ball.x_m, 3), round(p.ball.y_m, 3))}  -> {out / 'perception.png'}")
    if json_out:
        typer.echo(json.dumps(percepts))


def register(app: typer.Typer) -> None:
    app.command("calibrate")(calibrate_command)
    app.command("perception-bench")(perception_bench_command)
    app.command("perception-view")(perception_view_command)
