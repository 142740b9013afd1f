"""The `robotstadium` command line. Each stage contributes its commands from its own module."""

from __future__ import annotations

import sys

import typer

from robotstadium.errors import EXIT_BAD_INPUT, BadInput, fail, sigterm_interrupts  # noqa: F401  (fail: errors.py)

app = typer.Typer(add_completion=False, no_args_is_help=True, help="A Nao soccer player and its MuJoCo stadium.")


def _register() -> None:
    # Imported here so that one command's heavy imports do not slow the others.
    from robotstadium.commands import view_commands as stadium_commands

    stadium_commands.register(app)
    for module in (
        "robotstadium.tools.motion_commands",
        "robotstadium.tools.motion_tune_commands",
        "robotstadium.perception.commands",
        "robotstadium.commands.fsm_commands",
        "robotstadium.commands.gc_commands",
        "robotstadium.tools.perception_commands",
        "robotstadium.experiments.commands",
        "robotstadium.experiments.ablation_commands",
        "robotstadium.experiments.match_commands",
        "robotstadium.config.commands",
        "robotstadium.replay.commands",
        "robotstadium.tools.env_bench_commands",
        "robotstadium.experiments.tournament_commands",
        "robotstadium.experiments.sweep_commands",
        "robotstadium.tools.faults_bench_commands",
        "robotstadium.tools.soak_commands",
    ):
        try:
            mod = __import__(module, fromlist=["register"])
        except ModuleNotFoundError as exc:
            if exc.name == module:
                continue  # that stage has no commands yet
            raise
        mod.register(app)


def main() -> None:
    _register()
    sigterm_interrupts()
    try:
        app()
    except BadInput as exc:  # bad input only: any other exception is a bug and keeps its traceback
        typer.echo(f"error: {exc}", err=True)
        sys.exit(EXIT_BAD_INPUT)
