"""The `robotstadium` command line. Each stage contributes its commands from its own module."""

from __future__ import annotations

import sys

import typer

app = typer.Typer(add_completion=False, no_args_is_help=True, help="A Nao soccer player and its MuJoCo stadium.")


class UsageError(Exception):
    """Bad input from the user: printed as one line, exit code 2, no traceback."""


def fail(message: str) -> None:
    """Bad input on the command line: a one-line message on stderr, exit code 2."""
    typer.echo(f"error: {message}", err=True)
    raise typer.Exit(2)


def _register() -> None:
    # Imported here so that one command's heavy imports do not slow the others.
    from robotstadium.stadium import commands as stadium_commands

    stadium_commands.register(app)
    for module in (
        "robotstadium.tools.motion_commands",
        "robotstadium.perception.commands",
        "robotstadium.behavior.commands",
        "robotstadium.gamecontroller.commands",
        "robotstadium.tools.perception_commands",
        "robotstadium.experiments.commands",
        "robotstadium.experiments.tournament_commands",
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
    try:
        app()
    except (UsageError, ValueError) as exc:
        typer.echo(f"error: {exc}", err=True)
        sys.exit(2)
