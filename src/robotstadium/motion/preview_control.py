"""ZMP preview control of the linear inverted pendulum (Kajita et al. 2003, Katayama's servo form).

The centre of mass moves at a constant height z_c, so along each horizontal axis
    p = c - (z_c / g) * c''          (p: zero-moment point, c: centre of mass)
The state (c, c', c'') is driven by its jerk. An optimal controller with an integral of the ZMP
error minimises  sum Q e^2 + R u^2  and looks `preview_s` into the future ZMP reference: it starts
moving the centre of mass before the reference moves, which is what makes walking possible.

x and y are independent and share the gains: one `PreviewController` handles (2,) arrays.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.linalg import solve_discrete_are

from robotstadium import nao

GRAVITY_MPS2 = 9.81


@dataclass(frozen=True)
class PreviewConfig:
    dt_s: float = nao.CONTROL_PERIOD_S
    preview_s: float = 1.6  # SPEC 4a: the preview that walked
    com_height_m: float = 0.26  # replaced by the walk with the stance's own CoM height
    q_zmp_error: float = 1.0
    r_jerk: float = 1e-6

    @property
    def preview_ticks(self) -> int:
        return int(round(self.preview_s / self.dt_s))


@dataclass(frozen=True)
class PreviewGains:
    a: np.ndarray  # (3, 3) state transition
    b: np.ndarray  # (3,) jerk input
    c: np.ndarray  # (3,) ZMP output row
    gi: float  # integral gain
    gx: np.ndarray  # (3,) state gain
    gd: np.ndarray  # (N,) preview gains for the reference 1..N ticks ahead


def compute_gains(config: PreviewConfig) -> PreviewGains:
    dt, zc = config.dt_s, config.com_height_m
    a = np.array([[1.0, dt, dt * dt / 2], [0.0, 1.0, dt], [0.0, 0.0, 1.0]])
    b = np.array([dt**3 / 6, dt * dt / 2, dt])
    c = np.array([1.0, 0.0, -zc / GRAVITY_MPS2])
    # Augmented system on (accumulated ZMP error, state increment): the integral removes offsets.
    a_aug = np.zeros((4, 4))
    a_aug[0, 0] = 1.0
    a_aug[0, 1:] = c @ a
    a_aug[1:, 1:] = a
    b_aug = np.concatenate([[c @ b], b]).reshape(4, 1)
    q_aug = np.zeros((4, 4))
    q_aug[0, 0] = config.q_zmp_error
    r = np.array([[config.r_jerk]])
    p = solve_discrete_are(a_aug, b_aug, q_aug, r)
    denom = float(r[0, 0] + (b_aug.T @ p @ b_aug)[0, 0])
    k = (b_aug.T @ p @ a_aug).ravel() / denom
    gi, gx = float(k[0]), k[1:].copy()
    # Preview gains: the closed loop propagated over the reference's future ticks.
    a_closed = a_aug - b_aug @ k.reshape(1, 4)
    unit = np.array([1.0, 0.0, 0.0, 0.0])
    x_vec = -a_closed.T @ p @ unit
    gd = np.zeros(config.preview_ticks)
    gd[0] = -gi
    for j in range(1, config.preview_ticks):
        gd[j] = float(b_aug.ravel() @ x_vec) / denom
        x_vec = a_closed.T @ x_vec
    return PreviewGains(a, b, c, gi, gx, gd)


class PreviewController:
    """Centre-of-mass generator for x and y together (state arrays of shape (3, 2))."""

    def __init__(self, config: PreviewConfig, start_xy_m: np.ndarray) -> None:
        self.config = config
        self.gains = compute_gains(config)
        self.reset(start_xy_m)

    def reset(self, start_xy_m: np.ndarray) -> None:
        self.state = np.zeros((3, 2))
        self.state[0] = start_xy_m
        self.error_sum = np.zeros(2)
        self._last_zmp = np.array(start_xy_m, dtype=float)

    @property
    def com_xy_m(self) -> np.ndarray:
        return self.state[0].copy()

    @property
    def com_velocity_mps(self) -> np.ndarray:
        return self.state[1].copy()

    @property
    def zmp_xy_m(self) -> np.ndarray:
        return self.gains.c @ self.state

    def step(self, zmp_reference_m: np.ndarray) -> np.ndarray:
        """Advance one tick. zmp_reference_m: (N, 2), row 0 = now, row j = j ticks ahead."""
        g = self.gains
        ref = np.asarray(zmp_reference_m, dtype=float)
        n = len(g.gd)
        if len(ref) < n + 1:  # hold the last value beyond what the planner produced
            ref = np.vstack([ref, np.repeat(ref[-1:], n + 1 - len(ref), axis=0)])
        zmp = g.c @ self.state
        self.error_sum += zmp - ref[0]
        jerk = -g.gi * self.error_sum - g.gx @ self.state - g.gd @ ref[1 : n + 1]
        self.state = g.a @ self.state + np.outer(g.b, jerk)
        return self.com_xy_m

    def shift(self, offset_xy_m: np.ndarray) -> None:
        """Move the whole state (used when the walk frame is re-anchored)."""
        self.state[0] += offset_xy_m
