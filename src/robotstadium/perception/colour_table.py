"""The colour table: every RGB value maps to one colour class through a lookup table.

The robot does not reason about colours at run time; it looks each pixel up in a 64x64x64 table
(the two low bits of each channel dropped) and gets one of the classes below. The table is data:
`robotstadium calibrate` builds it from rendered images labelled by the simulator, and the player
loads the committed default (`robotstadium/data/colour_table.npz`). Until calibrated, a table can
be made from the field's nominal colours under a shading model (`nominal_table`).
"""

from __future__ import annotations

from dataclasses import dataclass
from importlib import resources
from pathlib import Path

import numpy as np

from robotstadium.field import COLOURS_RGBA

#: colour classes; the index is the label stored in the table and in every segmented image
CLASS_NAMES: tuple[str, ...] = ("unknown", "green", "white", "orange", "yellow", "blue", "cyan", "magenta")
CLASS_INDEX: dict[str, int] = {n: i for i, n in enumerate(CLASS_NAMES)}
UNKNOWN, GREEN, WHITE, ORANGE, YELLOW, BLUE, CYAN, MAGENTA = range(len(CLASS_NAMES))

#: colours used to draw segmented images (RGB uint8), one per class
CLASS_DISPLAY_RGB = np.array(
    [[0, 0, 0], [40, 140, 40], [255, 255, 255], [255, 130, 0], [240, 220, 0], [20, 60, 240], [0, 220, 220],
     [220, 0, 200]],
    dtype=np.uint8,
)

TABLE_BITS = 6  # bits kept per channel: 64 levels, a 256 KiB table
_SHIFT = 8 - TABLE_BITS
_LEVELS = 1 << TABLE_BITS
FORMAT_VERSION = 1


class ColourTableError(ValueError):
    """A colour table file that is missing or malformed (the message names the file)."""


@dataclass(frozen=True, eq=False)
class ColourTable:
    """labels[r >> 2, g >> 2, b >> 2] is the class of the RGB colour (r, g, b)."""

    labels: np.ndarray  # (64, 64, 64) uint8, values < len(CLASS_NAMES)
    source: str = "nominal"  # where the table came from, for reports

    def __post_init__(self) -> None:
        if self.labels.shape != (_LEVELS,) * 3 or self.labels.dtype != np.uint8:
            raise ValueError(f"colour table must be a {_LEVELS}^3 uint8 array, got {self.labels.shape} {self.labels.dtype}")
        # the flat copy makes the per-pixel lookup a single fancy index
        object.__setattr__(self, "_flat", np.ascontiguousarray(self.labels).reshape(-1))

    def classify(self, pixels_rgb: np.ndarray) -> np.ndarray:
        """(H, W, 3) uint8 image -> (H, W) uint8 class labels."""
        p = pixels_rgb >> _SHIFT
        index = (p[..., 0].astype(np.int32) << (2 * TABLE_BITS)) | (p[..., 1].astype(np.int32) << TABLE_BITS) | p[..., 2]
        return self._flat[index]

    def save(self, path: Path) -> None:
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        np.savez_compressed(
            path, labels=self.labels, classes=np.array(CLASS_NAMES), version=np.int32(FORMAT_VERSION),
            source=np.array(self.source),
        )


def load_table(path: Path | str) -> ColourTable:
    """Read a table written by `ColourTable.save`; any problem raises ColourTableError naming the file."""
    path = Path(path)
    if not path.exists():
        raise ColourTableError(f"colour table file not found: {path}")
    if not path.is_file():  # a device such as /dev/zero would be read for ever
        raise ColourTableError(f"colour table {path} is not a regular file")
    try:
        with np.load(path, allow_pickle=False) as data:
            labels = np.asarray(data["labels"])
            classes = tuple(str(c) for c in data["classes"])
            version = int(data["version"])
            source = str(data["source"]) if "source" in data else str(path)
    except (OSError, ValueError, KeyError, EOFError) as exc:
        raise ColourTableError(f"colour table file {path} is malformed: {exc}") from exc
    if version != FORMAT_VERSION:
        raise ColourTableError(f"colour table file {path} has format version {version}, expected {FORMAT_VERSION}")
    if classes != CLASS_NAMES:
        raise ColourTableError(f"colour table file {path} has classes {classes}, expected {CLASS_NAMES}")
    if labels.shape != (_LEVELS,) * 3 or labels.dtype != np.uint8 or labels.max() >= len(CLASS_NAMES):
        raise ColourTableError(f"colour table file {path} holds a {labels.shape} {labels.dtype} table, expected {_LEVELS}^3 uint8")
    return ColourTable(labels, source=source)


DEFAULT_TABLE_RESOURCE = "colour_table.npz"


def default_table_path() -> Path:
    return Path(str(resources.files("robotstadium") / "data" / DEFAULT_TABLE_RESOURCE))


def load_default_table() -> ColourTable:
    """The committed, calibrated table the player uses."""
    return load_table(default_table_path())


# --- the uncalibrated starting point ------------------------------------------------------------
@dataclass(frozen=True)
class ShadingModel:
    """Rendered colour = albedo * diffuse + specular (grey), clipped: what a lit matte surface gives."""

    diffuse_min: float = 0.25  # surfaces facing away from the lights
    diffuse_max: float = 1.3
    specular_max: float = 0.25
    samples: int = 12
    max_distance: float = 0.12  # RGB distance (0..1 scale) beyond which a colour stays unknown


def nominal_table(shading: ShadingModel = ShadingModel()) -> ColourTable:
    """A table from the field's nominal colours (field.COLOURS_RGBA) under `shading`."""
    from scipy.spatial import cKDTree

    centres = (np.arange(_LEVELS) + 0.5) / _LEVELS
    grid = np.stack(np.meshgrid(centres, centres, centres, indexing="ij"), axis=-1).reshape(-1, 3)
    a = np.linspace(shading.diffuse_min, shading.diffuse_max, shading.samples)
    s = np.linspace(0.0, shading.specular_max, max(2, shading.samples // 3))
    shades, owners = [], []
    for name in CLASS_NAMES[1:]:
        albedo = np.array(COLOURS_RGBA[name][:3])
        shaded = np.clip(a[:, None, None] * albedo + s[None, :, None], 0.0, 1.0).reshape(-1, 3)
        shades.append(shaded)
        owners.append(np.full(len(shaded), CLASS_INDEX[name], dtype=np.uint8))
    # every table cell takes the class of the nearest shaded nominal colour, if near enough
    dist, nearest = cKDTree(np.concatenate(shades)).query(grid)
    labels = np.concatenate(owners)[nearest]
    labels[dist > shading.max_distance] = UNKNOWN
    return ColourTable(labels.reshape((_LEVELS,) * 3), source="nominal")


def table_from_counts(counts: np.ndarray, min_count: int = 2, min_share: float = 0.6, fill_distance: int = 2) -> ColourTable:
    """A table from per-cell label counts (64, 64, 64, classes), as calibration collects them.

    A cell takes the class most often seen there if it holds at least `min_share` of the cell's
    samples; cells never seen borrow the label of the nearest seen cell within `fill_distance`
    cells, so that colours between the calibration samples are still classified.
    """
    from scipy import ndimage

    total = counts.sum(axis=-1)
    winner = counts.argmax(axis=-1).astype(np.uint8)
    share = np.divide(counts.max(axis=-1), total, out=np.zeros(total.shape), where=total > 0)
    seen = total >= min_count
    labels = np.where(seen & (share >= min_share), winner, UNKNOWN).astype(np.uint8)
    dist, (ir, ig, ib) = ndimage.distance_transform_edt(~seen, return_indices=True)
    filled = labels[ir, ig, ib]
    labels = np.where(~seen & (dist <= fill_distance), filled, labels).astype(np.uint8)
    return ColourTable(labels, source="calibrated")


def paint(labels: np.ndarray) -> np.ndarray:
    """Segmented image (H, W) -> RGB picture for people."""
    return CLASS_DISPLAY_RGB[labels]
