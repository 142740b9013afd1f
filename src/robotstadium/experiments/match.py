"""A refereed match: two teams of three (goalkeeper + two field players), cyan against magenta.

The match owns the stadium, the referee and the network: GameController packets reach every robot
through `Simulation.deliver`; what a robot sends (return packets, team messages) is routed by the
match's task (match_task.py), which the stadium's loop (stadium_loop.py, the episode's too) runs
after each step. Results are written as they come: events.jsonl (every referee decision),
score.json, video.mp4.
"""

from __future__ import annotations

import json
import math
import os
import time
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Callable


from robotstadium import team_setup
from robotstadium.experiments.match_settings import MATCH_DEFAULTS
from robotstadium.experiments.referee import Referee, RefereeConfig
from robotstadium.field import DEFAULT_FIELD, FieldConfig
from robotstadium.faults import NO_FAULTS, FaultInjector, FaultsConfig
from robotstadium.gamecontroller.sender import MatchSetup
from robotstadium.experiments.brains import BrainPool
from robotstadium.experiments.external_gc import ExternalGameController, ExternalGcConfig
from robotstadium.experiments.match_metrics import GameStateTrace, state_probe
from robotstadium.experiments.match_task import MatchTask, write_score
from robotstadium.experiments.match_watch import MatchWatch, WatchConfig
from robotstadium.experiments.stadium_loop import TickTimes, play
from robotstadium.outputs import partial_name, write_json, write_text
from robotstadium.replay.minds import MindProbe
from robotstadium.stadium.simulation import Placement, Simulation, StadiumConfig
from robotstadium.stadium.world import WorldConfig

@dataclass(frozen=True)
class MatchConfig:
    half_s: float = MATCH_DEFAULTS.half_s
    seed: int = MATCH_DEFAULTS.seed
    video: bool = True
    out_dir: Path | None = None
    camera_fps: float = MATCH_DEFAULTS.camera_fps
    players_per_team: int = MATCH_DEFAULTS.players_per_team
    #: None: the referee's defaults with this match's half length and team size (tests shorten
    #: READY and SET here; half_s and players_per_team above win over the ones in it)
    referee: RefereeConfig | None = None
    #: worker processes that run some of the robots' software (0: all in this one)
    brain_processes: int = 0
    #: each team's player, by registered name or MODULE:FACTORY (player_registry.py): `team` plays
    #: with roles (goalkeeper, striker, supporter), `paper-team` three copies of the paper's player
    teams: tuple[str, str] = (MATCH_DEFAULTS.team_a, MATCH_DEFAULTS.team_b)
    #: every robot's software configuration (None: the defaults)
    player_settings: object | None = None
    #: video size and rate, replay.rrd, live viewer (the video itself is `video` above)
    watch: WatchConfig = WatchConfig()
    #: "builtin": the referee broadcasts the packets itself; "external": a real GameController
    #: does, driven by the referee over its automatic-referee interface
    gamecontroller: str = "builtin"
    external: ExternalGcConfig | None = None  # None: ExternalGcConfig() (its defaults)
    #: what goes wrong between the stadium and the robots (the configuration's faults section)
    faults: FaultsConfig = NO_FAULTS
    #: record every robot's game state as it changes (game_states.jsonl, and its lag in the summary)
    trace_game_states: bool = False


def start_placements(players_per_team: int, field: FieldConfig = DEFAULT_FIELD) -> list[Placement]:
    """Robots begin on the touch lines of their own halves, facing the field (as teams walk in);
    team 0 attacks +x in the first half (SPEC section 1)."""
    spots = team_setup.touch_line_spots(field)
    return [Placement(*team_setup.start_spot(players_per_team, k + 1, attack_positive_x=team == 0, spots=spots))
            for team in (0, 1) for k in range(players_per_team)]


def make_team_player(config) -> "object":
    """A robot's software from its description (module level: worker processes build them too)."""
    from robotstadium.team_player import TeamPlayer

    return TeamPlayer(config)


def _context(cfg: MatchConfig, setup: MatchSetup, placements: list[Placement], r: int, pitch: FieldConfig):
    """What robot r's software knows at set-up: team, number, size, where it is put."""
    from robotstadium.player_interface import PlayerContext

    team, number = divmod(r, cfg.players_per_team)
    keeper = team_setup.goalkeeper_number(cfg.players_per_team)
    extra = {"settings": cfg.player_settings} if cfg.player_settings is not None else {}
    return PlayerContext(robot_index=r, team_index=team, role="goalkeeper" if number + 1 == keeper else "field_player",
                         attack="yellow" if team == 0 else "blue", field=pitch, team_number=setup.team_numbers[team],
                         player_number=number + 1, players_per_team=cfg.players_per_team,
                         start_pose=(placements[r].x_m, placements[r].y_m, placements[r].theta_rad), **extra)


def run_match(cfg: MatchConfig, on_tick: Callable[[float, list[int]], None] | None = None) -> dict:
    from robotstadium.player_registry import build_guarded

    if not (math.isfinite(cfg.half_s) and 1.0 <= cfg.half_s <= 3600):
        raise ValueError(f"--half-s must be in [1, 3600], got {cfg.half_s}")
    if not 1 <= cfg.players_per_team <= team_setup.MAX_PLAYERS_PER_TEAM:
        raise ValueError(f"players per team must be 1..{team_setup.MAX_PLAYERS_PER_TEAM}, got {cfg.players_per_team}")
    if not (math.isfinite(cfg.camera_fps) and 1.0 <= cfg.camera_fps <= 30.0):
        raise ValueError(f"camera rate must be 1..30 frames per second, got {cfg.camera_fps}")
    if cfg.gamecontroller not in ("builtin", "external"):
        raise ValueError(f"--gamecontroller must be builtin or external, got {cfg.gamecontroller!r}")
    gc = None
    team_numbers = MatchSetup().team_numbers
    if cfg.gamecontroller == "external":
        gc = ExternalGameController(cfg.external or ExternalGcConfig())
        team_numbers = gc.start()  # GameControllerUnavailable before anything is built
    wall0, cpu0 = time.perf_counter(), time.process_time()
    n = 2 * cfg.players_per_team
    pitch = (cfg.referee or RefereeConfig()).field  # the match is played on the field its referee judges
    sim = Simulation(StadiumConfig(world=WorldConfig(robot_count=n, field=pitch), camera_fps=cfg.camera_fps))
    placements = start_placements(cfg.players_per_team, pitch)
    faults = FaultInjector(cfg.faults, cfg.seed, n)
    frames = faults.frames(sim.reset(cfg.seed, placements, ball_xy_m=(0.0, 0.0)))
    faults.weaken(sim)
    keeper = team_setup.goalkeeper_number(cfg.players_per_team)
    setup = MatchSetup(team_numbers=team_numbers, players_per_team=cfg.players_per_team, goalkeepers=(keeper, keeper))
    referee_config = replace(cfg.referee or RefereeConfig(), half_s=cfg.half_s, players_per_team=cfg.players_per_team,
                             play_clears_penalties=gc is not None)
    referee = Referee(referee_config, setup)
    referee.broadcast = gc is None
    descriptions = [(cfg.teams[r // cfg.players_per_team], _context(cfg, setup, placements, r, pitch)) for r in range(n)]
    out = Path(cfg.out_dir) if cfg.out_dir else None
    events_file = None
    if out:
        out.mkdir(parents=True, exist_ok=True)
        events_file = open(partial_name(out / "events.jsonl"), "w", buffering=1)
    watch = MatchWatch(out, sim, replace(cfg.watch, video=cfg.video),
                       [f"{('c', 'm')[r // cfg.players_per_team]}{r % cfg.players_per_team + 1}" for r in range(n)])
    brains = BrainPool(build_guarded, descriptions, cfg.brain_processes,
                       probe=state_probe(cfg.trace_game_states, MindProbe() if watch.wants_minds else None))
    states = GameStateTrace(n) if cfg.trace_game_states else None
    task = MatchTask(referee, cfg.players_per_team, brains, watch, gc, events_file, out, states, wall0)
    spent = TickTimes()
    completed = False
    try:
        play(sim, frames, brains, task, faults, (lambda t: on_tick(t, referee.score)) if on_tick else None, spent)
        completed = task.interrupted is None
    except KeyboardInterrupt:  # Ctrl-C or a kill: the summary says so, what was written stays
        task.interrupted = f"interrupted by Ctrl-C or a kill (at {sim.time_s:.1f} s simulated)"
        raise
    finally:
        player_errors = _errors(brains)
        brains.close()
        watch.close()
        if gc is not None:
            gc.close()
        task.flush_events()
        if events_file:
            events_file.close()
            os.replace(events_file.name, out / "events.jsonl")
        interrupted, falls = task.interrupted, task.falls
        summary = _summary(referee, sim, wall0, n, completed, task.counters)
        summary["falls_by_state"] = dict(falls.by_state)
        summary["falls_by_cause"] = dict(falls.by_cause)
        summary["falls"] = falls.falls
        robot_minutes = n * sim.time_s / 60.0
        summary["falls_per_robot_minute"] = round(len(falls.falls) / robot_minutes, 3) if robot_minutes > 0 else None
        summary.update(task.localization.summary())
        summary["collisions"] = referee.pushing.collisions
        summary["pushing_fouls"] = len(referee.pushing.fouls)
        summary["own_goals"] = sum(1 for g in referee.goals if g["own_goal"])
        summary["goals_without_a_touch"] = sum(1 for g in referee.goals if g["touched_last_by_robot"] is None)
        summary["brain_processes"] = brains.worker_processes
        summary["players"] = {"team_a": cfg.teams[0], "team_b": cfg.teams[1]}
        summary["player_errors"] = {str(r): e for r, e in enumerate(player_errors) if e is not None}
        summary["interrupted"] = interrupted
        summary["outcome"] = "completed" if summary["completed"] else "interrupted" if interrupted else "stopped"
        summary["teams"] = list(cfg.teams)
        summary["gamecontroller"] = gc.summary() if gc is not None else {"mode": "builtin"}
        summary["wall_time_by_part_s"] = {k: round(v, 1) for k, v in (
            ("players", spent.players_s), ("stadium", spent.stadium_s), ("referee_and_logs", spent.task_s))}
        if cfg.faults.active:
            summary["faults"] = faults.summary()
        if states is not None:
            summary["game_states"] = states.summary()
            if out:
                write_text(out / "game_states.jsonl", "".join(
                    json.dumps({"t": round(t, 3), "robot": r, "state": s}) + "\n" for t, r, s in states.changes))
        if watch.replay_summary is not None:
            summary["replay"] = watch.replay_summary
        if watch.video_summary is not None:
            summary["video"] = watch.video_summary
        # the machine is shared: CPU time says what the match costs, wall time what it took
        summary["cpu_time_s"] = round(time.process_time() - cpu0, 2)
        summary["rtf_cpu"] = round(sim.time_s / summary["cpu_time_s"], 3) if summary["cpu_time_s"] > 0 else None
        if out:
            write_json(out / "summary.json", summary)
            write_score(out, referee, sim)
    return summary


def _errors(brains: BrainPool) -> list:
    try:
        return brains.errors()
    except (RuntimeError, OSError):  # a worker that died has no errors to tell
        return []


def _summary(referee: Referee, sim, wall0: float, n: int, completed: bool, counters: dict) -> dict:
    wall = time.perf_counter() - wall0
    return {
        "completed": completed and referee.finished,
        "score": list(referee.score),
        "goals": referee.goals,
        "events": len(referee.events),
        "penalties": sum(1 for e in referee.events if e.kind == "penalty"),
        "set_pieces": sum(1 for e in referee.events if e.kind in ("throw_in", "goal_kick", "corner_kick")),
        "sim_time_s": round(sim.time_s, 2),
        "wall_time_s": round(wall, 2),
        "rtf": round(sim.time_s / wall, 3) if wall > 0 else None,
        "robots": n,
        "team_messages": counters["team_messages"],
        "team_message_bitrate_bps": round(8 * counters["team_bytes"] / max(sim.time_s, 1e-9), 1),
        "return_packets": counters["returns"],
        "relayed_gamecontroller_packets": counters["relayed_packets"],
    }
