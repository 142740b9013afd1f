"""faults-bench: the paper's experiment and a short match under each fault, against no fault.

For each fault, seeded episodes (the same seeds as the fault-free run, undisturbed) give its goal
rate and the ratio to the fault-free rate; a short match (every robot's game state traced) gives
how late the slowest robot followed a GameController state change, how many it missed, and how
often a team's field players agreed on one striker (what lost team messages break; the episode
has no teammates, so a packet-only fault has no episode goal rate: the match's figures stand for it).
"""

from __future__ import annotations

from concurrent.futures import FIRST_COMPLETED, wait

from robotstadium.pools import process_pool
from dataclasses import dataclass, replace
from typing import Callable

from robotstadium.faults.config import NO_FAULTS, FaultsConfig

#: the faults the bench measures, by the name its keys start with
BENCH_FAULTS: dict[str, FaultsConfig] = {
    "camera_blackout_2s": FaultsConfig(camera_blackout_s=2.0, camera_blackout_every_s=30.0),
    "image_noise_20": FaultsConfig(image_noise_std_levels=20.0),
    "gc_loss_50pct": FaultsConfig(gc_loss_fraction=0.5),
    "gc_loss_50pct_burst4": FaultsConfig(gc_loss_fraction=0.5, gc_loss_burst_packets=4.0),
    "team_loss_50pct": FaultsConfig(team_loss_fraction=0.5),
    "encoder_noise_1deg": FaultsConfig(encoder_noise_std_rad=0.0175),
    "weak_left_knee_70pct": FaultsConfig(weak_joint="LKneePitch", weak_joint_torque_ratio=0.7),
}
BASELINE = "no_fault"


@dataclass(frozen=True)
class FaultsBenchConfig:
    episodes: int = 10
    jobs: int = 2
    seed: int = 0
    time_limit_s: float = 120.0
    match_half_s: float = 20.0
    faults: tuple[str, ...] = tuple(BENCH_FAULTS)
    matches: bool = True


def touches_packets_only(faults: FaultsConfig) -> bool:
    return faults.active and replace(faults, gc_loss_fraction=0.0, gc_loss_burst_packets=0.0, team_loss_fraction=0.0,
                                     team_loss_burst_packets=0.0) == NO_FAULTS


def _episode(args: tuple[str, int, object]) -> tuple[str, int, dict]:
    from robotstadium.experiments.episode import run_episode

    name, e, cfg = args
    try:
        return name, e, run_episode(cfg)
    except Exception as exc:  # a crashed episode is a result: it scored no goal
        return name, e, {"outcome": "error", "error": f"{type(exc).__name__}: {exc}"}


def _match(args: tuple[str, FaultsConfig, int, float]) -> tuple[str, dict]:
    from robotstadium.experiments.match import MatchConfig, run_match

    name, faults, seed, half_s = args
    summary = run_match(MatchConfig(half_s=half_s, seed=seed, video=False, faults=faults, trace_game_states=True,
                                    brain_processes=0))
    return name, {**summary["game_states"], "score": summary["score"], "completed": summary["completed"]}


def run_faults_bench(cfg: FaultsBenchConfig, progress: Callable[[str], None] | None = None) -> dict:
    from robotstadium.experiments.episode_config import EpisodeConfig
    from robotstadium.seeds import EPISODE_SEED_STRIDE

    names = (BASELINE, *cfg.faults)
    faults = {BASELINE: NO_FAULTS, **{n: BENCH_FAULTS[n] for n in cfg.faults}}
    base = EpisodeConfig(time_limit_s=cfg.time_limit_s, video=False)
    # the episode has no GameController and no teammates: packet faults are measured in the match only
    episodes = [(n, e, replace(base, seed=cfg.seed * EPISODE_SEED_STRIDE + e, faults=faults[n]))
                for n in names if not touches_packets_only(faults[n]) for e in range(cfg.episodes)]
    matches = [(n, faults[n], cfg.seed, cfg.match_half_s) for n in names] if cfg.matches else []
    outcomes: dict[str, list[dict]] = {n: [] for n in names}
    match_results: dict[str, dict] = {}
    with process_pool(cfg.jobs) as pool:
        pending = {pool.submit(_match, m) for m in matches} | {pool.submit(_episode, e) for e in episodes}
        while pending:
            done, pending = wait(pending, return_when=FIRST_COMPLETED)
            for future in done:
                result = future.result()
                if len(result) == 3:
                    outcomes[result[0]].append(result[2])
                    what = f"{result[0]} episode {result[1]}: {result[2].get('outcome')}"
                else:
                    match_results[result[0]] = result[1]
                    what = f"{result[0]} match: lag max {result[1].get('state_lag_s_max')} s"
                if progress is not None:
                    progress(what)
    return figures(names, outcomes, match_results, cfg)


def figures(names, outcomes: dict[str, list[dict]], matches: dict[str, dict], cfg: FaultsBenchConfig) -> dict:
    def rate(n: str) -> float | None:
        runs = outcomes[n]
        return round(sum(1 for s in runs if s.get("outcome") == "goal") / len(runs), 3) if runs else None

    out: dict = {"episodes_per_fault": cfg.episodes, "seed": cfg.seed, "time_limit_s": cfg.time_limit_s,
                 "match_half_s": cfg.match_half_s if cfg.matches else None}
    baseline = rate(BASELINE)
    for n in names:
        if outcomes[n]:
            out[f"{n}_goal_rate"] = rate(n)
            if n != BASELINE:
                out[f"{n}_goal_rate_ratio"] = round(rate(n) / baseline, 3) if baseline else None
            out[f"{n}_errors"] = sum(1 for s in outcomes[n] if s.get("outcome") == "error")
        if n in matches:
            m = matches[n]
            out[f"{n}_state_lag_s_max"] = m["state_lag_s_max"]
            out[f"{n}_state_lag_s_median"] = m["state_lag_s_median"]
            out[f"{n}_state_changes_missed"] = m["state_changes_missed"]
            out[f"{n}_state_changes_followed"] = m["state_changes_followed"]
            out[f"{n}_match_goals"] = sum(m["score"])
            out[f"{n}_striker_agreement_share"] = m.get("striker_agreement_share")
            base = matches.get(BASELINE, {}).get("striker_agreement_share")
            if n != BASELINE and base and m.get("striker_agreement_share") is not None:
                out[f"{n}_striker_agreement_ratio"] = round(m["striker_agreement_share"] / base, 3)
    return out


__all__ = ["BENCH_FAULTS", "FaultsBenchConfig", "run_faults_bench", "figures"]
