"""The perception stage's contract: clear errors for bad images, empty percepts for empty frames."""

from __future__ import annotations

import numpy as np
import pytest

from robotstadium.motion.poses import STAND_POSE_RAD
from robotstadium.perception.colour_table import load_default_table
from robotstadium.perception.perceptor import Perceptor, perceive
from robotstadium.representations import CameraImage, SensorFrame


def _frame(images=None) -> SensorFrame:
    return SensorFrame(1.5, STAND_POSE_RAD, np.array([0, 0, 9.81]), np.zeros(3), 0.0, 0.0, np.zeros(8), images or {})


@pytest.fixture(scope="module")
def table():
    return load_default_table()


@pytest.mark.parametrize(
    "pixels, message",
    [
        (np.zeros((120, 160, 3), np.float32), "uint8"),
        (np.zeros((120, 160), np.uint8), "shape"),
        (np.zeros((120, 160, 4), np.uint8), "shape"),
        ([[0, 0, 0]], "numpy array"),
    ],
)
def test_bad_image_raises_a_clear_value_error(table, pixels, message):
    image = CameraImage("CameraTop", pixels, 0.0, STAND_POSE_RAD)
    with pytest.raises(ValueError, match=message):
        perceive(image, _frame(), table)


def test_bad_joint_array_and_unknown_camera(table):
    pixels = np.zeros((120, 160, 3), np.uint8)
    with pytest.raises(ValueError, match="joint_angles_rad"):
        perceive(CameraImage("CameraTop", pixels, 0.0, np.zeros(5)), _frame(), table)
    with pytest.raises(ValueError, match="CameraSide"):
        perceive(CameraImage("CameraSide", pixels, 0.0, STAND_POSE_RAD), _frame(), table)


def test_no_image_gives_empty_percepts(table):
    p = perceive(None, _frame(), table)
    assert (p.time_s, p.posts, p.beacons, p.ball, p.goals) == (1.5, (), (), None, ())


def test_featureless_image_gives_empty_percepts(table):
    grass = np.tile(np.array([38, 140, 38], np.uint8), (120, 160, 1))
    rng = np.random.default_rng(0)
    noisy = np.clip(grass.astype(int) + rng.integers(-6, 7, grass.shape), 0, 255).astype(np.uint8)
    for pixels in (np.zeros((120, 160, 3), np.uint8), noisy):
        p = perceive(CameraImage("CameraTop", pixels, 2.0, STAND_POSE_RAD), _frame(), table)
        assert (p.time_s, p.posts, p.beacons, p.ball) == (2.0, (), (), None)


def test_perceptor_uses_the_frame_image_and_the_default_table():
    perceptor = Perceptor()
    assert perceptor(_frame()) is None  # no new camera frame this tick
    pixels = np.zeros((120, 160, 3), np.uint8)
    p = perceptor(_frame({"CameraTop": CameraImage("CameraTop", pixels, 3.0, STAND_POSE_RAD)}))
    assert p is not None and p.time_s == 3.0 and p.camera == "CameraTop"


def test_vision_is_the_default_provider_and_oracle_needs_one(tmp_path):
    from robotstadium.perception.providers import PerceptionConfig, make_percept_provider

    assert isinstance(make_percept_provider(), Perceptor)
    with pytest.raises(ValueError, match="oracle"):
        make_percept_provider(PerceptionConfig(provider="oracle"))
    fake = lambda frame, camera="CameraTop": None  # noqa: E731
    assert make_percept_provider(PerceptionConfig(provider="oracle"), oracle=fake) is fake
    from robotstadium.perception.colour_table import ColourTableError

    with pytest.raises(ColourTableError, match="missing.npz"):
        make_percept_provider(PerceptionConfig(table_path=str(tmp_path / "missing.npz")))


def test_any_image_and_any_posture_gives_percepts_not_exceptions(table):
    from robotstadium import nao

    rng = np.random.default_rng(7)
    for k in range(40):
        q = rng.uniform(nao.JOINT_LOWER_RAD, nao.JOINT_UPPER_RAD)
        # blocks of random colour: runs and blobs of every class, unlike pixel noise
        pixels = np.kron(rng.integers(0, 256, (12, 16, 3)), np.ones((10, 10, 1))).astype(np.uint8)
        frame = SensorFrame(0.0, q, np.zeros(3), np.zeros(3), float(rng.uniform(-3, 3)), float(rng.uniform(-3, 3)),
                            np.zeros(8), {})
        camera = ("CameraTop", "CameraBottom")[k % 2]
        p = perceive(CameraImage(camera, pixels, 0.0, q), frame, table)
        assert p.camera == camera
        assert all(np.isfinite(post.bearing_rad) for post in p.posts)
        assert p.ball is None or np.isfinite(p.ball.x_m)
