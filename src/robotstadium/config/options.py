"""The options every configurable command shares: `--config FILE.toml` and repeatable `--set`."""

from __future__ import annotations

from pathlib import Path
from typing import Any, List, Mapping, Optional

import typer

CONFIG_OPTION = typer.Option(None, "--config", help="a TOML file of configuration (robotstadium config show prints one)")
SET_OPTION = typer.Option([], "--set", help="KEY.PATH=VALUE, e.g. experiment.time_limit_s=60 (repeatable)")
OVERWRITE_OPTION = typer.Option(False, "--overwrite", help="--out may hold earlier results: delete them first")

ConfigFile = Optional[Path]
Sets = List[str]


def effective(config_file: ConfigFile, sets: Sets, flags: Mapping[str, Any] | None = None):
    """The configuration a command runs with: defaults, file, --set, then its own flags."""
    from robotstadium.config import load

    return load(config_file, sets or (), flags)


def write_config(out_dir: Path, configuration) -> Path:
    """config.toml beside the results: `--config` on it runs the same configuration again."""
    from robotstadium.config import to_toml
    from robotstadium.outputs import write_text

    out_dir.mkdir(parents=True, exist_ok=True)
    return write_text(out_dir / "config.toml", to_toml(configuration))
