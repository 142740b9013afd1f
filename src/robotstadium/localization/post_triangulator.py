"""E2's triangulation: the goal posts remembered during a head sweep, carried to now -> a field pose.

The behavior remembers each post with the head angles and the odometry of its sighting (the
paper, V.A.5); this is the one place that turns such a pair into a pose. Bearings are taken from
the camera's point on the ground (it moves with the head), and a prior pose, when there is one,
picks between the two poses that fit two bearings and one distance equally well.
"""

from __future__ import annotations

from typing import Callable, Sequence

from robotstadium.field import FieldConfig
from robotstadium.localization.camera_geometry import camera_ground_offset_m
from robotstadium.localization.triangulation import (
    DEFAULT_TRIANGULATION, LandmarkSighting, TriangulationConfig, carry_sighting, triangulate,
)
from robotstadium.representations import Odometry, RobotPose


def make_triangulator(field: FieldConfig, prior: Callable[[], RobotPose | None] = lambda: None,
                      config: TriangulationConfig = DEFAULT_TRIANGULATION):
    """`triangulator(posts, colour, odometry_now) -> RobotPose | None` (behavior.inputs.Triangulator)."""

    def triangulator(posts: Sequence, colour: str, odometry_now: Odometry) -> RobotPose | None:
        sightings = []
        for post in posts:
            x, y = field.goal_posts(colour)[post.side]
            viewpoint = camera_ground_offset_m(post.head_yaw_rad, post.head_pitch_rad)
            seen = LandmarkSighting(x, y, post.bearing_rad, post.distance_m, viewpoint_xy_m=viewpoint)
            sightings.append(carry_sighting(seen, post.odometry, odometry_now))
        guess = prior()
        result = triangulate(sightings, prior=guess if guess is not None and guess.valid else None, field=field,
                             config=config)
        return None if result is None else result.pose

    return triangulator


__all__ = ["make_triangulator"]
