"""The robot's pose from landmark bearings (paper V.C.1): two posts of a goal, or a post and a beacon.

Two bearings alone fix only the angle the landmarks subtend, so the robot lies somewhere on an arc
of the inscribed-angle circle through them: a one-parameter family. What picks the point:

1. any further measurement — a post's distance from its visible foot, or a third bearing — and
   then a Gauss-Newton refinement over every measurement (three bearings: classic resection);
2. otherwise a prior pose (the filter's, or the last fix) — the arc point nearest to it;
3. otherwise the arc's apex, the point on the chord's perpendicular bisector: the distance one
   reads off the goal's angular width when one faces the goal squarely, which is how the paper's
   robot looks at the goal before it triangulates (E1 -> E2).

Bearings are taken from a viewpoint (the camera's foot point, offset from the robot origin by the
head yaw: see camera_geometry.camera_ground_offset_m); distances are from the robot origin.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Literal, Sequence

import numpy as np

from robotstadium.field import DEFAULT_FIELD, FieldConfig
from robotstadium.geometry import wrap_rad
from robotstadium.representations import Odometry, RobotPose

Method = Literal["resection", "arc_prior", "arc_apex"]


@dataclass(frozen=True)
class LandmarkSighting:
    x_m: float  # the landmark's field position
    y_m: float
    bearing_rad: float  # robot frame, CCW from forward, seen from viewpoint_xy_m
    distance_m: float | None = None  # horizontal, from the robot origin
    viewpoint_xy_m: tuple[float, float] = (0.0, 0.0)  # where the bearing was taken, robot frame


@dataclass(frozen=True)
class TriangulationConfig:
    arc_samples: int = 360  # per circle; the solver refines between samples
    bearing_std_rad: float = math.radians(2.0)
    distance_std_rel: float = 0.10  # a post's foot distance is good to about 10 %
    iterations: int = 10
    #: a second minimum this far from the best, fitting within this chi-square margin, is a rival
    rival_separation_m: float = 0.3
    rival_cost_margin: float = 4.0
    #: std reported when the arc point is chosen by a prior or the apex (not measured)
    unresolved_std_m: float = 0.5


@dataclass(frozen=True)
class Triangulation:
    pose: RobotPose
    method: Method
    residual_rms: float  # in units of the measurement std
    #: another pose fits the measurements about as well (two bearings and one distance: the
    #: side-side-angle triangle has two solutions); the prior chose, or the std says so
    ambiguous: bool = False


DEFAULT_TRIANGULATION = TriangulationConfig()


def head_to_robot_bearing(angle_in_image_rad: float, head_yaw_rad: float) -> float:
    """Bearing in the robot frame of a landmark seen at an angle off the optical axis (level head)."""
    return float(wrap_rad(head_yaw_rad + angle_in_image_rad))


def carry_sighting(sighting: LandmarkSighting, odometry_then: Odometry, odometry_now: Odometry) -> LandmarkSighting:
    """A sighting remembered at an earlier odometry pose, expressed in the robot frame of now.

    The ray is unchanged in the world; only the frame it is written in moves. Its distance is
    dropped because the robot origin has moved off the ray's start.
    """
    dth = odometry_then.theta_rad - odometry_now.theta_rad
    c_now, s_now = math.cos(odometry_now.theta_rad), math.sin(odometry_now.theta_rad)
    c_then, s_then = math.cos(odometry_then.theta_rad), math.sin(odometry_then.theta_rad)
    vx, vy = sighting.viewpoint_xy_m
    wx = odometry_then.x_m + c_then * vx - s_then * vy - odometry_now.x_m  # viewpoint, odometry frame
    wy = odometry_then.y_m + s_then * vx + c_then * vy - odometry_now.y_m
    moved = math.hypot(odometry_now.x_m - odometry_then.x_m, odometry_now.y_m - odometry_then.y_m) > 1e-6
    return replace(
        sighting,
        bearing_rad=float(wrap_rad(sighting.bearing_rad + dth)),
        viewpoint_xy_m=(c_now * wx + s_now * wy, -s_now * wx + c_now * wy),
        distance_m=None if moved else sighting.distance_m,
    )


def arc_viewpoints(a: LandmarkSighting, b: LandmarkSighting, samples: int) -> np.ndarray:
    """Points P (k, 2) where the angle from landmark a to landmark b equals the measured one."""
    delta = float(wrap_rad(b.bearing_rad - a.bearing_rad))
    la, lb = np.array([a.x_m, a.y_m]), np.array([b.x_m, b.y_m])
    chord = lb - la
    length = float(np.linalg.norm(chord))
    if length < 1e-6 or abs(math.sin(delta)) < 1e-4:
        return np.empty((0, 2))  # same landmark, or collinear with the robot: no circle
    normal = np.array([-chord[1], chord[0]]) / length
    radius = length / (2.0 * abs(math.sin(delta)))
    offset = length / (2.0 * math.tan(delta))
    phi = np.linspace(0.0, 2.0 * math.pi, samples, endpoint=False)
    ring = radius * np.stack([np.cos(phi), np.sin(phi)], axis=1)
    points = np.concatenate([ring + (la + lb) / 2 + sign * offset * normal for sign in (1.0, -1.0)])
    angle_a = np.arctan2(la[1] - points[:, 1], la[0] - points[:, 0])
    angle_b = np.arctan2(lb[1] - points[:, 1], lb[0] - points[:, 0])
    on_arc = np.abs(wrap_rad(angle_b - angle_a - delta)) < 1e-6
    away = (np.linalg.norm(points - la, axis=1) > 1e-3) & (np.linalg.norm(points - lb, axis=1) > 1e-3)
    return points[on_arc & away]


@dataclass(frozen=True, eq=False)
class _Measured:
    """The sightings as arrays, built once per fix: the solver evaluates residuals dozens of times."""

    marks: np.ndarray  # (m, 5): landmark x, y, viewpoint x, y, bearing
    ranged: np.ndarray  # indices of the sightings with a distance
    distance_m: np.ndarray
    bearing_std_rad: float
    distance_std_m: np.ndarray

    @staticmethod
    def of(sightings: Sequence[LandmarkSighting], config: TriangulationConfig) -> "_Measured":
        marks = np.array([(s.x_m, s.y_m, *s.viewpoint_xy_m, s.bearing_rad) for s in sightings])
        ranged = np.array([i for i, s in enumerate(sightings) if s.distance_m is not None], dtype=int)
        measured = np.array([sightings[i].distance_m for i in ranged], dtype=float)
        return _Measured(marks, ranged, measured, config.bearing_std_rad,
                         config.distance_std_rel * np.maximum(measured, 0.1))


def _residuals(params: np.ndarray, m: _Measured) -> np.ndarray:
    """Whitened residuals of poses (k, 3) against every measurement: (k, measurements)."""
    x, y, th = params[:, 0:1], params[:, 1:2], params[:, 2:3]
    c, s_ = np.cos(th), np.sin(th)
    marks = m.marks
    px = x + c * marks[:, 2] - s_ * marks[:, 3]
    py = y + s_ * marks[:, 2] + c * marks[:, 3]
    bearing = wrap_rad(np.arctan2(marks[:, 1] - py, marks[:, 0] - px) - th - marks[:, 4]) / m.bearing_std_rad
    if len(m.ranged) == 0:
        return bearing
    dist = np.hypot(marks[m.ranged, 0] - x, marks[m.ranged, 1] - y)
    return np.concatenate([bearing, (dist - m.distance_m) / m.distance_std_m], axis=1)


def arc_poses(points: np.ndarray, a: LandmarkSighting, b: LandmarkSighting) -> np.ndarray:
    """Robot poses (k, 3) for viewpoints on the arc: heading from both bearings, origin behind.

    The whole one-parameter family two bearings allow: what a filter injects when it is lost.
    """
    angles = [np.arctan2(s.y_m - points[:, 1], s.x_m - points[:, 0]) - s.bearing_rad for s in (a, b)]
    th = np.arctan2(np.sin(angles[0]) + np.sin(angles[1]), np.cos(angles[0]) + np.cos(angles[1]))
    vx = (a.viewpoint_xy_m[0] + b.viewpoint_xy_m[0]) / 2
    vy = (a.viewpoint_xy_m[1] + b.viewpoint_xy_m[1]) / 2
    x = points[:, 0] - (np.cos(th) * vx - np.sin(th) * vy)
    y = points[:, 1] - (np.sin(th) * vx + np.cos(th) * vy)
    return np.stack([x, y, th], axis=1)


def _refine(start: np.ndarray, m: _Measured, config: TriangulationConfig) -> tuple[np.ndarray, np.ndarray]:
    """Levenberg-Marquardt on (x, y, theta): the pose and its covariance.

    Damped, and a step is kept only when it lowers the cost: with as many measurements as
    unknowns the problem can be near-singular, and a plain Gauss-Newton step then flies off.
    """
    p = start.astype(float).copy()
    eps = np.full(3, 1e-6)
    damping = 1e-3
    cost = float(np.sum(_residuals(p[None], m) ** 2))
    normal = np.eye(3)
    for _ in range(config.iterations):
        trial = np.vstack([p, p + np.diag(eps)])
        r = _residuals(trial, m)
        jac = ((r[1:] - r[0]) / eps[:, None]).T  # (m, 3)
        normal = jac.T @ jac
        step = np.linalg.solve(normal + damping * (np.diag(np.diag(normal)) + 1e-9 * np.eye(3)), -jac.T @ r[0])
        candidate = p + step
        candidate[2] = float(wrap_rad(candidate[2]))
        new_cost = float(np.sum(_residuals(candidate[None], m) ** 2))
        if new_cost < cost:
            converged = cost - new_cost < 1e-8 * (1.0 + cost) or np.max(np.abs(step)) < 1e-7
            p, cost, damping = candidate, new_cost, damping / 10
            if converged:
                break
        else:
            damping *= 10
            if damping > 1e6:
                break
    return p, np.linalg.pinv(normal)


def _resect(poses: np.ndarray, sightings, prior: RobotPose | None, config: TriangulationConfig) -> Triangulation:
    """Best arc pose by every measurement, refined; a rival minimum far from it is reported."""
    m = _Measured.of(sightings, config)
    cost = np.sum(_residuals(poses, m) ** 2, axis=1)
    first = int(np.argmin(cost))
    far = np.hypot(*(poses[:, :2] - poses[first, :2]).T) > config.rival_separation_m
    starts = [poses[first]] + ([poses[far][int(np.argmin(cost[far]))]] if far.any() else [])
    fits = []
    for start in starts:
        pose, cov = _refine(start, m, config)
        fits.append((float(np.sum(_residuals(pose[None], m) ** 2)), pose, cov))
    fits.sort(key=lambda f: f[0])
    ambiguous = (
        len(fits) == 2
        and fits[1][0] - fits[0][0] < config.rival_cost_margin
        and math.hypot(*(fits[1][1][:2] - fits[0][1][:2])) > config.rival_separation_m
    )
    if ambiguous and prior is not None and prior.valid:
        fits.sort(key=lambda f: math.hypot(f[1][0] - prior.x_m, f[1][1] - prior.y_m))
    chi2, best, cov = fits[0]
    std_xy = float(math.sqrt(max(cov[0, 0] + cov[1, 1], 0.0) / 2))
    std_th = float(math.sqrt(max(cov[2, 2], 0.0)))
    if ambiguous:
        gap = float(np.hypot(*(fits[1][1][:2] - best[:2])))
        std_xy = max(std_xy, gap / 2)
    rms = math.sqrt(chi2 / _residuals(best[None], m).shape[1])
    return Triangulation(RobotPose(*map(float, best), std_xy, std_th, True), "resection", rms, ambiguous)


def triangulate(
    sightings: Sequence[LandmarkSighting],
    prior: RobotPose | None = None,
    config: TriangulationConfig = DEFAULT_TRIANGULATION,
    field: FieldConfig = DEFAULT_FIELD,
) -> Triangulation | None:
    """The robot's field pose from two or more landmark sightings; None when they fix nothing."""
    if len(sightings) < 2:
        return None
    # the pair with the widest angle gives the best-conditioned arc
    pairs = [(i, j) for i in range(len(sightings)) for j in range(i + 1, len(sightings))]
    pairs.sort(key=lambda ij: -abs(math.sin(float(wrap_rad(sightings[ij[1]].bearing_rad - sightings[ij[0]].bearing_rad)) / 2)))
    for i, j in pairs:
        points = arc_viewpoints(sightings[i], sightings[j], config.arc_samples)
        if len(points):
            break
    else:
        return None
    poses = arc_poses(points, sightings[i], sightings[j])
    inside = (np.abs(poses[:, 0]) <= field.carpet_length_m / 2) & (np.abs(poses[:, 1]) <= field.carpet_width_m / 2)
    if inside.any():
        poses = poses[inside]
    measurements = len(sightings) + sum(s.distance_m is not None for s in sightings)
    if measurements >= 3:
        return _resect(poses, sightings, prior, config)
    if prior is not None and prior.valid:
        gap = np.hypot(poses[:, 0] - prior.x_m, poses[:, 1] - prior.y_m) + 0.3 * np.abs(wrap_rad(poses[:, 2] - prior.theta_rad))
        best, method = poses[int(np.argmin(gap))], "arc_prior"
    else:
        la, lb = np.array([sightings[i].x_m, sightings[i].y_m]), np.array([sightings[j].x_m, sightings[j].y_m])
        chord = (lb - la) / np.linalg.norm(lb - la)
        rel = poses[:, :2] - la
        best, method = poses[int(np.argmax(np.abs(rel[:, 0] * chord[1] - rel[:, 1] * chord[0])))], "arc_apex"
    pose = RobotPose(*map(float, best), config.unresolved_std_m, config.unresolved_std_m / 2.0, True)
    return Triangulation(pose, method, 0.0)
