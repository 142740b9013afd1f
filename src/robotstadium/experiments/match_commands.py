"""`robotstadium match`: two teams refereed by the simulated (or a real) GameController."""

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
from robotstadium.errors import EXIT_INTERRUPTED, fail as _fail, report_bad_input_in
from robotstadium.experiments.commands import check_player_spec
from robotstadium.experiments.episode_commands import check_viewer, video_config_from
from robotstadium.outputs import check_folder, default_folder, prepare_folder, write_json
from robotstadium.seeds import check_seed


def match(
    half_s: Optional[float] = typer.Option(None, "--half-s", help="length of each half, simulated seconds "
                                           "(match.half_s, default 600)"),
    seed: Optional[int] = typer.Option(None, "--seed", help="match.seed, default 0"),
    out: Optional[Path] = typer.Option(None, "--out", help="folder for video, events, score "
                                       "(default runs/match-<time>-<suffix>)"),
    overwrite: bool = OVERWRITE_OPTION,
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
    out_dir = check_folder(out or default_folder("match"))
    check_seed(seed)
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
    from robotstadium.player_interface import PlayerContext

    configuration = effective(config_file, sets, {
        "match.half_s": Flag("--half-s", half_s), "match.seed": Flag("--seed", seed),
        "match.players_per_team": Flag("--players-per-team", players_per_team),
        "match.camera_fps": Flag("--camera-fps", camera_fps), "match.brain_processes": Flag("--brain-processes", brain_processes),
        "match.team_a": Flag("--team-a", team_a), "match.team_b": Flag("--team-b", team_b)})
    m = configuration.match
    half_s, players_per_team, brain_processes = m.half_s, m.players_per_team, m.brain_processes
    if brain_processes is None:
        brain_processes = min(2 * players_per_team - 1, max(0, (os.cpu_count() or 1) - 1))
    for option, spec in (("--team-a", m.team_a), ("--team-b", m.team_b)):
        check_player_spec(spec, option, PlayerContext(team_number=1, players_per_team=players_per_team,
                                                      field=configuration.field, settings=configuration.player_settings))
    video_config = video_config_from(video_size, video_fps)
    check_viewer(viewer)
    prepare_folder(out_dir, overwrite=overwrite)
    write_config(out_dir, configuration)
    cfg = MatchConfig(half_s=half_s, seed=m.seed, video=not no_video, out_dir=out_dir,
                      players_per_team=players_per_team, camera_fps=m.camera_fps, brain_processes=brain_processes,
                      teams=(m.team_a, m.team_b), referee=configuration.referee(),
                      player_settings=configuration.player_settings,
                      watch=WatchConfig(video_config=video_config, record=record, viewer=viewer),
                      gamecontroller=gamecontroller, external=ExternalGcConfig(host=gc_host),
                      faults=configuration.faults)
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
    write_json(out_dir / "summary.json", summary)
    for robot, failure in summary.get("player_errors", {}).items():
        typer.echo(f"robot {robot}'s player failed at {failure['time_s']} s: {failure['error']}", err=True)
    if summary.get("interrupted"):
        typer.echo(f"interrupted: {summary['interrupted']}; what was written so far is in {out_dir}", err=True)
    typer.echo(f"{'completed' if summary['completed'] else 'stopped'}: cyan {summary['score'][0]} : "
               f"{summary['score'][1]} magenta after {summary['sim_time_s']} s simulated, rtf {summary['rtf']}; files in {out_dir}")
    if json_out:
        typer.echo(json.dumps(summary))


def register(app: typer.Typer) -> None:
    app.command()(match)
    report_bad_input_in(app)
