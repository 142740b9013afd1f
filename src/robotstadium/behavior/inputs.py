"""What the behavior reads each tick, and what it remembers of the goal posts it has seen.

The behavior sees only what the robot sees: percepts of the current camera frame (None on ticks
without a new frame), the world model's own estimates and the motion layer's status. Nothing
here comes from the simulator.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Literal

from robotstadium.field import DEFAULT_FIELD, FieldConfig, GoalColour
from robotstadium.representations import BallEstimate, MotionStatus, Odometry, Percepts, RobotPose

PostSide = Literal["left", "right"]


@dataclass(frozen=True)
class BehaviorInputs:
    time_s: float
    percepts: Percepts | None  # None on ticks without a new camera frame
    pose: RobotPose  # the world model's estimate (particle filter); may be invalid
    ball: BallEstimate  # field frame; may be invalid
    motion: MotionStatus
    attack_colour: GoalColour = "yellow"
    #: the other robots the world model knows (field frame: (x, y, teammate)); empty without one
    robots: tuple[tuple[float, float, bool], ...] = ()


@dataclass(frozen=True)
class RememberedPost:
    """A goal post seen during a head sweep, kept with the head angles and the odometry of then.

    The paper (V.A.5): both posts rarely fit in one image, so every post seen is saved with the
    joint configuration of the head, and E2 triangulates from the saved pair.
    """

    side: PostSide | Literal["unknown"]  # "unknown" only in BehaviorMemory.sideless_post
    colour: GoalColour
    bearing_rad: float  # robot frame, at the moment of the sighting
    distance_m: float | None
    head_yaw_rad: float
    head_pitch_rad: float
    odometry: Odometry  # the robot's odometry when it was seen, to carry the bearing to now
    time_s: float


#: E2's localisation: the remembered posts (both sides), the colour of the goal they belong to and
#: the odometry of now -> a field pose, or None when they fix nothing. Injected, so that the
#: localisation module (or a test oracle) can be plugged in.
Triangulator = Callable[[tuple[RememberedPost, ...], GoalColour, Odometry], RobotPose | None]


def localization_triangulator(field: FieldConfig = DEFAULT_FIELD) -> Triangulator:
    """E2's default: the localisation module's triangulation of the remembered posts, the only
    place the two meet (localization/post_triangulator.py)."""
    # Imported when built, not at module load: the behavior's tables and diagrams need no numpy.
    from robotstadium.localization.post_triangulator import make_triangulator

    return make_triangulator(field)
