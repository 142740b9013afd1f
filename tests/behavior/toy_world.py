"""TEST DOUBLE ONLY: a kinematic toy world for testing the behavior in isolation.

Not the stadium and not a simulation of the Nao: the robot is a point with a heading that moves
exactly as the requested walk velocities say, the head jumps to its targets, a kick sends the ball
off when it lies in front of the kicking foot, and "perception" is an oracle that reports what lies
inside an idealised camera's field of view. It exists so that the behavior's decisions can be
tested fast and deterministically, without physics, rendering or vision.
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass, field

from robotstadium import nao
from robotstadium.behavior.geometry import field_to_robot, robot_to_field, wrap_rad
from robotstadium.behavior.inputs import BehaviorInputs
from robotstadium.field import DEFAULT_FIELD, FieldConfig
from robotstadium.representations import (BallEstimate, BallPercept, GoalPostPercept, HeadRequest, MotionRequest,
                                          MotionStatus, Odometry, Percepts, RobotPose)

HFOV = nao.CAMERA_HFOV_RAD
VFOV = nao.vertical_fov_rad()
SWEEP_YAWS = tuple(max(-2.085, min(2.085, math.radians(-120 + 40 * i))) for i in range(7))


@dataclass(frozen=True)
class ToyConfig:
    dt_s: float = 0.01
    frame_every_ticks: int = 3  # about 30 frames per second
    camera_height_m: float = 0.5
    turn_rate_radps: float = 0.8
    walk_to_speed_mps: float = 0.08
    #: farther than this from its target a walk_to walks at full stride, as the real walk does
    walk_to_stride_beyond_m: float = 0.4
    walk_to_stride_mps: float = 0.25
    sweep_dwell_s: float = 0.25
    kick_duration_s: float = 0.8
    kick_distance_m: float = 2.5
    get_up_duration_s: float = 2.0
    ball_view_range_m: float = 5.0
    ball_deceleration_mps2: float = 0.6
    body_radius_m: float = 0.12  # the ball cannot enter this circle around the torso
    pose_valid: bool = True  # False: the world model gives no pose, E2 must triangulate
    cameras: tuple[str, ...] = ("CameraTop", "CameraBottom")  # what the "player" delivers
    #: Gaussian noise (std) on the ball percept, relative to its distance, and on the pose
    ball_noise_rel: float = 0.0
    pose_noise_m: float = 0.0
    pose_noise_rad: float = 0.0
    seed: int = 0
    #: a ball filter fed with a wrong pose: its field position is off by this much
    ball_estimate_bias_m: tuple[float, float] = (0.0, 0.0)


@dataclass
class KickRecord:
    time_s: float
    foot: str
    style: str
    robot: RobotPose
    ball_before: tuple[float, float]
    hit: bool


@dataclass
class ToyWorld:
    """TEST DOUBLE: integrates MotionRequests kinematically and answers with oracle inputs."""

    robot: RobotPose
    ball: tuple[float, float]
    config: ToyConfig = field(default_factory=ToyConfig)
    field_map: FieldConfig = DEFAULT_FIELD
    attack_colour: str = "yellow"
    time_s: float = 0.0
    head_yaw: float = 0.0
    head_pitch: float = 0.0
    camera: str = "CameraTop"
    ball_velocity: tuple[float, float] = (0.0, 0.0)
    ball_hidden: bool = False
    #: (x, y, radius) of a circle inside which no goal post is ever seen (the posts one behind
    #: the other, say); None: none
    post_blind_spot: tuple[float, float, float] | None = None
    fallen: str = "upright"
    kicks: list[KickRecord] = field(default_factory=list)
    goal: str | None = None
    blocks: int = 0  # shots stopped by the robot's body
    ball_last_seen_s: float = -math.inf
    _tick: int = 0
    _request_id: int = -1
    _kind: str = ""
    _started_s: float = 0.0
    _done: bool = True
    _turned: float = 0.0
    _walk_to_target: tuple[float, float, float] = (0.0, 0.0, 0.0)
    _head_kind: str = ""
    _sweep_index: int = 0
    _sweep_slot: int = 0
    _sweep_dir: int = 1
    _sweep_since: float = 0.0
    _track_time: float | None = None
    _odometry: Odometry = field(default_factory=Odometry)
    _rng: random.Random = field(default_factory=random.Random)

    def __post_init__(self) -> None:
        self._rng.seed(self.config.seed)

    # --- the oracle senses ---------------------------------------------------------------------
    def _camera_tilt(self) -> float:
        return self.head_pitch + nao.CAMERA_TILT_RAD[self.camera]

    def _in_view(self, bearing: float, depression_low: float, depression_high: float) -> bool:
        if abs(wrap_rad(bearing - self.head_yaw)) > HFOV / 2:
            return False
        tilt = self._camera_tilt()
        return depression_low <= tilt + VFOV / 2 and depression_high >= tilt - VFOV / 2

    def _image_x(self, bearing: float) -> float:
        w = nao.CAMERA_WIDTH_PX
        return (w - 1) / 2 - math.tan(wrap_rad(bearing - self.head_yaw)) / math.tan(HFOV / 2) * w / 2

    def _percepts(self) -> Percepts:
        h = self.config.camera_height_m
        posts = []
        blind = self.post_blind_spot
        in_blind_spot = blind is not None and math.hypot(self.robot.x_m - blind[0], self.robot.y_m - blind[1]) < blind[2]
        for colour in () if in_blind_spot else ("yellow", "blue"):
            for side, (px, py) in self.field_map.goal_posts(colour).items():
                x, y = field_to_robot(self.robot, px, py)
                d, b = math.hypot(x, y), math.atan2(y, x)
                # the paper's scan band is the image centre row: it must cross the post
                centre = self._camera_tilt()
                if self.camera == "CameraTop" and abs(wrap_rad(b - self.head_yaw)) < HFOV / 2 \
                        and -math.atan2(0.9 - h, d) <= centre <= math.atan2(h, d):
                    posts.append(GoalPostPercept(colour, side, b, self._image_x(b), d, self.head_yaw, self.head_pitch))
        ball = None
        bx, by = field_to_robot(self.robot, *self.ball)
        d, b = math.hypot(bx, by), math.atan2(by, bx)
        dep = math.atan2(h, d)
        if not self.ball_hidden and d < self.config.ball_view_range_m and self._in_view(b, dep, dep):
            hh = nao.CAMERA_HEIGHT_PX
            y_px = (hh - 1) / 2 + math.tan(dep - self._camera_tilt()) / math.tan(VFOV / 2) * hh / 2
            noise = self.config.ball_noise_rel * d
            bx, by = bx + self._rng.gauss(0.0, noise), by + self._rng.gauss(0.0, noise)
            ball = BallPercept(bx, by, self._image_x(b), y_px, 3.0, b)
            self.ball_last_seen_s = self.time_s
        return Percepts(self.time_s, self.camera, tuple(posts), (), ball, self.head_yaw, self.head_pitch)

    def status(self) -> MotionStatus:
        return MotionStatus(motion=self._kind or "stand", done=self._done, fallen=self.fallen,
                            odometry=self._odometry, request_id=self._request_id, head_yaw_rad=self.head_yaw,
                            head_pitch_rad=self.head_pitch, sweep_index=self._sweep_index)

    def inputs(self) -> BehaviorInputs:
        frame = self._percepts() if self._tick % self.config.frame_every_ticks == 0 else None
        c, g = self.config, self._rng.gauss
        pose = RobotPose(self.robot.x_m + g(0.0, c.pose_noise_m), self.robot.y_m + g(0.0, c.pose_noise_m),
                         self.robot.theta_rad + g(0.0, c.pose_noise_rad), 0.05, 0.03, True) \
            if c.pose_valid else RobotPose(0.0, 0.0, 0.0)
        seen = self.ball_last_seen_s > -math.inf
        bias_x, bias_y = c.ball_estimate_bias_m
        estimate = BallEstimate(self.ball[0] + bias_x, self.ball[1] + bias_y, *self.ball_velocity, 0.05,
                                self.ball_last_seen_s, seen)
        return BehaviorInputs(self.time_s, frame, pose, estimate, self.status(), self.attack_colour)

    # --- the world moves -----------------------------------------------------------------------
    def knock_down(self, side: str = "fallen_front") -> None:
        self.fallen, self._done = side, False

    def _move_robot(self, dx: float, dy: float, dtheta: float) -> None:
        x, y = robot_to_field(self.robot, dx, dy)
        self.robot = RobotPose(x, y, wrap_rad(self.robot.theta_rad + dtheta))
        o = self._odometry
        ox, oy = robot_to_field(RobotPose(o.x_m, o.y_m, o.theta_rad), dx, dy)
        self._odometry = Odometry(ox, oy, o.theta_rad + dtheta)

    def _head(self, request: HeadRequest) -> None:
        self.camera = request.camera if request.camera in self.config.cameras else self.config.cameras[0]
        if request.kind != self._head_kind:
            self._head_kind = request.kind
            if request.kind == "sweep":
                self._sweep_index, self._sweep_slot, self._sweep_dir, self._sweep_since = 0, 0, 1, self.time_s
        if request.kind == "fixed":
            self.head_yaw, self.head_pitch = request.yaw_rad, request.pitch_rad
        elif request.kind == "sweep":
            level = (self._sweep_index // len(SWEEP_YAWS)) % 2
            self.head_yaw = SWEEP_YAWS[self._sweep_slot]
            step = math.radians(30) if request.sweep_elevation_step_rad is None else request.sweep_elevation_step_rad
            self.head_pitch = min(max(request.pitch_rad + level * step, math.radians(-38.5)), math.radians(29.5))
            if self.time_s - self._sweep_since >= self.config.sweep_dwell_s:
                self._sweep_index += 1
                self._sweep_since = self.time_s
                nxt = self._sweep_slot + self._sweep_dir
                if 0 <= nxt < len(SWEEP_YAWS):
                    self._sweep_slot = nxt
                else:
                    self._sweep_dir = -self._sweep_dir
        elif request.kind == "track" and request.target_image_time_s != self._track_time:
            self._track_time = request.target_image_time_s
            self.head_yaw -= math.atan(request.target_image_x * math.tan(HFOV / 2))
            self.head_pitch += math.atan(request.target_image_y * math.tan(VFOV / 2))
        self.head_yaw = max(-2.085, min(2.085, self.head_yaw))
        self.head_pitch = max(-0.672, min(0.515, self.head_pitch))

    def _kick(self, request: MotionRequest) -> None:
        bx, by = field_to_robot(self.robot, *self.ball)
        if request.kick_style == "side":
            hit = 0.0 <= bx <= 0.2 and abs(by) < 0.08
            direction = self.robot.theta_rad + (math.pi / 2 if request.kick_foot == "right" else -math.pi / 2)
        else:
            foot_y = 0.05 if request.kick_foot == "left" else -0.05
            hit = 0.08 <= bx <= 0.26 and abs(by - foot_y) < 0.06
            direction = self.robot.theta_rad
        self.kicks.append(KickRecord(self.time_s, request.kick_foot, request.kick_style, self.robot, self.ball, hit))
        if hit:
            speed = math.sqrt(2 * self.config.ball_deceleration_mps2 * self.config.kick_distance_m)
            self.ball_velocity = (speed * math.cos(direction), speed * math.sin(direction))

    def _body(self, request: MotionRequest) -> None:
        dt = self.config.dt_s
        if request.request_id != self._request_id:
            self._request_id, self._kind, self._started_s = request.request_id, request.kind, self.time_s
            self._done, self._turned = request.kind in ("stand", "stop"), 0.0
        elapsed = self.time_s - self._started_s
        if self.fallen != "upright" and request.kind != "get_up":
            return
        if request.kind == "walk":
            self._move_robot(request.vx_mps * dt, request.vy_mps * dt, request.vtheta_radps * dt)
        elif request.kind == "walk_to" and not self._done:
            if elapsed == 0.0:  # the target is fixed in the odometry frame when the request starts
                o = self._odometry
                tx, ty = robot_to_field(RobotPose(o.x_m, o.y_m, o.theta_rad), request.dx_m, request.dy_m)
                self._walk_to_target = (tx, ty, o.theta_rad + request.dtheta_rad)
            o = self._odometry
            tx, ty, tth = self._walk_to_target
            rx, ry = field_to_robot(RobotPose(o.x_m, o.y_m, o.theta_rad), tx, ty)
            rth = wrap_rad(tth - o.theta_rad)
            dist = math.hypot(rx, ry)
            speed = self.config.walk_to_stride_mps if dist > self.config.walk_to_stride_beyond_m else self.config.walk_to_speed_mps
            step = min(dist, speed * dt)
            turn = math.copysign(min(abs(rth), self.config.turn_rate_radps * dt), rth)
            self._move_robot(rx / dist * step if dist > 1e-9 else 0.0, ry / dist * step if dist > 1e-9 else 0.0, turn)
            self._done = dist < 0.005 and abs(rth) < 0.01
        elif request.kind == "turn" and not self._done:
            step = math.copysign(min(self.config.turn_rate_radps * dt, abs(request.dtheta_rad) - self._turned),
                                 request.dtheta_rad)
            self._move_robot(0.0, 0.0, step)
            self._turned += abs(step)
            self._done = self._turned >= abs(request.dtheta_rad) - 1e-9
        elif request.kind == "kick" and not self._done:
            if elapsed >= self.config.kick_duration_s / 2 and not any(k.time_s >= self._started_s for k in self.kicks):
                self._kick(request)
            self._done = elapsed >= self.config.kick_duration_s
        elif request.kind == "get_up" and not self._done:
            if self.fallen == "upright" or elapsed >= self.config.get_up_duration_s:
                self.fallen, self._done = "upright", True

    def _move_ball(self) -> None:
        dt = self.config.dt_s
        vx, vy = self.ball_velocity
        speed = math.hypot(vx, vy)
        if speed > 0:
            slower = max(0.0, speed - self.config.ball_deceleration_mps2 * dt) / speed
            self.ball = (self.ball[0] + vx * dt, self.ball[1] + vy * dt)
            self.ball_velocity = (vx * slower, vy * slower)
        bx, by = field_to_robot(self.robot, *self.ball)
        d = math.hypot(bx, by)
        if 1e-9 < d < self.config.body_radius_m:  # walked into, or shot at: stopped at the body's circle
            self.ball = robot_to_field(self.robot, bx / d * self.config.body_radius_m, by / d * self.config.body_radius_m)
            if math.hypot(*self.ball_velocity) > 0.3:
                self.blocks += 1
            self.ball_velocity = (0.0, 0.0)
        half = self.field_map.half_length_m
        if self.goal is None and abs(self.ball[0]) > half and abs(self.ball[1]) < self.field_map.goal_inner_width_m / 2:
            self.goal = "yellow" if self.ball[0] > 0 else "blue"

    def apply(self, request: MotionRequest) -> None:
        self._head(request.head)
        self._body(request)
        self._move_ball()
        self.time_s += self.config.dt_s
        self._tick += 1


def run(world: ToyWorld, behavior, until, max_time_s: float = 60.0) -> list[tuple[float, str, MotionRequest]]:
    """Step behavior and world together until `until(world, behavior)` or the time limit."""
    trace = []
    while world.time_s < max_time_s and not until(world, behavior):
        request, _ = behavior.step(world.inputs())
        trace.append((world.time_s, behavior.state, request))
        world.apply(request)
    return trace
