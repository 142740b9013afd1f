"""Draw an automaton table as a Mermaid state diagram or a Graphviz DOT graph.

Both are text built from the very table the robot runs, so the picture cannot drift from the code.
Each state shows its meaning; each edge shows its event and the event's meaning.
"""

from __future__ import annotations

from typing import Literal

from robotstadium.behavior.fsm import AutomatonTable

DiagramFormat = Literal["mermaid", "dot"]
FORMATS: tuple[str, ...] = ("mermaid", "dot")


def _mermaid_text(text: str) -> str:
    # Mermaid ends a label at ':' or ';' and reads '#' as an entity start: replace them.
    return text.replace(":", " -").replace(";", ",").replace("#", "no.")


def _dot_text(text: str) -> str:
    return text.replace("\\", "\\\\").replace('"', '\\"')


def to_mermaid(table: AutomatonTable) -> str:
    lines = ["stateDiagram-v2", f"    %% automaton {table.name}: generated from its table",
             f"    [*] --> {table.initial}"]
    for state, meaning in table.states.items():
        lines.append(f"    {state} : {state} {_mermaid_text(meaning)}")
    for source, event, target in table.edges():
        lines.append(f"    {source} --> {target} : {event} {_mermaid_text(table.events[event])}")
    return "\n".join(lines) + "\n"


def to_dot(table: AutomatonTable) -> str:
    lines = [f'digraph "{_dot_text(table.name)}" {{', "    rankdir=LR;",
             '    node [shape=box, style=rounded, fontname="Helvetica"];',
             '    edge [fontname="Helvetica", fontsize=10];',
             '    __start [shape=point, label=""];',
             f"    __start -> {table.initial};"]
    for state, meaning in table.states.items():
        lines.append(f'    {state} [label="{state}\\n{_dot_text(meaning)}"];')
    for source, event, target in table.edges():
        label = f"{event} {table.events[event]}"
        lines.append(f'    {source} -> {target} [label="{_dot_text(label)}"];')
    lines.append("}")
    return "\n".join(lines) + "\n"


def render(table: AutomatonTable, fmt: str) -> str:
    if fmt == "mermaid":
        return to_mermaid(table)
    if fmt == "dot":
        return to_dot(table)
    raise ValueError(f"unknown diagram format {fmt!r} (known: {', '.join(FORMATS)})")
