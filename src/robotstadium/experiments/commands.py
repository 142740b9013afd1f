"""`robotstadium run` (the paper's experiment) and `robotstadium eval` (many episodes)."""

from __future__ import annotations

import json
import math
import os
from pathlib import Path
from typing import Optional

import typer

from robotstadium.config.files import Flag
from robotstadium.config.options import (
    CONFIG_OPTION, OVERWRITE_OPTION, SET_OPTION, ConfigFile, Sets, effective, write_config,
)
from robotstadium.experiments.episode_commands import (DISTURB_OPTION, MOVE_BALL_OPTION, PUSH_OPTION, check_viewer,
                                                     floats, video_config_from)
from robotstadium.errors import EXIT_INTERRUPTED, fail as _fail, report_bad_input_in
from robotstadium.experiments.options import ADDRESS_OPTION, BACKEND_OPTION, episodes_backend
from robotstadium.outputs import check_folder, default_folder, prepare_folder, write_json
from robotstadium.seeds import MAX_EPISODES, check_seed


def check_player_spec(spec: str, option: str, context) -> None:
    """Bad player specs exit 2 before anything starts: the factory is loaded and called once."""
    from robotstadium.perception.colour_table import ColourTableError
    from robotstadium.player_registry import build_player

    try:
        build_player(spec, context, option)
    except ColourTableError as exc:  # perception.table_path names a table that cannot be used
        _fail(f"perception.table_path: {exc}")


GOALS_OPTION = typer.Option(None, "--goals", help="play on until N goals (the ball put on a new random spot after "
                            "each) or the time limit (experiment.goals, default 1)")


def _check_goals(goals: int | None) -> None:
    if goals is not None and goals < 1:
        _fail(f"--goals must be at least 1, got {goals}")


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
    goals: Optional[int] = GOALS_OPTION,
    attack: Optional[str] = typer.Option(None, "--attack", help="yellow|blue: the goal to score in (default yellow)"),
    player: Optional[str] = typer.Option(None, "--player", help="NAME (registered) or MODULE:FACTORY: the robot's "
                                         "software (experiment.player, default paper)"),
    config_file: ConfigFile = CONFIG_OPTION,
    sets: Sets = SET_OPTION,
    out: Optional[Path] = typer.Option(None, "--out", help="folder for video, trace, plot, summary "
                                       "(default runs/run-<time>-<suffix>)"),
    overwrite: bool = OVERWRITE_OPTION,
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

    _check_goals(goals)
    out_dir = check_folder(out or default_folder("run"))
    check_seed(seed)
    robot_pose = None
    if robot is not None:
        x, y, deg = floats(robot, 3, "--robot")
        robot_pose = (x, y, math.radians(deg))
    ball_xy = floats(ball, 2, "--ball") if ball is not None else None
    video_config = video_config_from(video_size, video_fps)
    configuration = effective(config_file, sets, {
        "experiment.seed": Flag("--seed", seed), "experiment.start_fallen": Flag("--start-fallen", start_fallen),
        "experiment.time_limit_s": Flag("--time-limit", time_limit), "experiment.disturb": Flag("--disturb", disturb),
        "experiment.move_ball_every_s": Flag("--move-ball-every", move_ball_every),
        "experiment.push_every_s": Flag("--push-every", push_every), "experiment.attack": Flag("--attack", attack),
        "experiment.player": Flag("--player", player), "experiment.goals": Flag("--goals", goals)})
    cfg = configuration.episode(robot_pose=robot_pose, ball_xy_m=ball_xy, video=not no_video, out_dir=out_dir,
                                configuration=config_record(configuration), video_config=video_config,
                                record=record, viewer=viewer)
    validate(cfg)
    check_viewer(viewer)
    check_player_spec(cfg.player, "--player", episode_context(cfg))
    prepare_folder(out_dir, overwrite=overwrite)
    write_config(out_dir, configuration)
    time_limit = cfg.disturbance().time_limit_s
    try:
        with Progress(TextColumn("[bold]run"), BarColumn(), TextColumn("{task.completed:.0f}/{task.total:.0f} s sim"),
                      TimeElapsedColumn(), transient=True, console=__import__("rich.console").console.Console(stderr=True)) as bar:
            task = bar.add_task("run", total=time_limit)
            summary = run_episode(cfg, on_tick=lambda t: bar.update(task, completed=t) if int(t * 100) % 50 == 0 else None)
    except KeyboardInterrupt:
        typer.echo(f"interrupted: what was written so far is in {out_dir} (summary.json says \"interrupted\")", err=True)
        raise typer.Exit(EXIT_INTERRUPTED)
    if summary.get("error"):
        typer.echo(f"the player failed: {summary['error']}", err=True)
    typer.echo(f"{summary['outcome']} after {summary['sim_time_s']} s simulated ({summary['wall_time_s']} s wall); "
               f"goals {summary['goals']} at {summary['goal_times_s']} s, replans {summary['replans']}; "
               f"falls {summary['falls']}, get-ups {summary['get_ups']}, ball moves {summary['ball_moves']}; "
               f"files in {out_dir}")
    if json_out:
        typer.echo(json.dumps(summary))


def eval_command(
    episodes: int = typer.Option(40, "--episodes", help=f"1..{MAX_EPISODES}"),
    jobs: int = typer.Option(2, "--jobs", help="1..64 processes"),
    seed: Optional[int] = typer.Option(None, "--seed", help="experiment.seed, default 0"),
    disturb: Optional[str] = DISTURB_OPTION,
    move_ball_every: Optional[float] = MOVE_BALL_OPTION,
    push_every: Optional[float] = PUSH_OPTION,
    goals: Optional[int] = GOALS_OPTION,
    resume: bool = typer.Option(False, "--resume", help="go on from the episodes already stored in --out (the same "
                                "seed, episodes, time limit, disturbance, player and configuration)"),
    out: Optional[Path] = typer.Option(None, "--out", help="folder for the SQLite, CSV, plots, summary "
                                       "(default runs/eval-<time>-<suffix>)"),
    overwrite: bool = OVERWRITE_OPTION,
    time_limit: Optional[float] = typer.Option(None, "--time-limit", help="simulated seconds per episode "
                                               "(experiment.time_limit_s, default: the disturbance profile's)"),
    player: Optional[str] = typer.Option(None, "--player", help="NAME (registered) or MODULE:FACTORY: the robot's "
                                         "software (experiment.player, default paper)"),
    config_file: ConfigFile = CONFIG_OPTION,
    sets: Sets = SET_OPTION,
    backend_name: str = BACKEND_OPTION, address: Optional[str] = ADDRESS_OPTION,
    json_out: bool = typer.Option(False, "--json"),
) -> None:
    """Many seeded episodes in parallel: goal rate, time to goal, falls, transition coverage."""
    if resume and out is None:
        _fail("--resume needs --out, the folder of the evaluation to go on with")
    out = check_folder(out or default_folder("eval"))
    check_seed(seed)
    backend = episodes_backend(episodes, jobs, time_limit, backend_name, address)
    _check_goals(goals)
    from robotstadium.config import config_hash, record

    configuration = effective(config_file, sets, {
        "experiment.seed": Flag("--seed", seed), "experiment.disturb": Flag("--disturb", disturb),
        "experiment.time_limit_s": Flag("--time-limit", time_limit),
        "experiment.move_ball_every_s": Flag("--move-ball-every", move_ball_every),
        "experiment.push_every_s": Flag("--push-every", push_every), "experiment.player": Flag("--player", player),
        "experiment.goals": Flag("--goals", goals)})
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
    manifest = {"command": "eval", "seed": seed, "episodes": episodes, "time_limit_s": time_limit, "disturb": disturb,
                "player": player, "config_hash": config_hash(configuration)}
    prepare_folder(out, overwrite=overwrite, resume=resume, manifest=manifest)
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

            result = evaluate(episodes, jobs, seed, disturb, out, resume, time_limit, on_result, base, backend)
    except KeyboardInterrupt:
        typer.echo(f"interrupted: {len(collected)} finished episodes are stored in {out} (use --resume)", err=True)
        raise typer.Exit(EXIT_INTERRUPTED)
    save_plots(out, list(collected.values()))
    result["player"] = player
    result.update(base.disturbance().summary)
    result.update(record(configuration))
    write_json(out / "summary.json", result)
    table = Table(title=f"{result['episodes']} episodes")
    for key in ("goal_rate", "time_to_goal_s_median", "time_to_goal_s_p90", "falls_per_episode", "e6_time_s_median",
                "replans_per_episode", "triangulation_error_m_median", "wall_time_s"):
        table.add_row(key, str(result[key]))
    Console().print(table)
    for e in sorted(collected):
        s = collected[e]
        if s.get("outcome") != "goal":
            typer.echo(f"episode {e} (seed {s.get('seed')}): {s.get('outcome')} {s.get('error', '')}")
    if json_out:
        typer.echo(json.dumps({k: v for k, v in result.items() if k != "config"}))


def register(app: typer.Typer) -> None:
    app.command()(run)
    app.command("eval")(eval_command)
    report_bad_input_in(app)
