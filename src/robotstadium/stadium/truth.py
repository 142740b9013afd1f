"""Ground truth of the stadium: for the referee, the evaluation and the tests, never for a player."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import robotstadium.stadium.mujoco_gl  # noqa: F401  (the OpenGL backend, before mujoco)
import mujoco
import numpy as np

from robotstadium.stadium.contacts import BallTouch

if TYPE_CHECKING:
    from robotstadium.stadium.simulation import Simulation


def quat_to_rpy(q) -> tuple[float, float, float]:
    """Roll, pitch, yaw (rad, ZYX convention) of a unit quaternion (w, x, y, z)."""
    w, x, y, z = q.tolist() if isinstance(q, np.ndarray) else q
    roll = math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
    pitch = math.asin(max(-1.0, min(1.0, 2 * (w * y - z * x))))
    yaw = math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
    return roll, pitch, yaw


_UPRIGHT_COS = math.cos(math.radians(45))  # torso within 45 deg of vertical


@dataclass(frozen=True)
class RobotTruth:
    x_m: float
    y_m: float
    theta_rad: float  # heading of the torso's x axis projected on the ground
    torso_height_m: float
    roll_rad: float
    pitch_rad: float
    upright: bool  # torso within 45 deg of vertical
    body_on_ground: bool  # some part other than the soles touches the carpet
    vx_mps: float = 0.0  # the torso's velocity over the ground, field frame
    vy_mps: float = 0.0


@dataclass(frozen=True)
class BallTruth:
    x_m: float
    y_m: float
    z_m: float
    vx_mps: float
    vy_mps: float
    vz_mps: float

    @property
    def speed_mps(self) -> float:
        return math.sqrt(self.vx_mps**2 + self.vy_mps**2 + self.vz_mps**2)


@dataclass(frozen=True)
class WorldTruth:
    time_s: float
    robots: tuple[RobotTruth, ...]
    ball: BallTruth
    #: the last robot whose geom touched the ball, from the physics contacts (None: none yet)
    ball_last_touch: BallTouch | None = None
    #: robots in contact with each other during the last control tick, as pairs (i < j)
    robot_contacts: frozenset[tuple[int, int]] = frozenset()


def read_truth(sim: "Simulation") -> WorldTruth:
    d = sim.data
    qpos, qvel = d.qpos, d.qvel
    robots = []
    on_ground = _bodies_on_ground(sim)
    rot = np.empty(9)
    for r in range(sim.robot_count):
        a, v = sim._root_q[r], sim._root_v[r]
        mujoco.mju_quat2Mat(rot, qpos[a + 3: a + 7])
        m = rot.tolist()  # row-major 3 x 3
        x, y, z, *quat = qpos[a: a + 7].tolist()
        roll, pitch, _ = quat_to_rpy(quat)
        vx, vy = qvel[v: v + 2].tolist()  # a free joint's linear velocity: world frame
        robots.append(RobotTruth(x, y, math.atan2(m[3], m[0]), z, roll, pitch, m[8] > _UPRIGHT_COS, r in on_ground,
                                 vx, vy))
    b = qpos[sim._ball_q: sim._ball_q + 3].tolist()
    bv = qvel[sim._ball_v: sim._ball_v + 3].tolist()
    return WorldTruth(float(sim.time_s), tuple(robots), BallTruth(*b, *bv),
                      sim.contacts.last_ball_touch, sim.contacts.robot_pairs)


def _bodies_on_ground(sim: "Simulation") -> set[int]:
    """Robots with a non-sole geom in contact with the carpet (the referee reads this every tick:
    the geom pairs as one list, the robots of the geoms from the contact watch's table)."""
    if sim.data.ncon == 0:
        return set()
    carpet, soles = sim._carpet_geom, sim._sole_geoms
    robot_of = sim.contacts.robot_of
    out = set()
    for g1, g2 in sim.data.contact.geom.tolist():
        g = g2 if g1 == carpet else g1 if g2 == carpet else -1
        if g >= 0 and g not in soles and robot_of[g] >= 0:
            out.add(robot_of[g])
    return out
