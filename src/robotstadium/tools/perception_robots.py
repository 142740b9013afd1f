"""perception-bench's robot section: other robots found in the top camera's image, scored on truth.

Six robots (three cyan, three magenta) stand where a seeded draw puts them, several in front of the
camera robot; one frame of its top camera goes through the player's perception. A robot counts as
in view when it stands within 3 m and the centre of its team band projects into the image onto
band-coloured pixels of the simulator's segmentation (so a robot hidden behind another is not
held against the detector). A detection is correct when a robot of its colour stands within
0.1 m + 30 % of the distance of where it was put.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from robotstadium.field import DEFAULT_FIELD
from robotstadium.motion.poses import STAND_POSE_RAD
from robotstadium.nao import JOINT_INDEX
from robotstadium.perception import colour_table as ct
from robotstadium.perception.camera_model import camera_view
from robotstadium.perception.perceptor import perceive_image
from robotstadium.representations import ActuatorCommand

ROBOT_RANGE_M = 3.0
BAND_BELOW_TORSO_M = 0.03  # the band's centre under the torso origin (robot_model)
ROBOT_COUNT = 6
COLOURS = ("cyan",) * 3 + ("magenta",) * 3  # the stadium's default team colours by robot index


@dataclass(frozen=True)
class RobotBenchConfig:
    samples: int = 60
    seed: int = 0
    settle_ticks: int = 10
    in_front: tuple[int, int] = (1, 4)  # how many of the others stand in front of the camera
    range_m: tuple[float, float] = (0.4, 3.5)


def _scene(rng: np.random.Generator, cfg: RobotBenchConfig):
    from robotstadium.stadium.simulation import Placement

    f = DEFAULT_FIELD
    x, y = rng.uniform(-f.half_length_m + 0.3, f.half_length_m - 0.3), rng.uniform(-f.half_width_m + 0.3, f.half_width_m - 0.3)
    theta = rng.uniform(-math.pi, math.pi)
    yaw, pitch = rng.uniform(-0.6, 0.6), rng.uniform(-0.1, 0.4)
    places = [Placement(x, y, theta)]
    front = int(rng.integers(cfg.in_front[0], cfg.in_front[1] + 1))
    for j in range(1, ROBOT_COUNT):
        for _ in range(200):
            if j <= front:
                d, a = rng.uniform(*cfg.range_m), theta + yaw + rng.uniform(-0.5, 0.5)
                ox, oy = x + d * math.cos(a), y + d * math.sin(a)
            else:
                ox, oy = rng.uniform(-3.3, 3.3), rng.uniform(-2.3, 2.3)
            clear = all(math.hypot(ox - p.x_m, oy - p.y_m) > 0.35 for p in places)
            if clear and abs(ox) < 3.5 and abs(oy) < 2.5:
                break
        else:  # a crowded draw: anywhere on the carpet
            ox, oy = rng.uniform(-3.3, 3.3), rng.uniform(-2.3, 2.3)
        places.append(Placement(float(ox), float(oy), float(rng.uniform(-math.pi, math.pi))))
    return places, float(yaw), float(pitch)


def score_robots(percepts, view, seg: np.ndarray, truth) -> dict:
    me = truth.robots[0]
    c, s = math.cos(me.theta_rad), math.sin(me.theta_rad)
    h, w = seg.shape
    others = []
    for j, robot in enumerate(truth.robots[1:], start=1):
        dx, dy = robot.x_m - me.x_m, robot.y_m - me.y_m
        rx, ry = c * dx + s * dy, -s * dx + c * dy
        label = ct.CYAN if COLOURS[j] == "cyan" else ct.MAGENTA
        uv = view.project((rx, ry, robot.torso_height_m - BAND_BELOW_TORSO_M))
        seen = False
        if uv is not None and 0 <= uv[0] < w and 0 <= uv[1] < h:
            iu, iv = int(round(uv[0])), int(round(uv[1]))
            seen = bool((seg[max(0, iv - 1): iv + 2, max(0, iu - 1): iu + 2] == label).any())
        others.append({"robot": j, "xy": (rx, ry), "colour": COLOURS[j], "distance_m": math.hypot(rx, ry),
                       "in_view": seen and math.hypot(rx, ry) <= ROBOT_RANGE_M})

    def match(p):
        best = None
        for o in others:
            err = math.dist((p.x_m, p.y_m), o["xy"])
            if o["colour"] == p.team_colour and err <= 0.1 + 0.3 * o["distance_m"] and (best is None or err < best[0]):
                best = (err, o)
        return best

    detections = []
    for p in percepts.robots:
        m = match(p)
        detections.append({"colour": p.team_colour, "distance_m": math.hypot(p.x_m, p.y_m), "by": p.located_by,
                           "robot": None if m is None else m[1]["robot"],
                           "error_rel": None if m is None else abs(math.hypot(p.x_m, p.y_m) - m[1]["distance_m"]) / m[1]["distance_m"]})
    found = {d["robot"] for d in detections if d["robot"] is not None}
    in_view = [o for o in others if o["in_view"]]
    return {"in_view": len(in_view), "found": sum(o["robot"] in found for o in in_view),
            "detections": [d for d in detections if d["distance_m"] <= ROBOT_RANGE_M],
            "error_rel": [d["error_rel"] for d in detections if d["robot"] in {o["robot"] for o in in_view}]}


def run_robot_samples(cfg: RobotBenchConfig, table: ct.ColourTable, out: Path) -> dict:
    from robotstadium.stadium.simulation import Simulation, StadiumConfig

    sim = Simulation(StadiumConfig.for_robots(ROBOT_COUNT))
    rng = np.random.default_rng([cfg.seed, 23])
    idle = ActuatorCommand(STAND_POSE_RAD, np.ones(len(STAND_POSE_RAD)), cameras=())
    rows = []
    with open(out / "robot_samples.jsonl", "w") as log:
        for k in range(cfg.samples):
            places, yaw, pitch = _scene(rng, cfg)
            q = STAND_POSE_RAD.copy()
            q[JOINT_INDEX["HeadYaw"]], q[JOINT_INDEX["HeadPitch"]] = yaw, pitch
            sim.reset(seed=cfg.seed * 1000 + k, placements=places, ball_xy_m=(0.0, 2.6), joint_angles_rad=q)
            hold = ActuatorCommand(q, np.ones(len(q)), cameras=())
            for _ in range(cfg.settle_ticks - 1):
                sim.step([hold] + [idle] * (ROBOT_COUNT - 1))
            frame = sim.step([ActuatorCommand(q, np.ones(len(q)), cameras=("CameraTop",))] + [idle] * (ROBOT_COUNT - 1))[0]
            image = frame.images["CameraTop"]
            view = camera_view(image, frame.inertial_roll_rad, frame.inertial_pitch_rad)
            result = perceive_image(image, frame, table, view=view)
            row = {"sample": k, **score_robots(result.percepts, result.view, sim.render_camera(0, "CameraTop", segmentation=True), sim.truth())}
            rows.append(row)
            log.write(json.dumps(row) + "\n")
    in_view = sum(r["in_view"] for r in rows)
    dets = [d for r in rows for d in r["detections"]]
    errors = [e for r in rows for e in r["error_rel"] if e is not None]
    return {
        "robot_samples": len(rows),
        "robots_in_view": in_view,
        "robot_recall": round(sum(r["found"] for r in rows) / in_view, 3) if in_view else None,
        "robot_precision": round(sum(d["robot"] is not None for d in dets) / len(dets), 3) if dets else None,
        "robot_distance_error_rel_median": round(float(np.median(errors)), 3) if errors else None,
        "robot_located_by_feet_share": round(sum(d["by"] == "feet" for d in dets) / len(dets), 3) if dets else None,
        "robot_note": f"within {ROBOT_RANGE_M:g} m; 6 robots, 1-4 in front of the camera",
    }
