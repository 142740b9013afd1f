"""The player sees only what a robot sees: the behavior never reaches into the simulator."""

from __future__ import annotations

import json
import math
from pathlib import Path

import robotstadium.behavior as behavior_package
from robotstadium.behavior.field_player import FieldPlayerBehavior
from robotstadium.representations import RobotPose

from .toy_world import ToyWorld, run

BEHAVIOR_DIR = Path(behavior_package.__file__).parent


def test_no_behavior_module_imports_the_stadium_or_the_experiments(module_imports):
    files = sorted(BEHAVIOR_DIR.glob("*.py"))
    assert len(files) >= 10
    for path in files:
        for name in module_imports(path):
            assert not name.startswith(("robotstadium.stadium", "robotstadium.experiments", "robotstadium.tools",
                                        "mujoco")), f"{path.name} imports {name}"


def test_every_logged_cause_is_plain_json():
    world = ToyWorld(RobotPose(1.5, 1.0, math.pi), (0.0, -1.0))
    behavior = FieldPlayerBehavior()
    run(world, behavior, lambda w, b: w.goal is not None, max_time_s=90.0)
    lines = [json.dumps(record.to_json()) for record in behavior.log]
    assert len(lines) == len(behavior.log) >= 8
    decoded = [json.loads(line) for line in lines]
    assert all(set(d) == {"time_s", "from", "event", "to", "cause"} for d in decoded)
    assert [d["time_s"] for d in decoded] == sorted(d["time_s"] for d in decoded)
