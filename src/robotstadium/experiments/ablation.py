"""The ablation of the paper's departures: the default player with one switch at a time set to
the paper's side (behavior/departures.py), the same seeded episodes for every row, and the table
of what each of our choices buys.

Each row is one `robotstadium eval` (run as its own process, with --resume, into its own folder),
so every figure in the table comes with the command that measures it, and an interrupted
ablation goes on where it stopped. The disturbance is passed through to eval's configuration
(experiment.disturb) as given.
"""

from __future__ import annotations

import json
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

from robotstadium.behavior.departures import DEPARTURES, Departure
from robotstadium.errors import BadInput

BEGIN, END = "<!-- ablation:begin -->", "<!-- ablation:end -->"
TITLE = "## Where we depart from the paper, and what it buys"


@dataclass(frozen=True)
class Row:
    name: str
    player: str
    sets: tuple[str, ...] = ()
    departure: Departure | None = None


def _value(value: object) -> str:
    return str(value).lower() if isinstance(value, bool) else str(value)


def rows() -> tuple[Row, ...]:
    """The default, each departure with a switch set to the paper's side alone, and paper-strict."""
    singles = tuple(Row(d.id, "paper", (f"behavior.field_player.{d.key}={_value(d.paper_value)}",), d)
                    for d in DEPARTURES if d.key is not None)
    return (Row("default", "paper"), *singles, Row("paper-strict", "paper-strict"))


def select(names: str | None) -> tuple[Row, ...]:
    known = rows()
    if names is None:
        return known
    wanted = [n.strip() for n in names.split(",") if n.strip()]
    unknown = [n for n in wanted if n not in {r.name for r in known}]
    if unknown or not wanted:
        raise BadInput(f"--only: unknown rows {unknown or names!r} (known: {', '.join(r.name for r in known)})")
    return tuple(r for r in known if r.name in wanted)


def folder(row: Row, disturb: str | None) -> str:
    return row.name + (f"-{disturb}" if disturb else "")


def eval_args(row: Row, episodes: int, jobs: int, seed: int, disturb: str | None, time_limit_s: float | None,
              out: Path | None = None) -> list[str]:
    """The eval command of a row (without the program name)."""
    args = ["eval", "--episodes", str(episodes), "--jobs", str(jobs), "--seed", str(seed)]
    if row.player != "paper":
        args += ["--player", row.player]
    for item in row.sets:
        args += ["--set", item]
    if disturb is not None:
        args += ["--set", f"experiment.disturb={disturb}"]
    if time_limit_s is not None:
        args += ["--time-limit", f"{time_limit_s:g}"]
    if out is not None:
        args += ["--out", str(out)]
    return args + ["--json"]


def run_row(args: list[str]) -> dict:
    """One row's eval in its own process (its progress bar on our stderr); its JSON summary."""
    done = subprocess.run([sys.executable, "-c", "from robotstadium.cli import main; main()", *args, "--resume"],
                          stdout=subprocess.PIPE, text=True)
    lines = done.stdout.strip().splitlines()
    if done.returncode != 0 or not lines:
        raise BadInput(f"robotstadium {' '.join(args)} exited with {done.returncode}")
    return json.loads(lines[-1])


def stored(out: Path, episodes: int) -> dict | None:
    """A row's figures from the episodes its folder holds (the first `episodes` of them), without
    playing any: an interrupted ablation still gives its table. None when it holds none."""
    from robotstadium.experiments.evaluation import aggregate

    path = out / "episodes.sqlite"
    if not path.exists():
        return None
    import sqlite3

    with sqlite3.connect(path) as db:
        done = {e: json.loads(s) for e, s in db.execute("SELECT episode, summary FROM episodes") if e < episodes}
    return aggregate([done[e] for e in sorted(done)], 0.0) if done else None


def _rate(summary: dict) -> str:
    goals = summary.get("outcomes", {}).get("goal", 0)
    errors = summary.get("outcomes", {}).get("error", 0)  # episodes that crashed are no misses of the player
    return f"{summary['goal_rate']:.2f} ({goals}/{summary['episodes']})" + (f", {errors} failed to run" if errors else "")


def _median(summary: dict) -> str:
    t = summary.get("time_to_goal_s_median")
    return "-" if t is None else f"{t:.1f}"


def _falls(summary: dict) -> str:
    f = summary.get("falls_per_episode")
    return "-" if f is None else f"{f:.2f}"


def _cell(text: str) -> str:
    return text.replace("|", "\\|")


def heading(disturb: str | None) -> str:
    """A table's first line, which also names it when a later run keeps it (`kept_tables`)."""
    return f"**{'Undisturbed' if disturb is None else f'Disturbance {disturb!r}'}**"


def table(results: dict[str, dict], commands: dict[str, str], disturb: str | None, measured_by: str = "") -> str:
    """One Markdown table: a row per departure (its measured effect), then the default and paper-strict.
    `measured_by` is the ablation command that played it, so a table kept by a later run keeps its own."""
    lines = [heading(disturb), "", *([f"Generated by `{measured_by}` (not by hand).", ""] if measured_by else []),
             "| departure | the paper | ours (the default) | why | goal rate, the paper's side | "
             "median time to goal (s) | falls an episode | measured by |", "|---|---|---|---|---|---|---|---|"]
    for d in DEPARTURES:
        name = d.id
        if d.key is None:
            lines.append(f"| {d.name} | {_cell(d.paper)} | {_cell(d.ours)} | {_cell(d.why)} | no switch | - | - | - |")
            continue
        if name not in results:
            command = f"`{commands[name]}`" if name in commands else "-"  # a row outside --only
            lines.append(f"| {d.name} (`{d.key}`) | {_cell(d.paper)} | {_cell(d.ours)} | {_cell(d.why)} | "
                         f"not measured | - | - | {command} |")
            continue
        r = results[name]
        lines.append(f"| {d.name} (`{d.key}`) | {_cell(d.paper)} | {_cell(d.ours)} | {_cell(d.why)} | {_rate(r)} | "
                     f"{_median(r)} | {_falls(r)} | `{commands[name]}` |")
    for name, label in (("default", "none: the default, ours everywhere"), ("paper-strict", "all: `paper-strict`")):
        if name in results:
            r = results[name]
            lines.append(f"| {label} | | | | {_rate(r)} | {_median(r)} | {_falls(r)} | `{commands[name]}` |")
    return "\n".join(lines) + "\n"


def section(tables: list[str], episodes: int) -> str:
    return "\n".join([
        BEGIN, TITLE, "",
        "Each row is the default player with that one switch set to the paper's side, the same seeded "
        f"episodes for every row ({episodes} here unless a table says otherwise); the last rows are the "
        "default itself and `paper-strict` (every switch the paper's). Goal rates and times are simulated, "
        "from random starts as in `robotstadium eval`. Each table names the command that played it.", "",
        *tables, END]) + "\n"


def kept_tables(readme: str) -> dict[str, str]:
    """The tables of the README's ablation section by heading, so that a run of one disturbance
    replaces its own table and keeps the others (each with the command that measured it)."""
    if BEGIN not in readme or END not in readme:
        return {}
    body = readme.split(BEGIN, 1)[1].split(END, 1)[0]
    tables: dict[str, str] = {}
    current: list[str] | None = None
    for line in body.splitlines():
        if line.startswith("**Undisturbed**") or line.startswith("**Disturbance "):
            current = tables.setdefault(line.strip(), [])  # type: ignore[assignment]
        if current is not None:
            current.append(line)
    return {k: "\n".join(v).rstrip("\n") + "\n" for k, v in tables.items()}


def merged(played: dict[str, str], kept: dict[str, str]) -> list[str]:
    """The tables played now, with the kept ones they do not replace; undisturbed first."""
    union = {**kept, **played}
    order = sorted(union, key=lambda k: (k != heading(None), k))
    return [union[k] for k in order]


def splice(readme: str, text: str) -> str:
    """The README with its ablation section replaced by `text` (appended when it has none)."""
    if BEGIN in readme and END in readme:
        head, rest = readme.split(BEGIN, 1)
        tail = rest.split(END, 1)[1].lstrip("\n")
        return head + text + ("\n" + tail if tail else "")
    return readme.rstrip("\n") + "\n\n" + text


__all__ = ["Row", "rows", "select", "folder", "eval_args", "run_row", "stored", "heading", "table", "section", "kept_tables", "merged", "splice"]
