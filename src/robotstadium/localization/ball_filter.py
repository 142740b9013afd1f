"""BallFilter: a Kalman filter on the ball's field position and velocity, provides BallEstimate.

The ball rolls on carpet: it decelerates at a nearly constant rate until it stops (SPEC 4a's
feasibility model gave about 0.6 m/s^2; this stadium's ball, measured rolling, 0.41), so the prediction removes that much speed each step and never turns
the velocity round; a constant-velocity model would let a kicked ball roll for ever.

Observations are the vision's robot-frame ground position of the ball and the robot's pose. The
measurement noise grows with distance (range is the weak direction of a monocular camera) and
takes in the pose's own uncertainty. A moved ball is told from noise by gating: one observation
outside the gate is rejected as a false detection; two in a row that agree with each other mean
the ball really is elsewhere (kicked, or put back by the referee), and the filter restarts there.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from robotstadium.field import DEFAULT_FIELD
from robotstadium.localization.frames import robot_to_field, rotation_2d
from robotstadium.representations import BallEstimate, BallPercept, RobotPose

_H = np.hstack([np.eye(2), np.zeros((2, 2))])


@dataclass(frozen=True)
class BallFilterConfig:
    #: the ball's rolling deceleration on the carpet (the field map's calibration)
    deceleration_mps2: float = DEFAULT_FIELD.ball.rolling_deceleration_mps2
    accel_noise_mps2: float = 0.5  # what the model misses: bumps, spin, feet touching it
    range_std_m: float = 0.02  # at the feet
    range_std_rel: float = 0.05  # grows with distance (the 5 % target)
    bearing_std_rad: float = math.radians(2.0)
    max_pose_std_m: float = 0.5  # an unknown pose still gives the ball a place, loosely
    gate_chi2: float = 13.8  # 99.9 % for two degrees of freedom
    jump_agree_m: float = 0.3  # two rejected observations this close: the ball moved
    jump_window_s: float = 0.5
    reset_velocity_std_mps: float = 1.5
    lost_after_s: float = 3.0
    valid_std_m: float = 1.0


DEFAULT_BALL_FILTER = BallFilterConfig()


class BallFilter:
    def __init__(self, config: BallFilterConfig = DEFAULT_BALL_FILTER) -> None:
        self.config = config
        self.state = np.zeros(4)  # x, y, vx, vy in the field frame
        self.covariance = np.diag([1e4, 1e4, 1.0, 1.0])
        self.time_s: float | None = None
        self.last_seen_s = -math.inf
        self.initialised = False
        self.jumps = 0  # how many times the ball was found to have moved
        self.rejected = 0  # observations rejected as noise
        self._pending: tuple[float, np.ndarray] | None = None

    # --- model ------------------------------------------------------------------------------
    def _roll(self, state: np.ndarray, dt_s: float) -> tuple[np.ndarray, float, float]:
        """State after dt under friction, the effective travel time and the speed ratio."""
        v = state[2:]
        speed = float(np.hypot(*v))
        a = self.config.deceleration_mps2
        if speed < 1e-9:
            return state.copy(), dt_s, 1.0
        new_speed = max(0.0, speed - a * dt_s)
        travel = (speed + new_speed) / 2.0 * dt_s if new_speed > 0 else speed * speed / (2.0 * a)
        out = state.copy()
        out[:2] += v / speed * travel
        out[2:] = v / speed * new_speed
        return out, travel / speed, new_speed / speed

    def predict_to(self, time_s: float) -> None:
        if self.time_s is None or not self.initialised:
            self.time_s = time_s
            return
        dt = max(0.0, time_s - self.time_s)
        self.time_s = time_s
        if dt == 0.0:
            return
        self.state, tau, gain = self._roll(self.state, dt)
        f = np.eye(4)
        f[0, 2] = f[1, 3] = tau
        f[2, 2] = f[3, 3] = gain
        q = self.config.accel_noise_mps2**2
        g = np.array([[dt * dt / 2, 0], [0, dt * dt / 2], [dt, 0], [0, dt]])
        self.covariance = f @ self.covariance @ f.T + q * (g @ g.T)

    def predict_position(self, t_ahead_s: float) -> tuple[float, float]:
        """Where the ball will be t_ahead_s after the filter's time (it stops, it never reverses)."""
        rolled, _, _ = self._roll(self.state, max(0.0, t_ahead_s))
        return float(rolled[0]), float(rolled[1])

    def rest_position(self) -> tuple[float, float]:
        """Where the ball will come to rest."""
        speed = float(np.hypot(*self.state[2:]))
        return self.predict_position(speed / self.config.deceleration_mps2 + 1e-3)

    # --- observations -----------------------------------------------------------------------
    def measurement_covariance(self, ball_robot_xy_m: tuple[float, float], pose: RobotPose) -> np.ndarray:
        """Field-frame covariance of one observation: camera noise plus the pose's own."""
        cfg = self.config
        distance = math.hypot(*ball_robot_xy_m)
        bearing = math.atan2(ball_robot_xy_m[1], ball_robot_xy_m[0])
        pose_xy = min(pose.std_xy_m, cfg.max_pose_std_m) if pose.valid else cfg.max_pose_std_m
        pose_th = min(pose.std_theta_rad, 0.5) if pose.valid else 0.5
        radial = cfg.range_std_m + cfg.range_std_rel * distance
        tangential = distance * math.hypot(cfg.bearing_std_rad, pose_th)
        rot = rotation_2d(pose.theta_rad + bearing)
        return rot @ np.diag([radial**2, tangential**2]) @ rot.T + pose_xy**2 * np.eye(2)

    def reset(self, x_m: float, y_m: float, time_s: float, position_cov: np.ndarray | None = None) -> None:
        self.state = np.array([x_m, y_m, 0.0, 0.0])
        cov = np.eye(2) * 0.01 if position_cov is None else position_cov
        self.covariance = np.zeros((4, 4))
        self.covariance[:2, :2] = cov
        self.covariance[2:, 2:] = np.eye(2) * self.config.reset_velocity_std_mps**2
        self.time_s = time_s
        self.last_seen_s = time_s
        self.initialised = True
        self._pending = None

    def observe(self, time_s: float, ball_robot_xy_m: tuple[float, float], pose: RobotPose) -> bool:
        """Fuse one observation; False when it was rejected as noise (or held as a possible jump)."""
        if not all(math.isfinite(v) for v in (*ball_robot_xy_m, pose.x_m, pose.y_m, pose.theta_rad)):
            self.rejected += 1
            return False
        z = np.array(robot_to_field(pose, *ball_robot_xy_m))
        r = self.measurement_covariance(ball_robot_xy_m, pose)
        if not self.initialised or time_s - self.last_seen_s > self.config.lost_after_s:
            self.reset(float(z[0]), float(z[1]), time_s, r)
            return True
        self.predict_to(time_s)
        innovation = z - _H @ self.state
        s = _H @ self.covariance @ _H.T + r
        if float(innovation @ np.linalg.solve(s, innovation)) > self.config.gate_chi2:
            return self._outlier(time_s, z, r)
        gain = self.covariance @ _H.T @ np.linalg.inv(s)
        self.state = self.state + gain @ innovation
        self.covariance = (np.eye(4) - gain @ _H) @ self.covariance
        self.covariance = (self.covariance + self.covariance.T) / 2
        self.last_seen_s = time_s
        self._pending = None
        return True

    def _outlier(self, time_s: float, z: np.ndarray, r: np.ndarray) -> bool:
        cfg = self.config
        pending = self._pending
        if pending is not None and time_s - pending[0] <= cfg.jump_window_s and np.hypot(*(z - pending[1])) <= cfg.jump_agree_m:
            self.jumps += 1
            self.reset(float(z[0]), float(z[1]), time_s, r)
            return True
        self._pending = (time_s, z)
        self.rejected += 1
        return False

    def update(self, time_s: float, percept: BallPercept | None, pose: RobotPose) -> BallEstimate:
        """The tick: predict to now, fuse the ball percept when there is one."""
        if percept is None:
            self.predict_to(time_s)
        else:
            self.observe(time_s, (percept.x_m, percept.y_m), pose)
        return self.estimate()

    def estimate(self) -> BallEstimate:
        cfg = self.config
        x, y, vx, vy = (float(v) for v in self.state)
        std = math.sqrt(max(float(self.covariance[0, 0] + self.covariance[1, 1]), 0.0) / 2)
        fresh = self.time_s is not None and self.time_s - self.last_seen_s <= cfg.lost_after_s
        return BallEstimate(x, y, vx, vy, std, self.last_seen_s, self.initialised and fresh and std <= cfg.valid_std_m)
