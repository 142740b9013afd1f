"""Goal posts, the paper's way (Section V.B, Fig. 5): scan a horizontal band for the goal colour.

Runs of goal-coloured columns in a band 7 px high are post candidates. The band lies on the
horizon (the image row of the camera's own height): the paper's image-centre band when the head is
level, and a band every post still crosses when the head pitches, since posts (0.9 m) are taller
than the camera is high (about 0.5 m). Each candidate is grown up and down its columns; the
pixels above it tell the left post from the right (the crossbar runs from the top of the post
towards the other post); a stack of yellow and blue is a beacon, not a post. The bearing comes from
the column through the camera pose; the distance from the post's foot where it stands on visible
carpet.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from robotstadium.field import FieldConfig
from robotstadium.perception import colour_table as ct
from robotstadium.perception.camera_model import CameraView
from robotstadium.representations import GoalPostPercept

GOAL_COLOURS = {"yellow": ct.YELLOW, "blue": ct.BLUE}


@dataclass(frozen=True)
class GoalPostConfig:
    band_height_px: int = 7  # the paper: 5 to 11
    column_fill: float = 0.5  # share of a band column in goal colour for it to count
    max_gap_px: int = 1  # gaps this wide inside a run are bridged (a misclassified pixel)
    min_width_px: int = 2
    row_fill: float = 0.5  # share of a candidate's row in goal colour while growing it
    min_height_to_width: float = 2.0  # posts are tall; a crossbar seen in the band is not
    crossbar_rows: int = 3  # rows at the post's top searched for the crossbar
    crossbar_min_px: int = 3  # the crossbar must run at least this far beside the post
    crossbar_min_cut_px: int = 8  # ... and this far when the post is cut by the image's side border
    width_tolerance: float = 0.5  # measured width may differ from the foot-distance width by this share


@dataclass(frozen=True)
class PostCandidate:
    """A goal-coloured run in the band grown into a vertical segment (image pixels, inclusive)."""

    colour: str
    left_px: int
    right_px: int
    top_px: int
    bottom_px: int
    band_row_px: float

    @property
    def width_px(self) -> int:
        return self.right_px - self.left_px + 1

    @property
    def height_px(self) -> int:
        return self.bottom_px - self.top_px + 1

    @property
    def centre_x_px(self) -> float:
        return (self.left_px + self.right_px) / 2.0


def band_rows(view: CameraView, width: int, height: int, band_height_px: int) -> np.ndarray:
    """(band_height, width) row indices of the scan band, following the horizon line."""
    half = band_height_px // 2
    h0, h1 = view.horizon_row_px(0.0), view.horizon_row_px(width - 1.0)
    if h0 is None or h1 is None:
        centre = np.full(width, (height - 1) / 2.0)
    else:
        centre = np.linspace(h0, h1, width)
    centre = np.clip(np.rint(centre), half, height - 1 - half).astype(np.int32)
    return centre[None, :] + np.arange(-half, half + 1, dtype=np.int32)[:, None]


def _runs(hit: np.ndarray, max_gap: int) -> list[tuple[int, int]]:
    """Inclusive [start, end] runs of True, bridging gaps up to max_gap."""
    idx = np.flatnonzero(hit)
    if idx.size == 0:
        return []
    breaks = np.flatnonzero(np.diff(idx) > max_gap + 1)
    starts = np.concatenate(([idx[0]], idx[breaks + 1]))
    ends = np.concatenate((idx[breaks], [idx[-1]]))
    return list(zip(starts.tolist(), ends.tolist()))


def find_candidates(labels: np.ndarray, rows: np.ndarray, colour: str, cfg: GoalPostConfig) -> list[PostCandidate]:
    """Runs of goal colour in the band `rows` (from band_rows), grown along their columns."""
    height, width = labels.shape
    code = GOAL_COLOURS[colour]
    band = labels[rows, np.arange(width)[None, :]] == code
    hit = np.count_nonzero(band, axis=0) >= cfg.column_fill * rows.shape[0]
    if not hit.any():
        return []
    out = []
    for u0, u1 in _runs(hit, cfg.max_gap_px):
        if u1 - u0 + 1 < cfg.min_width_px:
            continue
        centre_row = int(rows[rows.shape[0] // 2, (u0 + u1) // 2])
        strip = np.count_nonzero(labels[:, u0 : u1 + 1] == code, axis=1) >= cfg.row_fill * (u1 - u0 + 1)
        if not strip[centre_row]:
            continue
        # the run of goal-coloured rows through the band row: the post's extent
        above = np.flatnonzero(~strip[:centre_row])
        below = np.flatnonzero(~strip[centre_row:])
        top = int(above[-1]) + 1 if above.size else 0
        bottom = centre_row + int(below[0]) - 1 if below.size else height - 1
        out.append(PostCandidate(colour, u0, u1, top, bottom, float(centre_row)))
    return out


def _is_stacked(labels: np.ndarray, c: PostCandidate) -> bool:
    """A beacon: the other goal colour directly above or below the candidate in its columns."""
    other = ct.BLUE if c.colour == "yellow" else ct.YELLOW
    cols = labels[:, c.left_px : c.right_px + 1]
    for row in (c.top_px - 1, c.top_px - 2, c.bottom_px + 1, c.bottom_px + 2):
        if 0 <= row < labels.shape[0] and (cols[row] == other).mean() >= 0.5:
            return True
    return False


def crossbar_side(labels: np.ndarray, c: PostCandidate, cfg: GoalPostConfig, cut_side: bool = False) -> str:
    """'left' when the crossbar leaves the top of the post to the right (the post is the goal's
    left one, seen from the field), 'right' for the opposite, 'unknown' when no crossbar is seen.

    The crossbar overhangs each post's outer side by its radius: that stub is at most about a
    post's width, so the crossbar must reach further than that. A post cut by the image's side
    border may have its real crossbar beyond the border: only a long reach inwards counts then."""
    code = GOAL_COLOURS[c.colour]
    height, width = labels.shape
    reach_left = reach_right = 0
    for row in range(c.top_px, min(height, c.top_px + cfg.crossbar_rows)):
        line = labels[row] == code
        u = c.left_px - 1
        while u >= 0 and line[u]:
            u -= 1
        reach_left = max(reach_left, c.left_px - 1 - u)
        u = c.right_px + 1
        while u < width and line[u]:
            u += 1
        reach_right = max(reach_right, u - c.right_px - 1)
    longer, shorter = max(reach_left, reach_right), min(reach_left, reach_right)
    needed = max(cfg.crossbar_min_px, c.width_px + 1)
    if cut_side:
        needed = max(needed, cfg.crossbar_min_cut_px, 2 * c.width_px)
    if longer < needed or longer < 2 * shorter:
        return "unknown"
    return "left" if reach_right > reach_left else "right"


def _foot_visible(labels: np.ndarray, c: PostCandidate) -> bool:
    """The foot is seen when the post ends on carpet (green or a white line) inside the image."""
    if c.bottom_px >= labels.shape[0] - 1:
        return False
    below = labels[c.bottom_px + 1, c.left_px : c.right_px + 1]
    return bool(2 * np.count_nonzero((below == ct.GREEN) | (below == ct.WHITE)) >= below.size)


def _elevation_rad(view: CameraView, u_px: float, v_px: float) -> float:
    ray = view.ray(u_px, v_px)
    return math.atan2(float(ray[2]), math.hypot(float(ray[0]), float(ray[1])))


def _range_from_foot_and_top(view: CameraView, c: PostCandidate, u_px: float, range_m: float, field: FieldConfig) -> float:
    """Horizontal range of the post's axis from the camera, fitted to both its foot and its top.

    The foot alone fixes the range from one image row: at 5 m a row is 5 % of it. The crossbar's
    top (at crossbar height, over the post's axis) is another row whose error is independent, so
    a least-squares fit of both elevations (a few Gauss-Newton steps) averages the two.
    """
    h = float(view.position_m[2])
    r = field.goal_post_diameter_m / 2.0
    foot = _elevation_rad(view, u_px, c.bottom_px + 0.5)
    top = _elevation_rad(view, u_px, c.top_px - 0.5)
    d = range_m
    for _ in range(4):
        res = np.array([foot - math.atan2(-h, d - r), top - math.atan2(field.goal_crossbar_height_m - h, d)])
        # derivatives of the predicted elevations with respect to the range
        jac = np.array([h / ((d - r) ** 2 + h * h), -(field.goal_crossbar_height_m - h) / (d * d + (field.goal_crossbar_height_m - h) ** 2)])
        d = max(d + float(jac @ res) / float(jac @ jac), 2 * r)
    return d


def _visible_height_m(view: CameraView, c: PostCandidate, horizontal_m: float) -> float:
    """Height on the pole seen at the image's top edge, for a pole at that horizontal distance."""
    ray = view.ray(c.centre_x_px, -0.5)
    run = math.hypot(float(ray[0]), float(ray[1]))
    return float(view.position_m[2] + ray[2] * horizontal_m / max(run, 1e-9))


def _measure(labels: np.ndarray, view: CameraView, field: FieldConfig, cfg: GoalPostConfig, c: PostCandidate):
    """(axis column, side, distance, position) of a candidate, or None when it is no post."""
    width = labels.shape[1]
    touches_top = c.top_px == 0
    # a post cut by the left or right border: only its inner edge is where it seems
    cut_side = c.left_px == 0 or c.right_px == width - 1
    if c.height_px < cfg.min_height_to_width * c.width_px and not touches_top:
        return None
    if _is_stacked(labels, c):
        return None
    side = crossbar_side(labels, c, cfg, cut_side)
    centre_x, distance, position = c.centre_x_px, None, None
    if not _foot_visible(labels, c):
        return centre_x, side, distance, position
    ground = view.intersect_height(centre_x, c.bottom_px + 0.5, 0.0)
    if ground is None:
        return centre_x, side, distance, position
    range_m = float(np.linalg.norm(ground[:2] - view.position_m[:2]))
    expected_w = view.focal_px * field.goal_post_diameter_m / max(range_m, 1e-3)
    slack = cfg.width_tolerance * expected_w + 1.5
    if c.width_px > expected_w + slack or (not cut_side and c.width_px < expected_w - slack):
        return None  # a goal-coloured blob whose size does not fit a post there
    if touches_top and _visible_height_m(view, c, range_m) < field.beacon_height_m / 3 + 0.03:
        return None  # all we see could be a beacon's lowest segment, its other colours above the image
    if cut_side and c.width_px < expected_w:
        centre_x = c.right_px + 0.5 - expected_w / 2 if c.left_px == 0 else c.left_px - 0.5 + expected_w / 2
        ground = view.intersect_height(centre_x, c.bottom_px + 0.5, 0.0)
        if ground is None:
            return None
    horiz = ground[:2] - view.position_m[:2]
    direction = horiz / max(float(np.linalg.norm(horiz)), 1e-9)
    # the foot pixel is the post's front face: its axis lies one radius further
    reach = float(np.linalg.norm(horiz)) + field.goal_post_diameter_m / 2.0
    if side != "unknown" and not touches_top:
        # the crossbar's top is in view too: a second, independent row for the range
        reach = _range_from_foot_and_top(view, c, centre_x, reach, field)
    centre = view.position_m[:2] + reach * direction
    position = (float(centre[0]), float(centre[1]))
    return centre_x, side, math.hypot(*position), position


def detect_posts(
    labels: np.ndarray, view: CameraView, field: FieldConfig, cfg: GoalPostConfig = GoalPostConfig(),
    head_yaw_rad: float = 0.0, head_pitch_rad: float = 0.0,
) -> tuple[GoalPostPercept, ...]:
    """Every goal post in a segmented image, left to right, yellow then blue."""
    percepts: list[GoalPostPercept] = []
    rows = band_rows(view, labels.shape[1], labels.shape[0], cfg.band_height_px)
    for colour in GOAL_COLOURS:
        found = []
        for c in find_candidates(labels, rows, colour, cfg):
            measured = _measure(labels, view, field, cfg, c)
            if measured is None:
                continue
            centre_x, side, distance, position = measured
            found.append((c, side, view.bearing_rad(centre_x, c.band_row_px), distance, position, centre_x))
        found = _resolve_sides(found)
        for c, side, bearing, distance, position, centre_x in found:
            percepts.append(GoalPostPercept(
                colour=colour, side=side, bearing_rad=bearing, image_x_px=centre_x, distance_m=distance,
                head_yaw_rad=head_yaw_rad, head_pitch_rad=head_pitch_rad, image_top_px=c.top_px,
                image_bottom_px=c.bottom_px, width_px=c.width_px, position_m=position,
            ))
    return tuple(percepts)


def _resolve_sides(found: list) -> list:
    """Two posts of one goal: the image order settles what the crossbar test left open."""
    if len(found) != 2:
        return found
    (a, sa, *ra), (b, sb, *rb) = sorted(found, key=lambda f: f[0].centre_x_px)
    if b.left_px - a.right_px < max(a.width_px, b.width_px):
        return found  # too close together for two posts 1.5 m apart: pieces of one, split by something in front
    if sa == sb or "unknown" in (sa, sb):
        sa, sb = "left", "right"
    return [(a, sa, *ra), (b, sb, *rb)]
