"""Representations: the plain, frozen data that flows between the stages.

camera image -> Percepts -> (RobotPose, BallEstimate) -> behavior -> MotionRequest -> ActuatorCommand

`SensorFrame` and `ActuatorCommand` are the whole boundary between robot and world (SPEC section 5):
the player reads the first and writes the second, nothing else. Joint arrays are always in
`robotstadium.nao.JOINT_NAMES` order. Arrays inside frozen dataclasses are never mutated.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Literal, Mapping

import numpy as np

from robotstadium import nao

FallState = Literal["upright", "fallen_front", "fallen_back", "falling"]


# --- the robot/world boundary ------------------------------------------------------------------
@dataclass(frozen=True, eq=False)
class CameraImage:
    camera: str  # "CameraTop" or "CameraBottom"
    pixels_rgb: np.ndarray  # (height, width, 3) uint8
    time_s: float
    #: the joint angles at the moment the image was taken (the camera pose is computed from them)
    joint_angles_rad: np.ndarray
    hfov_rad: float = nao.CAMERA_HFOV_RAD

    @property
    def width_px(self) -> int:
        return int(self.pixels_rgb.shape[1])

    @property
    def height_px(self) -> int:
        return int(self.pixels_rgb.shape[0])


@dataclass(frozen=True, eq=False)
class SensorFrame:
    time_s: float
    joint_angles_rad: np.ndarray  # (21,)
    accelerometer_mps2: np.ndarray  # (3,) torso frame, includes gravity (+9.81 z when upright)
    gyro_radps: np.ndarray  # (3,) torso frame
    inertial_roll_rad: float
    inertial_pitch_rad: float
    foot_pressure_n: np.ndarray  # (8,) in nao.FSR_NAMES order
    images: Mapping[str, CameraImage] = field(default_factory=dict)  # only cameras with a new frame
    received: tuple[bytes, ...] = ()  # datagrams received since the last tick

    def joint(self, name: str) -> float:
        return float(self.joint_angles_rad[nao.JOINT_INDEX[name]])


@dataclass(frozen=True, eq=False)
class ActuatorCommand:
    joint_targets_rad: np.ndarray  # (21,)
    stiffness: np.ndarray  # (21,) 0 = limp .. 1 = full
    cameras: tuple[str, ...] = ("CameraTop",)  # cameras the player wants frames from
    send: tuple[bytes, ...] = ()  # datagrams to send

    @staticmethod
    def from_dicts(
        targets_rad: Mapping[str, float],
        stiffness: Mapping[str, float] | float = 1.0,
        cameras: tuple[str, ...] = ("CameraTop",),
        send: tuple[bytes, ...] = (),
    ) -> "ActuatorCommand":
        """Build from name -> value maps; unknown joint names raise, naming the joint."""
        q = np.zeros(nao.JOINT_COUNT)
        for name, value in targets_rad.items():
            if name not in nao.JOINT_INDEX:
                raise KeyError(f"unknown joint name {name!r} (known: {', '.join(nao.JOINT_NAMES)})")
            q[nao.JOINT_INDEX[name]] = value
        if isinstance(stiffness, Mapping):
            s = np.zeros(nao.JOINT_COUNT)
            for name, value in stiffness.items():
                if name not in nao.JOINT_INDEX:
                    raise KeyError(f"unknown joint name {name!r}")
                s[nao.JOINT_INDEX[name]] = value
        else:
            s = np.full(nao.JOINT_COUNT, float(stiffness))
        return ActuatorCommand(q, s, cameras, send)


# --- perception --------------------------------------------------------------------------------
@dataclass(frozen=True)
class GoalPostPercept:
    colour: str  # "yellow" | "blue"
    side: Literal["left", "right", "unknown"]
    bearing_rad: float  # in the robot (torso-projected-on-ground) frame, CCW from forward
    image_x_px: float
    distance_m: float | None = None  # when the post's foot is visible
    head_yaw_rad: float = 0.0
    head_pitch_rad: float = 0.0
    #: the post's vertical extent in the image (rows), its width, and its centre on the ground in
    #: the robot frame when the foot is visible
    image_top_px: float | None = None
    image_bottom_px: float | None = None
    width_px: float | None = None
    position_m: tuple[float, float] | None = None


@dataclass(frozen=True)
class GoalPercept:
    """Both posts of one goal in one image (the paper's case (i))."""

    colour: str  # "yellow" | "blue"
    left: GoalPostPercept
    right: GoalPostPercept

    @property
    def centre_bearing_rad(self) -> float:
        return 0.5 * (self.left.bearing_rad + self.right.bearing_rad)


@dataclass(frozen=True)
class BeaconPercept:
    name: str  # "beacon_left" (+y) | "beacon_right" (-y)
    bearing_rad: float
    image_x_px: float
    distance_m: float | None = None


@dataclass(frozen=True)
class BallPercept:
    x_m: float  # on the ground, robot frame
    y_m: float
    image_x_px: float
    image_y_px: float
    radius_px: float
    bearing_rad: float

    @property
    def distance_m(self) -> float:
        return math.hypot(self.x_m, self.y_m)


@dataclass(frozen=True)
class RobotPercept:
    """Another robot seen in the image: where it stands, robot frame (m), and its team's colour."""

    x_m: float
    y_m: float
    team_colour: str  # "cyan" or "magenta"
    bearing_rad: float
    image_x_px: float
    image_y_px: float
    width_px: float
    located_by: str = "feet"  # "feet": the ground under its lowest pixel; "band": the band's height


@dataclass(frozen=True)
class Percepts:
    time_s: float
    camera: str
    posts: tuple[GoalPostPercept, ...] = ()
    beacons: tuple[BeaconPercept, ...] = ()
    ball: BallPercept | None = None
    head_yaw_rad: float = 0.0
    head_pitch_rad: float = 0.0
    goals: tuple[GoalPercept, ...] = ()  # goals whose two posts are both in this image
    robots: tuple[RobotPercept, ...] = ()  # other robots, nearest first
    #: the camera's pose in the robot frame when the image was taken (a
    #: localization.camera_geometry.CameraPose), so the behavior can ask what should have been
    #: in view; None when the provider does not know it
    view: Any = field(default=None, compare=False, repr=False)


# --- world model -------------------------------------------------------------------------------
@dataclass(frozen=True)
class RobotPose:
    x_m: float
    y_m: float
    theta_rad: float
    std_xy_m: float = math.inf
    std_theta_rad: float = math.inf
    valid: bool = False


@dataclass(frozen=True)
class BallEstimate:
    x_m: float  # field frame
    y_m: float
    vx_mps: float = 0.0
    vy_mps: float = 0.0
    std_m: float = math.inf
    last_seen_s: float = -math.inf
    valid: bool = False


# --- motion ------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Odometry:
    """Accumulated own-motion estimate in the robot's odometry frame (never ground truth)."""

    x_m: float = 0.0
    y_m: float = 0.0
    theta_rad: float = 0.0


MotionKind = Literal["stand", "walk", "walk_to", "turn", "kick", "get_up", "stop"]
HeadKind = Literal["fixed", "sweep", "track", "keep"]


@dataclass(frozen=True)
class HeadRequest:
    """What the neck should do. `track` keeps an image point at the centre of the image."""

    kind: HeadKind = "keep"
    yaw_rad: float = 0.0  # for "fixed"
    pitch_rad: float = 0.0  # for "fixed"; for "sweep" the elevation to sweep at
    target_image_x: float = 0.0  # for "track": target offset from the image centre, -1..1 of half-width
    target_image_y: float = 0.0  # for "track": -1..1 of half-height, + down
    camera: str = "CameraTop"
    #: for "track": when the image showing the target was taken (CameraImage.time_s); the neck
    #: then corrects from the head angles of that moment, so a repeated stale offset cannot overshoot
    target_image_time_s: float | None = None
    #: for "sweep": the pitch added on every second pass (+ further down); None: the motion's own
    #: (30 deg further down, or up where the neck has no room left)
    sweep_elevation_step_rad: float | None = None


@dataclass(frozen=True)
class MotionRequest:
    """What the behavior asks of the motion layer, every tick.

    kind: stand | walk (velocities) | walk_to (relative target, the paper's gait rule) | turn (in
    place, by dtheta) | kick (foot + style) | get_up | stop (clean stop, then stand).
    A request is identified by its `request_id`: a new id starts the motion anew; the same id
    repeated every tick continues it.
    """

    kind: MotionKind = "stand"
    vx_mps: float = 0.0
    vy_mps: float = 0.0
    vtheta_radps: float = 0.0
    dx_m: float = 0.0
    dy_m: float = 0.0
    dtheta_rad: float = 0.0
    kick_foot: Literal["left", "right"] = "right"
    kick_style: Literal["forward", "side"] = "forward"
    head: HeadRequest = field(default_factory=HeadRequest)
    request_id: int = 0


@dataclass(frozen=True)
class MotionStatus:
    motion: str  # the motion currently executing, e.g. "walk", "kick_right", "get_up_back"
    done: bool  # the last requested motion has finished
    fallen: FallState = "upright"
    odometry: Odometry = field(default_factory=Odometry)
    request_id: int = 0
    refused: str | None = None  # why the last request was refused (during a fall or a get-up)
    clamped: tuple[str, ...] = ()  # which request fields were clamped to the limits
    head_yaw_rad: float = 0.0
    head_pitch_rad: float = 0.0
    sweep_index: int = 0  # how many sweep positions have been visited in the current sweep
