"""The RoboCup 2010 Kid-size field: every dimension in one typed configuration.

Field frame: origin at the centre spot, x towards the yellow goal, y to the left of someone facing
the yellow goal, z up. Both the stadium (which builds it) and the player (whose map it is) read it.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

GoalColour = Literal["yellow", "blue"]

#: rendered colours (RGBA, 0..1); vision calibrates its colour table on these
COLOURS_RGBA: dict[str, tuple[float, float, float, float]] = {
    "green": (0.15, 0.55, 0.15, 1.0),
    "white": (1.0, 1.0, 1.0, 1.0),
    "orange": (1.0, 0.54, 0.08, 1.0),
    "yellow": (0.95, 0.85, 0.05, 1.0),
    "blue": (0.05, 0.25, 0.95, 1.0),
    "cyan": (0.0, 0.85, 0.85, 1.0),
    "magenta": (0.85, 0.0, 0.75, 1.0),
    "robot_grey": (0.22, 0.22, 0.24, 1.0),
    "net_grey": (0.85, 0.85, 0.85, 0.3),
}


@dataclass(frozen=True)
class BallSpec:
    radius_m: float = 0.0325
    mass_kg: float = 0.055
    sliding_friction: float = 0.8
    torsional_friction: float = 0.005
    rolling_friction: float = 0.002  # SPEC 4a: 1.7 m/s rolled 2.35 m; 1e-4 rolls for ever
    #: what a rolling ball loses per second on this carpet: 0.41-0.42 m/s^2 measured on the
    #: stadium's ball between 0.5 and 1.5 s after a push at 1.5-2 m/s (a calibration, as one would
    #: make on a real carpet); the players' ball models read it here
    rolling_deceleration_mps2: float = 0.42
    #: contact time constant and damping ratio (< 1: a little bounce)
    solref_timeconst_s: float = 0.01
    solref_dampratio: float = 0.4


@dataclass(frozen=True)
class FieldConfig:
    length_m: float = 6.0  # between the outer edges of the goal lines
    width_m: float = 4.0
    line_width_m: float = 0.05
    centre_circle_diameter_m: float = 1.2
    goal_area_depth_m: float = 0.6
    goal_area_width_m: float = 2.2
    penalty_mark_distance_m: float = 1.8
    carpet_length_m: float = 7.4
    carpet_width_m: float = 5.4
    goal_post_diameter_m: float = 0.10
    goal_inner_width_m: float = 1.5  # between the inner faces of the posts
    goal_crossbar_height_m: float = 0.90
    goal_depth_m: float = 0.50
    beacon_offset_outside_m: float = 0.4
    beacon_height_m: float = 0.45
    beacon_diameter_m: float = 0.10
    ball: BallSpec = field(default_factory=BallSpec)

    # --- derived geometry -----------------------------------------------------------------
    @property
    def half_length_m(self) -> float:
        return self.length_m / 2.0

    @property
    def half_width_m(self) -> float:
        return self.width_m / 2.0

    @property
    def post_centre_y_m(self) -> float:
        return self.goal_inner_width_m / 2.0 + self.goal_post_diameter_m / 2.0

    def goal_x_m(self, colour: GoalColour) -> float:
        return self.half_length_m if colour == "yellow" else -self.half_length_m

    def goal_posts(self, colour: GoalColour) -> dict[str, tuple[float, float]]:
        """Post centres keyed 'left'/'right' as seen by a player attacking that goal.

        The posts stand just behind the goal line: their front faces touch its outer edge."""
        sign = 1.0 if colour == "yellow" else -1.0
        x = self.goal_x_m(colour) + sign * self.goal_post_diameter_m / 2
        y = self.post_centre_y_m
        if colour == "yellow":  # attacker faces +x: left is +y
            return {"left": (x, y), "right": (x, -y)}
        return {"left": (x, -y), "right": (x, y)}

    def beacons(self) -> dict[str, tuple[float, float, tuple[str, str, str]]]:
        """Beacon name -> (x, y, colours bottom-middle-top)."""
        y = self.half_width_m + self.beacon_offset_outside_m
        return {
            "beacon_left": (0.0, y, ("yellow", "blue", "yellow")),
            "beacon_right": (0.0, -y, ("blue", "yellow", "blue")),
        }

    def inside_field(self, x_m: float, y_m: float, margin_m: float = 0.0) -> bool:
        return abs(x_m) <= self.half_length_m - margin_m and abs(y_m) <= self.half_width_m - margin_m

    def inside_carpet(self, x_m: float, y_m: float) -> bool:
        return abs(x_m) <= self.carpet_length_m / 2 and abs(y_m) <= self.carpet_width_m / 2


DEFAULT_FIELD = FieldConfig()
