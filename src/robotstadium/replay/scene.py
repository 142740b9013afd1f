"""The stadium in Rerun, built from the compiled MJCF: every geom as a Rerun shape, logged once,
and every body's pose as a column per frame.

Entities: `world/field/...` for the world body's geoms (carpet with its painted lines, goals,
beacons), `world/ball`, `world/robots/r<k>/<link>` for each robot's links. Each body entity
carries its world pose; its shapes sit below it at their pose in the body's frame. Geoms that
only the robots' cameras see (the hall's walls) are left out.
"""

from __future__ import annotations

import mujoco
import numpy as np
import rerun as rr

from robotstadium.replay.columns import TIMELINE
from robotstadium.stadium.field_model import CAMERA_ONLY_GROUP

_SHAPE_ENTITY = {mujoco.mjtGeom.mjGEOM_BOX: "boxes", mujoco.mjtGeom.mjGEOM_SPHERE: "spheres",
                 mujoco.mjtGeom.mjGEOM_CAPSULE: "capsules", mujoco.mjtGeom.mjGEOM_CYLINDER: "cylinders",
                 mujoco.mjtGeom.mjGEOM_ELLIPSOID: "spheres"}


def body_entity(model: mujoco.MjModel, body: int) -> str:
    name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, body) or f"body{body}"
    if body == 0:
        return "world/field"
    head, _, rest = name.partition("_")
    if rest and head[:1] == "r" and head[1:].isdigit():
        return f"world/robots/{head}/{rest}"
    return f"world/{name}"


def _wxyz_to_xyzw(q: np.ndarray) -> np.ndarray:
    return np.asarray(q)[..., [1, 2, 3, 0]]


def _rgba_u8(model: mujoco.MjModel, g: int) -> np.ndarray:
    rgba = model.geom_rgba[g]
    mat = model.geom_matid[g]
    if mat >= 0 and np.allclose(rgba, 0.5):  # MuJoCo's default geom colour: the material decides
        rgba = model.mat_rgba[mat]
    return np.round(np.clip(rgba, 0, 1) * 255).astype(np.uint8)


def _log_plane(stream: rr.RecordingStream, model: mujoco.MjModel, g: int, path: str) -> None:
    """A textured plane (the carpet with its lines) as a two-triangle mesh."""
    hx, hy = model.geom_size[g][:2]
    corners = np.array([[-hx, -hy, 0], [hx, -hy, 0], [hx, hy, 0], [-hx, hy, 0]], np.float32)
    rot = np.empty(9)
    mujoco.mju_quat2Mat(rot, model.geom_quat[g])
    vertices = corners @ rot.reshape(3, 3).T + model.geom_pos[g]
    texture = None
    mat = model.geom_matid[g]
    if mat >= 0:
        ids = [t for t in np.atleast_1d(model.mat_texid[mat]) if t >= 0]
        if ids:
            t = ids[0]
            h, w, c = model.tex_height[t], model.tex_width[t], model.tex_nchannel[t]
            texture = model.tex_data[model.tex_adr[t]: model.tex_adr[t] + h * w * c].reshape(h, w, c)
    kwargs = {}
    if texture is not None:
        # the texture's first row is the plane's +y edge, its first column the -x edge
        kwargs = {"vertex_texcoords": [[0, 1], [1, 1], [1, 0], [0, 0]], "albedo_texture": texture[:, :, :3]}
    else:
        kwargs = {"vertex_colors": [_rgba_u8(model, g)] * 4}
    stream.log(path, rr.Mesh3D(vertex_positions=vertices, triangle_indices=[[0, 1, 2], [0, 2, 3]],
                               vertex_normals=[[0, 0, 1]] * 4, **kwargs), static=True)


def log_static_scene(stream: rr.RecordingStream, model: mujoco.MjModel) -> None:
    """Every visible geom, grouped by body and shape, at its pose in its body's frame."""
    stream.log("world", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
    groups: dict[tuple[str, int], list[int]] = {}
    for g in range(model.ngeom):
        if model.geom_group[g] == CAMERA_ONLY_GROUP:
            continue
        kind = int(model.geom_type[g])
        base = body_entity(model, int(model.geom_bodyid[g]))
        if kind == mujoco.mjtGeom.mjGEOM_PLANE:
            name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, g) or f"plane{g}"
            _log_plane(stream, model, g, f"{base}/{name}")
        elif kind in _SHAPE_ENTITY:
            groups.setdefault((base, kind), []).append(g)
    for (base, kind), geoms in groups.items():
        size = model.geom_size[geoms]
        pos = model.geom_pos[geoms].astype(np.float32)
        quat = _wxyz_to_xyzw(model.geom_quat[geoms]).astype(np.float32)
        colours = np.stack([_rgba_u8(model, g) for g in geoms])
        path = f"{base}/{_SHAPE_ENTITY[kind]}"
        solid = rr.components.FillMode.Solid
        if kind == mujoco.mjtGeom.mjGEOM_BOX:
            shape = rr.Boxes3D(half_sizes=size, centers=pos, quaternions=quat, colors=colours, fill_mode=solid)
        elif kind in (mujoco.mjtGeom.mjGEOM_SPHERE, mujoco.mjtGeom.mjGEOM_ELLIPSOID):
            half = size if kind == mujoco.mjtGeom.mjGEOM_ELLIPSOID else np.repeat(size[:, :1], 3, axis=1)
            shape = rr.Ellipsoids3D(half_sizes=half, centers=pos, quaternions=quat, colors=colours, fill_mode=solid)
        elif kind == mujoco.mjtGeom.mjGEOM_CYLINDER:
            shape = rr.Cylinders3D(lengths=2 * size[:, 1], radii=size[:, 0], centers=pos, quaternions=quat,
                                   colors=colours, fill_mode=solid)
        else:
            # MuJoCo's capsule is centred on its origin, Rerun's starts there and runs along +z
            axes = np.empty((len(geoms), 3))
            for k, g in enumerate(geoms):
                rot = np.empty(9)
                mujoco.mju_quat2Mat(rot, model.geom_quat[g])
                axes[k] = rot.reshape(3, 3)[:, 2]
            start = pos - axes * size[:, 1:2]
            shape = rr.Capsules3D(lengths=2 * size[:, 1], radii=size[:, 0], translations=start, quaternions=quat,
                                  colors=colours, fill_mode=solid)
        stream.log(path, shape, static=True)


class BodyPoses:
    """The world pose of every moving body that has something to show, sampled per frame and
    sent as one column per body now and then."""

    def __init__(self, stream: rr.RecordingStream, model: mujoco.MjModel) -> None:
        with_geoms = sorted({int(b) for b, grp in zip(model.geom_bodyid, model.geom_group)
                             if b != 0 and grp != CAMERA_ONLY_GROUP})
        self.stream = stream
        self.bodies = np.array(with_geoms, dtype=int)
        self.entities = [body_entity(model, b) for b in with_geoms]
        self._times_s: list[float] = []
        self._positions: list[np.ndarray] = []
        self._quaternions: list[np.ndarray] = []
        self.frames = 0

    def sample(self, data: mujoco.MjData, time_s: float) -> None:
        self._times_s.append(time_s)
        self._positions.append(data.xpos[self.bodies].astype(np.float32))
        self._quaternions.append(_wxyz_to_xyzw(data.xquat[self.bodies]).astype(np.float32))
        self.frames += 1

    def flush(self) -> None:
        if not self._times_s:
            return
        times = rr.TimeColumn(TIMELINE, duration=np.asarray(self._times_s))
        positions, quaternions = np.stack(self._positions), np.stack(self._quaternions)
        for k, path in enumerate(self.entities):
            self.stream.send_columns(path, indexes=[times], columns=rr.Transform3D.columns(
                translation=positions[:, k], quaternion=quaternions[:, k]))
        self._times_s, self._positions, self._quaternions = [], [], []
