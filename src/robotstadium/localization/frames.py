"""Robot frame <-> field frame for points, given the robot's pose (x, y, theta) on the field:
the shared plane geometry (robotstadium.geometry), under the localisation's own names."""

from __future__ import annotations

from robotstadium.geometry import field_to_robot, robot_to_field, rotation_2d

__all__ = ["field_to_robot", "robot_to_field", "rotation_2d"]
