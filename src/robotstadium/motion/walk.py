"""The walk: footsteps -> ZMP reference -> preview-controlled centre of mass -> leg IK, each tick.

Everything is planned in the *walk frame*, fixed on the ground where the walk started (origin
between the feet). Footsteps are re-planned at every step boundary from the request: velocities
(`walk`) or a relative target (`walk_to`, `turn`). The target and the heading are compared with the
robot's own odometry (gyro heading), never with ground truth: that closes the loop on the drift
that an open-loop walk accumulates (SPEC 4a: 37-98 deg over 2 m).

Each tick the whole-body centre of mass of the nominal model is put where the preview controller
wants it by moving the torso (fixed-point iterations, warm-started from the previous tick).
The torso's yaw is the mean of the feet's yaws, which is what the shared HipYawPitch can give.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from robotstadium import kinematics, nao
from robotstadium.geometry import wrap_rad
from robotstadium.motion import footsteps as fs
from robotstadium.motion.capture_kinematic import KinematicCaptureEstimator
from robotstadium.motion.footsteps import Pose2D, StepLimits, StepSize
from robotstadium.motion.leg_fk import LegKinematics
from robotstadium.motion.leg_ik import solve_legs
from robotstadium.motion.poses import STAND_POSE_RAD
from robotstadium.motion.preview_control import PreviewConfig, PreviewController
from robotstadium.motion.step_adjust import (CaptureError, CapturePointEstimator, StepAdjustConfig, adjusted_landing,
                                             com_shift)
from robotstadium.motion.walk_balance import BalanceConfig, BalanceFeedback
from robotstadium.motion.walk_timeline import Timeline, TimedStep, TimelineConfig, zmp_point
from robotstadium.representations import SensorFrame


@dataclass(frozen=True)
class WalkConfig:
    dt_s: float = nao.CONTROL_PERIOD_S
    # 9 cm steps (footsteps.StepLimits) every 0.28 s walk 0.31 m/s steady; at 0.36 s 0.24, and
    # 10 cm steps slipped more than they gained (0.25-0.31 m/s, odometry off up to 0.09 m)
    step_duration_s: float = 0.28
    # Small steps take longer: a short step at 0.28 s swings the knee faster than its motor can
    # (the lift needs its time), so the step time grows to this as the step shrinks. 0.32 keeps
    # 0.1 m/s, 0.4 rad/s and 0.04 m/s sideways within the motors' speeds (test_walk.py); 0.44
    # did too, but its slow last steps cost 0.01 m/s over a 2 m walk.
    slow_step_duration_s: float = 0.32
    double_support_ratio: float = 0.30  # SPEC 4a: 30 % walked, 15 % fell
    start_hold_s: float = 0.10  # the ZMP waits between the feet while the torso lowers
    # the first double support: the CoM moves onto the first support (0.25 s walked 0.248 m/s
    # over 2 m with the 0.10 s settle below; 0.20 and 0.05 walked 0.252, 0 falls in 20)
    start_shift_s: float = 0.20
    # A recovery step out of a shoved stance: its first double support, then each of its steps.
    # Quick, because the capture point runs away at exp(t * 6.1/s) once it has left the soles:
    # standing 2.5 N*s shoves (40 seeded directions, seeds 0-4) stood 165 of 200 times with
    # 0.08 s and 0.28 s, 188 with 0.04 s and 0.20 s (0.05/0.20: 185, 0.05/0.19: 111 of 120 on
    # seeds 0-2, 0.05/0.21: 110; 0.05 or 0.20 alone: 29 and 28 of 40 on seed 0, side shoves fell).
    recovery_shift_s: float = 0.04
    recovery_step_duration_s: float = 0.20
    torso_height_m: float = 0.305  # below the stand's 0.326 m so that long steps stay reachable
    torso_pitch_rad: float = math.radians(3.0)
    settle_s: float = 0.05  # after the terminal shift, before the walk reports done
    heading_gain: float = 1.0  # step yaw per rad of heading error (the torso turns half of it)
    steer_distance_m: float = 0.4  # beyond this a walk_to walks facing its target
    # Tighter than this, quick steps never arrive: stepping in place rocks the heading +-1.5 deg
    # and the position by a centimetre, and a 1 cm / 1 deg goal kept the robot stepping for ever.
    arrive_tolerance_m: float = 0.015
    arrive_tolerance_rad: float = math.radians(2.0)
    # Torso placements per tick that put the model's CoM on the preview's (warm-started from the
    # last tick). One is cheaper but slipped more: a 2.0 m walk went 2.13 m, odometry off 0.15.
    com_iterations: int = 1
    planned_steps: int = 6  # covers the 1.6 s preview at 0.4 s per step
    limits: StepLimits = field(default_factory=StepLimits)
    # A recovery step from a shoved stance may be longer than a walking step: a standing robot
    # shoved backwards at 2.5 N*s has its capture point 8 cm behind the ankles, and the walk's
    # 5 cm backward step left it falling (6 of the 7 standing falls in 40 bench shoves).
    recovery_limits: StepLimits = field(default_factory=lambda: StepLimits(
        forward_m=0.10, backward_m=0.09, side_m=0.08, speed_change_m=0.10))
    timeline: TimelineConfig = field(default_factory=TimelineConfig)
    preview: PreviewConfig = field(default_factory=PreviewConfig)
    balance: BalanceConfig = field(default_factory=BalanceConfig)
    step_adjust: StepAdjustConfig = field(default_factory=StepAdjustConfig)

    @property
    def max_speed_mps(self) -> float:
        return self.limits.forward_m / self.step_duration_s

    def step_time_s(self, size: StepSize) -> float:
        """The step's duration: step_duration_s for a full step (or more), slow_step_duration_s for none."""
        lim = self.limits
        sx_max = lim.forward_m if size.sx_m >= 0 else lim.backward_m
        share = min(1.0, math.sqrt((size.sx_m / sx_max) ** 2 + (size.sy_m / lim.side_m) ** 2
                                   + (size.stheta_rad / lim.turn_rad) ** 2))
        return self.slow_step_duration_s + (self.step_duration_s - self.slow_step_duration_s) * share


@dataclass(frozen=True)
class WalkOutput:
    joint_targets_rad: np.ndarray
    swing_side: str | None
    steps_taken: int
    done: bool
    clamped_joints: tuple[str, ...] = ()
    support_side: str | None = None  # the foot carrying the weight (None: standing on both)


def _rz(yaw_rad: float) -> np.ndarray:
    c, s = math.cos(yaw_rad), math.sin(yaw_rad)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _ry(pitch_rad: float) -> np.ndarray:
    c, s = math.cos(pitch_rad), math.sin(pitch_rad)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def _foot_matrix(pose: Pose2D, lift_m: float) -> np.ndarray:
    return kinematics.transform(_rz(pose.theta_rad), (pose.x_m, pose.y_m, lift_m))


def _ground_pose(matrix: np.ndarray) -> Pose2D:
    return Pose2D(float(matrix[0, 3]), float(matrix[1, 3]), math.atan2(matrix[1, 0], matrix[0, 0]))


_NO_SHIFT = np.zeros(2)
_NO_SHIFT.flags.writeable = False


class WalkGenerator:
    """start() from the measured pose, then set_velocity / set_target / stop, and step() each tick."""

    def __init__(self, config: WalkConfig = WalkConfig()) -> None:
        self.config = config
        self.active = False
        self.steps_taken = 0
        self.balance = BalanceFeedback(config.balance)
        self.kin = LegKinematics()
        self._ref: tuple[Timeline, int, np.ndarray] | None = None  # the ZMP reference, per timeline

    # --- requests ---------------------------------------------------------------------------------
    def start(self, measured_q: np.ndarray, odometry: Pose2D, base_pose_rad: np.ndarray = STAND_POSE_RAD,
              hurry: bool = False) -> None:
        """Anchor the walk frame between the measured feet; the CoM starts where it is.

        hurry: a recovery step from standing, its foot lifting after `recovery_shift_s` (no hold).
        """
        cfg = self.config
        self._hold_s = 0.0 if hurry else cfg.start_hold_s
        self._shift_s = cfg.recovery_shift_s if hurry else cfg.start_shift_s
        self._recovering = hurry  # a recovery's steps are quick and may be long, whatever is asked
        self._recovery_until = 0  # the steps before this one (by steps_taken) are recovery steps
        soles, com_t = self.kin.soles_and_com(measured_q)
        left_t, right_t = _ground_pose(soles["left"]), _ground_pose(soles["right"])
        mid = fs.interpolate_pose(left_t, right_t, 0.5)  # the walk frame, seen from the torso
        self.left, self.right = left_t.relative_to(mid), right_t.relative_to(mid)
        torso = Pose2D().relative_to(mid)
        com_xy = torso.offset(com_t[0], com_t[1])
        com_height = -0.5 * (soles["left"][2, 3] + soles["right"][2, 3]) + com_t[2]
        height_drop = -0.5 * (soles["left"][2, 3] + soles["right"][2, 3]) - cfg.torso_height_m
        pc = replace(cfg.preview, dt_s=cfg.dt_s, com_height_m=com_height - height_drop)
        self.preview = PreviewController(pc, com_xy)
        self.capture = CapturePointEstimator(cfg.step_adjust, pc.com_height_m, cfg.dt_s)
        self.kinematic_capture = KinematicCaptureEstimator(cfg.step_adjust, pc.com_height_m, cfg.dt_s)
        self.capture_error = CaptureError()
        self._com_shift = _NO_SHIFT
        self.landings_adjusted = 0
        self.base_pose = np.array(base_pose_rad, dtype=float)  # arms and head come from it
        self.q = np.array(measured_q, dtype=float)
        self.com_offset = com_t
        self.start_height_m = -0.5 * (soles["left"][2, 3] + soles["right"][2, 3])
        self.t_s = 0.0
        self.tick = 0
        self.steps_taken = 0
        self.active = True
        self.stop_requested = False
        self.mode = "velocity"
        self.velocity = StepSize()
        self.target_odo: Pose2D | None = None
        self.heading_goal_rad = odometry.theta_rad
        self.world_from_walk = odometry.compose(torso.inverse())  # odometry frame <- walk frame
        self.balance.reset()
        self._measured_heading = odometry.theta_rad
        self._torso_plan = torso
        self._next_swing = "left"
        self._last_sx = 0.0
        self._prev_zmp = com_xy
        self._serial = 0  # counts requests: a plan made before the latest one is out of date
        self.timeline = self._plan(self._hold_s, first=True)

    def set_velocity(self, vx_mps: float, vy_mps: float, vtheta_radps: float) -> None:
        self.mode, self.stop_requested = "velocity", False
        self.velocity = StepSize(vx_mps, vy_mps, vtheta_radps)
        self._serial += 1
        self._replan_current()

    def set_target(self, target_in_odometry: Pose2D) -> None:
        """Walk to a pose of the odometry frame (the engine turns relative targets into these)."""
        self.mode, self.stop_requested = "target", False
        self.target_odo = target_in_odometry
        self._serial += 1
        self._replan_current()

    def end_recovery(self) -> None:
        """A request takes over a recovery step: that step ends as planned, the steps after it are
        the walk's own (they used to stay recovery steps, quick and long, for the whole walk)."""
        if self._recovering:
            self._recovering = False
            self._recovery_until = self.steps_taken + 1

    def stop(self) -> None:
        self.stop_requested = True
        self._serial += 1
        self._replan_current()

    def _replan_current(self) -> None:
        """A new request changes the current step too, as long as its foot has not lifted."""
        tl = self.timeline
        if tl.steps and self.t_s < tl.steps[0].swing_start_s and self.steps_taken == 0:
            first = self.steps_taken == 0
            swing = None if first else tl.steps[0].step.swing_side
            self.timeline = self._plan(tl.steps[0].step.start_s, swing, first=first)

    # --- planning -------------------------------------------------------------------------------
    def _wanted(self, index: int, swing_side: str, support: Pose2D, walk_target: Pose2D | None) -> StepSize:
        cfg, t = self.config, self.config.step_duration_s
        if self.stop_requested:
            return StepSize()
        if self.mode == "target" and walk_target is not None:
            rem = walk_target.relative_to(fs.step_centre(support, swing_side, cfg.limits))
            if abs(rem.x_m) < cfg.arrive_tolerance_m and abs(rem.y_m) < cfg.arrive_tolerance_m:
                rem = Pose2D(0.0, 0.0, rem.theta_rad)
            distance = math.hypot(rem.x_m, rem.y_m)
            if distance > cfg.steer_distance_m:
                # Far away: face the target and walk at it; drift becomes a small turn, not a
                # side step that would eat the step budget. A target well off the bow is turned
                # to first (cos^2 takes the forward step to 0 at 90 deg), as the paper's robot did.
                # The final heading comes when near.
                bearing = math.atan2(rem.y_m, rem.x_m)
                forward = min(distance, cfg.limits.forward_m) * max(0.0, math.cos(bearing)) ** 2
                return StepSize(forward, 0.0, bearing * cfg.heading_gain)
            theta = wrap_rad(rem.theta_rad)
            if abs(theta) < cfg.arrive_tolerance_rad:
                theta = 0.0
            return StepSize(rem.x_m, rem.y_m, theta)
        v = self.velocity
        correction = self.heading_error_rad * cfg.heading_gain if index == 0 else 0.0
        # The step's length at the step time it will take (one fixed-point pass: time <-> size).
        t = cfg.step_time_s(StepSize(v.sx_m * t, 2.0 * v.sy_m * t, 2.0 * v.stheta_rad * t))
        return StepSize(v.sx_m * t, 2.0 * v.sy_m * t, 2.0 * v.stheta_rad * t + correction)

    def _plan(self, start_s: float, first_swing: str | None = None, first: bool = False) -> Timeline:
        feet = {"left": self.left, "right": self.right}
        swing = first_swing or self._next_swing
        if first:
            swing = fs.first_swing_side(self._wanted(0, "left", feet["right"], self._walk_target()))
        previous_sx = 0.0 if first else self._last_sx
        steps, feet, terminal = self._plan_steps(feet, swing, start_s, previous_sx, first, self.config.planned_steps)
        return self._timeline(start_s, steps, feet, terminal, self._prev_zmp)

    def _walk_target(self) -> Pose2D | None:
        if self.mode == "target" and self.target_odo is not None:
            return self.target_odo.relative_to(self.world_from_walk)
        return None

    def _timeline(self, start_s: float, steps: list[TimedStep], feet: dict, terminal: bool,
                  initial_zmp: np.ndarray) -> Timeline:
        final = 0.5 * (feet["left"].xy + feet["right"].xy)
        self._planned_serial = self._serial
        return Timeline(start_s, tuple(steps), initial_zmp, terminal, final, self.config.timeline)

    def _plan_steps(self, feet: dict, swing: str, t: float, previous_sx: float, first: bool, count: int,
                    index0: int = 0) -> tuple[list[TimedStep], dict, bool]:
        """Up to `count` steps from `feet`, opening with `swing` at time t: (steps, feet after, terminal)."""
        cfg = self.config
        walk_target = self._walk_target()
        steps: list[TimedStep] = []
        terminal = False
        for i in range(index0, index0 + count):
            support = feet[fs.other_side(swing)]
            wanted = self._wanted(i, swing, support, walk_target)
            quick = self._recovering or self.steps_taken + i < self._recovery_until
            limits = cfg.recovery_limits if quick else cfg.limits
            size, _ = fs.limit_step(wanted, swing, limits, previous_sx)
            previous_sx = size.sx_m
            land = fs.landing(support, swing, size, cfg.limits)
            # Timed by what is asked, not by what this foot may do: a sideways walk's closing step
            # (no side motion of its own) takes as long as the opening one.
            duration = cfg.recovery_step_duration_s if quick else cfg.step_time_s(wanted)
            ds, ss = duration * cfg.double_support_ratio, duration * (1.0 - cfg.double_support_ratio)
            if size.is_zero and self._goal_reached(swing, support, walk_target):
                parallel = land.relative_to(feet[swing])
                if max(abs(parallel.x_m), abs(parallel.y_m)) < 1e-3 and abs(parallel.theta_rad) < 0.01:
                    terminal = True  # already standing square: no closing step needed
                    break
                terminal = True
            step_ds = self._shift_s if (first and i == 0) else ds
            steps.append(TimedStep(fs.Footstep(swing, support, feet[swing], land, size, t), step_ds, ss))
            feet = {**feet, swing: land}
            t += step_ds + ss
            swing = fs.other_side(swing)
            if terminal:
                break
        return steps, feet, terminal

    def _adjust_landing(self, frame: SensorFrame, pitch_reference_rad: float, yaw_rad: float) -> None:
        """During a swing, move its landing by the capture-point error and re-plan the steps after it."""
        cfg = self.config.step_adjust
        if not cfg.enabled:
            return  # nothing else reads the error
        # A recovery from standing starts its walker in the middle of the shove, and the kinematic
        # estimate's bias filter would take the shove's own velocity for a bias: it keeps the inertial one.
        if cfg.estimator == "kinematic" and not self._recovering:
            left, right, _, _, _ = self.timeline.feet_at(self.t_s, self.left, self.right)
            error = self.kinematic_capture.update(frame, {"left": left, "right": right}, yaw_rad,
                                                  self.preview.state[0] + self._com_shift, self.preview.state[1])
        else:
            c, s = math.cos(yaw_rad), math.sin(yaw_rad)
            plan = self.preview.state[2]  # the plan's CoM acceleration, walk frame -> heading frame
            error = self.capture.update(frame, pitch_reference_rad,
                                        np.array([c * plan[0] + s * plan[1], -s * plan[0] + c * plan[1]]))
        self.capture_error = error
        tl = self.timeline
        if not tl.steps:
            return
        current = tl.steps[0]
        if not current.swing_start_s <= self.t_s <= current.end_s:
            return
        if (self.t_s - current.swing_start_s) / current.single_support_s > cfg.latest_phase:
            return
        st = current.step
        if not self._answers_shoves(st):
            return
        nominal = fs.landing(st.support, st.swing_side, st.size, self.config.limits)
        lim = self.config.limits
        sway = min(1.0, math.hypot(st.size.sy_m / lim.side_m, st.size.stheta_rad / lim.turn_rad))
        land = adjusted_landing(nominal, st.support, st.swing_side, error, cfg, sway)
        if float(np.hypot(*(land.xy - st.swing_to.xy))) < cfg.replan_change_m:
            return
        moved = replace(current, step=replace(st, swing_to=land))
        feet = {st.swing_side: land, st.support_side: st.support}
        rest, feet, terminal = self._plan_steps(feet, st.support_side, moved.end_s, st.size.sx_m, False,
                                                self.config.planned_steps - 1, index0=1)
        if tl.terminal and not rest:
            terminal = True
        self.timeline = self._timeline(tl.start_s, [moved, *rest], feet, terminal, tl.initial_zmp_m)
        self.landings_adjusted += 1

    def _answers_shoves(self, step) -> bool:
        """Whether the capture error moves this step's landing and the hips (step_adjust.min_step_forward_m)."""
        return self._recovering or abs(step.size.sx_m) >= self.config.step_adjust.min_step_forward_m

    def _goal_reached(self, swing: str, support: Pose2D, walk_target: Pose2D | None) -> bool:
        if self.stop_requested or self.mode == "velocity":
            return self.stop_requested
        rem = self._wanted(0, swing, support, walk_target)
        return rem.is_zero

    def _reference(self, tl: Timeline, count: int) -> np.ndarray:
        """The next `count` ticks of ZMP reference, computed once per timeline and sliced."""
        if self._ref is None or self._ref[0] is not tl or self.tick - self._ref[1] + count > len(self._ref[2]):
            horizon = count + int(round((tl.end_s - self.t_s) / self.config.dt_s)) + 50
            self._ref = (tl, self.tick, tl.zmp_reference(self.t_s, self.config.dt_s, max(horizon, count)))
        start = self.tick - self._ref[1]
        return self._ref[2][start : start + count]

    @property
    def heading_error_rad(self) -> float:
        return wrap_rad(self.heading_goal_rad - self._measured_heading)

    # --- the tick -------------------------------------------------------------------------------
    def step(self, frame: SensorFrame, odometry: Pose2D) -> WalkOutput:
        cfg = self.config
        self._measured_heading = odometry.theta_rad
        if self.mode == "velocity" and not self.stop_requested:
            self.heading_goal_rad += self.velocity.stheta_rad * cfg.dt_s
        tl = self.timeline
        if tl.steps and self.t_s >= tl.steps[0].end_s:
            done_step = tl.steps[0].step
            if done_step.swing_side == "left":
                self.left = done_step.swing_to
            else:
                self.right = done_step.swing_to
            self.steps_taken += 1
            self._last_sx = done_step.size.sx_m
            self._prev_zmp = zmp_point(done_step.support, done_step.support_side, cfg.timeline)
            # Re-anchor the odometry link on the planned torso, then plan from the new support.
            self.world_from_walk = odometry.compose(self._torso_plan.inverse())
            self._next_swing = done_step.support_side
            if not (tl.terminal and len(tl.steps) == 1) or self._serial != self._planned_serial:
                self.timeline = self._plan(self.t_s)
            else:
                self.timeline = replace(tl, steps=(), start_s=self.t_s, initial_zmp_m=self._prev_zmp)
        elif not tl.steps and (not tl.terminal or self._serial != self._planned_serial):
            # A request during the closing shift: walk on from where the ZMP is now.
            self._prev_zmp = self._reference(tl, 1)[0]
            self.timeline = self._plan(self.t_s)
        ramp = min(1.0, self.t_s / max(self._hold_s + self._shift_s, 1e-6))
        left, right, _, _, _ = self.timeline.feet_at(self.t_s, self.left, self.right)
        heading_rad = left.theta_rad + 0.5 * wrap_rad(right.theta_rad - left.theta_rad)  # before any re-plan
        self._adjust_landing(frame, cfg.torso_pitch_rad * ramp, heading_rad)
        tl = self.timeline
        n = cfg.preview.preview_ticks + 1
        com_xy = self.preview.step(self._reference(tl, n))
        if cfg.step_adjust.enabled and (self._recovering or (tl.steps and self._answers_shoves(tl.steps[0].step))):
            self._com_shift = com_shift(self.capture_error, heading_rad, cfg.step_adjust)
            com_xy = com_xy + self._com_shift
        else:
            self._com_shift = _NO_SHIFT
        left, right, lift_l, lift_r, swinging = tl.feet_at(self.t_s, self.left, self.right)
        height = self.start_height_m + (cfg.torso_height_m - self.start_height_m) * ramp
        yaw = left.theta_rad + 0.5 * wrap_rad(right.theta_rad - left.theta_rad)
        adjust = self.balance.update(frame, swinging)
        rot = _rz(yaw) @ _ry(cfg.torso_pitch_rad * ramp)  # lean in as the torso lowers, no jolt
        foot_l, foot_r = _foot_matrix(left, lift_l), _foot_matrix(right, lift_r)
        for _ in range(cfg.com_iterations):
            com_w = rot @ self.com_offset
            torso = kinematics.transform(rot, (com_xy[0] - com_w[0], com_xy[1] - com_w[1], height))
            inv = kinematics.inverse_transform(torso)
            sol = solve_legs(self.base_pose, inv @ foot_l, inv @ foot_r)
            self.com_offset = self.kin.centre_of_mass(sol.joint_angles_rad)
        self._torso_plan = Pose2D(float(torso[0, 3]), float(torso[1, 3]), yaw)
        q = self.balance.apply(sol.joint_angles_rad, adjust, swinging)
        self.q = q
        support = tl.weight_side(self.t_s)
        self.t_s += cfg.dt_s
        self.tick += 1
        done = tl.terminal and not tl.steps and self.t_s >= tl.end_s + cfg.settle_s
        if done:
            self.active = False
        return WalkOutput(q, swinging, self.steps_taken, done, sol.clamped_joints, support)
