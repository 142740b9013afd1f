"""Beacons: poles of three stacked segments, yellow-blue-yellow (+y) or blue-yellow-blue (-y).

A beacon is found as a connected region of goal colours (yellow or blue) whose columns read, from
the bottom up, three alternating segments of similar height. A goal post is a single colour all
along and much taller than a beacon (0.9 m against 0.45 m), so the two never share this test.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from robotstadium.field import FieldConfig
from robotstadium.perception import colour_table as ct
from robotstadium.perception.camera_model import CameraView
from robotstadium.representations import BeaconPercept


@dataclass(frozen=True)
class BeaconConfig:
    min_width_px: int = 2
    min_segment_px: int = 1
    #: each segment's height over the mean segment height (they are equal on the pole)
    segment_ratio_min: float = 0.45
    segment_ratio_max: float = 1.8
    row_fill: float = 0.5  # share of a row in one colour to count it for that colour
    width_tolerance: float = 0.6  # measured width against the width expected from the foot distance


def _segments(rows: np.ndarray) -> list[tuple[int, int]]:
    """(label, length) runs of a top-to-bottom row sequence, unknown rows dropped."""
    out: list[list[int]] = []
    for value in rows.tolist():
        if value == ct.UNKNOWN:
            continue
        if out and out[-1][0] == value:
            out[-1][1] += 1
        else:
            out.append([value, 1])
    return [(v, n) for v, n in out]


def _identify(segs: list[tuple[int, int]], top_cut: bool, bottom_cut: bool, field: FieldConfig, cfg: BeaconConfig) -> str | None:
    """The beacon whose colours read as `segs` (top to bottom), or None.

    Three segments of similar height must match a beacon's order exactly. When the image border
    cuts the pole, two segments with the whole end segment still tell the beacons apart: their
    end colours differ (yellow at both ends of the +y pole, blue at both ends of the -y pole)."""
    colours = {name: tuple(ct.CLASS_INDEX[c] for c in cs) for name, (_, _, cs) in field.beacons().items()}
    seen = tuple(v for v, _ in reversed(segs))  # bottom up
    lengths = np.array([n for _, n in reversed(segs)], dtype=float)
    if len(segs) == 3:
        whole = lengths[int(bottom_cut): 3 - int(top_cut)]  # cut segments are shorter: judge whole ones
        ratio = whole / whole.mean() if whole.size else np.ones(1)
        if not np.all((ratio >= cfg.segment_ratio_min) & (ratio <= cfg.segment_ratio_max)):
            return None
        return next((n for n, c in colours.items() if c == seen), None)
    if len(segs) == 2 and top_cut != bottom_cut:
        # the end segment is whole; the middle one, cut or not, is no longer than a segment
        whole, other = (lengths[0], lengths[1]) if top_cut else (lengths[1], lengths[0])
        if other > cfg.segment_ratio_max * whole:
            return None
        return next((n for n, c in colours.items() if (c[:2] == seen if top_cut else c[1:] == seen)), None)
    return None


def detect_beacons(
    labels: np.ndarray, view: CameraView, field: FieldConfig, cfg: BeaconConfig = BeaconConfig()
) -> tuple[BeaconPercept, ...]:
    mask = (labels == ct.YELLOW) | (labels == ct.BLUE)
    rows, cols = np.flatnonzero(mask.any(axis=1)), np.flatnonzero(mask.any(axis=0))
    if rows.size == 0:
        return ()
    r0, c0 = int(rows[0]), int(cols[0])  # label only the goal-coloured part of the image
    crop = mask[r0 : rows[-1] + 1, c0 : cols[-1] + 1].astype(np.uint8)
    count, _, stats, _ = cv2.connectedComponentsWithStats(crop, connectivity=8, ltype=cv2.CV_16U)
    found: list[BeaconPercept] = []
    for k in range(1, count):
        x, y, w, h, _ = (int(v) for v in stats[k])
        x, y = x + c0, y + r0
        if w < cfg.min_width_px or h < 3 * cfg.min_segment_px:
            continue
        block = labels[y : y + h, x : x + w]
        yellow = (block == ct.YELLOW).mean(axis=1)
        blue = (block == ct.BLUE).mean(axis=1)
        per_row = np.where(yellow >= cfg.row_fill, ct.YELLOW, np.where(blue >= cfg.row_fill, ct.BLUE, ct.UNKNOWN))
        segs = _segments(per_row)
        segs = [s for s in segs if s[1] >= cfg.min_segment_px]
        name = _identify(segs, y == 0, y + h >= labels.shape[0], field, cfg)
        if name is None:
            continue
        centre_x = x + (w - 1) / 2.0
        centre_y = y + (h - 1) / 2.0
        distance = None
        bottom = y + h - 1
        below = labels[min(bottom + 1, labels.shape[0] - 1), x : x + w]
        if bottom < labels.shape[0] - 1 and 2 * np.count_nonzero((below == ct.GREEN) | (below == ct.WHITE)) >= w:
            ground = view.intersect_height(centre_x, bottom + 0.5, 0.0)
            if ground is not None:
                horiz = np.linalg.norm(ground[:2] - view.position_m[:2])
                expected_w = view.focal_px * field.beacon_diameter_m / max(horiz, 1e-3)
                if abs(w - expected_w) > cfg.width_tolerance * expected_w + 1.5:
                    continue
                direction = (ground[:2] - view.position_m[:2]) / max(horiz, 1e-9)
                centre = ground[:2] + direction * field.beacon_diameter_m / 2.0
                distance = float(np.hypot(*centre))
        found.append(BeaconPercept(
            name=name, bearing_rad=view.bearing_rad(centre_x, centre_y),
            image_x_px=centre_x, distance_m=distance,
        ))
    return tuple(found)
