"""The colour table: lookup, storage, calibration counts and the errors for bad files."""

from __future__ import annotations

import numpy as np
import pytest

from robotstadium.field import COLOURS_RGBA
from robotstadium.perception import colour_table as ct


@pytest.fixture(scope="module")
def nominal():
    return ct.nominal_table()


def _rgb(name: str, scale: float = 1.0) -> np.ndarray:
    return np.clip(np.array(COLOURS_RGBA[name][:3]) * scale * 255, 0, 255).astype(np.uint8)


@pytest.mark.parametrize("name", ["green", "orange", "yellow", "blue", "cyan", "magenta"])
@pytest.mark.parametrize("scale", [0.6, 1.0])
def test_nominal_table_classifies_shaded_field_colours(nominal, name, scale):
    image = np.tile(_rgb(name, scale), (4, 5, 1))
    assert (nominal.classify(image) == ct.CLASS_INDEX[name]).all()


def test_default_table_separates_the_rendered_colours():
    table = ct.load_default_table()
    assert table.source == "calibrated"
    image = np.array([[[40, 140, 40], [250, 140, 20], [235, 215, 15], [15, 60, 235], [170, 175, 185]]], dtype=np.uint8)
    # grass, ball, goal yellow, goal blue, the grey backdrop (unknown)
    assert ct.load_default_table().classify(image).tolist() == [[ct.GREEN, ct.ORANGE, ct.YELLOW, ct.BLUE, ct.UNKNOWN]]


def test_save_and_load_round_trip(tmp_path, nominal):
    path = tmp_path / "t.npz"
    nominal.save(path)
    loaded = ct.load_table(path)
    assert np.array_equal(loaded.labels, nominal.labels)
    image = np.random.default_rng(3).integers(0, 256, (12, 16, 3), dtype=np.uint8)
    assert np.array_equal(loaded.classify(image), nominal.classify(image))


def test_missing_file_is_named(tmp_path):
    path = tmp_path / "absent.npz"
    with pytest.raises(ct.ColourTableError, match="absent.npz"):
        ct.load_table(path)


def test_garbage_file_is_named(tmp_path):
    path = tmp_path / "garbage.npz"
    path.write_bytes(b"not a table at all")
    with pytest.raises(ct.ColourTableError, match="garbage.npz.*malformed"):
        ct.load_table(path)


def test_wrong_shape_and_wrong_classes_are_rejected(tmp_path):
    small = tmp_path / "small.npz"
    np.savez(small, labels=np.zeros((8, 8, 8), np.uint8), classes=np.array(ct.CLASS_NAMES), version=np.int32(1))
    with pytest.raises(ct.ColourTableError, match="small.npz"):
        ct.load_table(small)
    other = tmp_path / "other.npz"
    np.savez(other, labels=np.zeros((64,) * 3, np.uint8), classes=np.array(["a", "b"]), version=np.int32(1))
    with pytest.raises(ct.ColourTableError, match="other.npz.*classes"):
        ct.load_table(other)


def test_table_from_counts_takes_the_majority_and_fills_near_gaps():
    counts = np.zeros((64, 64, 64, len(ct.CLASS_NAMES)), np.int64)
    counts[10, 40, 10, ct.GREEN] = 50
    counts[10, 40, 10, ct.WHITE] = 3
    counts[60, 30, 2, ct.ORANGE] = 9
    counts[60, 30, 2, ct.YELLOW] = 8  # too close a call: unknown
    table = ct.table_from_counts(counts, min_count=2, min_share=0.6, fill_distance=2)
    assert table.labels[10, 40, 10] == ct.GREEN
    assert table.labels[11, 41, 10] == ct.GREEN  # unseen neighbour borrows the label
    assert table.labels[10, 48, 10] == ct.UNKNOWN  # too far from any sample
    assert table.labels[60, 30, 2] == ct.UNKNOWN


def test_a_table_of_the_wrong_shape_cannot_be_built():
    with pytest.raises(ValueError, match="64"):
        ct.ColourTable(np.zeros((32, 32, 32), np.uint8))


def test_committed_table_matches_the_stadium_rendering():
    """Fresh scenes (a seed calibration never used), scored against the simulator's segmentation:
    fails when the stadium's colours or lights change and the table needs `robotstadium calibrate`."""
    from robotstadium.tools import calibrate as cal

    counts = cal.collect_counts(cal.CalibrationConfig(images=8, seed=12345, robots=6))
    recall = cal.pixel_accuracy(ct.load_default_table(), counts)
    for name in ("green", "orange", "yellow", "blue", "cyan", "magenta"):
        if name in recall:
            assert recall[name] > 0.97, (name, recall[name])
    assert {"green", "yellow", "blue"} <= set(recall)
