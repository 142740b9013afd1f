"""`robotstadium run` (the paper's experiment) and `robotstadium eval` (many episodes)."""

from __future__ import annotations

import json
import math
import os
import time
from pathlib import Path
from typing import Optional

import typer

from robotstadium.config.options import CONFIG_OPTION, SET_OPTION, ConfigFile, Sets, effective, write_config
from robotstadium.experiments.episode_commands import (DISTURB_OPTION, MOVE_BALL_OPTION, PUSH_OPTION, check_viewer,
                                                     floats, video_config_from)
from robotstadium.errors import EXIT_INTERRUPTED, fail as _fail, report_bad_input_in


def check_player_spec(spec: str, option: str, context) -> None:
    """Bad player specs exit 2 before anything starts: the factory is loaded and called once."""
    from robotstadium.perception.colour_table import ColourTableError
    from robotstadium.player_registry import build_player

    try:
        build_player(spec, context, option)
    except ColourTableError as exc:  # perception.table_path names a table that cannot be used
        _fail(f"perception.table_path: {exc}")


def run(
    seed: Optional[int] = typer.Option(None, "--seed", help="draws robot and ball positions when not given "
                                       "(key experiment.seed, default 0)"),
    robot: Optional[str] = typer.Option(None, "--robot", help="X,Y,DEG: robot position (m) and heading (deg)"),
    ball: Optional[str] = typer.Option(None, "--ball", help="X,Y: ball position (m)"),
    start_fallen: Optional[str] = typer.Option(None, "--start-fallen", help="front|back: begin lying down"),
    time_limit: Optional[float] = typer.Option(None, "--time-limit", help="simulated seconds (experiment.time_limit_s, "
                                               "default: the disturbance profile's)"),
    disturb: Optional[str] = DISTURB_OPTION,
    move_ball_every: Optional[float] = MOVE_BALL_OPTION,
    push_every: Optional[float] = PUSH_OPTION,
    attack: Optional[str] = typer.Option(None, "--attack", help="yellow|blue: the goal to score in (default yellow)"),
    player: Optional[str] = typer.Option(None, "--player", help="NAME (registered) or MODULE:FACTORY: the robot's "
                                         "software (experiment.player, default paper)"),
    config_file: ConfigFile = CONFIG_OPTION,
    sets: Sets = SET_OPTION,
    out: Optional[Path] = typer.Option(None, "--out", help="folder for video, trace, plot, summary"),
    no_video: bool = typer.Option(False, "--no-video", help="skip the video"),
    video_size: str = typer.Option("1280x720", "--video-size", help="WIDTHxHEIGHT of the video in pixels"),
    video_fps: float = typer.Option(25.0, "--video-fps", help="frames per second of the video"),
    record: bool = typer.Option(True, "--record/--no-record", help="write replay.rrd (open it with `robotstadium replay`)"),
    viewer: bool = typer.Option(False, "--viewer", help="MuJoCo's interactive viewer beside the simulation (needs a screen)"),
    json_out: bool = typer.Option(False, "--json", help="print the summary as JSON on the last line"),
) -> None:
    """Play the paper's experiment: one robot scores from any start, until a goal or the time limit."""
    from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn

    from robotstadium.config import record as config_record
    from robotstadium.experiments.episode import episode_context, run_episode, validate

    robot_pose = None
    if robot is not None:
        x, y, deg = floats(robot, 3, "--robot")
        robot_pose = (x, y, math.radians(deg))
    ball_xy = floats(ball, 2, "--ball") if ball is not None else None
    out_dir = out or Path("runs") / time.strftime("%Y%m%d-%H%M%S")
    video_config = video_config_from(video_size, video_fps)
    configuration = effective(config_file, sets, {
        "experiment.seed": seed, "experiment.start_fallen": start_fallen, "experiment.time_limit_s": time_limit,
        "experiment.disturb": disturb, "experiment.move_ball_every_s": move_ball_every, "experiment.push_every_s": push_every,
        "experiment.attack": attack, "experiment.player": player})
    cfg = configuration.episode(robot_pose=robot_pose, ball_xy_m=ball_xy, video=not no_video, out_dir=out_dir,
                                configuration=config_record(configuration), video_config=video_config,
                                record=record, viewer=viewer)
    validate(cfg)
    check_viewer(viewer)
    check_player_spec(cfg.player, "--player", episode_context(cfg))
    write_config(out_dir, configuration)
    time_limit = cfg.disturbance().time_limit_s
    try:
        with Progress(TextColumn("[bold]run"), BarColumn(), TextColumn("{task.completed:.0f}/{task.total:.0f} s sim"),
                      TimeElapsedColumn(), transient=True, console=__import__("rich.console").console.Console(stderr=True)) as bar:
            task = bar.add_task("run", total=time_limit)
            summary = run_episode(cfg, on_tick=lambda t: bar.update(task, completed=t) if int(t * 100) % 50 == 0 else None)
    except KeyboardInterrupt:
        typer.echo(f"interrupted: what was written so far is in {out_dir}", err=True)
        raise typer.Exit(EXIT_INTERRUPTED)
    if summary.get("error"):
        typer.echo(f"the player failed: {summary['error']}", err=True)
    typer.echo(f"{summary['outcome']} after {summary['sim_time_s']} s simulated ({summary['wall_time_s']} s wall); "
               f"falls {summary['falls']}, get-ups {summary['get_ups']}, ball moves {summary['ball_moves']}; "
               f"files in {out_dir}")
    if json_out:
        typer.echo(json.dumps(summary))


def eval_command(
    episodes: int = typer.Option(40, "--episodes"),
    jobs: int = typer.Option(2, "--jobs"),
    seed: Optional[int] = typer.Option(None, "--seed", help="experiment.seed, default 0"),
    disturb: Optional[str] = DISTURB_OPTION,
    move_ball_every: Optional[float] = MOVE_BALL_OPTION,
    push_every: Optional[float] = PUSH_OPTION,
    resume: bool = typer.Option(False, "--resume", help="go on from the episodes already stored in --out"),
    out: Path = typer.Option(Path("runs/eval"), "--out"),
    time_limit: Optional[float] = typer.Option(None, "--time-limit", help="simulated seconds per episode "
                                               "(experiment.time_limit_s, default: the disturbance profile's)"),
    player: Optional[str] = typer.Option(None, "--player", help="NAME (registered) or MODULE:FACTORY: the robot's "
                                         "software (experiment.player, default paper)"),
    config_file: ConfigFile = CONFIG_OPTION,
    sets: Sets = SET_OPTION,
    json_out: bool = typer.Option(False, "--json"),
) -> None:
    """Many seeded episodes in parallel: goal rate, time to goal, falls, transition coverage."""
    if not 1 <= episodes <= 100_000:
        _fail(f"--episodes must be 1..100000, got {episodes}")
    if not 1 <= jobs <= 64:
        _fail(f"--jobs must be 1..64, got {jobs}")
    if time_limit is not None and not (math.isfinite(time_limit) and 0 < time_limit <= 3600):
        _fail(f"--time-limit must be in (0, 3600], got {time_limit}")
    from robotstadium.config import config_hash, record

    configuration = effective(config_file, sets, {
        "experiment.seed": seed, "experiment.disturb": disturb, "experiment.time_limit_s": time_limit,
        "experiment.move_ball_every_s": move_ball_every, "experiment.push_every_s": push_every,
        "experiment.player": player})
    experiment = configuration.experiment
    seed, disturb, time_limit, player = experiment.seed, experiment.disturb, experiment.time_limit_s, experiment.player
    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn
    from rich.table import Table

    from robotstadium.experiments.episode import episode_context, validate
    from robotstadium.experiments.evaluation import evaluate, save_plots

    base = configuration.episode(video=False, configuration={"config_hash": config_hash(configuration)})
    validate(base)
    check_player_spec(player, "--player", episode_context(base))
    write_config(out, configuration)
    console = Console(stderr=True)
    collected: dict[int, dict] = {}
    try:
        with Progress(TextColumn("[bold]eval"), BarColumn(), MofNCompleteColumn(), TextColumn("goals {task.fields[goals]}"),
                      TimeElapsedColumn(), console=console) as bar:
            task = bar.add_task("eval", total=episodes, goals=0)

            def on_result(e: int, s: dict) -> None:
                collected[e] = s
                bar.update(task, completed=len(collected), goals=sum(1 for v in collected.values() if v.get("outcome") == "goal"))

            result = evaluate(episodes, jobs, seed, disturb, out, resume, time_limit, on_result, base)
    except KeyboardInterrupt:
        typer.echo(f"interrupted: {len(collected)} finished episodes are stored in {out} (use --resume)", err=True)
        raise typer.Exit(EXIT_INTERRUPTED)
    save_plots(out, list(collected.values()))
    result["player"] = player
    result.update(base.disturbance().summary)
    result.update(record(configuration))
    (out / "summary.json").write_text(json.dumps(result, indent=2) + "\n")
    table = Table(title=f"{result['episodes']} episodes")
    for key in ("goal_rate", "time_to_goal_s_median", "time_to_goal_s_p90", "falls_per_episode", "e6_time_s_median",
                "wall_time_s"):
        table.add_row(key, str(result[key]))
    Console().print(table)
    for e in sorted(collected):
        s = collected[e]
        if s.get("outcome") != "goal":
            typer.echo(f"episode {e} (seed {s.get('seed')}): {s.get('outcome')} {s.get('error', '')}")
    if json_out:
        typer.echo(json.dumps({k: v for k, v in result.items() if k != "config"}))


def match(
    half_s: Optional[float] = typer.Option(None, "--half-s", help="length of each half, simulated seconds "
                                           "(match.half_s, default 600)"),
    seed: Optional[int] = typer.Option(None, "--seed", help="match.seed, default 0"),
    out: Optional[Path] = typer.Option(None, "--out", help="folder for video, events, score"),
    no_video: bool = typer.Option(False, "--no-video"),
    players_per_team: Optional[int] = typer.Option(None, "--players-per-team", help="1..3 (with 2 or 3, player 1 "
                                                   "keeps goal; match.players_per_team, default 3)"),
    camera_fps: Optional[float] = typer.Option(None, "--camera-fps", help="frames per second per robot (1..30; "
                                               "match.camera_fps, default 15)"),
    brain_processes: Optional[int] = typer.Option(
        None, "--brain-processes", help="worker processes for the robots' software (default: one per spare core)"),
    team_a: Optional[str] = typer.Option(None, "--team-a", help="NAME or MODULE:FACTORY: the cyan team's software "
                                         "(match.team_a, default team)"),
    team_b: Optional[str] = typer.Option(None, "--team-b", help="NAME or MODULE:FACTORY: the magenta team's software"),
    config_file: ConfigFile = CONFIG_OPTION,
    sets: Sets = SET_OPTION,
    video_size: str = typer.Option("1280x720", "--video-size", help="WIDTHxHEIGHT of the video in pixels"),
    video_fps: float = typer.Option(25.0, "--video-fps", help="frames per second of the video"),
    record: bool = typer.Option(True, "--record/--no-record", help="write replay.rrd (open it with `robotstadium replay`)"),
    viewer: bool = typer.Option(False, "--viewer", help="MuJoCo's interactive viewer beside the simulation (needs a screen)"),
    gamecontroller: str = typer.Option("builtin", "--gamecontroller",
                                       help="builtin | external: a real GameController broadcasts and is driven over TCP 8750"),
    gc_host: str = typer.Option("127.0.0.1", "--gc-host", help="the external GameController's host"),
    json_out: bool = typer.Option(False, "--json"),
) -> None:
    """Two teams of three (cyan against magenta), refereed by the simulated GameController."""
    if gamecontroller not in ("builtin", "external"):
        _fail(f"--gamecontroller must be builtin or external, got {gamecontroller!r}")
    if half_s is not None and not (math.isfinite(half_s) and 1.0 <= half_s <= 3600):
        _fail(f"--half-s must be in [1, 3600], got {half_s}")
    if players_per_team is not None and not 1 <= players_per_team <= 3:
        _fail(f"--players-per-team must be 1..3, got {players_per_team}")
    if camera_fps is not None and not (math.isfinite(camera_fps) and 1.0 <= camera_fps <= 30.0):
        _fail(f"--camera-fps must be in [1, 30], got {camera_fps}")
    if brain_processes is not None and not 0 <= brain_processes <= 5:
        _fail(f"--brain-processes must be 0..5, got {brain_processes}")
    from rich.console import Console
    from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn

    from robotstadium.config import record as config_record
    from robotstadium.experiments.external_gc import ExternalGcConfig, GameControllerUnavailable
    from robotstadium.experiments.match import MatchConfig, run_match
    from robotstadium.experiments.match_watch import WatchConfig
    from robotstadium.field import DEFAULT_FIELD
    from robotstadium.player_interface import PlayerContext

    configuration = effective(config_file, sets, {
        "match.half_s": half_s, "match.seed": seed, "match.players_per_team": players_per_team,
        "match.camera_fps": camera_fps, "match.brain_processes": brain_processes, "match.team_a": team_a,
        "match.team_b": team_b})
    m = configuration.match
    if configuration.field != DEFAULT_FIELD:
        _fail("field: a match is played on the default field only (its kick-off spots and the stadium "
              "it builds are the default field's); the field section reaches run and eval")
    half_s, players_per_team, brain_processes = m.half_s, m.players_per_team, m.brain_processes
    if brain_processes is None:
        brain_processes = min(2 * players_per_team - 1, max(0, (os.cpu_count() or 1) - 1))
    for option, spec in (("--team-a", m.team_a), ("--team-b", m.team_b)):
        check_player_spec(spec, option, PlayerContext(team_number=1, players_per_team=players_per_team,
                                                      settings=configuration.player_settings))
    video_config = video_config_from(video_size, video_fps)
    check_viewer(viewer)
    out_dir = out or Path("runs") / ("match-" + time.strftime("%Y%m%d-%H%M%S"))
    write_config(out_dir, configuration)
    cfg = MatchConfig(half_s=half_s, seed=m.seed, video=not no_video, out_dir=out_dir,
                      players_per_team=players_per_team, camera_fps=m.camera_fps, brain_processes=brain_processes,
                      teams=(m.team_a, m.team_b), referee=configuration.referee(),
                      player_settings=configuration.player_settings,
                      watch=WatchConfig(video_config=video_config, record=record, viewer=viewer),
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
        raise typer.Exit(EXIT_INTERRUPTED)
    summary.update(config_record(configuration))
    (out_dir / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")
    for robot, failure in summary.get("player_errors", {}).items():
        typer.echo(f"robot {robot}'s player failed at {failure['time_s']} s: {failure['error']}", err=True)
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
    report_bad_input_in(app)
