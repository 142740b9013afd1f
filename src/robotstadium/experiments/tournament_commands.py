"""`robotstadium tournament`: seeded matches between two teams, results in SQLite, the table."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Optional

import typer

from robotstadium.config.options import OVERWRITE_OPTION
from robotstadium.outputs import check_folder, default_folder, prepare_folder
from robotstadium.seeds import check_seed

from robotstadium.errors import fail as _fail
from robotstadium.errors import report_bad_input_in


def tournament(
    matches: int = typer.Option(10, "--matches", help="how many matches (sides swap every other one)"),
    team_a: str = typer.Option("team", "--team-a", help="NAME or MODULE:FACTORY: team = roles (goalkeeper, "
                               "striker, supporter)"),
    team_b: str = typer.Option("paper-team", "--team-b", help="NAME or MODULE:FACTORY: paper-team = three copies "
                               "of the paper's field player under the game-state layer"),
    half_s: float = typer.Option(120.0, "--half-s", help="length of each half (simulated seconds)"),
    jobs: int = typer.Option(1, "--jobs", help="matches played at once, one process each"),
    seed: int = typer.Option(0, "--seed", help="match k plays seed + k"),
    out: Optional[Path] = typer.Option(None, "--out", help="folder for the SQLite results and each match "
                                       "(default runs/tournament-<time>-<suffix>)"),
    resume: bool = typer.Option(False, "--resume", help="play only the matches not yet stored in --out (the same "
                                "teams, seed, half length and number of matches)"),
    overwrite: bool = OVERWRITE_OPTION,
    json_out: bool = typer.Option(False, "--json"),
) -> None:
    """Seeded matches between two teams: wins, draws, goals, a 95 % interval of the goal difference."""
    from robotstadium.experiments.commands import check_player_spec
    from robotstadium.player_interface import PlayerContext

    if resume and out is None:
        _fail("--resume needs --out, the folder of the tournament to go on with")
    out = check_folder(out or default_folder("tournament"))
    check_seed(seed)
    if not 1 <= matches <= 1000:
        _fail(f"--matches must be 1..1000, got {matches}")
    for option, name in (("--team-a", team_a), ("--team-b", team_b)):
        check_player_spec(name, option, PlayerContext(team_number=1, players_per_team=3))
    if not (math.isfinite(half_s) and 1.0 <= half_s <= 3600):
        _fail(f"--half-s must be in [1, 3600], got {half_s}")
    if not 1 <= jobs <= 16:
        _fail(f"--jobs must be 1..16, got {jobs}")
    prepare_folder(out, overwrite=overwrite, resume=resume, manifest={
        "command": "tournament", "matches": matches, "team_a": team_a, "team_b": team_b, "half_s": half_s, "seed": seed})
    from robotstadium.experiments.tournament import TournamentConfig, pairing, run_tournament

    cfg = TournamentConfig(matches=matches, team_a=team_a, team_b=team_b, half_s=half_s, jobs=jobs, seed=seed, out_dir=out)

    def on_result(k: int, summary: dict) -> None:
        cyan, magenta = pairing(cfg, k)
        typer.echo(f"match {k} (seed {seed + k}): {cyan} {summary['score'][0]} : {summary['score'][1]} {magenta}", err=True)

    try:
        result = run_tournament(cfg, on_result, resume=resume)
    except KeyboardInterrupt:
        typer.echo(f"interrupted: the finished matches are stored in {out} (use --resume)", err=True)
        raise typer.Exit(130)
    for side in ("a", "b"):
        r = result["table"][side]
        typer.echo(f"{side.upper()} {r['team']:6s} played {r['played']}  won {r['wins']}  drawn {r['draws']}  "
                   f"lost {r['losses']}  goals {r['goals_for']}:{r['goals_against']}")
    typer.echo(f"goal difference A - B per match: {result['goal_difference_a_minus_b_mean']} "
               f"(95 % interval {result['goal_difference_a_minus_b_ci95']}); results in {out}")
    if json_out:
        typer.echo(json.dumps(result))


def register(app: typer.Typer) -> None:
    app.command()(tournament)
    report_bad_input_in(app)
