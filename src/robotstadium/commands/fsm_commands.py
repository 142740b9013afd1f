"""`robotstadium fsm`: draw a role's automaton from the table the robot runs."""

from __future__ import annotations

import json
from pathlib import Path

import typer

from robotstadium.errors import fail as _fail, report_bad_input_in
from robotstadium.outputs import check_file, write_text

from robotstadium.behavior.diagram import FORMATS, render
from robotstadium.behavior.fsm import AutomatonTable
from robotstadium.behavior.roles import ROLES

#: every registered role's table, by role name
TABLES: dict[str, AutomatonTable] = {name: spec.table for name, spec in ROLES.items()}


def fsm(
    fmt: str = typer.Option("mermaid", "--format", help="mermaid | dot"),
    role: str = typer.Option("field_player", "--role", help=" | ".join(ROLES)),
    out: Path | None = typer.Option(None, "--out", help="also write the diagram to this file"),
    overwrite: bool = typer.Option(False, "--overwrite", help="--out may exist: replace it"),
    as_json: bool = typer.Option(False, "--json", help="a summary as one JSON object on the last line"),
) -> None:
    """Draw the behavior automaton (states, events and their meanings) as Mermaid or DOT."""
    if fmt not in FORMATS:
        _fail(f"unknown --format {fmt!r} (known: {', '.join(FORMATS)})")
    if role not in TABLES:
        _fail(f"unknown --role {role!r} (known: {', '.join(TABLES)})")
    if out is not None:
        check_file(out)
        if out.exists() and not overwrite:
            _fail(f"--out {out} exists; give --overwrite to replace it, or another file name")
    table = TABLES[role]
    text = render(table, fmt)
    if out is not None:
        try:
            out.parent.mkdir(parents=True, exist_ok=True)
            write_text(out, text)
        except OSError as exc:
            _fail(f"cannot write {out}: {exc.strerror or exc}")
    typer.echo(text, nl=False)
    if as_json:
        typer.echo(json.dumps({"role": role, "format": fmt, "states": len(table.states),
                               "events": len(table.events), "transitions": len(table.transitions),
                               "initial": table.initial, "out": str(out) if out else None}))


def register(app: typer.Typer) -> None:
    app.command("fsm")(fsm)
    report_bad_input_in(app)
