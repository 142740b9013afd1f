"""The ball: orange connected components that are round and as big as a ball at their distance.

The blob's centre is taken as the image of the ball's centre (a 6.5 cm ball subtends a few
pixels, so the perspective shift of a sphere's outline is far below a pixel); its position is
where the camera ray through that point meets the plane z = ball radius, the projective geometry
of the camera pose rather than the paper's equation (1), which holds only for its own setup.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np

from robotstadium.field import BallSpec
from robotstadium.perception import colour_table as ct
from robotstadium.perception.camera_model import CameraView
from robotstadium.representations import BallPercept


@dataclass(frozen=True)
class BallConfig:
    min_area_px: int = 3  # a ball at 3 m covers about 12 px of a 160x120 image
    min_fill: float = 0.45  # blob area over its bounding circle's area (a disc fills 0.785 of its box)
    max_aspect: float = 1.8  # bounding box, when the blob is not cut by the image border
    #: measured radius over the radius a ball at the ray's distance would have
    size_ratio_min: float = 0.5
    size_ratio_max: float = 1.8
    max_distance_m: float = 8.0


@dataclass(frozen=True)
class BallCandidate:
    centre_x_px: float
    centre_y_px: float
    radius_px: float
    area_px: int
    score: float


def _blob_circle(x: int, y: int, w: int, h: int, area: int, shape: tuple[int, int]) -> tuple[float, float, float, bool]:
    """Centre and radius of the disc a blob is part of; cut blobs take their full side as diameter."""
    height, width = shape
    cut_x = x == 0 or x + w >= width
    cut_y = y == 0 or y + h >= height
    radius = max(w, h) / 2.0
    cx, cy = x + (w - 1) / 2.0, y + (h - 1) / 2.0
    # a disc cut by a border: its uncut extent gives the radius, the centre lies beyond the cut
    if cut_x and not cut_y:
        cx = (x + w - 1 - radius + 0.5) if x == 0 else (x + radius - 0.5)
    if cut_y and not cut_x:
        cy = (y + h - 1 - radius + 0.5) if y == 0 else (y + radius - 0.5)
    return cx, cy, radius, cut_x or cut_y


def find_ball(
    labels: np.ndarray, view: CameraView, ball: BallSpec = BallSpec(), cfg: BallConfig = BallConfig()
) -> BallPercept | None:
    """The most ball-like orange blob, or None."""
    mask = labels == ct.ORANGE
    rows, cols = np.flatnonzero(mask.any(axis=1)), np.flatnonzero(mask.any(axis=0))
    if rows.size == 0:
        return None
    # components of the orange part only: the ball is small, the crop makes labelling cheap
    r0, c0 = int(rows[0]), int(cols[0])
    crop = mask[r0 : rows[-1] + 1, c0 : cols[-1] + 1].astype(np.uint8)
    count, _, stats, centroids = cv2.connectedComponentsWithStats(crop, connectivity=8, ltype=cv2.CV_16U)
    best: tuple[float, BallPercept] | None = None
    for k in range(1, count):
        x, y, w, h, area = (int(v) for v in stats[k])
        x, y = x + c0, y + r0
        centroids[k] += (c0, r0)
        if area < cfg.min_area_px:
            continue
        cx, cy, radius, cut = _blob_circle(x, y, w, h, area, labels.shape)
        if not cut:
            if max(w, h) > cfg.max_aspect * min(w, h) + 1:
                continue
            if area < cfg.min_fill * math.pi * radius * radius:
                continue
            cx, cy = float(centroids[k][0]), float(centroids[k][1])
        centre = view.intersect_height(cx, cy, ball.radius_m)
        if centre is None:
            continue
        distance_cam = view.distance_to_camera_m(centre)
        if math.hypot(centre[0], centre[1]) > cfg.max_distance_m:
            continue
        expected = view.focal_px * ball.radius_m / max(distance_cam, 1e-3)
        # a pixel of anti-aliasing either way is worth a lot for a ball 2 px in radius
        ratio = (radius + 0.5) / (expected + 0.5)
        if not cfg.size_ratio_min <= ratio <= cfg.size_ratio_max:
            continue
        score = area * (1.0 - abs(math.log(ratio)))
        percept = BallPercept(
            x_m=float(centre[0]), y_m=float(centre[1]), image_x_px=cx, image_y_px=cy, radius_px=radius,
            bearing_rad=math.atan2(float(centre[1]), float(centre[0])),
        )
        if best is None or score > best[0]:
            best = (score, percept)
    return None if best is None else best[1]


def ball_in_field(percept: BallPercept, robot_x_m: float, robot_y_m: float, robot_theta_rad: float) -> tuple[float, float]:
    """The ball's field position given the robot's pose."""
    c, s = math.cos(robot_theta_rad), math.sin(robot_theta_rad)
    return robot_x_m + c * percept.x_m - s * percept.y_m, robot_y_m + s * percept.x_m + c * percept.y_m
