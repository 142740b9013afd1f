"""The motion engine: the one interface between the behavior and the motors.

`step(frame, request) -> (ActuatorCommand, MotionStatus)` once per 10 ms tick. The engine owns
the walk (walk, walk_to, turn, stop), standing, odometry and the dispatch to the keyframed kicks
and get-ups, the fall detector and the head controller. Rules:

* a request is identified by its request_id: a new id starts the motion anew, the same id
  continues it (a `walk` may update its velocities under the same id);
* values beyond the walk's limits are clamped, and the clamped fields are named in the status;
* while falling, lying or getting up, any request but `get_up` is refused (`refused` says why),
  and a refused request is never executed later, half-way or otherwise;
* a fall aborts whatever runs: the protective posture takes over at once.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from robotstadium import nao
from robotstadium.geometry import min_jerk
from robotstadium.motion.engine_requests import RequestLimits, clamp_request, relative_target
from robotstadium.motion.fall_detector import FallDetector, FallDetectorConfig, protective_command
from robotstadium.motion.get_up import GetUp, GetUpConfig
from robotstadium.motion.head_control import HeadConfig, HeadController
from robotstadium.motion.keyframes import KeyframePlayer
from robotstadium.motion.kicks import kick_motion
from robotstadium.motion.odometry import OdometryConfig, OdometryEstimator
from robotstadium.motion.footsteps import Pose2D
from robotstadium.motion.poses import STAND_POSE_RAD
from robotstadium.motion.step_adjust import CapturePointEstimator
from robotstadium.motion.walk import WalkConfig, WalkGenerator
from robotstadium.motion.walk_balance import BalanceConfig, BalanceFeedback
from robotstadium.representations import ActuatorCommand, MotionRequest, MotionStatus, SensorFrame


#: Standing, a shove is met by the ankles: their pitch and roll follow the torso's tilt and its
#: rate, as the walk's feedback does for its stance leg. Measured on 0.1 s pushes in seeded random
#: directions on a standing robot: without it 9 of 36 (15-25 N) and 32 of 60 (20-30 N)
#: toppled, with it 5 of 36 and 25 of 60 (25 N: 10 -> 3 of 20; 20 N and 30 N unchanged).
STAND_BALANCE = BalanceConfig(ankle_pitch_gyro_gain=0.1, ankle_roll_gyro_gain=0.1, hip_roll_gyro_gain=0.0,
                              ankle_pitch_tilt_gain=0.5, ankle_roll_tilt_gain=0.5, max_correction_rad=0.25,
                              tilt_filter_s=0.02)


_FULL_STIFFNESS = np.ones(nao.JOINT_COUNT)
_FULL_STIFFNESS.setflags(write=False)  # shared by every command (commands' arrays are never mutated)


@dataclass(frozen=True)
class EngineConfig:
    walk: WalkConfig = field(default_factory=WalkConfig)
    odometry: OdometryConfig = field(default_factory=OdometryConfig)
    fall: FallDetectorConfig = field(default_factory=FallDetectorConfig)
    get_up: GetUpConfig = field(default_factory=GetUpConfig)
    head: HeadConfig = field(default_factory=HeadConfig)
    requests: RequestLimits | None = None  # None: what the walk configuration can do
    stand_transition_s: float = 0.6  # from wherever the joints are to the stand pose
    #: standing, both ankles lean the body forwards by this (negative ankle pitch tips the shins
    #: forwards): the stand pose's centre of mass is 1.2 cm behind the soles' centre, which left
    #: less room for a shove backwards than forwards
    stand_lean_rad: float = 0.0
    #: standing, a capture point this far out (m, forward/backward and sideways) is more than the
    #: ankles hold: the walk takes a recovery step towards it (None: never)
    stand_step_threshold_m: tuple[float, float] | None = (0.05, 0.04)
    stand_step_gain: float = 1.0  # the step's target per metre of capture-point error
    #: gyro and tilt feedback on both ankles while standing (None: the stand pose alone)
    stand_balance: BalanceConfig | None = STAND_BALANCE
    detect_falls: bool = True


class MotionEngine:
    def __init__(self, config: EngineConfig = EngineConfig()) -> None:
        self.config = config
        self.walker = WalkGenerator(config.walk)
        self._stand_balance = BalanceFeedback(config.stand_balance, config.walk.dt_s) if config.stand_balance else None
        self.odometry = OdometryEstimator(config.odometry)
        self.fall = FallDetector(config.fall)
        self.head = HeadController(config.head)
        self.get_up = GetUp(config.get_up)
        self.limits = config.requests or RequestLimits.from_walk(config.walk)
        self._stand_settled = False
        self._stand_pose = np.array(STAND_POSE_RAD, dtype=float)
        for name in ("LAnklePitch", "RAnklePitch"):
            self._stand_pose[nao.JOINT_INDEX[name]] -= config.stand_lean_rad

    def reset(self, frame: SensorFrame) -> None:
        self.odometry.reset(frame)
        self.fall.reset()
        self.head = HeadController(self.config.head)
        self.walker.active = False
        self.motion = "stand"
        self.request_id: int | None = None
        self.done = True
        self.refused: str | None = None
        self.clamped: tuple[str, ...] = ()
        self._pending: MotionRequest | None = None  # a kick waiting for the walk to stop
        #: a get-up asked for while the robot was still falling: it starts once the robot lies (it
        #: used to be answered "done, already up", and a caller that repeats its request id, as
        #: the team player does, then left the robot lying until the referee removed it)
        self._get_up_when_lying = False
        self._kick: KeyframePlayer | None = None
        self._walk_request: MotionRequest | None = None
        self._last_q: np.ndarray | None = None
        self._begin_stand(frame)
        self.recovery_steps = 0

    # --- motions ----------------------------------------------------------------------------------
    def _begin_stand(self, frame: SensorFrame) -> None:
        self.motion = "stand"
        # From the last command, not the measured angles: those sag under load, and starting
        # from them would make the servos jump by the sag at once.
        start = self._last_q if self._last_q is not None else frame.joint_angles_rad
        self._stand_from = np.array(start, dtype=float)
        self._stand_start_s = frame.time_s
        self._stand_capture = CapturePointEstimator(self.config.walk.step_adjust, 0.26, self.config.walk.dt_s)
        if self._stand_balance is not None:
            self._stand_balance.reset()

    def _stand_targets(self, frame: SensorFrame) -> np.ndarray:
        s = min_jerk((frame.time_s - self._stand_start_s) / self.config.stand_transition_s)
        q = self._stand_from + (self._stand_pose - self._stand_from) * s
        if self._stand_balance is None:
            return q
        return self._stand_balance.apply(q, self._stand_balance.update(frame, None), None)

    def _start_walk(self, frame: SensorFrame, request: MotionRequest) -> None:
        if not self.walker.active:
            self.walker.start(frame.joint_angles_rad, self.odometry.pose)
        else:
            self.walker.end_recovery()
        self.motion = "walk"
        self._walk_request = request
        if request.kind == "walk":
            self.walker.set_velocity(request.vx_mps, request.vy_mps, request.vtheta_radps)
        else:
            self.walker.set_target(relative_target(self.odometry.pose, request))

    def _start_kick(self, frame: SensorFrame, request: MotionRequest) -> None:
        self._kick = KeyframePlayer(kick_motion(request.kick_foot, request.kick_style), frame)
        self.motion = f"kick_{request.kick_style}_{request.kick_foot}"

    def _recovery_step(self, frame: SensorFrame) -> bool:
        """Standing and shoved beyond what the ankles hold: a step towards the capture point."""
        cfg = self.config
        error = self._stand_capture.update(frame, 0.0, np.zeros(2))
        if cfg.stand_step_threshold_m is None or not self._stand_settled or self._pending is not None:
            return False
        fwd, side = cfg.stand_step_threshold_m
        if abs(error.forward_m) < fwd and abs(error.left_m) < side:
            return False
        self.walker.start(frame.joint_angles_rad, self.odometry.pose, hurry=True)
        target = Pose2D(cfg.stand_step_gain * error.forward_m, cfg.stand_step_gain * error.left_m)
        self.walker.set_target(self.odometry.pose.compose(target))
        self.motion = "walk"
        self._walk_request = None  # nobody asked: when it is over the robot stands again
        self.recovery_steps += 1
        return True

    # --- requests ---------------------------------------------------------------------------------
    def _accept(self, frame: SensorFrame, request: MotionRequest, fallen: str) -> None:
        self.request_id, self.refused, self.clamped = request.request_id, None, ()
        busy = fallen != "upright" or self.motion.startswith("get_up") or self.motion in ("falling", "fallen")
        if busy and request.kind != "get_up":
            self.refused = f"refused: robot is {fallen if fallen != 'upright' else self.motion}"
            return
        request, self.clamped, problem = clamp_request(request, self.limits)
        if problem:
            self.refused = problem
            return
        self.done = False
        self._pending = None
        kind = request.kind
        if kind == "get_up":
            if fallen in ("fallen_front", "fallen_back"):
                self._start_get_up(frame, fallen)
            elif fallen == "falling":
                self._get_up_when_lying = True
            else:
                self.done = True  # already up
        elif kind in ("walk", "walk_to", "turn"):
            if self.motion.startswith("kick"):
                self._pending = request  # a kick finishes first
            else:
                self._start_walk(frame, request)
        elif kind == "kick":
            if self.motion == "walk":
                self.walker.stop()
                self._pending = request
            elif not self.motion.startswith("kick"):
                self._start_kick(frame, request)
        elif kind in ("stop", "stand"):
            if self.motion == "walk":
                self.walker.stop()
            elif not self.motion.startswith("kick"):
                self._begin_stand(frame)

    def _start_get_up(self, frame: SensorFrame, fallen: str) -> None:
        self.get_up.start(frame, fallen)
        self.motion = f"get_up_{fallen.removeprefix('fallen_')}"

    def _update_walk_request(self, request: MotionRequest) -> None:
        """The same `walk` request id with new velocities steers the running walk."""
        old = self._walk_request
        if self.motion != "walk" or request.kind != "walk" or old is None:
            return
        if (old.vx_mps, old.vy_mps, old.vtheta_radps) != (request.vx_mps, request.vy_mps, request.vtheta_radps):
            request, self.clamped, problem = clamp_request(request, self.limits)
            if not problem:
                self._walk_request = request
                self.walker.set_velocity(request.vx_mps, request.vy_mps, request.vtheta_radps)

    # --- the tick ---------------------------------------------------------------------------------
    def step(self, frame: SensorFrame, request: MotionRequest) -> tuple[ActuatorCommand, MotionStatus]:
        fallen = self.fall.update(frame) if self.config.detect_falls else "upright"
        if fallen != "upright" and not self.motion.startswith("get_up"):
            if self.motion not in ("falling", "fallen"):
                self.walker.active = False
                self._kick, self._pending, self.done = None, None, False
            self.motion = "falling" if fallen == "falling" else "fallen"
        elif fallen == "upright" and self.motion in ("falling", "fallen"):
            # upright again without a get-up (a stumble caught, or the referee stood it up): stand
            self._begin_stand(frame)
        if request.request_id != self.request_id:
            self._get_up_when_lying = False  # a new request replaces a waiting get-up
            self._accept(frame, request, fallen)
        elif self._get_up_when_lying and fallen != "falling":
            self._get_up_when_lying = False
            if fallen == "upright":
                self.done = True  # the fall was caught: already up
            else:
                self._start_get_up(frame, fallen)
        elif self.refused is None:
            self._update_walk_request(request)
        support = None
        stiffness = _FULL_STIFFNESS
        head_free = True
        if self.motion in ("falling", "fallen"):
            cmd = protective_command(frame)
            q, stiffness, head_free = cmd.joint_targets_rad, cmd.stiffness, False
        elif self.motion.startswith("get_up"):
            cmd = self.get_up.step(frame, fallen)
            q, stiffness, head_free = cmd.joint_targets_rad, cmd.stiffness, False
            if self.get_up.finished:
                self.done = self.get_up.succeeded
                self.odometry.reset(frame, self.odometry.pose)
                self._begin_stand(frame)
        elif self.motion == "walk":
            out = self.walker.step(frame, self.odometry.pose)
            q = out.joint_targets_rad
            support = out.support_side
            if out.done:
                self._walk_request = None
                self._begin_stand(frame)
                if self._pending is not None and self._pending.kind == "kick":
                    self._start_kick(frame, self._pending)
                    self._pending = None
                else:
                    self.done = True
        elif self.motion.startswith("kick") and self._kick is not None:
            cmd = self._kick.step(frame)
            q, stiffness = cmd.joint_targets_rad, cmd.stiffness
            support = "left" if self.motion.endswith("right") else "right"
            if self._kick.done(frame.time_s):
                self._kick = None
                self._begin_stand(frame)
                if self._pending is not None:
                    self._start_walk(frame, self._pending)
                    self._pending = None
                else:
                    self.done = True
        else:
            q = self._stand_targets(frame)
            if self._recovery_step(frame):
                q = self.walker.step(frame, self.odometry.pose).joint_targets_rad
        self._stand_settled = self.motion == "stand" and frame.time_s - self._stand_start_s >= self.config.stand_transition_s
        if self.motion == "stand" and self._walk_request is None and self._pending is None and self.refused is None:
            self.done = self.done or self._stand_settled
        yaw, pitch, sweep = self.head.step(frame, request.head, frame.time_s)
        if head_free:
            q = self.head.apply(q, yaw, pitch)
        self._last_q = q
        odo = self.odometry.update(frame, support)
        status = MotionStatus(
            motion=self.motion, done=self.done, fallen=fallen, odometry=odo, request_id=request.request_id,
            refused=self.refused, clamped=self.clamped, head_yaw_rad=yaw, head_pitch_rad=pitch, sweep_index=sweep,
        )
        return ActuatorCommand(nao.clamp_to_limits(q), stiffness), status
