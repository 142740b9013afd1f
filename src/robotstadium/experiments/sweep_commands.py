"""`robotstadium sweep`: eval's seeded episodes at every point of a grid or of random draws over
configuration keys, on either backend (sweep.py)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import List, Optional

import typer

from robotstadium.config.files import Flag
from robotstadium.config.options import (
    CONFIG_OPTION, OVERWRITE_OPTION, SET_OPTION, ConfigFile, Sets, effective, write_config,
)
from robotstadium.errors import EXIT_INTERRUPTED, fail, report_bad_input_in
from robotstadium.experiments.episode_commands import DISTURB_OPTION
from robotstadium.experiments.options import ADDRESS_OPTION, BACKEND_OPTION, episodes_backend
from robotstadium.outputs import check_folder, default_folder, prepare_folder
from robotstadium.seeds import check_seed


def _points(grid: list[str], random: list[str], samples: Optional[int], seed: int):
    from robotstadium.experiments.sweep import SweepPoint, grid_points, parse_grid, parse_random, random_points

    if bool(grid) == bool(random):
        fail("sweep: give --grid KEY=V1,V2,... (repeatable) or --random KEY=LOW:HIGH with --samples N, not both")
    if grid:
        if samples is not None:
            fail("--samples goes with --random, not --grid")
        return grid_points(parse_grid(grid)), [], "--grid"
    if samples is None or not 1 <= samples <= 10_000:
        fail(f"--random needs --samples N (1..10000), got {samples}")
    ranges = parse_random(random)
    bounds = [SweepPoint(0, tuple((k, r[end]) for k, r in ranges.items())) for end in (0, 1)]
    return random_points(ranges, samples, seed), bounds, "--random"


def _table(results: list[dict], title: str):
    from rich.table import Table

    table = Table(title=title)
    keys = list(results[0]["parameters"])
    for column in ("point", *keys, "episodes", "goal rate", "95 % interval", "median time to goal (s)"):
        table.add_column(column.replace(".", ".\n") if column in keys else column, justify="right")
    for r in results:
        ci = r["goal_rate_ci95"]
        table.add_row(str(r["point"]), *(str(r["parameters"][k]) for k in keys), str(r["episodes"]),
                      str(r["goal_rate"]), f"{ci[0]:.3f} .. {ci[1]:.3f}" if ci else "-", str(r["time_to_goal_s_median"]))
    return table


def sweep(
    grid: List[str] = typer.Option([], "--grid", help="KEY.PATH=V1,V2,...: values of a configuration key "
                                   "(repeatable: the points are the Cartesian product)"),
    random: List[str] = typer.Option([], "--random", help="KEY.PATH=LOW:HIGH: a range to draw from (repeatable; "
                                     "integers when both bounds are integers)"),
    samples: Optional[int] = typer.Option(None, "--samples", help="with --random: how many points to draw (seeded)"),
    episodes: int = typer.Option(8, "--episodes", help="seeded episodes a point (the same seeds at every point)"),
    jobs: int = typer.Option(2, "--jobs"),
    seed: Optional[int] = typer.Option(None, "--seed", help="experiment.seed, default 0: the episodes' seeds and "
                                       "the random points"),
    disturb: Optional[str] = DISTURB_OPTION,
    time_limit: Optional[float] = typer.Option(None, "--time-limit", help="simulated seconds per episode"),
    player: Optional[str] = typer.Option(None, "--player", help="NAME or MODULE:FACTORY (experiment.player)"),
    config_file: ConfigFile = CONFIG_OPTION,
    sets: Sets = SET_OPTION,
    backend_name: str = BACKEND_OPTION, address: Optional[str] = ADDRESS_OPTION,
    out: Optional[Path] = typer.Option(None, "--out", help="default runs/sweep-<time>-<suffix>"),
    resume: bool = typer.Option(False, "--resume", help="play only the episodes missing in --out (the same sweep)"),
    overwrite: bool = OVERWRITE_OPTION,
    json_out: bool = typer.Option(False, "--json"),
) -> None:
    """The same seeded episodes at every point of a sweep over configuration keys: goal rate (95 %
    interval) and median time to goal per point, as a table, plots and JSON."""
    if resume and out is None:
        fail("--resume needs --out, the folder of the sweep to go on with")
    out = check_folder(out or default_folder("sweep"))
    check_seed(seed)
    backend = episodes_backend(episodes, jobs, time_limit, backend_name, address)
    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    from robotstadium.config import config_hash
    from robotstadium.experiments.commands import check_player_spec
    from robotstadium.experiments.episode import episode_context
    from robotstadium.experiments.sweep import point_configurations, point_result, run_sweep
    from robotstadium.experiments.sweep_plots import save_sweep_plots
    from robotstadium.experiments.sweep_store import SweepStore

    flags = {"experiment.seed": Flag("--seed", seed), "experiment.disturb": Flag("--disturb", disturb),
             "experiment.time_limit_s": Flag("--time-limit", time_limit), "experiment.player": Flag("--player", player)}
    configuration = effective(config_file, sets, flags)
    points, bounds, option = _points(grid, random, samples, configuration.experiment.seed)
    if bounds:  # a range's bounds are checked as given, before the values drawn between them
        point_configurations(bounds, (config_file, sets or (), flags), option)
    configurations = point_configurations(points, (config_file, sets or (), flags), option)
    for spec in dict.fromkeys(c.experiment.player for c in configurations):
        check_player_spec(spec, "--player", episode_context(configurations[0].episode(video=False)))
    definition = {"points": [{"point": p.index, "parameters": p.as_dict} for p in points], "episodes": episodes,
                  "config_hash": config_hash(configuration)}
    if not resume:  # a folder with results is refused unless --overwrite clears it
        prepare_folder(out, overwrite=overwrite)
    store = SweepStore(out, definition, resume)
    write_config(out, configuration)
    results: dict = {}
    try:
        with Progress(TextColumn("[bold]sweep"), BarColumn(), MofNCompleteColumn(), TextColumn("goals {task.fields[goals]}"),
                      TimeElapsedColumn(), console=Console(stderr=True)) as bar:
            task = bar.add_task("sweep", total=len(points) * episodes, goals=0)

            def on_result(key: tuple[int, int], summary: dict) -> None:
                results[key] = summary
                goals = sum(1 for s in results.values() if s.get("outcome") == "goal")
                bar.update(task, completed=len(results), goals=goals)

            run_sweep(points, configurations, episodes, store, backend, on_result)
    except KeyboardInterrupt:
        typer.echo(f"interrupted: {len(results)} finished episodes are stored in {out} (use --resume)", err=True)
        raise typer.Exit(EXIT_INTERRUPTED)
    table = [point_result(p, [results[(p.index, e)] for e in range(episodes) if (p.index, e) in results]) for p in points]
    plots = save_sweep_plots(out, table)
    summary = {"points": table, "episodes_per_point": episodes, "backend": backend_name,
               "plots": [str(p) for p in plots], "config_hash": config_hash(configuration)}
    (out / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")
    Console().print(_table(table, f"{len(points)} points x {episodes} episodes"))
    if json_out:
        typer.echo(json.dumps(summary))


def register(app: typer.Typer) -> None:
    app.command()(sweep)
    report_bad_input_in(app)
