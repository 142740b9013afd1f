"""`robotstadium fsm` draws every state and event, with meanings, from the robot's own table."""

from __future__ import annotations

import json

import pytest
import typer
from typer.testing import CliRunner

from robotstadium.commands.fsm_commands import TABLES, register
from robotstadium.behavior.diagram import render


def _app() -> typer.Typer:
    app = typer.Typer()

    @app.callback()
    def _root() -> None:
        """A stand-in root so that `fsm` stays a sub-command."""

    register(app)
    return app


@pytest.mark.parametrize("fmt", ["mermaid", "dot"])
@pytest.mark.parametrize("role", sorted(TABLES))
def test_diagram_has_every_state_event_and_edge(fmt: str, role: str):
    table = TABLES[role]
    text = render(table, fmt)
    for state, meaning in table.states.items():
        assert state in text
        assert meaning.split(":")[0].split(";")[0] in text
    for event, meaning in table.events.items():
        assert f"{event} {meaning}" in text
    arrow = "-->" if fmt == "mermaid" else "->"
    edge_lines = [line for line in text.splitlines()
                  if arrow in line and "[*]" not in line and "__start" not in line]
    assert len(edge_lines) == len(table.transitions)
    assert (f"[*] --> {table.initial}" if fmt == "mermaid" else f"__start -> {table.initial};") in text


def test_cli_prints_diagram_and_json(tmp_path):
    out = tmp_path / "keeper.dot"
    result = CliRunner().invoke(_app(), ["fsm", "--format", "dot", "--role", "goalkeeper",
                                         "--out", str(out), "--json"])
    assert result.exit_code == 0, result.output
    summary = json.loads(result.stdout.strip().splitlines()[-1])
    assert summary == {"role": "goalkeeper", "format": "dot", "states": 5, "events": 9,
                       "transitions": 15, "initial": "G1", "out": str(out)}
    assert out.read_text().startswith('digraph "goalkeeper"')


@pytest.mark.parametrize("args", [["--format", "svg"], ["--role", "coach"]])
def test_cli_bad_input_exits_2(args):
    result = CliRunner().invoke(_app(), ["fsm", *args])
    assert result.exit_code == 2
    assert "error:" in result.stderr


def test_cli_unwritable_out_exits_2(tmp_path):
    blocker = tmp_path / "a_file"
    blocker.write_text("not a folder")
    result = CliRunner().invoke(_app(), ["fsm", "--out", str(blocker / "fsm.mmd")])
    assert result.exit_code == 2
    assert result.stderr.startswith("error: --out") and "a_file is a file, not a folder" in result.stderr
