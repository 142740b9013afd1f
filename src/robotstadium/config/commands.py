"""`robotstadium config show`: the effective configuration as TOML that `--config` reads back."""

from __future__ import annotations

import typer

from robotstadium.config.options import CONFIG_OPTION, SET_OPTION, ConfigFile, Sets, effective
from robotstadium.errors import report_bad_input_in

config_app = typer.Typer(no_args_is_help=True, help="The configuration tree: what a user tunes.")


@config_app.command("show")
def show(config_file: ConfigFile = CONFIG_OPTION, sets: Sets = SET_OPTION) -> None:
    """Print the effective configuration (defaults, then --config, then each --set) as TOML."""
    from robotstadium.config import config_hash, to_toml

    configuration = effective(config_file, sets)
    typer.echo(f"# robotstadium configuration, hash {config_hash(configuration)}")
    typer.echo(to_toml(configuration), nl=False)


def register(app: typer.Typer) -> None:
    app.add_typer(config_app, name="config")
    report_bad_input_in(app)
