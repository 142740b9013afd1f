"""`robotstadium env-bench`: the Gymnasium environments' speed and the automaton's goal rate, as JSON.

Needs the `[rl]` extra (gymnasium); without it the command says so and exits with code 2.
"""

from __future__ import annotations

import json
import math

import typer

from robotstadium.errors import fail, report_bad_input_in
from robotstadium.seeds import check_seed


def env_bench(
    json_out: bool = typer.Option(False, "--json", help="print the figures as one JSON object on the last line"),
    sections: str = typer.Option("speed,vector,joints,fsm", "--sections", help="comma-separated: speed, vector, joints, fsm"),
    steps: int = typer.Option(300, "--steps", help="environment steps per speed measurement (a round of the vector's: 5 rounds; joints: 5x)"),
    episodes: int = typer.Option(20, "--episodes", help="FsmPolicy episodes for the goal rate"),
    seed: int = typer.Option(0, "--seed", help="first episode seed"),
    jobs: int = typer.Option(2, "--jobs", help="processes playing the FsmPolicy episodes"),
) -> None:
    """Measure NaoSoccer-v0 and NaoSoccerJoints-v0 (steps/s, real-time factor, AsyncVectorEnv speed-up)
    and the paper's automaton playing NaoSoccer-v0 (goal rate over seeded episodes)."""
    try:
        import gymnasium  # noqa: F401
    except ModuleNotFoundError:
        fail("env-bench needs gymnasium: pip install 'robotstadium[rl]'")
    from robotstadium.envs.bench import SECTIONS, run_env_bench

    chosen = tuple(s.strip() for s in sections.split(",") if s.strip())
    for name in chosen:
        if name not in SECTIONS:
            fail(f"--sections: unknown section {name!r} (known: {', '.join(SECTIONS)})")
    if not chosen:
        fail("--sections is empty")
    if not 10 <= steps <= 100_000:
        fail(f"--steps must be in [10, 100000], got {steps}")
    if not 1 <= episodes <= 10_000:
        fail(f"--episodes must be in [1, 10000], got {episodes}")
    if not 1 <= jobs <= 64:
        fail(f"--jobs must be in [1, 64], got {jobs}")
    check_seed(seed)
    result = run_env_bench(chosen, steps, episodes, seed, jobs, log=lambda line: typer.echo(line, err=True))
    clean = {k: (None if isinstance(v, float) and not math.isfinite(v) else v) for k, v in result.items()}
    if not json_out:
        for key, value in clean.items():
            typer.echo(f"{key:36s} {value}")
    typer.echo(json.dumps(clean))


def register(app: typer.Typer) -> None:
    app.command("env-bench")(env_bench)
    report_bad_input_in(app)
