"""`robotstadium faults-bench`: goal rates and game-state lags under each injected fault."""

from __future__ import annotations

import json
import math

import typer

from robotstadium.errors import EXIT_INTERRUPTED, fail as _fail, report_bad_input_in
from robotstadium.seeds import check_seed


def faults_bench(
    episodes: int = typer.Option(10, "--episodes", help="seeded episodes per fault (and without one), 1..1000"),
    jobs: int = typer.Option(2, "--jobs", help="processes, 1..64"),
    seed: int = typer.Option(0, "--seed", help="episode k plays seed * 100003 + k, as in eval"),
    time_limit: float = typer.Option(120.0, "--time-limit", help="simulated seconds per episode, (0, 3600]"),
    half_s: float = typer.Option(20.0, "--half-s", help="each half of the short match, simulated seconds, [1, 3600]"),
    faults: str = typer.Option("", "--faults", help="comma-separated names (default: all of them)"),
    no_match: bool = typer.Option(False, "--no-match", help="episodes only, no match"),
    json_out: bool = typer.Option(False, "--json", help="print the figures as one JSON object on the last line"),
) -> None:
    """The paper's experiment and a short match under each fault: goal rates against no fault,
    and how late every robot followed each GameController state change."""
    from robotstadium.tools.faults_bench import BENCH_FAULTS, FaultsBenchConfig, run_faults_bench

    check_seed(seed)
    if not 1 <= episodes <= 1000:
        _fail(f"--episodes must be 1..1000, got {episodes}")
    if not 1 <= jobs <= 64:
        _fail(f"--jobs must be 1..64, got {jobs}")
    if not (math.isfinite(time_limit) and 0 < time_limit <= 3600):
        _fail(f"--time-limit must be in (0, 3600], got {time_limit}")
    if not (math.isfinite(half_s) and 1 <= half_s <= 3600):
        _fail(f"--half-s must be in [1, 3600], got {half_s}")
    chosen = tuple(f.strip() for f in faults.split(",") if f.strip())
    if faults.strip() and not chosen:
        _fail(f"--faults {faults!r} names no fault (known: {', '.join(BENCH_FAULTS)})")
    chosen = chosen or tuple(BENCH_FAULTS)
    unknown = [f for f in chosen if f not in BENCH_FAULTS]
    if unknown:
        _fail(f"--faults: unknown {', '.join(unknown)} (known: {', '.join(BENCH_FAULTS)})")
    cfg = FaultsBenchConfig(episodes=episodes, jobs=jobs, seed=seed, time_limit_s=time_limit, match_half_s=half_s,
                            faults=chosen, matches=not no_match)
    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    from robotstadium.faults import NO_FAULTS
    from robotstadium.tools.faults_bench import touches_packets_only

    total = sum((0 if touches_packets_only(BENCH_FAULTS.get(n, NO_FAULTS)) else episodes) + (0 if no_match else 1)
                for n in ("no_fault", *chosen))
    try:
        with Progress(TextColumn("[bold]faults-bench"), BarColumn(), MofNCompleteColumn(), TextColumn("{task.description}"),
                      TimeElapsedColumn(), console=Console(stderr=True)) as bar:
            task = bar.add_task("", total=total)
            result = run_faults_bench(cfg, progress=lambda what: bar.update(task, advance=1, description=what))
    except KeyboardInterrupt:
        typer.echo("interrupted: faults-bench writes no files, nothing was kept", err=True)
        raise typer.Exit(EXIT_INTERRUPTED)
    if not json_out:
        for key, value in result.items():
            typer.echo(f"{key:44s} {value}")
    typer.echo(json.dumps(result))


def register(app: typer.Typer) -> None:
    app.command("faults-bench")(faults_bench)
    report_bad_input_in(app)
