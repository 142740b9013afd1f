"""Who provides the Percepts: the real vision (the default) or an oracle, chosen by configuration.

As B-Human picks a representation's provider in one configuration file, the player asks
`make_percept_provider(config)` for something it can call every tick: `provider(frame, camera)`
returns the Percepts of the frame's new image, or None when the frame brings no image.

- "vision" (default): the colour table and the detectors on the camera's pixels.
- "oracle": ground truth plus noise, for testing the behavior in isolation. Nothing in the
  player has the truth, so the oracle itself is built outside (`tools.oracle_percepts`, from the
  stadium) and handed in; this module only refuses to run "oracle" without one. The main
  commands never configure it.
"""

from __future__ import annotations

from dataclasses import dataclass
from dataclasses import field as dc_field
from pathlib import Path
from typing import Literal, Protocol

from robotstadium.perception.colour_table import load_default_table, load_table
from robotstadium.perception.perceptor import Perceptor, PerceptorConfig
from robotstadium.representations import Percepts, SensorFrame


class PerceptProvider(Protocol):
    def __call__(self, frame: SensorFrame, camera: str = "CameraTop") -> Percepts | None: ...


@dataclass(frozen=True)
class PerceptionConfig:
    provider: Literal["vision", "oracle"] = "vision"
    table_path: str | None = None  # None: the committed, calibrated table
    perceptor: PerceptorConfig = dc_field(default_factory=PerceptorConfig)


def make_percept_provider(config: PerceptionConfig = PerceptionConfig(), oracle: PerceptProvider | None = None) -> PerceptProvider:
    """The configured provider; a missing or malformed table file raises ColourTableError naming it."""
    if config.provider == "vision":
        table = load_default_table() if config.table_path is None else load_table(Path(config.table_path))
        return Perceptor(table, config.perceptor)
    if config.provider == "oracle":
        if oracle is None:
            raise ValueError("percept provider 'oracle' needs an oracle built from the truth (tests and experiments only)")
        return oracle
    raise ValueError(f"unknown percept provider {config.provider!r} (known: vision, oracle)")
