"""The kicks (SPEC section 6, paper section V.A.4): forward with either foot, sideways with the inside.

Only the right-foot kicks exist as data (`kick_forward_right.json`, `kick_side_right.json`); the
left-foot kicks are the same motions mirrored joint by joint, as the paper did with its Perl
script. Each kick also says where the ball must lie, in the robot frame (x forward, y left, from
the point between the ankles), so that the behavior knows where to step before kicking:

* forward: ball in front of the kicking foot, it leaves along +x;
* side: ball in front of the feet, a little towards the support foot; the kicking foot swings
  out and sweeps it with its inside edge, so the right foot sends the ball to the left (+y) and
  the left foot sends it to the right (-y).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Literal

from robotstadium.motion.keyframes import KeyframeMotion, load_motion

KickFoot = Literal["left", "right"]
KickStyle = Literal["forward", "side"]


@dataclass(frozen=True)
class KickGeometry:
    """Where the ball should be for a right-foot kick (robot frame, m) and where it goes."""

    ball_x_m: float
    ball_y_m: float
    direction_rad: float  # the ball's direction of travel in the robot frame
    tolerance_x_m: float  # how far from the spot the ball may lie, along x and along y, and
    tolerance_y_m: float  # the kick still works: measured (below)


#: right-foot kicks; the left ones mirror y and the direction. The forward kick's box is measured
#: with the ball placed on a grid before a standing robot: from x 0.125 to
#: 0.175 m and y -0.052 to -0.008 m every kick went 3.2-3.75 m within 4.7 deg of straight; at
#: y -0.08 it went 18-24 deg to the right, at y +0.02 30-35 deg to the left, at x 0.21 hardly at
#: all. The side kick's spot was only ever tried within a centimetre.
RIGHT_KICK_GEOMETRY: dict[KickStyle, KickGeometry] = {
    "forward": KickGeometry(ball_x_m=0.15, ball_y_m=-0.03, direction_rad=0.0, tolerance_x_m=0.025, tolerance_y_m=0.022),
    "side": KickGeometry(ball_x_m=0.16, ball_y_m=0.03, direction_rad=1.5708, tolerance_x_m=0.02, tolerance_y_m=0.02),
}


def kick_name(foot: KickFoot, style: KickStyle) -> str:
    return f"kick_{style}_{foot}"


@lru_cache(maxsize=None)
def kick_motion(foot: KickFoot, style: KickStyle = "forward") -> KeyframeMotion:
    """The keyframed kick; the left foot's is the mirror of the right foot's data file."""
    if foot not in ("left", "right"):
        raise ValueError(f"kick foot must be 'left' or 'right', got {foot!r}")
    if style not in ("forward", "side"):
        raise ValueError(f"kick style must be 'forward' or 'side', got {style!r}")
    right = load_motion(kick_name("right", style))
    return right if foot == "right" else right.mirrored(kick_name("left", style))


def kick_geometry(foot: KickFoot, style: KickStyle = "forward") -> KickGeometry:
    """Where the ball must lie for this kick, and where it will go (robot frame)."""
    g = RIGHT_KICK_GEOMETRY[style]
    if foot == "right":
        return g
    return KickGeometry(g.ball_x_m, -g.ball_y_m, -g.direction_rad, g.tolerance_x_m, g.tolerance_y_m)
