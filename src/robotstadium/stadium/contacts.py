"""Who touches the ball, and which robots touch each other, from MuJoCo's contact list.

Read after every physics step (2 ms): a kick's contact lasts only a few steps, and the control
tick (10 ms) would miss some. The result is ground truth for the referee (through
`Simulation.truth()`), never for a player. A tick in which no robot geom comes within
`REACH_M` of the ball and no two robots within `REACH_M` of each other cannot bring such a
contact, and its steps' contact lists are not read.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from robotstadium.stadium.tick_kernels import contacts_possible

BALL_GEOM = "orange_ball"
#: relative motion that two bounding spheres may close within one tick (6 physics steps of 2 ms
#: from the positions before the tick's first step) at 20 m/s, far above a kicked ball or a fall
REACH_M = 20.0 * 0.012


@dataclass(frozen=True)
class BallTouch:
    robot: int  # index of the robot whose geom touched the ball
    time_s: float  # the last physics step the contact was there


def robot_of_geom(model: mujoco.MjModel) -> np.ndarray:
    """For every geom the index of the robot it belongs to (names `r<k>_...`), or -1."""
    out = np.full(model.ngeom, -1, dtype=np.int64)
    for g in range(model.ngeom):
        name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, g) or ""
        head = name.split("_", 1)[0]
        if name.startswith("r") and "_" in name and head[1:].isdigit():
            out[g] = int(head[1:])
    return out


class ContactWatch:
    """`begin_tick` before a control tick's steps, then `observe` after each of them (where
    begin_tick says it is needed), `end_tick` after the last."""

    def __init__(self, model: mujoco.MjModel) -> None:
        #: for every geom the robot it belongs to, or -1 (a list: read per contact in Python)
        self._robot_of = robot_of_geom(model)
        self.robot_of: list[int] = self._robot_of.tolist()
        self._robot_count = int(self._robot_of.max()) + 1
        self._rbound = model.geom_rbound.copy()
        self._reach_m = REACH_M + float(model.geom_margin.max(initial=0.0))  # contacts begin at the margin
        self._ball = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, BALL_GEOM)
        if self._ball < 0:
            raise KeyError(BALL_GEOM)
        self.reset()

    def reset(self) -> None:
        self.last_ball_touch: BallTouch | None = None
        #: pairs (i < j) of robots in contact during the last control tick
        self.robot_pairs: frozenset[tuple[int, int]] = frozenset()
        self._pairs: set[tuple[int, int]] = set()
        self._watching = True  # whether this tick's contacts are read

    def begin_tick(self, data: mujoco.MjData) -> bool:
        """Whether this tick's steps need `observe` (False: no contact it watches can happen)."""
        self._pairs = set()
        self._watching = contacts_possible(data.geom_xpos, self._rbound, self._robot_of, self._robot_count,
                                           self._ball, self._reach_m)
        return self._watching

    def end_tick(self) -> None:
        self.robot_pairs = frozenset(self._pairs)

    def observe(self, data: mujoco.MjData, time_s: float) -> None:
        if not self._watching or data.ncon == 0:
            return
        # a handful of contacts per step: plain Python on the geom pairs costs a tenth of NumPy's
        # per-call overhead, and this runs after every 2 ms physics step
        robot_of, ball = self.robot_of, self._ball
        touch = -1
        for g1, g2 in data.contact.geom.tolist():
            r1, r2 = robot_of[g1], robot_of[g2]
            if g1 == ball:
                touch = r2 if r2 >= 0 else touch
            elif g2 == ball:
                touch = r1 if r1 >= 0 else touch
            elif r1 >= 0 and r2 >= 0 and r1 != r2:
                self._pairs.add((min(r1, r2), max(r1, r2)))
        if touch >= 0:
            self.last_ball_touch = BallTouch(touch, time_s)
