"""Other robots: the team's colour band round the waist, and the body below it down to the feet.

Every Nao wears its team's colour (cyan or magenta) as a band round the bottom of its torso. A
band blob is a robot when it is as wide as a torso at its distance. Its position is where the
robot stands: the ray through the lowest body pixel under the band (the first green row below
it, scanning down the band's columns) meets the ground; when the feet are below the image or
hidden, the ray through the band's centre meets the band's own height. Pure image geometry: the
labels, the camera pose from the joint angles, nothing of the simulator.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np

from robotstadium.perception import colour_table as ct
from robotstadium.perception.camera_model import CameraView
from robotstadium.representations import RobotPercept

TEAM_CLASSES = {ct.CYAN: "cyan", ct.MAGENTA: "magenta"}


@dataclass(frozen=True)
class RobotDetectorConfig:
    min_area_px: int = 3  # a band at 4 m is about 6 x 1 px in a 160 x 120 image
    #: the band's height above the ground: the torso origin of a standing Nao (about 0.31 m, knees
    #: bent) less the band's offset (0.03 m)
    band_height_m: float = 0.28
    #: the band's visible width, between its narrow side (0.094 m) and its diagonal (0.16 m)
    band_width_min_m: float = 0.06
    band_width_max_m: float = 0.22
    #: a pixel of anti-aliasing and the blob's own quantisation on either side
    width_slack_px: float = 2.0
    #: feet and band disagree by more than this share of the distance: the band is used
    feet_band_agreement: float = 0.35
    max_distance_m: float = 6.0
    #: band blobs this close (px) are one robot (an arm in front of the band splits it)
    merge_gap_px: int = 2


def _ground_row(labels: np.ndarray, x0: int, x1: int, y_from: int) -> int | None:
    """The last body row before green under columns x0..x1, scanning down from y_from; None when
    the body reaches the image's bottom (the feet are out of view)."""
    h = labels.shape[0]
    band = labels[y_from:, x0: x1 + 1]
    if band.size == 0:
        return None
    green_share = (band == ct.GREEN).mean(axis=1)
    rows = np.flatnonzero(green_share > 0.5)
    if rows.size == 0:
        return None
    row = y_from + int(rows[0]) - 1
    return row if row < h - 1 else None


def find_robots(labels: np.ndarray, view: CameraView, cfg: RobotDetectorConfig = RobotDetectorConfig()) -> tuple[RobotPercept, ...]:
    """Every robot whose team band is in the image, nearest first."""
    found: list[RobotPercept] = []
    kernel = np.ones((1, 1 + 2 * cfg.merge_gap_px), np.uint8)
    for cls, colour in TEAM_CLASSES.items():
        mask = (labels == cls).astype(np.uint8)
        if not mask.any():
            continue
        merged = cv2.dilate(mask, kernel)
        count, comp, stats, _ = cv2.connectedComponentsWithStats(merged, connectivity=8)
        for k in range(1, count):
            x, y, w, h, _ = (int(v) for v in stats[k])
            area = int(mask[comp == k].sum())
            if area < cfg.min_area_px:
                continue
            # the dilation widened the blob: the band's own extent
            cols = np.flatnonzero((mask & (comp == k)).any(axis=0))
            x0, x1 = int(cols[0]), int(cols[-1])
            cx, cy = (x0 + x1) / 2.0, y + (h - 1) / 2.0
            percept = _locate(labels, view, cfg, colour, x0, x1, cx, cy, y + h)
            if percept is not None:
                found.append(percept)
    return tuple(sorted(found, key=lambda p: math.hypot(p.x_m, p.y_m)))


def _locate(labels, view: CameraView, cfg: RobotDetectorConfig, colour: str, x0: int, x1: int,
            cx: float, cy: float, below_row: int) -> RobotPercept | None:
    band = view.intersect_height(cx, cy, cfg.band_height_m)
    feet_row = _ground_row(labels, x0, x1, below_row)
    feet = view.intersect_height(cx, feet_row + 0.5, 0.0) if feet_row is not None else None
    where, source = band, "band"
    if feet is not None:
        d_feet = math.hypot(feet[0], feet[1])
        d_band = math.hypot(band[0], band[1]) if band is not None else math.inf
        if band is None or abs(d_feet - d_band) <= cfg.feet_band_agreement * d_band:
            where, source = feet, "feet"
    if where is None:
        return None
    distance = math.hypot(where[0], where[1])
    if distance > cfg.max_distance_m:
        return None
    # the band must be as wide as a torso at that distance (a blue beacon segment is not)
    d_cam = view.distance_to_camera_m((where[0], where[1], cfg.band_height_m))
    width_px = x1 - x0 + 1
    cut = x0 == 0 or x1 == labels.shape[1] - 1
    wide_enough = width_px + cfg.width_slack_px >= view.focal_px * cfg.band_width_min_m / d_cam
    narrow_enough = width_px - cfg.width_slack_px <= view.focal_px * cfg.band_width_max_m / d_cam
    if not narrow_enough or (not wide_enough and not cut):
        return None
    return RobotPercept(x_m=float(where[0]), y_m=float(where[1]), team_colour=colour,
                        bearing_rad=math.atan2(float(where[1]), float(where[0])),
                        image_x_px=cx, image_y_px=cy, width_px=float(width_px), located_by=source)
