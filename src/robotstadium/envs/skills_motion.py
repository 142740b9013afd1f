"""The player's motion layer, played through NaoSoccer-v0's skills action instead of the motors.

`FsmPolicy` runs the real player (perception, localization, the automaton) and puts this object
where the player keeps its MotionEngine: the automaton's MotionRequest becomes a skills action,
and the MotionStatus the automaton reads is rebuilt from the observation (the `motion` state and
the `odometry`) and from the request itself:

* walk: the velocities, as fractions of the walk's limits;
* stand / stop: no walk; done once the robot has stood still for the engine's stand transition;
* walk_to / turn (the paper's gait to a relative target): steered every step towards the target
  carried by the observed odometry (`_target_velocities`); done when every axis is within
  AXIS_TOLERANCE (or went past it) and the robot stands;
* kick: held until the observation shows the kick ran and ended;
* get_up: nothing to do, the environment gets the robot up; done when it is up.

The head: the engine's head controller runs here (sweeps, ball tracking) and its targets become
the head action.
"""

from __future__ import annotations

import math

import numpy as np

from robotstadium import nao
from robotstadium.behavior.walk_control import WalkControlConfig, walk_velocities
from robotstadium.envs.observations import MOTION_STATES
from robotstadium.envs.skills import KICKS, encode_head, encode_walk, walk_limits
from robotstadium.motion.engine import EngineConfig
from robotstadium.motion.footsteps import Pose2D
from robotstadium.motion.head_control import HeadController
from robotstadium.representations import ActuatorCommand, MotionRequest, MotionStatus, Odometry, SensorFrame
from robotstadium.geometry import wrap_rad

#: per axis (x m, y m, theta rad): a walk_to this near its target on an axis has arrived there
AXIS_TOLERANCE = (0.012, 0.012, math.radians(3.0))
DECISION_FILTER = 0.3  # of the offset's change taken per decision (about a step's averaging at 0.1 s)
#: slowest approach: forward, backward, sideways (m/s), turn (rad/s), in absolute units: a quarter of the 8 cm / 0.36 s
#: walk's limits, where it was tuned (20/20 goals); a fraction of a faster walk's overshoots
MIN_SPEEDS = (0.25 * 0.08 / 0.36, 0.25 * 0.05 / 0.36, 0.25 * 0.03 / 0.72, 0.25 * math.radians(20.0) / 0.72)
#: the relative walk steered by velocities: the behavior's controller, slower near the target
#: (the walk answers a new velocity only at its next step, 0.36 s later)
TARGET_WALK = WalkControlConfig(position_gain_per_s=1.0, turn_gain_per_s=0.8, slow_down_within_m=0.3)
_IDLE = ActuatorCommand(np.zeros(nao.JOINT_COUNT), np.zeros(nao.JOINT_COUNT), ())


class SkillsMotion:
    """Stands in for `MotionEngine`: `reset(frame)`, `step(frame, request) -> (command, status)`;
    `observe(obs, time_s)` before each player tick; `action` afterwards."""

    def __init__(self, engine: EngineConfig = EngineConfig()) -> None:
        self.engine_config = engine
        self.limits = walk_limits(engine)
        self.head = HeadController(engine.head)
        self.request = MotionRequest("stand", request_id=-1)
        self.state = "stand"
        self.odometry = Odometry()
        self._heading_obs: float | None = None
        self._lying = "fallen_back"
        self._stand_since_s = 0.0
        self._request_s = 0.0
        self._kick_seen = False
        self._target: Pose2D | None = None
        self._axes: list[bool] | None = None  # per axis x, y, theta: still walking towards the target
        self._filtered: np.ndarray | None = None
        self._head = (0.0, 0.0, 0)
        self.action = self._action(0.0, 0.0, 0.0, "none", "CameraTop")

    def reset(self, frame: SensorFrame) -> None:
        self.head = HeadController(self.engine_config.head)

    # --- what the robot knows of its motion, from the observation ----------------------------------
    def observe(self, obs: dict, time_s: float) -> MotionStatus:
        state = MOTION_STATES[int(obs["motion"])]
        x, y, heading = (float(v) for v in obs["odometry"])
        if self._heading_obs is None:
            theta = heading
        else:  # the observation wraps the heading; the automaton carries angles across turns
            theta = self.odometry.theta_rad + wrap_rad(heading - self._heading_obs)
        self._heading_obs = heading
        self.odometry = Odometry(x, y, theta)
        if state != "stand" or self.state != "stand":
            self._stand_since_s = time_s
        if state in ("fallen_front", "fallen_back"):
            self._lying = state
        self.state = state
        self._kick_seen |= state == "kick"
        return self.status(time_s)

    def _done(self, time_s: float) -> bool:
        kind, state = self.request.kind, self.state
        settled = state == "stand" and time_s - max(self._stand_since_s, self._request_s) >= \
            self.engine_config.stand_transition_s - 1e-9
        if kind in ("stand", "stop"):
            return settled
        if kind == "kick":
            return self._kick_seen and state == "stand"
        if kind == "get_up":
            return state in ("stand", "walk")
        if kind in ("walk_to", "turn"):
            return self._arrived() and state == "stand"
        return False  # a velocity walk goes on until another request

    def status(self, time_s: float) -> MotionStatus:
        state = self.state
        fallen = {"falling": "falling", "fallen_front": "fallen_front", "fallen_back": "fallen_back",
                  "getting_up": self._lying}.get(state, "upright")
        motion = {"kick": f"kick_{self.request.kick_style}_{self.request.kick_foot}", "fallen_front": "fallen",
                  "fallen_back": "fallen", "getting_up": f"get_up_{self._lying.removeprefix('fallen_')}"}.get(state, state)
        refused = None
        if fallen != "upright" and self.request.kind != "get_up":
            refused = f"refused: robot is {fallen}"
        yaw, pitch, sweep = self._head
        return MotionStatus(motion=motion, done=self._done(time_s), fallen=fallen, odometry=self.odometry,
                            request_id=self.request.request_id, refused=refused, head_yaw_rad=yaw,
                            head_pitch_rad=pitch, sweep_index=sweep)

    # --- the player's request -> the skills action --------------------------------------------------
    def _remaining(self) -> Pose2D:
        here = Pose2D(self.odometry.x_m, self.odometry.y_m, self.odometry.theta_rad)
        rem = self._target.relative_to(here)
        return Pose2D(rem.x_m, rem.y_m, wrap_rad(rem.theta_rad))

    def _arrived(self) -> bool:
        return self._axes is not None and not any(self._axes)

    def _target_velocities(self) -> tuple[float, float, float]:
        """Towards the walk_to / turn target. The odometry sways by centimetres with every step,
        so the remaining offset is low-passed over about a step, and an axis that has arrived or
        overshot stops for good: steered on the raw offset, the side steps swapped direction
        every few steps and the robot fell."""
        r = self._remaining()
        rem = np.array([r.x_m, r.y_m, r.theta_rad])
        if self._filtered is None:
            self._filtered = rem
        else:
            self._filtered = self._filtered + (rem - self._filtered) * min(1.0, DECISION_FILTER)
        if self._axes is None:
            self._signs = np.sign(rem)
            self._axes = [bool(abs(rem[i]) > AXIS_TOLERANCE[i]) for i in range(3)]
        f = self._filtered
        for i in range(3):
            if self._axes[i] and (np.sign(f[i]) != self._signs[i] or abs(f[i]) < AXIS_TOLERANCE[i]):
                self._axes[i] = False
        distance = math.hypot(f[0], f[1])
        if distance > TARGET_WALK.face_target_beyond_m:  # far: face it and walk (the cruise)
            return walk_velocities((float(f[0]), float(f[1])), None, TARGET_WALK)
        c = TARGET_WALK
        gains = (c.position_gain_per_s, c.position_gain_per_s, c.turn_gain_per_s)
        forward = self.limits.max_forward_mps if f[0] >= 0 else self.limits.max_backward_mps
        top = (min(forward, c.max_vx_mps), min(self.limits.max_side_mps, c.max_vy_mps),
               min(self.limits.max_turn_radps, c.max_vtheta_radps))
        v = [0.0, 0.0, 0.0]
        for i in range(3):
            if self._axes[i]:
                # at least MIN_SPEEDS: a crawl near the target never arrives
                slowest = MIN_SPEEDS[i + 1 if i or f[0] < 0 else 0]
                speed = min(top[i], max(slowest, gains[i] * abs(float(f[i]))))
                v[i] = math.copysign(speed, float(f[i]))
        return v[0], v[1], v[2]

    def _action(self, vx: float, vy: float, vtheta: float, kick: str, camera: str) -> dict:
        yaw, pitch, _ = self._head
        return {"walk": encode_walk(vx, vy, vtheta, self.limits), "head": encode_head(yaw, pitch),
                "camera": nao.CAMERA_NAMES.index(camera), "kick": KICKS.index(kick)}

    def step(self, frame: SensorFrame, request: MotionRequest) -> tuple[ActuatorCommand, MotionStatus]:
        t = frame.time_s
        if request.request_id != self.request.request_id:
            self._request_s, self._kick_seen, self._target = t, False, None
            self._axes, self._filtered = None, None
            here = Pose2D(self.odometry.x_m, self.odometry.y_m, self.odometry.theta_rad)
            if request.kind == "walk_to":
                self._target = here.compose(Pose2D(request.dx_m, request.dy_m, request.dtheta_rad))
            elif request.kind == "turn":
                self._target = here.compose(Pose2D(0.0, 0.0, request.dtheta_rad))
        self.request = request
        self._head = self.head.step(frame, request.head, t)
        vx = vy = vtheta = 0.0
        kick = "none"
        if request.kind == "walk":
            vx, vy, vtheta = request.vx_mps, request.vy_mps, request.vtheta_radps
        elif request.kind in ("walk_to", "turn") and not self._arrived():
            vx, vy, vtheta = self._target_velocities()
        elif request.kind == "kick" and not (self._kick_seen and self.state == "stand"):
            kick = request.kick_foot if request.kick_style == "forward" else f"side_{request.kick_foot}"
        self.action = self._action(vx, vy, vtheta, kick, request.head.camera)
        return _IDLE, self.status(t)


__all__ = ["SkillsMotion", "AXIS_TOLERANCE", "TARGET_WALK"]
