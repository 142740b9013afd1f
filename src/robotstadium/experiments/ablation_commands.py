"""`robotstadium ablation`: what each departure from the paper buys, measured, as a README table."""

from __future__ import annotations

import json
from pathlib import Path
from typing import List, Optional

import typer

from robotstadium.errors import fail as _fail, report_bad_input_in


def ablation(
    episodes: int = typer.Option(40, "--episodes", help="seeded episodes per row (the same seeds for every row)"),
    jobs: int = typer.Option(2, "--jobs"),
    seed: int = typer.Option(1, "--seed"),
    disturb: Optional[List[str]] = typer.Option(None, "--disturb", help="a disturbance, passed to eval as "
                                                "experiment.disturb (repeat for more tables; default: undisturbed)"),
    time_limit: Optional[float] = typer.Option(None, "--time-limit", help="simulated seconds per episode"),
    only: Optional[str] = typer.Option(None, "--only", help="comma-separated rows (default: all)"),
    out: Path = typer.Option(Path("runs/ablation"), "--out", help="one eval folder per row and disturbance"),
    readme: Optional[Path] = typer.Option(None, "--readme", help="replace the tables played in this "
                                                         "file's ablation section (the others are kept)"),
    from_stored: bool = typer.Option(False, "--stored", help="play nothing: the table from the episodes the "
                                     "folders hold (an interrupted ablation; rows say how many)"),
    json_out: bool = typer.Option(False, "--json"),
) -> None:
    """The default player with each departure from the paper undone alone, N seeded episodes a row."""
    from robotstadium.experiments import ablation as ab
    from robotstadium.experiments.options import check_batch

    from robotstadium.experiments.disturbance import PROFILES
    from robotstadium.outputs import check_file, check_folder, write_text
    from robotstadium.seeds import check_seed

    check_batch(episodes, jobs, time_limit)
    check_seed(seed)
    check_folder(out)
    for profile in disturb or ():
        if profile not in PROFILES:
            _fail(f"--disturb must be one of {', '.join(PROFILES)}; got {profile!r}")
    if readme is not None and not readme.is_file():
        _fail(f"--readme {readme}: {'not a regular file' if readme.exists() else 'no such file'}")
    if readme is not None:
        check_file(readme, "--readme")
    selected = ab.select(only)
    profiles: list[str | None] = list(disturb) if disturb else [None]
    played, measured = {}, {}
    for profile in profiles:
        results, commands = {}, {}
        for k, row in enumerate(selected, 1):
            typer.echo(f"[{k}/{len(selected)}] {row.name}" + (f", disturbance {profile}" if profile else ""), err=True)
            commands[row.name] = "robotstadium " + " ".join(ab.eval_args(row, episodes, jobs, seed, profile, time_limit))
            if from_stored:
                result = ab.stored(out / ab.folder(row, profile), episodes)
            else:
                result = ab.run_row(ab.eval_args(row, episodes, jobs, seed, profile, time_limit,
                                                 out / ab.folder(row, profile)))
            if result is not None:
                results[row.name] = result
        invocation = f"robotstadium ablation --episodes {episodes} --jobs {jobs} --seed {seed}" + (
            f" --disturb {profile}" if profile else "") + (f" --time-limit {time_limit:g}" if time_limit else "") + (
            f" --only {only}" if only else "") + (" --stored" if from_stored else "")
        played[ab.heading(profile)] = ab.table(results, commands, profile, invocation)
        measured[profile or "none"] = {name: {k: r.get(k) for k in ("goal_rate", "time_to_goal_s_median",
                                                                      "falls_per_episode", "episodes")}
                                       for name, r in results.items()}
    # with --readme, the tables of disturbances not played now stay as they were measured
    kept = ab.kept_tables(readme.read_text()) if readme is not None else {}
    text = ab.section(ab.merged(played, kept), episodes)
    out.mkdir(parents=True, exist_ok=True)
    write_text(out / "ablation.md", text)
    if readme is not None:
        write_text(readme, ab.splice(readme.read_text(), text))
    typer.echo(text)
    if json_out:
        typer.echo(json.dumps({"episodes_per_row": episodes, "seed": seed, "rows": measured}))


def register(app: typer.Typer) -> None:
    app.command()(ablation)
    report_bad_input_in(app)
