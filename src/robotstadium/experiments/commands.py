"""`robotstadium run` (the paper's experiment) and `robotstadium eval` (many episodes)."""

from __future__ import annotations

import json
import math
import os
import time
from pathlib import Path
from typing import Optional

import typer

from robotstadium.cli import fail as _fail


def _floats(text: str, count: int, name: str) -> tuple[float, ...]:
    try:
        values = tuple(float(v) for v in text.split(","))
    except ValueError:
        _fail(f"{name} must be {count} comma-separated numbers, got {text!r}")
    if len(values) != count or not all(math.isfinite(v) for v in values):
        _fail(f"{name} must be {count} comma-separated finite numbers, got {text!r}")
    return values


def run(
    seed: int = typer.Option(0, "--seed", help="draws robot and ball positions when not given"),
    robot: Optional[str] = typer.Option(None, "--robot", help="X,Y,DEG: robot position (m) and heading (deg)"),
    ball: Optional[str] = typer.Option(None, "--ball", help="X,Y: ball position (m)"),
    start_fallen: Optional[str] = typer.Option(None, "--start-fallen", help="front|back: begin lying down"),
    time_limit: float = typer.Option(180.0, "--time-limit", help="simulated seconds"),
    move_ball_every: Optional[float] = typer.Option(None, "--move-ball-every", help="move the ball every S s"),
    push_every: Optional[float] = typer.Option(None, "--push-every", help="shove the robot every S s"),
    attack: str = typer.Option("yellow", "--attack", help="yellow|blue: the goal to score in"),
    out: Optional[Path] = typer.Option(None, "--out", help="folder for video, trace, plot, summary"),
    no_video: bool = typer.Option(False, "--no-video", help="skip the video"),
    json_out: bool = typer.Option(False, "--json", help="print the summary as JSON on the last line"),
) -> None:
    """Play the paper's experiment: one robot scores from any start, until a goal or the time limit."""
    from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn

    from robotstadium.experiments.episode import EpisodeConfig, run_episode, validate

    robot_pose = None
    if robot is not None:
        x, y, deg = _floats(robot, 3, "--robot")
        robot_pose = (x, y, math.radians(deg))
    ball_xy = _floats(ball, 2, "--ball") if ball is not None else None
    out_dir = out or Path("runs") / time.strftime("%Y%m%d-%H%M%S")
    cfg = EpisodeConfig(seed=seed, robot_pose=robot_pose, ball_xy_m=ball_xy, start_fallen=start_fallen,
                        time_limit_s=time_limit, move_ball_every_s=move_ball_every, push_every_s=push_every,
                        attack=attack, video=not no_video, out_dir=out_dir)
    try:
        validate(cfg)
    except ValueError as exc:
        _fail(str(exc))
    try:
        with Progress(TextColumn("[bold]run"), BarColumn(), TextColumn("{task.completed:.0f}/{task.total:.0f} s sim"),
                      TimeElapsedColumn(), transient=True, console=__import__("rich.console").console.Console(stderr=True)) as bar:
            task = bar.add_task("run", total=time_limit)
            summary = run_episode(cfg, on_tick=lambda t: bar.update(task, completed=t) if int(t * 100) % 50 == 0 else None)
    except KeyboardInterrupt:
        typer.echo(f"interrupted: what was written so far is in {out_dir}", err=True)
        raise typer.Exit(130)
    typer.echo(f"{summary['outcome']} after {summary['sim_time_s']} s simulated ({summary['wall_time_s']} s wall); "
               f"falls {summary['falls']}, get-ups {summary['get_ups']}, ball moves {summary['ball_moves']}; "
               f"files in {out_dir}")
    if json_out:
        typer.echo(json.dumps(summary))


def eval_command(
    episodes: int = typer.Option(40, "--episodes"),
    jobs: int = typer.Option(2, "--jobs"),
    seed: int = typer.Option(0, "--seed"),
    disturb: bool = typer.Option(False, "--disturb", help="a ball move every 20 s and a push every 30 s"),
    resume: bool = typer.Option(False, "--resume", help="go on from the episodes already stored in --out"),
    out: Path = typer.Option(Path("runs/eval"), "--out"),
    time_limit: float = typer.Option(180.0, "--time-limit", help="simulated seconds per episode"),
    json_out: bool = typer.Option(False, "--json"),
) -> None:
    """Many seeded episodes in parallel: goal rate, time to goal, falls, transition coverage."""
    if not 1 <= episodes <= 100_000:
        _fail(f"--episodes must be 1..100000, got {episodes}")
    if not 1 <= jobs <= 64:
        _fail(f"--jobs must be 1..64, got {jobs}")
    if not (math.isfinite(time_limit) and 0 < time_limit <= 3600):
        _fail(f"--time-limit must be in (0, 3600], got {time_limit}")
    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn
    from rich.table import Table

    from robotstadium.experiments.evaluation import evaluate, save_plots

    console = Console(stderr=True)
    collected: dict[int, dict] = {}
    try:
        with Progress(TextColumn("[bold]eval"), BarColumn(), MofNCompleteColumn(), TextColumn("goals {task.fields[goals]}"),
                      TimeElapsedColumn(), console=console) as bar:
            task = bar.add_task("eval", total=episodes, goals=0)

            def on_result(e: int, s: dict) -> None:
                collected[e] = s
                bar.update(task, completed=len(collected), goals=sum(1 for v in collected.values() if v.get("outcome") == "goal"))

            result = evaluate(episodes, jobs, seed, disturb, out, resume, time_limit, on_result)
    except KeyboardInterrupt:
        typer.echo(f"interrupted: {len(collected)} finished episodes are stored in {out} (use --resume)", err=True)
        raise typer.Exit(130)
    save_plots(out, list(collected.values()))
    (out / "summary.json").write_text(json.dumps(result, indent=2) + "\n")
    table = Table(title=f"{result['episodes']} episodes")
    for key in ("goal_rate", "time_to_goal_s_median", "time_to_goal_s_p90", "falls_per_episode", "wall_time_s"):
        table.add_row(key, str(result[key]))
    Console().print(table)
    for e in sorted(collected):
        s = collected[e]
        if s.get("outcome") != "goal":
            typer.echo(f"episode {e} (seed {s.get('seed')}): {s.get('outcome')} {s.get('error', '')}")
    if json_out:
        typer.echo(json.dumps(result))


def match(
    half_s: float = typer.Option(600.0, "--half-s", help="length of each half (simulated seconds)"),
    seed: int = typer.Option(0, "--seed"),
    out: Optional[Path] = typer.Option(None, "--out", help="folder for video, events, score"),
    no_video: bool = typer.Option(False, "--no-video"),
    players_per_team: int = typer.Option(3, "--players-per-team", help="1..3 (with 2 or 3, player 1 keeps goal)"),
    camera_fps: float = typer.Option(15.0, "--camera-fps", help="frames per second per robot (1..30)"),
    brain_processes: Optional[int] = typer.Option(
        None, "--brain-processes", help="worker processes for the robots' software (default: one per spare core)"),
    gamecontroller: str = typer.Option("builtin", "--gamecontroller",
                                       help="builtin | external: a real GameController broadcasts and is driven over TCP 8750"),
    gc_host: str = typer.Option("127.0.0.1", "--gc-host", help="the external GameController's host"),
    json_out: bool = typer.Option(False, "--json"),
) -> None:
    """Two teams of three (cyan against magenta), refereed by the simulated GameController."""
    if gamecontroller not in ("builtin", "external"):
        _fail(f"--gamecontroller must be builtin or external, got {gamecontroller!r}")
    if not (math.isfinite(half_s) and 1.0 <= half_s <= 3600):
        _fail(f"--half-s must be in [1, 3600], got {half_s}")
    if not 1 <= players_per_team <= 3:
        _fail(f"--players-per-team must be 1..3, got {players_per_team}")
    if not (math.isfinite(camera_fps) and 1.0 <= camera_fps <= 30.0):
        _fail(f"--camera-fps must be in [1, 30], got {camera_fps}")
    if brain_processes is None:
        brain_processes = min(2 * players_per_team - 1, max(0, (os.cpu_count() or 1) - 1))
    if not 0 <= brain_processes <= 5:
        _fail(f"--brain-processes must be 0..5, got {brain_processes}")
    from rich.console import Console
    from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn

    from robotstadium.experiments.external_gc import ExternalGcConfig, GameControllerUnavailable
    from robotstadium.experiments.match import MatchConfig, run_match

    out_dir = out or Path("runs") / ("match-" + time.strftime("%Y%m%d-%H%M%S"))
    cfg = MatchConfig(half_s=half_s, seed=seed, video=not no_video, out_dir=out_dir,
                      players_per_team=players_per_team, camera_fps=camera_fps, brain_processes=brain_processes,
                      gamecontroller=gamecontroller, external=ExternalGcConfig(host=gc_host))
    total = 2 * half_s + 70.0  # two halves, and INITIAL, READY, SET before each
    try:
        with Progress(TextColumn("[bold]match"), BarColumn(), TextColumn("{task.fields[score]}  {task.completed:.0f} s sim"),
                      TimeElapsedColumn(), console=Console(stderr=True), transient=True) as bar:
            task = bar.add_task("match", total=total, score="0 : 0")

            def on_tick(t: float, score: list[int]) -> None:
                if int(t * 100) % 100 == 0:
                    bar.update(task, completed=t, score=f"cyan {score[0]} : {score[1]} magenta")

            summary = run_match(cfg, on_tick)
    except GameControllerUnavailable as exc:
        _fail(f"--gc-host {gc_host}: {exc}")
    except KeyboardInterrupt:
        typer.echo(f"interrupted: events and score so far are in {out_dir}", err=True)
        raise typer.Exit(130)
    if summary.get("interrupted"):
        typer.echo(f"interrupted: {summary['interrupted']}; what was written so far is in {out_dir}", err=True)
    typer.echo(f"{'completed' if summary['completed'] else 'stopped'}: cyan {summary['score'][0]} : "
               f"{summary['score'][1]} magenta after {summary['sim_time_s']} s simulated, rtf {summary['rtf']}; files in {out_dir}")
    if json_out:
        typer.echo(json.dumps(summary))


def register(app: typer.Typer) -> None:
    app.command()(run)
    app.command("eval")(eval_command)
    app.command()(match)
