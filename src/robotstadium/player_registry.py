"""Players by name or by path: the entry-point group `robotstadium.players`, or MODULE:FACTORY.

The project registers its own players in that group (pyproject.toml: `paper`, `goalkeeper`,
`team`), so a pip-installed package adds a player the same way, under its own name. A spec with
a colon is a path instead: `package.module:factory` (importable, or from the working directory)
or `path/to/file.py:factory`.

Everything that goes wrong with the spec itself (an unknown name, a module that does not import,
a factory that is not callable or returns something without `step`) raises PlayerSpecError, a
BadInput: the command line exits 2 with the reason. A player that raises while it plays is not
bad input but the player's own failure: `CrashGuard` records it and the robot goes limp.
"""

from __future__ import annotations

import importlib
import importlib.util
import os
import sys
from importlib.metadata import entry_points
from pathlib import Path

import numpy as np

from robotstadium import nao
from robotstadium.errors import BadInput
from robotstadium.player_interface import PlayerContext, PlayerFactory, SoccerPlayer
from robotstadium.representations import ActuatorCommand, SensorFrame

ENTRY_POINT_GROUP = "robotstadium.players"
#: the project's own entries, as pyproject.toml registers them: used when the package runs from a
#: source tree whose metadata is not installed
BUILT_IN: dict[str, str] = {
    "paper": "robotstadium.builtin_players:paper",
    "paper-strict": "robotstadium.builtin_players:paper_strict",
    "goalkeeper": "robotstadium.builtin_players:goalkeeper",
    "team": "robotstadium.builtin_players:team",
}


class PlayerSpecError(BadInput):
    """The player named on the command line cannot be built."""


def registered_players() -> dict[str, str]:
    """Registered name -> "module:factory", the project's own first."""
    found = {ep.name: ep.value for ep in entry_points(group=ENTRY_POINT_GROUP)}
    return {**BUILT_IN, **found}


def load_factory(spec: str, option: str = "--player") -> PlayerFactory:
    """The factory a registered name or a MODULE:FACTORY path names."""
    known = registered_players()
    target = known.get(spec, spec)
    if ":" not in target:
        raise PlayerSpecError(f"{option}: unknown player {spec!r} (registered: {', '.join(known)}; "
                              "or give MODULE:FACTORY)")
    module_name, _, attribute = target.partition(":")
    if not module_name or not attribute:
        raise PlayerSpecError(f"{option} {spec!r}: expected MODULE:FACTORY, e.g. my_team.players:make_player")
    try:
        module = _import(module_name)
    except PlayerSpecError:
        raise
    except Exception as exc:  # whatever the module raises on import, the spec is unusable
        raise PlayerSpecError(f"{option} {spec!r}: module {module_name!r} does not import "
                              f"({type(exc).__name__}: {exc})") from None
    factory = module
    for part in attribute.split("."):
        if not hasattr(factory, part):
            raise PlayerSpecError(f"{option} {spec!r}: module {module_name!r} has no {attribute!r}")
        factory = getattr(factory, part)
    if not callable(factory):
        raise PlayerSpecError(f"{option} {spec!r}: {attribute!r} is a {type(factory).__name__}, not callable")
    return factory


def _import(module_name: str):
    """A dotted module (found from the working directory too, as `python -m` would), or a .py file."""
    if module_name.endswith(".py") or os.sep in module_name:
        path = Path(module_name).resolve()
        if not path.is_file():
            raise FileNotFoundError(f"no file {path}")
        name = f"robotstadium_player_{path.stem}"
        spec = importlib.util.spec_from_file_location(name, path)
        module = importlib.util.module_from_spec(spec)
        sys.modules[name] = module  # dataclasses in the file look their module up here
        try:
            spec.loader.exec_module(module)
        except BaseException:
            del sys.modules[name]
            raise
        return module
    try:
        return importlib.import_module(module_name)
    except ModuleNotFoundError as exc:
        if os.getcwd() in sys.path or exc.name != module_name.split(".")[0]:
            raise
        sys.path.append(os.getcwd())
        return importlib.import_module(module_name)


def check_player(player: object, spec: str, option: str = "--player") -> SoccerPlayer:
    """The player itself, if it has a step(frame); PlayerSpecError otherwise."""
    if not callable(getattr(player, "step", None)):
        raise PlayerSpecError(f"{option} {spec!r}: the factory returned a {type(player).__name__}, "
                              "which has no step(frame) method")
    return player  # type: ignore[return-value]


def build_player(spec: str, context: PlayerContext, option: str = "--player") -> SoccerPlayer:
    """Load the factory, call it with the context, check what it returned."""
    return check_player(load_factory(spec, option)(context), spec, option)


def build_guarded(description: tuple[str, PlayerContext]) -> "CrashGuard":
    """A (spec, context) description -> a guarded player; module level, so worker processes can build it."""
    spec, context = description
    return CrashGuard(build_player(spec, context))


class CrashGuard:
    """Steps a player; when it raises, keeps the exception and sends the robot limp from then on
    (as a Nao whose program died), so that the other robots play on."""

    def __init__(self, player: SoccerPlayer) -> None:
        self.player = player
        self.error: str | None = None
        self.error_time_s: float | None = None

    @property
    def debug(self):
        return getattr(self.player, "debug", None)

    def step(self, frame: SensorFrame) -> ActuatorCommand:
        if self.error is None:
            try:
                return self.player.step(frame)
            except Exception as exc:  # the player's own failure: recorded, never the stadium's
                self.error = f"{type(exc).__name__}: {exc}"
                self.error_time_s = float(frame.time_s)
        # limp where the joints are (sensed angles may lie a hair beyond the limits a target must keep)
        held = np.clip(np.asarray(frame.joint_angles_rad, dtype=float), nao.JOINT_LOWER_RAD, nao.JOINT_UPPER_RAD)
        return ActuatorCommand(held, np.zeros(nao.JOINT_COUNT), ())


__all__ = ["ENTRY_POINT_GROUP", "PlayerSpecError", "registered_players", "load_factory", "build_player",
           "check_player", "build_guarded", "CrashGuard"]
