"""The legs' kinematics kernels, compiled by Numba for the 100 Hz loop.

The walk solves both legs' inverse kinematics and the whole-body centre of mass twice a tick,
and odometry runs the forward kinematics once more. Written with NumPy on 3x3 matrices that cost
about 0.8 ms a tick, nearly all of it NumPy's per-call overhead; six robots in a match need that
six times over. These kernels are the same arithmetic on scalars and small arrays, compiled
(`cache=True` keeps the machine code next to this file, so only the first run compiles).

`leg_fk.py` and `leg_ik.py` keep the meaning (docstrings, frames, the coupled HipYawPitch) and
call these; `tests/motion/test_ik.py` and `test_leg_fk.py` check them against the general
`kinematics` module.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit


@njit(cache=True)
def _mm(a, b):
    """3x3 @ 3x3 by hand: Numba's @ goes through BLAS, whose call costs more than the sum."""
    out = np.empty((3, 3))
    for r in range(3):
        for c in range(3):
            out[r, c] = a[r, 0] * b[0, c] + a[r, 1] * b[1, c] + a[r, 2] * b[2, c]
    return out


@njit(cache=True)
def _mv(a, v):
    return np.array([a[0, 0] * v[0] + a[0, 1] * v[1] + a[0, 2] * v[2],
                     a[1, 0] * v[0] + a[1, 1] * v[1] + a[1, 2] * v[2],
                     a[2, 0] * v[0] + a[2, 1] * v[1] + a[2, 2] * v[2]])


@njit(cache=True)
def leg_chain(a, k, k2, offset, mass, com, foot_height_m):
    """One leg's sole transform (4x4) and mass moment sum(m * c), both in the torso frame.

    a: the six joint angles; k, k2: each joint axis' skew matrix and its square (Rodrigues);
    offset: each joint's position in its parent; mass, com: each link's mass and CoM."""
    rot = np.eye(3)
    pos = np.zeros(3)
    moment = np.zeros(3)
    local = np.empty((3, 3))
    for i in range(6):
        s, c1 = math.sin(a[i]), 1.0 - math.cos(a[i])
        for r in range(3):
            for col in range(3):
                local[r, col] = (1.0 if r == col else 0.0) + s * k[i, r, col] + c1 * k2[i, r, col]
        pos = pos + _mv(rot, offset[i])
        rot = _mm(rot, local)
        moment += mass[i] * (pos + _mv(rot, com[i]))
    sole = np.eye(4)
    sole[:3, :3] = rot
    for r in range(3):
        sole[r, 3] = pos[r] - rot[r, 2] * foot_height_m
    return sole, moment


@njit(cache=True)
def _cross(u, v):
    return np.array([u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]])


@njit(cache=True)
def _ankle_target(sole, foot_height_m):
    rot = sole[:3, :3].copy()
    pos = sole[:3, 3] + rot[:, 2] * foot_height_m
    return pos, rot


@njit(cache=True)
def exact_hip_yaw_pitch(hip_m, hyp_axis, sole, foot_height_m):
    """The HipYawPitch angle that lets this leg reach its sole pose exactly (see leg_ik)."""
    pos, rot = _ankle_target(sole, foot_height_m)
    w = _cross(pos - hip_m, rot[:, 0].copy())
    a = w[0]
    kx = _cross(hyp_axis, np.array([1.0, 0.0, 0.0]))
    b = kx[0] * w[0] + kx[1] * w[1] + kx[2] * w[2]
    if abs(a) < 1e-12:
        return 0.0
    h = math.atan2(-a, b)
    if h > math.pi / 2:
        h -= math.pi
    elif h < -math.pi / 2:
        h += math.pi
    return h


@njit(cache=True)
def solve_leg(hip_m, hyp_axis, sole, h, thigh_m, tibia_m, foot_height_m):
    """(hip_yaw_pitch, hip_roll, hip_pitch, knee, ankle_pitch, ankle_roll, yaw_error, reach_error)
    of one leg for a given HipYawPitch angle h; the derivation is in leg_ik's docstrings."""
    pos, rot = _ankle_target(sole, foot_height_m)
    ax = hyp_axis
    k = np.array([[0.0, -ax[2], ax[1]], [ax[2], 0.0, -ax[0]], [-ax[1], ax[0], 0.0]])
    r_pelvis = np.eye(3) + math.sin(h) * k + (1.0 - math.cos(h)) * _mm(k, k)
    r_t = r_pelvis.T.copy()
    q = _mv(r_t, pos - hip_m)
    r_des = _mm(r_t, rot)
    roll = math.atan2(q[1], -q[2])
    c, s = math.cos(roll), math.sin(roll)
    rx_t = np.array([[1.0, 0.0, 0.0], [0.0, c, s], [0.0, -s, c]])
    v = _mv(rx_t, q)
    d = math.hypot(v[0], v[2])
    d_max = thigh_m + tibia_m
    reach_error = max(0.0, d - d_max)
    d = min(d, d_max - 1e-9)
    cos_knee = (d * d - thigh_m**2 - tibia_m**2) / (2 * thigh_m * tibia_m)
    knee = math.acos(max(-1.0, min(1.0, cos_knee)))
    beta = math.atan2(-v[0], -v[2])
    cos_alpha = (thigh_m**2 + d * d - tibia_m**2) / (2 * thigh_m * d)
    alpha = math.acos(max(-1.0, min(1.0, cos_alpha)))
    pitch = beta - alpha
    m = _mm(rx_t, r_des)
    nz0, nz1, nz2 = m[0, 2], m[1, 2], m[2, 2]
    ankle_roll = math.atan2(-nz1, math.hypot(nz0, nz2))
    phi = math.atan2(nz0, nz2)
    ankle_pitch = phi - pitch - knee
    cr, sr = math.cos(ankle_roll), math.sin(ankle_roll)
    cp, sp = math.cos(phi), math.sin(phi)
    reached = np.array([[cp, sp * sr, sp * cr], [0.0, cr, -sr], [-sp, cp * sr, cp * cr]])
    delta = _mm(reached.T.copy(), m)
    yaw_error = math.atan2(delta[1, 0], delta[0, 0])
    return h, roll, pitch, knee, ankle_pitch, ankle_roll, yaw_error, reach_error


@njit(cache=True)
def legs_chain(q, idx, k, k2, offset, mass, com, foot_height_m):
    """Both legs' `leg_chain` from the whole joint array q: (soles (2, 4, 4), mass moments (2, 3));
    idx (2, 6) are each leg's indices into q, the rest leg_chain's constants stacked per leg."""
    soles = np.empty((2, 4, 4))
    moments = np.empty((2, 3))
    a = np.empty(6)
    for leg in range(2):
        for i in range(6):
            a[i] = q[idx[leg, i]]
        sole, moment = leg_chain(a, k[leg], k2[leg], offset[leg], mass[leg], com[leg], foot_height_m)
        soles[leg] = sole
        moments[leg] = moment
    return soles, moments


@njit(cache=True)
def solve_legs(base, hips, axes, left_sole, right_sole, support, thigh_m, tibia_m, foot_height_m,
               leg_index, checked, lower, upper):
    """Both legs with the shared HipYawPitch (see leg_ik.solve_legs), one call for the 100 Hz loop.

    support: 0 left, 1 right (that leg exact), else the mean of the two exact angles. hips, axes:
    (2, 3) per leg; leg_index (2, 6) each leg's joints in the 21-joint array; checked: the leg
    joints whose clamping is reported. Returns (the base pose with both legs put in and clipped
    into [lower, upper] as np.clip does, (2, 8) the legs' solve_leg values, per checked joint
    whether the limits cut it)."""
    h_left = exact_hip_yaw_pitch(hips[0], axes[0], left_sole, foot_height_m)
    h_right = exact_hip_yaw_pitch(hips[1], axes[1], right_sole, foot_height_m)
    if support == 0:
        h = h_left
    elif support == 1:
        h = h_right
    else:
        h = 0.5 * (h_left + h_right)
    legs = np.empty((2, 8))
    for leg in range(2):
        sole = left_sole if leg == 0 else right_sole
        values = solve_leg(hips[leg], axes[leg], sole, h, thigh_m, tibia_m, foot_height_m)
        for i in range(8):
            legs[leg, i] = values[i]
    q = base.copy()
    for leg in range(2):
        for i in range(6):
            q[leg_index[leg, i]] = legs[leg, i]
    limited = q.copy()
    for i in range(q.shape[0]):
        v = q[i]  # as np.clip: NaN stays NaN, a value equal to a limit stays itself (-0.0 too)
        if v < lower[i]:
            v = lower[i]
        if v > upper[i]:
            v = upper[i]
        limited[i] = v
    cut = np.empty(checked.shape[0], np.bool_)
    for j in range(checked.shape[0]):
        cut[j] = limited[checked[j]] != q[checked[j]]
    return limited, legs, cut
