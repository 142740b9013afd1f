"""The robots' cameras, rendered as cheaply as llvmpipe allows.

On a machine without a GPU every image costs CPU that physics also needs, so the robot
cameras get their own renderer, set up for speed rather than looks:

* its own GL context with an offscreen buffer of exactly the camera's size (the overview's
  1280x720 buffer made every clear and every resolve cost more);
* no skybox (a textured sphere drawn for every image, about 0.5 ms); the hall's walls,
  plain boxes in geom group 3 which only the robots' cameras show, stand behind the field
  instead;
* sites hidden (they are sensors, not things a camera sees), and the goals' translucent nets
  too (spectators see them; for a robot they were only noise behind the goal frame);
* frustum culling: MuJoCo draws every geom it is given, in view or not. Before each image we
  give every geom whose bounding sphere lies wholly outside the camera's view frustum an alpha
  of 0, which `mjv_updateScene` skips, and restore the colours afterwards. With six robots on
  the field most of their 108 body geoms are behind or beside any one camera.

Culling only drops geoms that could not have covered a pixel, so the image is the same as
without it; tests/stadium/test_camera_render.py checks that.
"""

from __future__ import annotations

import math

import robotstadium.stadium.mujoco_gl  # noqa: F401  (the OpenGL backend, before mujoco)
import mujoco
import numpy as np

from robotstadium.stadium.field_model import CAMERA_ONLY_GROUP, SPECTATOR_ONLY_GROUP


def sized_renderer(model: mujoco.MjModel, height_px: int, width_px: int) -> mujoco.Renderer:
    """A renderer whose offscreen buffer is exactly its image (the model's default is 1280x720,
    and llvmpipe clears and resolves all of it for every image)."""
    g = model.vis.global_
    saved = (g.offwidth, g.offheight)
    g.offwidth, g.offheight = width_px, height_px
    try:
        return mujoco.Renderer(model, height_px, width_px)
    finally:
        g.offwidth, g.offheight = saved


class RobotCameraRenderer:
    def __init__(self, model: mujoco.MjModel, height_px: int, width_px: int, cull: bool = True):
        self.model = model
        self.cull = cull
        self._renderer = sized_renderer(model, height_px, width_px)
        self._renderer._scene.flags[mujoco.mjtRndFlag.mjRND_SKYBOX] = 0
        opt = mujoco.MjvOption()
        opt.sitegroup[:] = 0
        opt.geomgroup[CAMERA_ONLY_GROUP] = 1
        opt.geomgroup[SPECTATOR_ONLY_GROUP] = 0
        self._option = opt
        # planes have no bounding sphere (rbound 0): they are never culled
        self._cullable = model.geom_rbound > 0
        aspect = width_px / height_px
        self._aspect = aspect
        self._saved_alpha = model.geom_rgba[:, 3].copy()

    def _visible_mask(self, data: mujoco.MjData, camera_id: int) -> np.ndarray:
        """True for every geom whose bounding sphere reaches into the camera's view frustum."""
        half_v = math.radians(self.model.cam_fovy[camera_id]) / 2
        tan_v = math.tan(half_v)
        tan_h = tan_v * self._aspect
        rel = data.geom_xpos - data.cam_xpos[camera_id]
        local = rel @ data.cam_xmat[camera_id].reshape(3, 3)  # columns: camera x (right), y (up), z (back)
        x, y, depth = local[:, 0], local[:, 1], -local[:, 2]
        rb = self.model.geom_rbound
        # distance from a side plane = (depth * tan - |offset|) * cos(half-angle); inside when > -rb
        cos_h, cos_v = 1 / math.sqrt(1 + tan_h**2), 1 / math.sqrt(1 + tan_v**2)
        inside = (
            (depth > -rb)
            & ((depth * tan_h - np.abs(x)) * cos_h > -rb)
            & ((depth * tan_v - np.abs(y)) * cos_v > -rb)
        )
        return inside | ~self._cullable

    def render(self, data: mujoco.MjData, camera_name: str, segmentation: bool = False) -> np.ndarray:
        r = self._renderer
        cam_id = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_CAMERA, camera_name)
        if cam_id < 0:
            raise ValueError(f"unknown camera {camera_name!r}")
        alpha = self.model.geom_rgba[:, 3]
        if self.cull:
            np.copyto(self._saved_alpha, alpha)
            alpha[~self._visible_mask(data, cam_id)] = 0.0
        try:
            r.update_scene(data, camera=cam_id, scene_option=self._option)
        finally:
            if self.cull:
                alpha[:] = self._saved_alpha
        if not segmentation:
            return r.render()
        r.enable_segmentation_rendering()
        try:
            return r.render()
        finally:
            r.disable_segmentation_rendering()

    def close(self) -> None:
        self._renderer.close()
