"""Footstep planning: ground poses, step sizes, and the rules that keep the feet apart.

A step is described by the motion of the *step centre*, the point half a stance width from the
support foot towards the swing foot: the centre moves by (sx, sy, s_theta) in its own frame and
the swing foot lands half a stance width from the new centre, parallel to it. In forward walking
the swing foot thus moves 2*sx and lands sx ahead of the support foot; turning rotates the feet
about the point between them.

Sideways steps and turns open with the foot on their side (the left foot for +y or +theta) and
the other foot only closes up to a parallel stance, so the feet never cross or toe in.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from robotstadium.geometry import wrap_rad


@dataclass(frozen=True)
class Pose2D:
    x_m: float = 0.0
    y_m: float = 0.0
    theta_rad: float = 0.0

    def compose(self, other: "Pose2D") -> "Pose2D":
        """self (+) other: `other` expressed in this pose's frame."""
        c, s = math.cos(self.theta_rad), math.sin(self.theta_rad)
        return Pose2D(self.x_m + c * other.x_m - s * other.y_m,
                      self.y_m + s * other.x_m + c * other.y_m,
                      self.theta_rad + other.theta_rad)

    def inverse(self) -> "Pose2D":
        c, s = math.cos(self.theta_rad), math.sin(self.theta_rad)
        return Pose2D(-c * self.x_m - s * self.y_m, s * self.x_m - c * self.y_m, -self.theta_rad)

    def relative_to(self, base: "Pose2D") -> "Pose2D":
        """This pose seen from `base` (base^-1 (+) self)."""
        return base.inverse().compose(self)

    def offset(self, x_m: float, y_m: float) -> np.ndarray:
        """A point given in this pose's frame, in the parent frame, as an (x, y) array."""
        p = self.compose(Pose2D(x_m, y_m))
        return np.array([p.x_m, p.y_m])

    @property
    def xy(self) -> np.ndarray:
        return np.array([self.x_m, self.y_m])


def interpolate_pose(a: Pose2D, b: Pose2D, fraction: float) -> Pose2D:
    return Pose2D(a.x_m + (b.x_m - a.x_m) * fraction, a.y_m + (b.y_m - a.y_m) * fraction,
                  a.theta_rad + wrap_rad(b.theta_rad - a.theta_rad) * fraction)


@dataclass(frozen=True)
class StepLimits:
    forward_m: float = 0.09  # per step (0.10 slipped and spun the support foot)
    backward_m: float = 0.05
    side_m: float = 0.055  # an opening sideways step: 0.09 m/s at 0.28 s steps (4 of 4 upright)
    # An opening turn step: 46 deg/s turning in place. 36 deg turned 65 deg/s (no falls), but
    # asked the shared HipYawPitch motor for 1.2 times its 4.16 rad/s.
    turn_rad: float = 0.45
    closing_turn_rad: float = math.radians(8.0)  # a closing step may toe in this much (heading fixes)
    speed_change_m: float = 0.06  # largest change of sx from one step to the next (no jerky starts)
    stance_width_m: float = 0.10  # between the ankles (the hips are 0.10 m apart)


@dataclass(frozen=True)
class StepSize:
    sx_m: float = 0.0
    sy_m: float = 0.0
    stheta_rad: float = 0.0

    @property
    def is_zero(self) -> bool:
        return abs(self.sx_m) < 1e-6 and abs(self.sy_m) < 1e-6 and abs(self.stheta_rad) < 1e-6


@dataclass(frozen=True)
class Footstep:
    """One step: the swing foot moves from `swing_from` to `swing_to` while `support` stands."""

    swing_side: str  # "left" | "right"
    support: Pose2D
    swing_from: Pose2D
    swing_to: Pose2D
    size: StepSize
    start_s: float  # walk time at which the step's double support begins

    @property
    def support_side(self) -> str:
        return "right" if self.swing_side == "left" else "left"


def other_side(side: str) -> str:
    return "right" if side == "left" else "left"


def step_centre(support: Pose2D, swing_side: str, limits: StepLimits) -> Pose2D:
    sign = 1.0 if swing_side == "left" else -1.0
    return support.compose(Pose2D(0.0, sign * limits.stance_width_m / 2))


def landing(support: Pose2D, swing_side: str, size: StepSize, limits: StepLimits) -> Pose2D:
    """Where the swing foot lands for a step size (the size is assumed already limited)."""
    sign = 1.0 if swing_side == "left" else -1.0
    centre = step_centre(support, swing_side, limits).compose(Pose2D(size.sx_m, size.sy_m, size.stheta_rad))
    return centre.compose(Pose2D(0.0, sign * limits.stance_width_m / 2))


def limit_step(wanted: StepSize, swing_side: str, limits: StepLimits, previous_sx_m: float | None = None
               ) -> tuple[StepSize, bool]:
    """The feasible step closest to `wanted` for this swing foot; True when it had to be cut.

    Sideways steps only open with the foot on their side; turns too, except a small toe-in of the
    closing foot that lets the heading loop act on every step. The three parts share one
    elliptical budget ((sx/max)^2 + (sy/max)^2 + (s_theta/max)^2 <= 1): a combined step is never
    maximal in every direction at once, and a small heading fix costs the forward step little.
    sx changes by at most `speed_change_m` from the previous step.
    """
    sign = 1.0 if swing_side == "left" else -1.0
    sy = wanted.sy_m if wanted.sy_m * sign > 0 else 0.0
    if wanted.stheta_rad * sign > 0:
        st = wanted.stheta_rad
    else:
        st = max(-limits.closing_turn_rad, min(limits.closing_turn_rad, wanted.stheta_rad))
    sx = wanted.sx_m
    if previous_sx_m is not None:
        sx = max(previous_sx_m - limits.speed_change_m, min(previous_sx_m + limits.speed_change_m, sx))
    sx_max = limits.forward_m if sx >= 0 else limits.backward_m
    budget = math.sqrt((sx / sx_max) ** 2 + (sy / limits.side_m) ** 2 + (st / limits.turn_rad) ** 2)
    scale = 1.0 if budget <= 1.0 else 1.0 / budget
    cut = scale < 1.0 - 1e-9 or abs(sx - wanted.sx_m) > 1e-9
    return StepSize(sx * scale, sy * scale, st * scale), cut


def first_swing_side(wanted: StepSize) -> str:
    """Open with the foot on the side of a sideways or turning request."""
    if abs(wanted.sy_m) > 1e-6:
        return "left" if wanted.sy_m > 0 else "right"
    if abs(wanted.stheta_rad) > 1e-6:
        return "left" if wanted.stheta_rad > 0 else "right"
    return "left"
