"""The map the robot knows (posts and beacons, from FieldConfig) and how percepts name its entries.

A post is keyed by (colour, side), side as seen by the attacker of that goal (FieldConfig's own
convention); a post whose side the vision could not tell is "unknown" and matches either post of
its colour. Two unknown posts of one colour in one frame are told apart by their order: one sees
a goal from the field side, where the attacker's left post is the one further left (larger bearing).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Literal

from robotstadium.field import DEFAULT_FIELD, FieldConfig
from robotstadium.localization.camera_geometry import camera_ground_offset_m
from robotstadium.localization.triangulation import LandmarkSighting
from robotstadium.representations import GoalPostPercept, Percepts

LandmarkKind = Literal["post", "beacon"]


@dataclass(frozen=True)
class Landmark:
    name: str  # "yellow_left", "blue_right", "beacon_left", ...
    kind: LandmarkKind
    x_m: float
    y_m: float
    height_m: float
    colour: str = ""  # posts only
    side: str = ""  # posts only


def field_landmarks(field: FieldConfig = DEFAULT_FIELD) -> dict[str, Landmark]:
    """Every landmark of the map by name: four posts and two beacons."""
    out: dict[str, Landmark] = {}
    for colour in ("yellow", "blue"):
        for side, (x, y) in field.goal_posts(colour).items():
            out[f"{colour}_{side}"] = Landmark(f"{colour}_{side}", "post", x, y, field.goal_crossbar_height_m, colour, side)
    for name, (x, y, _) in field.beacons().items():
        out[name] = Landmark(name, "beacon", x, y, field.beacon_height_m)
    return out


def post_head_angles(percepts: Percepts, post: GoalPostPercept) -> tuple[float, float]:
    """The head angles a post was seen at: its own when the vision filled them, else the frame's."""
    if post.head_yaw_rad != 0.0 or post.head_pitch_rad != 0.0:
        return post.head_yaw_rad, post.head_pitch_rad
    return percepts.head_yaw_rad, percepts.head_pitch_rad


def frame_posts(percepts: Percepts) -> tuple[GoalPostPercept, ...]:
    """Every post of a frame: its posts, plus those only given inside a whole-goal percept; a
    post whose goal was seen whole takes its side from its place in the goal."""
    posts = list(percepts.posts)
    for goal in percepts.goals:
        for role, post in (("left", goal.left), ("right", goal.right)):
            sided = replace(post, side=role) if post.side == "unknown" else post
            if post in posts:
                posts[posts.index(post)] = sided
            else:
                posts.append(sided)
    return tuple(posts)


def resolved_sides(posts: tuple[GoalPostPercept, ...]) -> list[str]:
    """Each post's side, unknown ones resolved by order when two of one colour are seen."""
    sides = [p.side for p in posts]
    for colour in ("yellow", "blue"):
        idx = [i for i, p in enumerate(posts) if p.colour == colour]
        if len(idx) == 2 and all(sides[i] == "unknown" for i in idx):
            left, right = sorted(idx, key=lambda i: -posts[i].bearing_rad)
            sides[left], sides[right] = "left", "right"
    return sides


def candidate_names(colour: str, side: str) -> tuple[str, ...]:
    """The landmark names a post percept may be: one, or both posts of its colour."""
    if side in ("left", "right"):
        return (f"{colour}_{side}",)
    return (f"{colour}_left", f"{colour}_right")


def sightings_from_percepts(percepts: Percepts, field: FieldConfig = DEFAULT_FIELD) -> list[LandmarkSighting]:
    """Unambiguous landmark sightings in one frame: posts whose side stays unknown, unknown names
    and non-finite bearings are left out; a non-finite or non-positive distance is dropped."""
    marks = field_landmarks(field)
    out: list[LandmarkSighting] = []
    posts = frame_posts(percepts)
    view = camera_ground_offset_m(percepts.head_yaw_rad, percepts.head_pitch_rad, percepts.camera)
    seen = [(f"{p.colour}_{side}", p.bearing_rad, p.distance_m, camera_ground_offset_m(*post_head_angles(percepts, p), percepts.camera))
            for p, side in zip(posts, resolved_sides(posts))]
    seen += [(b.name, b.bearing_rad, b.distance_m, view) for b in percepts.beacons]
    for name, bearing, distance, viewpoint in seen:
        if name not in marks or not math.isfinite(bearing):
            continue
        if distance is not None and not (math.isfinite(distance) and distance > 0.0):
            distance = None
        out.append(LandmarkSighting(marks[name].x_m, marks[name].y_m, bearing, distance, viewpoint))
    return out
