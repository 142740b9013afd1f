"""`robotstadium soak-bench`: refereed matches in a row in one process; memory, files, children."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Optional

import typer

from robotstadium.config.options import OVERWRITE_OPTION
from robotstadium.errors import EXIT_INTERRUPTED, fail as _fail, report_bad_input_in
from robotstadium.outputs import check_folder, default_folder, prepare_folder, write_json
from robotstadium.seeds import check_seed


def soak_bench(
    half_s: float = typer.Option(600.0, "--half-s", help="each half, simulated seconds, [1, 3600]"),
    matches: int = typer.Option(2, "--matches", help="matches in a row, 2..20"),
    seed: int = typer.Option(0, "--seed", help="match k plays seed + k"),
    brain_processes: int = typer.Option(1, "--brain-processes", help="worker processes per match, 0..5"),
    out: Optional[Path] = typer.Option(None, "--out", help="folder for each match's files and soak.json "
                                       "(default runs/soak-<time>-<suffix>)"),
    overwrite: bool = OVERWRITE_OPTION,
    json_out: bool = typer.Option(False, "--json", help="print the figures as one JSON object on the last line"),
) -> None:
    """Matches of 2 x HALF_S in a row in one process: resident memory after each, and the file
    descriptors and child processes left behind."""
    out = check_folder(out or default_folder("soak"))
    check_seed(seed)
    if not (math.isfinite(half_s) and 1 <= half_s <= 3600):
        _fail(f"--half-s must be in [1, 3600], got {half_s}")
    if not 2 <= matches <= 20:
        _fail(f"--matches must be 2..20, got {matches}")
    if not 0 <= brain_processes <= 5:
        _fail(f"--brain-processes must be 0..5, got {brain_processes}")
    prepare_folder(out, overwrite=overwrite)
    from robotstadium.tools.soak import SoakConfig, run_soak

    def on_match(k: int, state: dict) -> None:
        typer.echo(f"match {k}: {state['resident_mb']} MiB resident, {state['open_descriptors']} descriptors, "
                   f"{state['child_processes']} children, score {state['score']}", err=True)

    try:
        result = run_soak(SoakConfig(half_s=half_s, matches=matches, seed=seed, brain_processes=brain_processes,
                                     out_dir=out), on_match)
    except KeyboardInterrupt:
        typer.echo(f"interrupted: the matches played so far are in {out}", err=True)
        raise typer.Exit(EXIT_INTERRUPTED)
    write_json(out / "soak.json", result)
    if not json_out:
        for key in ("resident_mb_after_first", "resident_mb_after_last", "resident_growth_after_first_ratio",
                    "open_descriptors_after_first",
                    "open_descriptors_growth_after_first", "child_processes_left", "all_completed"):
            typer.echo(f"{key:36s} {result[key]}")
    typer.echo(json.dumps({k: v for k, v in result.items() if k != "after_each_match"}))


def register(app: typer.Typer) -> None:
    app.command("soak-bench")(soak_bench)
    report_bad_input_in(app)
