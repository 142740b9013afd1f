"""Scoring of one perception result against the stadium's truth, and the bench's summary figures.

What is "in view" is read from the simulator's segmentation of the same camera view, so that a
ball hidden behind a robot, or a post beside the image, is not held against the detectors:
- ball: within 3 m of the robot and at least 30 % of its disc's expected pixels orange;
- post: its point at the camera's height projects into the image onto goal-coloured pixels.
A detection is correct when it lies on the real object: a ball percept on orange pixels of the
segmentation; a post percept within the post's angular half-width (+1.5 deg) of its true bearing,
with its side either right or left open.
"""

from __future__ import annotations

import math

import cv2
import numpy as np

from robotstadium.field import DEFAULT_FIELD
from robotstadium.localization.landmarks import sightings_from_percepts
from robotstadium.localization.triangulation import triangulate
from robotstadium.perception import colour_table as ct
from robotstadium.perception.perceptor import Perception
from robotstadium.geometry import wrap_rad

BALL_RANGE_M = 3.0
BALL_MIN_VISIBLE_SHARE = 0.3
BEARING_SLACK_RAD = math.radians(1.5)


def _near(seg: np.ndarray, u: float, v: float, label: int, radius: int = 1) -> bool:
    h, w = seg.shape
    # a blob cut by the border has its centre outside: look at the nearest pixels inside
    iu, iv = int(np.clip(round(u), 0, w - 1)), int(np.clip(round(v), 0, h - 1))
    return bool((seg[max(0, iv - radius): iv + radius + 1, max(0, iu - radius): iu + radius + 1] == label).any())


def score_sample(k: int, result: Perception, seg: np.ndarray, truth, frame_ms: float) -> dict:
    f = DEFAULT_FIELD
    p, view = result.percepts, result.view
    me = truth.robots[0]
    c, s = math.cos(me.theta_rad), math.sin(me.theta_rad)

    def to_robot(x: float, y: float) -> tuple[float, float]:
        dx, dy = x - me.x_m, y - me.y_m
        return c * dx + s * dy, -s * dx + c * dy

    h, w = seg.shape
    row: dict = {"sample": k, "frame_ms": frame_ms, "robot": [me.x_m, me.y_m, me.theta_rad]}
    # --- ball -----------------------------------------------------------------------------------
    bx, by = to_robot(truth.ball.x_m, truth.ball.y_m)
    dist = math.hypot(bx, by)
    d_cam = view.distance_to_camera_m((bx, by, f.ball.radius_m))
    expected_area = math.pi * (view.focal_px * f.ball.radius_m / d_cam) ** 2
    orange = int((seg == ct.ORANGE).sum())
    row["ball_visible"] = bool(dist <= BALL_RANGE_M and orange >= max(2.0, BALL_MIN_VISIBLE_SHARE * expected_area))
    row["ball_detected"] = p.ball is not None
    row["ball_correct"] = bool(p.ball is not None and _near(seg, p.ball.image_x_px, p.ball.image_y_px, ct.ORANGE, int(p.ball.radius_px) + 1))
    row["ball_distance_m"] = dist
    if p.ball is not None and row["ball_correct"]:
        row["ball_error_m"] = math.hypot(p.ball.x_m - bx, p.ball.y_m - by)
        row["ball_error_rel"] = row["ball_error_m"] / max(dist, 1e-6)
    # --- posts ----------------------------------------------------------------------------------
    cam_x, cam_y, cam_z = (float(v) for v in view.position_m)
    truth_posts = []
    for colour in ("yellow", "blue"):
        code = ct.YELLOW if colour == "yellow" else ct.BLUE
        for side, (fx, fy) in f.goal_posts(colour).items():
            px, py = to_robot(fx, fy)
            pix = view.project((px, py, cam_z))
            in_view = pix is not None and 1 <= pix[0] <= w - 2 and 0 <= pix[1] <= h - 1 and _near(seg, pix[0], pix[1], code)
            rng_m = math.hypot(px - cam_x, py - cam_y)
            truth_posts.append({"colour": colour, "side": side, "in_view": bool(in_view),
                                "bearing": math.atan2(py - cam_y, px - cam_x), "distance": math.hypot(px, py),
                                "half_width": math.atan2(f.goal_post_diameter_m / 2, rng_m)})
    detections = []
    for post in p.posts:
        match = None
        for t in truth_posts:
            if t["colour"] == post.colour and abs(wrap_rad(post.bearing_rad - t["bearing"])) <= t["half_width"] + BEARING_SLACK_RAD:
                match = t
        ok = match is not None and post.side in (match["side"], "unknown")
        d = {"colour": post.colour, "side": post.side, "correct": bool(ok)}
        if ok:
            match["found"] = True
            d["bearing_error_deg"] = math.degrees(abs(wrap_rad(post.bearing_rad - match["bearing"])))
            if post.distance_m is not None:
                d["distance_error_rel"] = abs(post.distance_m - match["distance"]) / match["distance"]
        detections.append(d)
    row["posts_in_view"] = sum(t["in_view"] for t in truth_posts)
    row["posts_found"] = sum(t["in_view"] and t.get("found", False) for t in truth_posts)
    row["post_detections"] = detections
    row["goals"] = len(p.goals)
    row["beacons_in_view"], row["beacons_found"], row["beacon_detections"] = _score_beacons(p, view, seg, to_robot)
    # --- triangulation --------------------------------------------------------------------------
    sightings = sightings_from_percepts(p)
    tri = triangulate(sightings) if len(sightings) >= 2 else None
    if tri is not None:
        row["triangulation_error_m"] = math.hypot(tri.pose.x_m - me.x_m, tri.pose.y_m - me.y_m)
        row["triangulation_error_deg"] = math.degrees(abs(wrap_rad(tri.pose.theta_rad - me.theta_rad)))
        row["triangulation_method"] = tri.method
    return row


def _score_beacons(p, view, seg: np.ndarray, to_robot) -> tuple[int, int, list[bool]]:
    """(beacons in view, of them found, correctness of each beacon percept)."""
    f = DEFAULT_FIELD
    h, w = seg.shape
    cam_x, cam_y = float(view.position_m[0]), float(view.position_m[1])
    in_view = found = 0
    truth = {}
    for name, (fx, fy, _) in f.beacons().items():
        bx, by = to_robot(fx, fy)
        pix = view.project((bx, by, f.beacon_height_m / 2))
        visible = pix is not None and 1 <= pix[0] <= w - 2 and 0 <= pix[1] <= h - 1 and (
            _near(seg, pix[0], pix[1], ct.YELLOW) or _near(seg, pix[0], pix[1], ct.BLUE))
        truth[name] = (math.atan2(by - cam_y, bx - cam_x), math.atan2(f.beacon_diameter_m / 2, math.hypot(bx - cam_x, by - cam_y)))
        in_view += visible
        found += visible and any(b.name == name for b in p.beacons)
    correct = [abs(wrap_rad(b.bearing_rad - truth[b.name][0])) <= truth[b.name][1] + BEARING_SLACK_RAD for b in p.beacons]
    return in_view, found, correct


def _median(values) -> float | None:
    values = [v for v in values if v is not None]
    return float(np.median(values)) if values else None


def _ratio(num: int, den: int) -> float | None:
    return num / den if den else None


def summarize(rows: list[dict]) -> dict:
    visible = [r for r in rows if r["ball_visible"]]
    detected = [r for r in rows if r["ball_detected"]]
    dets = [d for r in rows for d in r["post_detections"]]
    known = [d for d in dets if d["correct"] and d["side"] != "unknown"]
    tri = [r for r in rows if "triangulation_error_m" in r]
    return {
        "samples": len(rows),
        "ball_visible_samples": len(visible),
        "ball_recall": _ratio(sum(r["ball_correct"] for r in visible), len(visible)),
        "ball_precision": _ratio(sum(r["ball_correct"] for r in detected), len(detected)),
        "ball_error_rel_median": _median(r.get("ball_error_rel") for r in visible),
        "posts_in_view": sum(r["posts_in_view"] for r in rows),
        "post_recall": _ratio(sum(r["posts_found"] for r in rows), sum(r["posts_in_view"] for r in rows)),
        "post_precision": _ratio(sum(d["correct"] for d in dets), len(dets)),
        "post_side_known_share": _ratio(len(known), sum(d["correct"] for d in dets)),
        "post_bearing_error_deg_median": _median(d.get("bearing_error_deg") for d in dets),
        "post_distance_error_rel_median": _median(d.get("distance_error_rel") for d in dets),
        "beacons_in_view": sum(r["beacons_in_view"] for r in rows),
        "beacon_recall": _ratio(sum(r["beacons_found"] for r in rows), sum(r["beacons_in_view"] for r in rows)),
        "beacon_precision": _ratio(sum(sum(r["beacon_detections"]) for r in rows), sum(len(r["beacon_detections"]) for r in rows)),
        "triangulation_samples": len(tri),
        "triangulation_error_m_median": _median(r["triangulation_error_m"] for r in tri),
        "triangulation_error_deg_median": _median(r["triangulation_error_deg"] for r in tri),
        "filter_error_m_median": None,  # filled by the walks of perception_bench
        "frame_ms_median": _median(r["frame_ms"] for r in rows),
        "camera_pose_ms_median": _median(r.get("camera_pose_ms") for r in rows),
        "frame_with_pose_ms_median": _median(r["frame_ms"] + r.get("camera_pose_ms", 0.0) for r in rows),
    }


def write_picture(path, pixels_rgb: np.ndarray, result: Perception, scale: int = 4) -> None:
    """Camera image and its segmentation side by side, detections drawn on both."""
    h, w = result.labels.shape
    panels = []
    for base in (pixels_rgb, ct.paint(result.labels)):
        img = cv2.resize(np.ascontiguousarray(base), (w * scale, h * scale), interpolation=cv2.INTER_NEAREST)
        for u in (0, w - 1):
            v = result.view.horizon_row_px(u)
            if v is not None:
                cv2.line(img, (0 if u == 0 else w * scale - 1, int((v + 0.5) * scale)), (w * scale - 1 if u else 0, int((v + 0.5) * scale)), (255, 0, 0), 1)
        for post in result.percepts.posts:
            x = int((post.image_x_px + 0.5) * scale)
            top, bottom = int((post.image_top_px or 0) * scale), int(((post.image_bottom_px or h - 1) + 1) * scale)
            cv2.rectangle(img, (x - 2 * scale, top), (x + 2 * scale, bottom), (255, 0, 0), 2)
            label = post.side[0].upper() + ("" if post.distance_m is None else f" {post.distance_m:.2f}m")
            cv2.putText(img, label, (x - 2 * scale, max(12, top + 12)), cv2.FONT_HERSHEY_SIMPLEX, 0.4, (255, 0, 0), 1)
        for beacon in result.percepts.beacons:
            x = int((beacon.image_x_px + 0.5) * scale)
            cv2.putText(img, beacon.name[7], (x - 4, 14), cv2.FONT_HERSHEY_SIMPLEX, 0.5, (255, 0, 255), 1)
        ball = result.percepts.ball
        if ball is not None:
            centre = (int((ball.image_x_px + 0.5) * scale), int((ball.image_y_px + 0.5) * scale))
            cv2.circle(img, centre, int(max(ball.radius_px, 1.5) * scale), (255, 0, 0), 2)
            cv2.putText(img, f"{ball.distance_m:.2f}m", (centre[0] + 6, centre[1]), cv2.FONT_HERSHEY_SIMPLEX, 0.4, (255, 0, 0), 1)
        panels.append(img)
    cv2.imwrite(str(path), cv2.cvtColor(np.hstack(panels), cv2.COLOR_RGB2BGR))
