"""Where the field player departs from the paper: one entry per mechanism, with its switch.

Each entry names the configuration key under behavior.field_player that switches it, the
paper's value of that key (ours is the key's default, field_player_config.py), what the paper
says, what we do and why. `PAPER_SETTINGS` (the paper-strict player) and the ablation's table
(`robotstadium ablation`, README "Where we depart from the paper, and what it buys") are built
from these, so the text and the switch have one home.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Departure:
    id: str  # the ablation's row name (robotstadium ablation --only ID)
    name: str
    key: str | None  # under behavior.field_player; None: no switch (the model cannot do the paper's)
    paper_value: object
    paper: str
    ours: str
    why: str


DEPARTURES: tuple[Departure, ...] = (
    Departure("walk-rule", "walk rule", "walk.walk_rule", "paper",
              "V.A.1: the number of steps is the distance divided by the step size, truncated; the robot "
              "walks them and stops",
              "closed_loop: the point behind the ball sent to the walk as its target, sent again as "
              "the point moves; the walk steers every step at it and turns to the kick heading",
              "no stop to look again every leg; a moved ball bends the path at once"),
    Departure("turns", "turns", "walk.turn_rule", "paper_10deg",
              "V.A.2: turns in place in steps of about 10 deg, at most 5 deg of error",
              "continuous: any angle, to 2 deg on odometry",
              "the kick wants the heading within 7 deg: a 5 deg error spends most of it"),
    Departure("ball-search", "ball search", "ball_search", "paper",
              "V.B.2, V.A.5: the optical axis 45 deg down; when the ball is not found, 30 deg more "
              "elevation and sweep again (here: the bottom camera at head pitch 5 deg, then -25 deg)",
              "near_first: the top camera 15 deg down (0.7 m to the horizon), then 29.5 deg down, the "
              "neck's limit (0.5-2.6 m)",
              "the first pass sees near and far balls; 45 deg down sees 0.25-0.9 m only"),
    Departure("search-events", "T1 and T4", "search_events", "per_image",
              "IV.B: after each image without the goal (ball), T1 (T4), and a second image by a sweep",
              "per_sweep: one event after a whole pass of the neck (7 images)",
              "the same images; fewer events in the log, a pass is the unit the turns count"),
    Departure("ball-recall", "E3 looks where the ball was", "ball_recall_s", 0.0,
              "IV.B, V.A.5: E3 sweeps the head for the ball",
              "a ball seen in the last 5 s (during E1's sweep, say) is looked at first, for 0.6 s, "
              "then the sweep",
              "E1's level sweep has often seen the ball already; a pass of the neck costs 1.5-2 s"),
    Departure("e1-body-turn", "E1's body turn", "goal_search_body_turn", False,
              "IV.B: E1 sweeps the head only",
              "a 40 deg turn after each pass without both posts",
              "the head sees to +-143 deg: a goal behind the robot is never found"),
    Departure("e1-step-out", "E1's step out", "goal_search_step_out", False,
              "not in the paper",
              "every 4th pass without both posts, 0.6 m towards the field's centre",
              "on the goal line's extension the posts are one behind the other, never apart"),
    Departure("pose-source", "pose source", "pose_source", "triangulation",
              "V.C.1: the pose by triangulation from the posts' bearings (E2), the robot acts on it",
              "filter: a particle filter over posts and beacons, seeded by E2's fix",
              "the fix ages with odometry between E2s; the filter keeps it fresh from every image"),
    Departure("side-kick", "side kick", "side_kick_enabled", True,
              "V.A.4: a side kick with the inside of the foot",
              "off: forward kicks only (the side kick exists, 2.45 m)",
              "after a walk both side kicks toppled the robot at the end of the kick"),
    Departure("get-up", "get-up", None, None,
              "V.A.3, V.B.3: stands up only facing up; a robot lying face down rolls over first",
              "rises from the front; a robot lying on its back rolls onto its front first",
              "in this model the back get-up does not stand: the hip pitch stops at -88 deg and the "
              "ankle at -68 deg, and a robot sitting on its pelvis cannot bring its centre of mass "
              "over its feet (motion/get_up.py); paper-strict cannot switch it"),
)

#: behavior.field_player key -> the paper's value, for every departure with a switch
PAPER_SETTINGS: dict[str, object] = {d.key: d.paper_value for d in DEPARTURES if d.key is not None}

__all__ = ["Departure", "DEPARTURES", "PAPER_SETTINGS"]
