"""E2's default triangulator: the remembered posts handed to the localisation module.

The behavior keeps posts with the head angles and odometry of their sighting; the localisation
module knows how to carry a sighting to the present and resect a pose from it. This adapter is the
only place the two meet, so either side can change its own representation.
"""

from __future__ import annotations

from robotstadium.behavior.inputs import RememberedPost, Triangulator
from robotstadium.field import DEFAULT_FIELD, FieldConfig, GoalColour
from robotstadium.representations import Odometry, RobotPose


def localization_triangulator(field: FieldConfig = DEFAULT_FIELD) -> Triangulator:
    # Imported when built, not at module load: the behavior's tables and diagrams need no numpy.
    from robotstadium.localization.camera_geometry import camera_ground_offset_m
    from robotstadium.localization.triangulation import LandmarkSighting, carry_sighting, triangulate

    def run(posts: tuple[RememberedPost, ...], colour: GoalColour, odometry_now: Odometry) -> RobotPose | None:
        sightings = []
        for post in posts:
            x_m, y_m = field.goal_posts(colour)[post.side]
            viewpoint = camera_ground_offset_m(post.head_yaw_rad, post.head_pitch_rad)
            seen = LandmarkSighting(x_m, y_m, post.bearing_rad, post.distance_m, viewpoint)
            sightings.append(carry_sighting(seen, post.odometry, odometry_now))
        result = triangulate(sightings, field=field)
        return result.pose if result is not None else None

    return run
