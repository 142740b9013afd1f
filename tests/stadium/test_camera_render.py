"""The robots' camera renderer: culling never changes an image; walls and nets are where they belong."""

import numpy as np
import pytest

from robotstadium.stadium.camera_render import RobotCameraRenderer
from robotstadium.stadium.simulation import Placement, Simulation, StadiumConfig


@pytest.fixture(scope="module")
def six_robot_sim():
    sim = Simulation(StadiumConfig.for_robots(6))
    placements = [Placement(-2.0, 0.0, 0.0), Placement(-1.0, 0.8, 2.5), Placement(0.5, -0.6, -1.0),
                  Placement(1.2, 0.3, 3.0), Placement(2.0, -1.0, 0.7), Placement(-0.3, 1.4, -2.0)]
    sim.reset(0, placements, ball_xy_m=(-1.4, 0.1))
    return sim


@pytest.mark.parametrize("camera", ["CameraTop", "CameraBottom"])
def test_culling_leaves_every_image_unchanged(six_robot_sim, camera):
    sim = six_robot_sim
    h, w = sim.config.camera_height_px, sim.config.camera_width_px
    culled, plain = RobotCameraRenderer(sim.model, h, w), RobotCameraRenderer(sim.model, h, w, cull=False)
    dropped = 0
    for robot in range(6):
        a = culled.render(sim.data, f"r{robot}_{camera}")
        b = plain.render(sim.data, f"r{robot}_{camera}")
        assert np.array_equal(a, b), f"robot {robot} {camera}: culling changed {np.count_nonzero(a != b)} values"
        n_culled, n_plain = culled._renderer._scene.ngeom, plain._renderer._scene.ngeom
        assert n_culled <= n_plain
        dropped += n_plain - n_culled
    assert dropped > 6 * 10, "culling should drop most of the other robots' geoms somewhere"
    culled.close()
    plain.close()


def test_robot_camera_sees_walls_not_nets_and_model_colours_are_restored(six_robot_sim):
    sim = six_robot_sim
    before = sim.model.geom_rgba.copy()
    sim.render_camera(0, "CameraTop")
    assert np.array_equal(before, sim.model.geom_rgba)
    scene = sim._renderer._renderer._scene
    names = {sim.model.geom(scene.geoms[i].objid).name for i in range(scene.ngeom)}
    assert any(n.startswith("wall_") for n in names)
    assert not any(n.startswith("net_") for n in names)


def test_unknown_camera_is_named(six_robot_sim):
    six_robot_sim.render_camera(0, "CameraTop")  # the renderer is made by the first image, whichever test ran first
    with pytest.raises(ValueError, match="nope"):
        six_robot_sim._renderer.render(six_robot_sim.data, "nope")
