"""Configuration from a TOML file, `--set a.b.c=VALUE` overrides and command-line flags; back to TOML.

Precedence, lowest first: the dataclasses' defaults, the file (`--config`), each `--set` in
order, then the flags a command has always had (`--time-limit` is experiment.time_limit_s). The
effective tree prints as TOML that `--config` reads back unchanged (keys whose value is None are
left out: None is their default, and TOML has no null). Its hash is that of its canonical JSON.
"""

from __future__ import annotations

import hashlib
import json
import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterable, Mapping

import tomli_w

from robotstadium.config.schema import ConfigError, to_data, validate
from robotstadium.config.tree import DEFAULT_CONFIGURATION, Configuration
from robotstadium.outputs import read_capped


#: a configuration file is a few kilobytes: a longer one (or an endless one, /dev/zero) is refused
MAX_CONFIG_FILE_BYTES = 1 << 20


def read_file(path: Path | str) -> dict:
    path = Path(path)
    if path.exists() and not path.is_file():
        raise ConfigError(f"--config {path}: not a regular file")
    data = read_capped(path, MAX_CONFIG_FILE_BYTES, "--config")
    try:
        return tomllib.loads(data.decode("utf-8"))
    except UnicodeDecodeError as exc:
        raise ConfigError(f"--config {path}: not UTF-8 text ({exc.reason} at byte {exc.start})") from None
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(f"--config {path}: not valid TOML ({exc})") from None


def parse_set(item: str) -> dict:
    """'a.b.c=VALUE' -> {'a': {'b': {'c': VALUE}}}; VALUE is read as a TOML value (3, 0.5, true,
    "text", [1, 2]), else taken as a string."""
    key, sep, text = item.partition("=")
    key = key.strip()
    parts = key.split(".")
    if not sep or not key or not all(parts):
        raise ConfigError(f"--set {item!r}: expected KEY.PATH=VALUE, e.g. experiment.time_limit_s=60")
    try:
        value = tomllib.loads(f"v = {text.strip()}")["v"]
    except tomllib.TOMLDecodeError:
        value = text.strip()
    return nest(key, value)


def nest(key: str, value: Any) -> dict:
    out: dict = {}
    node = out
    parts = key.split(".")
    for part in parts[:-1]:
        node = node.setdefault(part, {})
    node[parts[-1]] = value
    return out


def _lay(base: dict, over: Mapping) -> dict:
    out = dict(base)
    for key, value in over.items():
        if isinstance(value, Mapping) and isinstance(out.get(key), dict):
            out[key] = _lay(out[key], value)
        else:
            out[key] = value
    return out


@dataclass(frozen=True)
class Flag:
    """The value a command-line flag gave a configuration key: a bad one is named by the flag the
    user typed (and the key), not by the key alone."""

    option: str  # e.g. "--time-limit"
    value: Any  # None: not given


def load(config_file: Path | str | None = None, sets: Iterable[str] = (),
         flags: Mapping[str, Any] | None = None) -> Configuration:
    """The effective configuration; flags map key paths to the values given on the command line
    (None: not given), each plain or as a `Flag`."""
    data: dict = read_file(config_file) if config_file is not None else {}
    for item in sets:
        data = _lay(data, parse_set(item))
    options = {}
    for key, value in (flags or {}).items():
        if isinstance(value, Flag):
            option, value = value.option, value.value
            if value is not None:
                options[key] = option
        if value is not None:
            data = _lay(data, nest(key, value))
    return validate(Configuration, data, DEFAULT_CONFIGURATION, options)


def _without_none(data: Any) -> Any:
    if isinstance(data, dict):
        return {k: _without_none(v) for k, v in data.items() if v is not None}
    return data


def as_data(configuration: Configuration) -> dict:
    """The tree as plain data (None values left out, as in the TOML)."""
    return _without_none(to_data(configuration))


def to_toml(configuration: Configuration) -> str:
    return tomli_w.dumps(as_data(configuration))


def config_hash(configuration: Configuration) -> str:
    """The first 16 hex digits of the SHA-256 of the tree's canonical JSON."""
    text = json.dumps(as_data(configuration), sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def record(configuration: Configuration) -> dict:
    """What a summary records: the effective configuration and its hash."""
    return {"config": as_data(configuration), "config_hash": config_hash(configuration)}


__all__ = ["Flag", "load", "read_file", "parse_set", "to_toml", "config_hash", "as_data", "record"]
