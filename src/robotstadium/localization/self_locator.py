"""SelfLocator: a particle filter over the robot's field pose (x, y, theta), provides RobotPose.

Requires the motion layer's cumulative odometry (only its increments are used), every Percepts of
the tick (posts with colour and side, beacons by name) and the fall state. The goal colours and
the named beacons break the field's half-turn symmetry by themselves: a yellow post is never a
blue one, so the filter needs no extra logic for it.

Recovery (augmented MCL): a short and a long running average of how well the particles predict
the landmarks are kept; when the short one drops below the long one (the robot was picked up and
put elsewhere) a share of the particles is replaced by poses drawn from the current landmarks:
around a triangulated pose, along the inscribed-angle arc of two bearings, or anywhere on the
field facing the one landmark seen. A fall spreads the cloud, since getting up turns the robot.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Sequence

import numpy as np

from robotstadium.field import DEFAULT_FIELD, FieldConfig
from robotstadium.localization import particle_models as pm
from robotstadium.localization.landmarks import (
    candidate_names,
    field_landmarks,
    frame_posts,
    post_head_angles,
    resolved_sides,
    sightings_from_percepts,
)
from robotstadium.localization.camera_geometry import camera_ground_offset_m
from robotstadium.localization.triangulation import (
    LandmarkSighting,
    arc_poses,
    arc_viewpoints,
    carry_sighting,
    triangulate,
    wrap_rad,
)
from robotstadium.representations import MotionStatus, Odometry, Percepts, RobotPose


@dataclass(frozen=True)
class SelfLocatorConfig:
    particle_count: int = 300
    motion: pm.MotionNoise = field(default_factory=pm.MotionNoise)
    sensor: pm.SensorNoise = field(default_factory=pm.SensorNoise)
    resample_ess_fraction: float = 0.5
    roughen_xy_m: float = 0.005  # jitter after resampling, against particle depletion
    roughen_theta_rad: float = 0.005
    alpha_slow: float = 0.02  # running averages of the measurement fit (augmented MCL)
    alpha_fast: float = 0.1  # slow enough that one frame with a false post is not a kidnap
    #: the fit a well-localised robot gets (per landmark, 0..1): a filter lost from the start has
    #: never known a good fit, so its long average alone would not call for injection
    fit_expected: float = 0.3
    max_inject_fraction: float = 0.2
    min_inject_fraction: float = 0.1  # below this the fit's ups and downs are noise, not a kidnap
    inject_xy_std_m: float = 0.10
    inject_theta_std_rad: float = 0.08
    memory_s: float = 3.0  # how long sightings are remembered for injection (head sweeps)
    fall_xy_std_m: float = 0.10
    fall_theta_std_rad: float = math.radians(25.0)
    cluster_radius_m: float = 0.5
    cluster_radius_rad: float = 0.6
    cluster_cell_m: float = 0.4  # grid cell for finding the densest cluster
    valid_std_xy_m: float = 0.4
    valid_weight: float = 0.5
    #: lost: the short-term fit fell below this share of the long-term one (moved, or confused)
    lost_fit_ratio: float = 0.5
    #: ticks of odometry gathered before the particles move, when no landmark comes sooner (a
    #: frame with a post or a beacon, or a fall, always moves them first); in between, the pose is dead-reckoned
    #: from the last estimate. Moving 300 particles 100 times a second was a third of a match's
    #: player time, for increments of a millimetre.
    motion_batch_ticks: int = 5
    #: share of the particles a triangulated pose (E2) takes over
    seed_share: float = 0.5


DEFAULT_SELF_LOCATOR = SelfLocatorConfig()


class SelfLocator:
    """The particle filter; one per robot, fed once per tick."""

    def __init__(self, config: SelfLocatorConfig = DEFAULT_SELF_LOCATOR, field_config: FieldConfig = DEFAULT_FIELD,
                 seed: int = 0, initial_pose: RobotPose | None = None) -> None:
        self.config = config
        self.field = field_config
        self._marks = field_landmarks(field_config)
        self._rng = np.random.default_rng(seed)
        #: the latest sighting of each landmark (keyed by its position), for injection
        self._memory: dict[tuple[float, float], tuple[float, Odometry, LandmarkSighting]] = {}
        self.injected_total = 0
        self.non_finite_particles_total = 0
        self.reset(initial_pose)

    # --- state ------------------------------------------------------------------------------
    def reset(self, pose: RobotPose | None = None) -> None:
        """Particles around a pose (with its std, when finite), or spread over the whole field."""
        n = self.config.particle_count
        if pose is None:
            self.particles = self._uniform(n)
        else:
            sxy = pose.std_xy_m if math.isfinite(pose.std_xy_m) else 0.2
            sth = pose.std_theta_rad if math.isfinite(pose.std_theta_rad) else 0.2
            mean = np.array([pose.x_m, pose.y_m, pose.theta_rad])
            self.particles = mean + self._rng.normal(0.0, 1.0, (n, 3)) * np.array([sxy, sxy, sth])
        self.weights = np.full(n, 1.0 / n)
        self._odometry: Odometry | None = None  # where the particles were last moved to
        self._last_tick_odometry: Odometry | None = None
        self._pending_ticks = 0
        self._fallen = "upright"
        self._w_slow = self._w_fast = None
        self._memory.clear()  # sightings from before a reset belong to another story
        self._pose = self._estimated = self._estimate(recluster=True)

    @property
    def pose(self) -> RobotPose:
        return self._pose

    def seed(self, pose: RobotPose, share: float | None = None) -> None:
        """A triangulated pose (E2's) put into the cloud: a share of the particles, the worst
        weighted, move round it. A filter that drifted while the head tracked the ball comes back
        at once instead of waiting for the landmarks' slow pull."""
        cfg = self.config
        if not all(math.isfinite(v) for v in (pose.x_m, pose.y_m, pose.theta_rad)):
            return
        if not self.field.inside_carpet(pose.x_m, pose.y_m):
            return  # a degenerate triangulation (posts nearly in line) can land kilometres away
        share = cfg.seed_share if share is None else share
        n = self.particles.shape[0]
        k = max(1, min(n, int(round(share * n))))
        sxy = pose.std_xy_m if math.isfinite(pose.std_xy_m) else cfg.inject_xy_std_m
        sth = pose.std_theta_rad if math.isfinite(pose.std_theta_rad) else cfg.inject_theta_std_rad
        worst = np.argsort(self.weights)[:k]
        mean = np.array([pose.x_m, pose.y_m, pose.theta_rad])
        self.particles[worst] = mean + self._rng.normal(0.0, 1.0, (k, 3)) * np.array([sxy, sxy, sth])
        self.particles[worst, 2] = wrap_rad(self.particles[worst, 2])
        self._keep_on_carpet()
        self.weights = np.full(n, 1.0 / n)
        self.injected_total += k
        self._pose = self._estimated = self._estimate(recluster=True)

    def _uniform(self, n: int) -> np.ndarray:
        hx, hy = self.field.half_length_m, self.field.half_width_m
        return np.stack([self._rng.uniform(-hx, hx, n), self._rng.uniform(-hy, hy, n),
                         self._rng.uniform(-math.pi, math.pi, n)], axis=1)

    # --- the tick -------------------------------------------------------------------------------
    def update_from_status(self, status: MotionStatus, percepts: Percepts | Sequence[Percepts] = ()) -> RobotPose:
        return self.update(status.odometry, percepts, status.fallen)

    def update(self, odometry: Odometry | None, percepts: Percepts | Sequence[Percepts] = (),
               fallen: str = "upright") -> RobotPose:
        frames = (percepts,) if isinstance(percepts, Percepts) else tuple(percepts)
        cfg = self.config
        fall_changed = (fallen == "upright") != (self._fallen == "upright")
        informative = fallen == "upright" and any(f.posts or f.beacons for f in frames)
        if odometry is not None:
            previous, self._last_tick_odometry = self._last_tick_odometry, odometry
            self._pending_ticks += 1
            if self._odometry is None:
                self._odometry = odometry
            elif previous is not None and math.hypot(odometry.x_m - previous.x_m,
                                                     odometry.y_m - previous.y_m) > cfg.motion.max_step_m:
                # the motion layer started counting again: the walk so far ends at the last tick
                self._move_particles(previous)
                self._odometry = odometry
            elif not informative and not fall_changed and self._pending_ticks < cfg.motion_batch_ticks:
                return self._dead_reckoned(odometry)
            else:
                self._move_particles(odometry)
            self._pending_ticks = 0
        if fall_changed:
            # falling, and getting up again, each turn the robot by an unknown amount
            self._spread(cfg.fall_xy_std_m, cfg.fall_theta_std_rad)
        self._fallen = fallen
        # a lying robot's camera looks at the sky or the carpet: its percepts are not trusted
        fits = [f for frame in frames for f in self._weigh(frame)] if fallen == "upright" else []
        self._keep_on_carpet()
        if fits:
            self._after_measurements(float(np.exp(np.mean(np.log(fits)))), frames)
        # weights change only with measurements: between them the same particles form the cluster
        self._pose = self._estimated = self._estimate(recluster=bool(fits))
        return self._pose

    def _move_particles(self, odometry: Odometry) -> None:
        delta = pm.odometry_delta(self._odometry, odometry, self.config.motion.max_step_m)
        pm.apply_motion(self.particles, delta, self.config.motion, self._rng, ticks=max(1, self._pending_ticks))
        self._odometry = odometry

    def _dead_reckoned(self, odometry: Odometry) -> RobotPose:
        """The last estimate moved by the odometry gathered since (the particles wait)."""
        dx, dy, dth = pm.odometry_delta(self._odometry, odometry, self.config.motion.max_step_m)
        p = self._estimated
        c, s = math.cos(p.theta_rad), math.sin(p.theta_rad)
        self._pose = RobotPose(p.x_m + c * dx - s * dy, p.y_m + s * dx + c * dy, float(wrap_rad(p.theta_rad + dth)),
                               p.std_xy_m, p.std_theta_rad, p.valid)
        return self._pose

    def _keep_on_carpet(self) -> None:
        """A robot is never off the carpet: particles pushed there (drift, a wild injection) stop at its edge."""
        hx, hy = self.field.carpet_length_m / 2, self.field.carpet_width_m / 2
        bad = ~np.isfinite(self.particles).all(axis=1)
        if bad.any():
            # a NaN from upstream (odometry, a fix) would make every later estimate NaN, and the
            # cluster grid of a NaN cloud asked for 69 GiB in a match: such particles start afresh
            self.particles[bad] = self._uniform(int(bad.sum()))
            self.non_finite_particles_total += int(bad.sum())
        if not np.isfinite(self.weights).all():
            self.weights = np.full(len(self.weights), 1.0 / len(self.weights))
        np.clip(self.particles[:, 0], -hx, hx, out=self.particles[:, 0])
        np.clip(self.particles[:, 1], -hy, hy, out=self.particles[:, 1])

    def _spread(self, xy_std: float, th_std: float) -> None:
        n = len(self.particles)
        self.particles += self._rng.normal(0.0, 1.0, (n, 3)) * np.array([xy_std, xy_std, th_std])
        self.particles[:, 2] = wrap_rad(self.particles[:, 2])

    def _weigh(self, frame: Percepts) -> list[float]:
        """Multiply the weights by every landmark of one frame; returns each one's predicted fit."""
        sensor = self.config.sensor
        fits = []
        measurements = []
        posts = frame_posts(frame)
        for post, side in zip(posts, resolved_sides(posts)):
            view = camera_ground_offset_m(*post_head_angles(frame, post), frame.camera)
            names = candidate_names(post.colour, side)
            measurements.append((names, post.bearing_rad, post.distance_m, view))
        view = camera_ground_offset_m(frame.head_yaw_rad, frame.head_pitch_rad, frame.camera)
        for beacon in frame.beacons:
            measurements.append(((beacon.name,), beacon.bearing_rad, beacon.distance_m, view))
        for names, bearing, distance, view in measurements:
            marks = [self._marks[n] for n in names if n in self._marks]
            if not marks or not math.isfinite(bearing):
                continue  # an unknown landmark name or a broken bearing says nothing
            if distance is not None and not (math.isfinite(distance) and distance > 0.0):
                distance = None
            lik = np.max([pm.landmark_likelihood(self.particles, (m.x_m, m.y_m), bearing, distance, view, sensor)
                          for m in marks], axis=0)
            fits.append(float(self.weights @ lik))
            self.weights = self.weights * lik
            self.weights /= self.weights.sum()
        self._remember(frame)
        return fits

    def _remember(self, frame: Percepts) -> None:
        if self._odometry is None:
            return
        for sighting in sightings_from_percepts(frame, self.field):
            self._memory[(sighting.x_m, sighting.y_m)] = (frame.time_s, self._odometry, sighting)
        self._memory = {k: m for k, m in self._memory.items() if frame.time_s - m[0] <= self.config.memory_s}

    def _after_measurements(self, fit: float, frames: tuple[Percepts, ...]) -> None:
        cfg = self.config
        if self._w_slow is None:
            self._w_slow = self._w_fast = fit
        self._w_slow += cfg.alpha_slow * (fit - self._w_slow)
        self._w_fast += cfg.alpha_fast * (fit - self._w_fast)
        reference = max(self._w_slow, cfg.fit_expected)
        inject = min(cfg.max_inject_fraction, max(0.0, 1.0 - self._w_fast / reference))
        inject = inject if inject >= cfg.min_inject_fraction else 0.0
        n = len(self.particles)
        ess = 1.0 / float(np.sum(self.weights ** 2))
        if ess >= cfg.resample_ess_fraction * n and inject == 0.0:
            return
        self.particles = self.particles[pm.systematic_resample(self.weights, self._rng)]
        self._spread(cfg.roughen_xy_m, cfg.roughen_theta_rad)
        self.weights = np.full(n, 1.0 / n)
        k = int(round(inject * n))
        if k > 0:
            fresh = self._injection(k, frames)
            if fresh is not None:
                self.particles[self._rng.choice(n, k, replace=False)] = fresh
                self.injected_total += k
                # a landmark seen near the horizon (a robot tipping over backwards) has a distance
                # of kilometres, and the ring drawn at it put particles there: the cluster grid over
                # them asked for 26 GiB in a match and the player died
                self._keep_on_carpet()

    def _injection(self, k: int, frames: tuple[Percepts, ...]) -> np.ndarray | None:
        """k poses drawn from what the landmarks say right now (None: they say nothing)."""
        cfg = self.config
        now = self._odometry or Odometry()
        latest = sorted(self._memory.values(), key=lambda m: m[0])
        sightings = [carry_sighting(s, odo, now) for _, odo, s in latest]
        noise = np.array([cfg.inject_xy_std_m, cfg.inject_xy_std_m, cfg.inject_theta_std_rad])
        fix = triangulate(sightings, prior=self._pose if self._pose.valid else None, field=self.field)
        if fix is not None and fix.method == "resection" and not fix.ambiguous:
            mean = np.array([fix.pose.x_m, fix.pose.y_m, fix.pose.theta_rad])
            return mean + self._rng.normal(0.0, 1.0, (k, 3)) * noise
        if len(sightings) >= 2:
            points = arc_viewpoints(sightings[0], sightings[-1], 360)
            if len(points):
                poses = arc_poses(points, sightings[0], sightings[-1])
                return poses[self._rng.integers(0, len(poses), k)] + self._rng.normal(0.0, 1.0, (k, 3)) * noise
        if sightings:  # one landmark: on the ring at its distance (or anywhere), facing it
            s = sightings[-1]
            cloud = self._uniform(k)
            if s.distance_m is not None:
                ring = self._rng.uniform(-math.pi, math.pi, k)
                radius = s.distance_m * (1.0 + self._rng.normal(0.0, cfg.sensor.distance_std_rel, k))
                cloud[:, 0] = s.x_m + radius * np.cos(ring)
                cloud[:, 1] = s.y_m + radius * np.sin(ring)
            cloud[:, 2] = wrap_rad(np.arctan2(s.y_m - cloud[:, 1], s.x_m - cloud[:, 0]) - s.bearing_rad)
            return cloud
        return None if not any(f.posts or f.beacons for f in frames) else self._uniform(k)

    def _estimate(self, recluster: bool) -> RobotPose:
        cfg = self.config
        if recluster or self._fallen != "upright":
            x, y, th, sxy, sth, w, self._members = pm.cluster_estimate(
                self.particles, self.weights, cfg.cluster_radius_m, cfg.cluster_radius_rad, cfg.cluster_cell_m)
        else:
            x, y, th, sxy, sth, w, _ = pm.cluster_moments(self.particles, self.weights, self._members)
        lost = self._w_fast is not None and self._w_fast < cfg.lost_fit_ratio * max(self._w_slow, cfg.fit_expected)
        valid = w >= cfg.valid_weight and sxy <= cfg.valid_std_xy_m and not lost
        return RobotPose(x, y, th, sxy, sth, valid)
