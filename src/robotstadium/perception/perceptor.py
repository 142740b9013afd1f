"""The perception stage the player calls: one camera image in, Percepts out.

camera image --colour table--> labels --band scan--> posts, goals
                                       --stacks-->    beacons
                                       --orange-->    ball
                                       --team bands-> robots
Everything comes from the image's pixels, the joint angles it was taken with and the inertial
unit's roll and pitch; nothing here knows the simulator.
"""

from __future__ import annotations

from dataclasses import dataclass
from dataclasses import field as dc_field

import numpy as np

from robotstadium import nao
from robotstadium.field import DEFAULT_FIELD, FieldConfig
from robotstadium.perception.ball import BallConfig, find_ball
from robotstadium.perception.beacons import BeaconConfig, detect_beacons
from robotstadium.perception.camera_model import CameraView, camera_view
from robotstadium.perception.colour_table import ColourTable, load_default_table
from robotstadium.perception.goal_posts import GoalPostConfig, detect_posts
from robotstadium.perception.robots import RobotDetectorConfig, find_robots
from robotstadium.representations import CameraImage, GoalPercept, Percepts, SensorFrame


@dataclass(frozen=True)
class PerceptorConfig:
    field: FieldConfig = DEFAULT_FIELD
    posts: GoalPostConfig = dc_field(default_factory=GoalPostConfig)
    beacons: BeaconConfig = dc_field(default_factory=BeaconConfig)
    ball: BallConfig = dc_field(default_factory=BallConfig)
    robots: RobotDetectorConfig = dc_field(default_factory=RobotDetectorConfig)


@dataclass(frozen=True, eq=False)
class Perception:
    """Percepts plus the intermediate products, for tools that draw or score them."""

    percepts: Percepts
    labels: np.ndarray  # (H, W) class labels
    view: CameraView


def check_image(image: CameraImage) -> None:
    """A clear ValueError for anything but an (H, W, 3) uint8 image with a joint array."""
    px = image.pixels_rgb
    if not isinstance(px, np.ndarray):
        raise ValueError(f"camera image {image.camera!r}: pixels_rgb must be a numpy array, got {type(px).__name__}")
    if px.dtype != np.uint8:
        raise ValueError(f"camera image {image.camera!r}: pixels_rgb must be uint8, got {px.dtype}")
    if px.ndim != 3 or px.shape[2] != 3 or px.shape[0] < 8 or px.shape[1] < 8:
        raise ValueError(f"camera image {image.camera!r}: pixels_rgb must have shape (H, W, 3), got {px.shape}")
    if image.camera not in nao.CAMERA_NAMES:
        raise ValueError(f"camera image: unknown camera {image.camera!r} (known: {', '.join(nao.CAMERA_NAMES)})")
    if np.shape(image.joint_angles_rad) != (nao.JOINT_COUNT,):
        raise ValueError(f"camera image {image.camera!r}: joint_angles_rad must have shape ({nao.JOINT_COUNT},)")


def goals_from_posts(posts) -> tuple[GoalPercept, ...]:
    goals = []
    for colour in ("yellow", "blue"):
        mine = [p for p in posts if p.colour == colour]
        left = [p for p in mine if p.side == "left"]
        right = [p for p in mine if p.side == "right"]
        if len(mine) == 2 and len(left) == 1 and len(right) == 1:
            goals.append(GoalPercept(colour, left[0], right[0]))
    return tuple(goals)


def perceive_image(
    image: CameraImage, frame: SensorFrame, table: ColourTable, config: PerceptorConfig = PerceptorConfig(),
    view: CameraView | None = None,
) -> Perception:
    """Percepts and intermediate products; `view` is the camera pose when the caller has it already."""
    check_image(image)
    labels = table.classify(image.pixels_rgb)
    if view is None:
        view = camera_view(image, frame.inertial_roll_rad, frame.inertial_pitch_rad)
    yaw = float(image.joint_angles_rad[nao.JOINT_INDEX["HeadYaw"]])
    pitch = float(image.joint_angles_rad[nao.JOINT_INDEX["HeadPitch"]])
    posts = detect_posts(labels, view, config.field, config.posts, yaw, pitch)
    percepts = Percepts(
        time_s=image.time_s, camera=image.camera, posts=posts,
        beacons=detect_beacons(labels, view, config.field, config.beacons),
        ball=find_ball(labels, view, config.field.ball, config.ball),
        head_yaw_rad=yaw, head_pitch_rad=pitch, goals=goals_from_posts(posts), view=view.pose,
        robots=find_robots(labels, view, config.robots),
    )
    return Perception(percepts, labels, view)


def perceive(image: CameraImage | None, frame: SensorFrame, table: ColourTable,
             config: PerceptorConfig = PerceptorConfig()) -> Percepts:
    """The percepts of one camera image; no image (no new frame) gives empty percepts."""
    if image is None:
        yaw = frame.joint("HeadYaw") if np.shape(frame.joint_angles_rad) == (nao.JOINT_COUNT,) else 0.0
        pitch = frame.joint("HeadPitch") if np.shape(frame.joint_angles_rad) == (nao.JOINT_COUNT,) else 0.0
        return Percepts(time_s=frame.time_s, camera="CameraTop", head_yaw_rad=yaw, head_pitch_rad=pitch)
    return perceive_image(image, frame, table, config).percepts


class Perceptor:
    """The stage object the player holds: the loaded table and the configuration."""

    def __init__(self, table: ColourTable | None = None, config: PerceptorConfig = PerceptorConfig()):
        self.table = table if table is not None else load_default_table()
        self.config = config

    def __call__(self, frame: SensorFrame, camera: str = "CameraTop") -> Percepts | None:
        """Percepts of the frame's new image from `camera`, None when the frame brings none."""
        image = frame.images.get(camera)
        if image is None:
            return None
        return perceive(image, frame, self.table, self.config)
