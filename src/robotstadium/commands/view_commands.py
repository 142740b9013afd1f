"""`robotstadium view` and `robotstadium bench`."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Optional

import typer

from robotstadium.config.options import OVERWRITE_OPTION
from robotstadium.errors import fail as _fail, report_bad_input_in
from robotstadium.outputs import atomic_path, check_folder, default_folder, prepare_folder
from robotstadium.seeds import check_seed


def view(
    out: Optional[Path] = typer.Option(None, "--out", help="folder for the PNGs (default runs/view-<time>-<suffix>)"),
    overwrite: bool = OVERWRITE_OPTION,
    robots: int = typer.Option(1, "--robots", help="number of robots (1..6)"),
    seed: int = typer.Option(0, "--seed"),
    settle_s: float = typer.Option(0.5, "--settle-s", help="simulated seconds to stand before the pictures"),
) -> None:
    """Write the overview and each robot's top and bottom camera images as PNGs."""
    out = check_folder(out or default_folder("view"))
    check_seed(seed)
    if not 1 <= robots <= 6:
        _fail(f"--robots must be 1..6, got {robots}")
    if not (0 <= settle_s <= 60):  # NaN fails this too
        _fail(f"--settle-s must be in [0, 60], got {settle_s}")
    prepare_folder(out, overwrite=overwrite)
    import imageio.v3 as iio
    import numpy as np

    from robotstadium import nao
    from robotstadium.nao import STAND_POSE_RAD
    from robotstadium.representations import ActuatorCommand
    from robotstadium.stadium.simulation import Placement, Simulation, StadiumConfig

    sim = Simulation(StadiumConfig.for_robots(robots))
    # robots face the yellow goal from the centre line outwards, the ball in front of the first
    placements = [Placement(1.2 - 0.9 * (i // 2), 0.6 * (1 if i % 2 else -1) * (i % 3 != 0), 0.0) for i in range(robots)]
    sim.reset(seed, placements, ball_xy_m=(1.8, 0.1))
    stand = ActuatorCommand(STAND_POSE_RAD.copy(), np.ones(nao.JOINT_COUNT), ())
    for _ in range(int(settle_s / sim.config.control_timestep_s)):
        sim.step([stand] * robots)
    images = {out / "overview.png": sim.render_overview(960, 640)}
    for r in range(robots):
        for cam in nao.CAMERA_NAMES:
            images[out / f"robot{r}_{cam}.png"] = sim.render_camera(r, cam)
    written = []
    for path, pixels in images.items():
        with atomic_path(path) as tmp:
            iio.imwrite(tmp, pixels)
        written.append(path)
    for p in written:
        typer.echo(str(p))


def bench(
    json_out: bool = typer.Option(False, "--json", help="print the figures as one JSON object on the last line"),
    sim_seconds: float = typer.Option(4.0, "--sim-seconds", help="simulated seconds per measurement"),
) -> None:
    """Measure the stadium's speed: raw physics, the Simulation with cameras, rendering."""
    if not (0.1 <= sim_seconds <= 600) or math.isnan(sim_seconds):
        _fail(f"--sim-seconds must be in [0.1, 600], got {sim_seconds}")
    from rich.console import Console

    from robotstadium.stadium.bench import run_bench

    console = Console(stderr=True)
    with console.status("measuring") as status:
        result = run_bench(sim_seconds, progress=lambda name: status.update(f"measuring {name}"))
    if not json_out:
        for k, v in result.items():
            typer.echo(f"{k:32s} {v}")
    typer.echo(json.dumps(result))


def register(app: typer.Typer) -> None:
    app.command()(view)
    app.command()(bench)
    report_bad_input_in(app)
