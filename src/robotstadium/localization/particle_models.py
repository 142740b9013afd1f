"""The particle filter's motion and sensor models, vectorised over particles (arrays (n, 3): x, y, theta).

Motion: the odometry increment, written in the robot frame at the previous tick, is applied to
every particle with noise that grows with the distance walked and the angle turned (walking
slips, and SPEC 4a saw the heading drift most).

Sensors: a landmark's bearing (seen from the camera's foot point) and, when the vision gives it,
its distance. Each measurement's likelihood is a Gaussian mixed with a constant floor, so one
wrong percept (a robot's cyan marker read as a post, a beacon half hidden) lowers weights but
never wipes out the particles near the truth.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from robotstadium import geometry
from robotstadium.geometry import wrap_rad
from robotstadium.representations import Odometry


@dataclass(frozen=True)
class MotionNoise:
    """Odometry error as a random walk: its variance grows with the distance walked and the angle
    turned, so the noise after one metre is the same whether it came in 10 or 100 increments."""

    xy_std_after_1m_m: float = 0.10  # translation std after one metre walked
    theta_std_after_1rad_rad: float = 0.10  # heading std after one radian turned
    theta_std_after_1m_rad: float = 0.15  # heading std after one metre walked
    xy_std_per_tick_m: float = 0.0005  # a floor, so a standing robot's cloud never collapses
    theta_std_per_tick_rad: float = 0.0005
    #: an odometry step larger than this is a restart of the motion layer, not a movement
    max_step_m: float = 0.5


@dataclass(frozen=True)
class SensorNoise:
    bearing_std_rad: float = math.radians(4.0)
    distance_std_rel: float = 0.10
    distance_std_min_m: float = 0.05
    outlier_floor: float = 0.05  # likelihood of a measurement that fits no particle


def odometry_delta(previous: Odometry, current: Odometry, max_step_m: float = math.inf) -> tuple[float, float, float]:
    """The increment between two cumulative odometries, in the robot frame at `previous`; none
    when it is longer than `max_step_m` (a jump, not a step)."""
    if math.hypot(current.x_m - previous.x_m, current.y_m - previous.y_m) > max_step_m:
        return 0.0, 0.0, 0.0
    return geometry.odometry_delta(previous, current)


def apply_motion(particles: np.ndarray, delta: tuple[float, float, float], noise: MotionNoise, rng: np.random.Generator,
                 ticks: int = 1) -> None:
    """Move every particle by the odometry increment of `ticks` ticks, in place, with noise.

    The noise is a random walk, so `ticks` increments applied at once get the same variance as
    one at a time (the per-tick floor counted `ticks` times)."""
    dx, dy, dth = delta
    n = len(particles)
    dist = math.hypot(dx, dy)
    xy_std = math.sqrt(noise.xy_std_after_1m_m**2 * dist + noise.xy_std_per_tick_m**2 * ticks)
    th_std = math.sqrt(noise.theta_std_after_1rad_rad**2 * abs(dth) + noise.theta_std_after_1m_rad**2 * dist
                       + noise.theta_std_per_tick_rad**2 * ticks)
    lx = dx + rng.normal(0.0, xy_std, n)
    ly = dy + rng.normal(0.0, xy_std, n)
    th = particles[:, 2]
    c, s = np.cos(th), np.sin(th)
    particles[:, 0] += c * lx - s * ly
    particles[:, 1] += s * lx + c * ly
    particles[:, 2] = wrap_rad(th + dth + rng.normal(0.0, th_std, n))


def landmark_likelihood(
    particles: np.ndarray,
    landmark_xy_m: tuple[float, float],
    bearing_rad: float,
    distance_m: float | None,
    viewpoint_xy_m: tuple[float, float],
    noise: SensorNoise,
) -> np.ndarray:
    """Likelihood (n,) of one landmark measurement at every particle."""
    x, y, th = particles[:, 0], particles[:, 1], particles[:, 2]
    c, s = np.cos(th), np.sin(th)
    vx, vy = viewpoint_xy_m
    ex = landmark_xy_m[0] - (x + c * vx - s * vy)
    ey = landmark_xy_m[1] - (y + s * vx + c * vy)
    err = wrap_rad(np.arctan2(ey, ex) - th - bearing_rad) / noise.bearing_std_rad
    z2 = err * err
    if distance_m is not None:
        sigma = max(noise.distance_std_rel * distance_m, noise.distance_std_min_m)
        derr = (np.hypot(landmark_xy_m[0] - x, landmark_xy_m[1] - y) - distance_m) / sigma
        z2 = z2 + derr * derr
    return (1.0 - noise.outlier_floor) * np.exp(-0.5 * z2) + noise.outlier_floor


def systematic_resample(weights: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """Indices drawn by low-variance (systematic) resampling of normalised weights."""
    n = len(weights)
    positions = (rng.random() + np.arange(n)) / n
    cumulative = np.cumsum(weights)
    cumulative[-1] = 1.0
    return np.searchsorted(cumulative, positions)


def cluster_estimate(particles: np.ndarray, weights: np.ndarray, radius_m: float, radius_rad: float,
                     cell_m: float = 0.4):
    """Mean and spread of the densest cluster: (x, y, theta, std_xy, std_theta, weight, member).

    A plain mean of a two-mode cloud lands between the modes, a point no particle holds; the
    cluster around the heaviest cell of a coarse grid is the pose a player can act on. The grid
    keeps this O(n log n): a histogram over the occupied cells only (however far the particles
    spread, it holds at most one bin per particle), then one pass for the particles near its peak.
    """
    # cell indices within +-2^30 (a field's cells number a few dozen), so that one int64 holds both
    ix, iy = (np.clip(np.floor(particles[:, k] / cell_m), -2**30, 2**30).astype(np.int64) for k in (0, 1))
    occupied, cell = np.unique(ix * 2**31 + iy, return_inverse=True)
    peak = int(np.argmax(np.bincount(cell, weights=weights, minlength=len(occupied))))
    seed = np.flatnonzero(cell == peak)
    x, y, th = cluster_moments(particles, weights, seed)[:3]
    dx, dy = particles[:, 0] - x, particles[:, 1] - y
    cos_d = np.cos(particles[:, 2] - th)
    member = np.flatnonzero((dx * dx + dy * dy < radius_m * radius_m) & (cos_d > math.cos(radius_rad)))
    if len(member) == 0:
        member = seed
    return cluster_moments(particles, weights, member)


def cluster_moments(particles: np.ndarray, weights: np.ndarray, member: np.ndarray):
    """(x, y, theta, std_xy, std_theta, weight, member) of the particles indexed by `member`."""
    w = weights[member]
    total = float(w.sum())
    w = w / total
    p = particles[member]
    x, y = float(w @ p[:, 0]), float(w @ p[:, 1])
    th = math.atan2(float(w @ np.sin(p[:, 2])), float(w @ np.cos(p[:, 2])))
    std_xy = math.sqrt(float(w @ ((p[:, 0] - x) ** 2 + (p[:, 1] - y) ** 2)) / 2.0)
    std_th = math.sqrt(float(w @ wrap_rad(p[:, 2] - th) ** 2))
    return x, y, th, std_xy, std_th, total, member
