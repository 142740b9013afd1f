"""The stadium tick's array work on 21 joints a robot, compiled by Numba.

Each control tick checks the commands, ramps the servo set-points over its physics substeps
and checks the physics afterwards. On arrays of 21 values NumPy's per-call overhead is nearly
all the cost (the ramp alone took four ufunc calls a substep, about 6 % of a NaoSoccer-v0
step's CPU). These kernels do the same comparisons and the same floating-point operations in
the same order, so the set-points and every result are bit for bit those of the NumPy code
they replace; `tests/stadium/test_tick_kernels.py` checks that against NumPy.
"""

from __future__ import annotations

import numpy as np
from numba import njit

BAD_TARGET = 1  # a joint target outside [lower, upper] or not a number
BAD_STIFFNESS = 2  # a stiffness outside [0, 1] or not a number
STIFFNESS_CHANGED = 4  # some stiffness differs from the last tick's
STEADY = 8  # every set-point reaches its target within the first substep (and nothing pushes)


@njit(cache=True)
def check_commands(desired, stiffness, last_stiffness, set_points, lower, upper, max_delta, pushing):
    """The tick's flags (the constants above, or-ed) for robots x joints arrays.

    STEADY when, without pushes, |desired - set_point| <= max_delta for every joint."""
    flags = 0
    steady = not pushing
    changed = False
    for r in range(desired.shape[0]):
        for i in range(desired.shape[1]):
            q = desired[r, i]
            if not (q >= lower[i] and q <= upper[i]):  # NaN fails both
                flags |= BAD_TARGET
            s = stiffness[r, i]
            if not (s >= 0.0 and s <= 1.0):
                flags |= BAD_STIFFNESS
            if s != last_stiffness[r, i]:
                changed = True
            if steady and not abs(q - set_points[r, i]) <= max_delta[i]:
                steady = False
    if changed:
        flags |= STIFFNESS_CHANGED
    if steady:
        flags |= STEADY
    return flags


@njit(cache=True)
def ramp_set_points(set_points, desired, max_delta, out):
    """out[k]: the set-points during substep k. Each moves towards its target by at most
    max_delta a substep: set_point += min(max(desired - set_point, -max_delta), max_delta)."""
    for r in range(desired.shape[0]):
        for i in range(desired.shape[1]):
            t = set_points[r, i]
            target = desired[r, i]
            hi = max_delta[i]
            lo = -hi
            for k in range(out.shape[0]):
                move = target - t
                if move < lo:  # np.maximum(move, lo): move unless it is below lo (NaN stays)
                    move = lo
                if move > hi:  # np.minimum(move, hi)
                    move = hi
                t = t + move
                out[k, r, i] = t


@njit(cache=True)
def contacts_possible(xpos, rbound, robot_of, robot_count, ball, reach_m):
    """Whether a robot geom may touch the ball, or two robots each other, within `reach_m` of
    relative motion: some robot geom's bounding sphere within reach of the ball's, or two
    robots' bounding spheres (around the mean of their geoms) within reach of each other."""
    centre = np.zeros((robot_count, 3))
    count = np.zeros(robot_count)
    for g in range(xpos.shape[0]):
        r = robot_of[g]
        if r < 0:
            continue
        gap = ((xpos[g, 0] - xpos[ball, 0]) ** 2 + (xpos[g, 1] - xpos[ball, 1]) ** 2
               + (xpos[g, 2] - xpos[ball, 2]) ** 2) ** 0.5 - rbound[g] - rbound[ball]
        if gap <= reach_m:
            return True
        for a in range(3):
            centre[r, a] += xpos[g, a]
        count[r] += 1.0
    if robot_count < 2:
        return False
    radius = np.zeros(robot_count)
    for r in range(robot_count):
        for a in range(3):
            centre[r, a] /= max(count[r], 1.0)
    for g in range(xpos.shape[0]):
        r = robot_of[g]
        if r >= 0:
            d = ((xpos[g, 0] - centre[r, 0]) ** 2 + (xpos[g, 1] - centre[r, 1]) ** 2
                 + (xpos[g, 2] - centre[r, 2]) ** 2) ** 0.5 + rbound[g]
            radius[r] = max(radius[r], d)
    for a in range(robot_count):
        for b in range(a + 1, robot_count):
            d = ((centre[a, 0] - centre[b, 0]) ** 2 + (centre[a, 1] - centre[b, 1]) ** 2
                 + (centre[a, 2] - centre[b, 2]) ** 2) ** 0.5
            if d - radius[a] - radius[b] <= reach_m:
                return True
    return False


@njit(cache=True)
def all_finite(values):
    for i in range(values.shape[0]):
        v = values[i]
        if not (v - v == 0.0):  # NaN and +-inf
            return False
    return True


__all__ = ["BAD_STIFFNESS", "BAD_TARGET", "STEADY", "STIFFNESS_CHANGED", "all_finite", "check_commands",
           "contacts_possible", "ramp_set_points"]
