"""`robotstadium motion-tune`: a get-up motion tuned under physics, written as a motion file."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import typer

from robotstadium.errors import fail

#: the motions motion-tune knows how to judge (tools.motion_tuning imports the stadium: not here,
#: so that commands which render nothing start no OpenGL probe)
TUNABLE = ("get_up_front", "roll_over_back")


def motion_tune(
    motion: str = typer.Option("get_up_front", "--motion", help="the motion to tune: " + ", ".join(TUNABLE)),
    starts: int = typer.Option(12, "--starts", help="lying starts collected from seeded shoves"),
    iterations: int = typer.Option(25, "--iterations", help="CMA-ES generations"),
    seed: int = typer.Option(9, "--seed", help="the starts' seed (keep it apart from the bench's 0)"),
    out: Path = typer.Option(Path("runs/motion-tune"), "--out", help="folder for the tuned motion file"),
    overwrite: bool = typer.Option(False, "--overwrite", help="OUT/MOTION.json may exist: replace it"),
    as_json: bool = typer.Option(False, "--json", help="print the costs as one JSON object on the last line"),
) -> None:
    """Tune a get-up's keyframes from seeded lying starts; the result goes to OUT/MOTION.json."""
    if motion not in TUNABLE:
        fail(f"--motion must be one of {', '.join(TUNABLE)}, got {motion!r}")
    if not 1 <= starts <= 200:
        fail(f"--starts must be 1..200, got {starts}")
    if not 1 <= iterations <= 1000:
        fail(f"--iterations must be 1..1000, got {iterations}")
    if not 0 <= seed < 2**31:
        fail(f"--seed must be 0..2^31-1, got {seed}")
    from robotstadium.outputs import check_folder, write_text

    check_folder(out)
    if (out / f"{motion}.json").exists() and not overwrite:
        fail(f"--out {out} already holds {motion}.json; give --overwrite to replace it, or another folder")
    from robotstadium.motion.keyframes import MOTIONS_DIR, load_motion
    from robotstadium.stadium.simulation import Simulation, StadiumConfig
    from robotstadium.tools.motion_tuning import collect_starts, motion_to_dict, tune

    def log(message: str) -> None:
        print(message, file=sys.stderr if as_json else sys.stdout, flush=True)

    sim = Simulation(StadiumConfig())
    lying = collect_starts(sim, motion, starts, seed)
    if not lying:
        fail(f"no shove of seed {seed} led to {motion}: try another --seed")
    raw = json.loads((MOTIONS_DIR / f"{motion}.json").read_text())
    try:
        best, cost, base_cost = tune(load_motion(motion), raw["keyframes"], lying, iterations, seed, log=log, sim=sim)
    except RuntimeError as error:
        fail(str(error))
    out.mkdir(parents=True, exist_ok=True)
    path = out / f"{motion}.json"
    write_text(path, json.dumps(motion_to_dict(best, raw.get("description", "")), indent=1) + "\n")
    result = {"motion": motion, "starts": len(lying), "iterations": iterations, "seed": seed,
              "cost_s_before": round(base_cost, 3), "cost_s_after": round(cost, 3),
              "duration_s_before": round(load_motion(motion).duration_s, 3), "duration_s_after": round(best.duration_s, 3),
              "file": str(path)}
    print(json.dumps(result) if as_json else "\n".join(f"{k}: {v}" for k, v in result.items()))


def register(app: typer.Typer) -> None:
    app.command("motion-tune")(motion_tune)
