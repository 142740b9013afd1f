"""MJCF of the 2010 Kid-size field: carpet with painted lines, goals, beacons, ball.

Everything comes from one `FieldConfig`. The lines are painted into the carpet's texture (one
plane instead of dozens of boxes keeps the renderer fast); goals and beacons are primitive geoms
whose names start with their colour class, so segmentation rendering can label them.
"""

from __future__ import annotations

import math

import cv2
import numpy as np

from robotstadium.field import COLOURS_RGBA, FieldConfig

TEXTURE_PX_PER_M = 100
CARPET_TEXTURE = "carpet.png"
#: collision bits: world and ball use bit 0; robots use bits 1..6 (see robot_model)
WORLD_CONTYPE = 1
ALL_ROBOTS_MASK = 0b1111110


def _rgba(name: str) -> str:
    return " ".join(f"{c:.3f}" for c in COLOURS_RGBA[name])


def carpet_texture_png(cfg: FieldConfig) -> bytes:
    """The carpet as a PNG: green with the white lines drawn at their real widths."""
    w = int(round(cfg.carpet_length_m * TEXTURE_PX_PER_M))
    h = int(round(cfg.carpet_width_m * TEXTURE_PX_PER_M))
    green = tuple(int(round(255 * c)) for c in COLOURS_RGBA["green"][:3])
    img = np.empty((h, w, 3), np.uint8)
    img[:] = green

    def px(x_m: float, y_m: float) -> tuple[int, int]:
        return int(round((x_m + cfg.carpet_length_m / 2) * TEXTURE_PX_PER_M)), int(
            round((cfg.carpet_width_m / 2 - y_m) * TEXTURE_PX_PER_M)
        )

    lw = cfg.line_width_m
    white = (255, 255, 255)

    def rect(x0: float, y0: float, x1: float, y1: float) -> None:
        a, b = px(min(x0, x1), max(y0, y1)), px(max(x0, x1), min(y0, y1))
        cv2.rectangle(img, a, (b[0] - 1, b[1] - 1), white, thickness=-1)

    hl, hw = cfg.half_length_m, cfg.half_width_m
    # boundary: the field size is measured between the outer edges of the lines
    rect(-hl, hw - lw, hl, hw)
    rect(-hl, -hw, hl, -hw + lw)
    rect(-hl, -hw, -hl + lw, hw)
    rect(hl - lw, -hw, hl, hw)
    rect(-lw / 2, -hw, lw / 2, hw)  # centre line
    cx, cy = px(0, 0)
    r_px = int(round((cfg.centre_circle_diameter_m / 2 - lw / 2) * TEXTURE_PX_PER_M))
    cv2.circle(img, (cx, cy), r_px, white, thickness=int(round(lw * TEXTURE_PX_PER_M)), lineType=cv2.LINE_AA)
    gd, gw = cfg.goal_area_depth_m, cfg.goal_area_width_m / 2
    for s in (-1, 1):
        x_line = s * hl
        x_front = s * (hl - gd)
        rect(x_front - lw / 2, -gw, x_front + lw / 2, gw)
        rect(x_line, gw - lw, x_front, gw)
        rect(x_line, -gw, x_front, -gw + lw)
        mx = s * (hl - cfg.penalty_mark_distance_m)
        rect(mx - lw, -lw / 2, mx + lw, lw / 2)
        rect(mx - lw / 2, -lw, mx + lw / 2, lw)
    rect(-lw, -lw / 2, lw, lw / 2)  # centre mark
    ok, buf = cv2.imencode(".png", img[:, :, ::-1])
    assert ok
    return buf.tobytes()


def _cyl(name: str, p0, p1, radius_m: float, colour: str, collide: bool = True) -> str:
    coll = f'contype="{WORLD_CONTYPE}" conaffinity="{ALL_ROBOTS_MASK | 1}"' if collide else 'contype="0" conaffinity="0"'
    a = " ".join(f"{v:.4f}" for v in (*p0, *p1))
    return f'<geom name="{name}" type="cylinder" fromto="{a}" size="{radius_m:.4f}" rgba="{_rgba(colour)}" {coll}/>'


def _goal_xml(cfg: FieldConfig, colour: str) -> str:
    s = 1.0 if colour == "yellow" else -1.0
    x, y = cfg.goal_posts(colour)["left"]
    y = abs(y)
    r = cfg.goal_post_diameter_m / 2
    top = cfg.goal_crossbar_height_m
    back = x + s * cfg.goal_depth_m
    parts = [
        _cyl(f"{colour}_post_left", (x, y, 0), (x, y, top), r, colour),
        _cyl(f"{colour}_post_right", (x, -y, 0), (x, -y, top), r, colour),
        _cyl(f"{colour}_crossbar", (x, -y - r, top - r), (x, y + r, top - r), r, colour),
    ]
    # the back frame is white, thin, and the net a translucent grey: only posts and bar are coloured
    fr = 0.015
    for sy in (-1, 1):
        parts.append(_cyl(f"white_goalframe_side_{colour}_{sy}", (x, sy * y, top - r), (back, sy * y, top - r), fr, "white"))
        parts.append(_cyl(f"white_goalframe_bottom_{colour}_{sy}", (x, sy * y, fr), (back, sy * y, fr), fr, "white"))
        parts.append(_cyl(f"white_goalframe_back_{colour}_{sy}", (back, sy * y, 0), (back, sy * y, top - r), fr, "white"))
    parts.append(_cyl(f"white_goalframe_backbar_{colour}", (back, -y, top - r), (back, y, top - r), fr, "white"))
    depth = cfg.goal_depth_m
    net = f'contype="{WORLD_CONTYPE}" conaffinity="{ALL_ROBOTS_MASK | 1}" rgba="{_rgba("net_grey")}" group="{SPECTATOR_ONLY_GROUP}"'
    parts.append(f'<geom name="net_back_{colour}" type="box" pos="{back + s * 0.01:.3f} 0 {top / 2:.3f}" size="0.005 {y:.3f} {top / 2:.3f}" {net}/>')
    for sy in (-1, 1):
        parts.append(
            f'<geom name="net_side_{colour}_{sy}" type="box" pos="{x + s * depth / 2:.3f} {sy * (y + r + 0.005):.3f} {top / 2:.3f}" '
            f'size="{depth / 2:.3f} 0.005 {top / 2:.3f}" {net}/>'
        )
    parts.append(f'<geom name="net_top_{colour}" type="box" pos="{x + s * depth / 2:.3f} 0 {top:.3f}" size="{depth / 2:.3f} {y:.3f} 0.005" {net}/>')
    return "\n    ".join(parts)


def _beacons_xml(cfg: FieldConfig) -> str:
    parts = []
    seg = cfg.beacon_height_m / 3
    r = cfg.beacon_diameter_m / 2
    for name, (x, y, colours) in cfg.beacons().items():
        for k, colour in enumerate(colours):
            parts.append(_cyl(f"{colour}_{name}_{k}", (x, y, k * seg), (x, y, (k + 1) * seg), r, colour))
    return "\n    ".join(parts)


def field_worldbody_xml(cfg: FieldConfig) -> str:
    """Worldbody children for the field (carpet, goals, beacons, lights) and the ball body."""
    b = cfg.ball
    carpet = (
        f'<geom name="green_carpet" type="plane" size="{cfg.carpet_length_m / 2} {cfg.carpet_width_m / 2} 10" '
        f'material="carpet" contype="{WORLD_CONTYPE}" conaffinity="{ALL_ROBOTS_MASK | 1}" friction="1 0.005 0.0001"/>'
    )
    ball = (
        f'<body name="ball" pos="0 0 {b.radius_m}"><freejoint name="ball_free"/>'
        f'<geom name="orange_ball" type="sphere" size="{b.radius_m}" mass="{b.mass_kg}" rgba="{_rgba("orange")}" '
        f'condim="6" priority="1" friction="{b.sliding_friction} {b.torsional_friction} {b.rolling_friction}" '
        f'solref="{b.solref_timeconst_s} {b.solref_dampratio}" contype="{WORLD_CONTYPE}" conaffinity="{ALL_ROBOTS_MASK | 1}"/>'
        f"</body>"
    )
    lights = (
        '<light name="sun" directional="true" pos="0 0 6" dir="0.2 0.1 -1" diffuse="0.55 0.55 0.55" '
        'specular="0 0 0" castshadow="false"/>'
    )
    parts = [lights, carpet, _goal_xml(cfg, "yellow"), _goal_xml(cfg, "blue"), _beacons_xml(cfg), ball]
    return "\n    ".join(parts + _hall_walls_xml(cfg))


#: geom groups: the nets are drawn for spectators only (translucent boxes cost llvmpipe about
#: 0.3 ms an image and tell a robot nothing), the hall's walls for the robots' cameras only
SPECTATOR_ONLY_GROUP = 2
CAMERA_ONLY_GROUP = 3
HALL_WALL_HEIGHT_M = 2.5
HALL_WALL_HALF_THICKNESS_M = 0.05


def _hall_walls_xml(cfg: FieldConfig) -> list[str]:
    """Four grey walls standing on the carpet's edges, seen only by the robots' cameras (group 3).

    They stand in for the skybox, which costs llvmpipe half a millisecond an image (and, on the
    carpet's edge, no floor beyond it is needed); the overview keeps its sky. No collisions."""
    t = HALL_WALL_HALF_THICKNESS_M
    hx, hy = cfg.carpet_length_m / 2 + t, cfg.carpet_width_m / 2 + t
    h = HALL_WALL_HEIGHT_M / 2
    walls = {"wall_x+": (hx, 0, t, hy), "wall_x-": (-hx, 0, t, hy), "wall_y+": (0, hy, hx, t), "wall_y-": (0, -hy, hx, t)}
    return [
        f'<geom name="{name}" type="box" pos="{x} {y} {h}" size="{sx} {sy} {h}" rgba="0.62 0.64 0.68 1" '
        f'group="{CAMERA_ONLY_GROUP}" contype="0" conaffinity="0"/>'
        for name, (x, y, sx, sy) in walls.items()
    ]


def field_assets_xml(cfg: FieldConfig) -> str:
    return (
        '<texture name="sky" type="skybox" builtin="gradient" rgb1="0.78 0.80 0.84" rgb2="0.55 0.57 0.60" width="64" height="64"/>'
        f'<texture name="carpet" type="2d" file="{CARPET_TEXTURE}"/>'
        '<material name="carpet" texture="carpet" texrepeat="1 1" texuniform="false" specular="0" shininess="0"/>'
    )


def goal_line_half_width(cfg: FieldConfig) -> float:
    return math.fabs(cfg.post_centre_y_m) - cfg.goal_post_diameter_m / 2
