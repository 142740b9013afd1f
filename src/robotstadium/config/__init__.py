"""One configuration tree for what a user tunes: sections built from the stages' dataclasses
(tree.py), validated by pydantic (schema.py), read from TOML and `--set` (files.py)."""

from robotstadium.config.files import Flag, as_data, config_hash, load, record, to_toml
from robotstadium.config.schema import ConfigError
from robotstadium.config.tree import DEFAULT_CONFIGURATION, Configuration

__all__ = ["Flag", "Configuration", "DEFAULT_CONFIGURATION", "ConfigError", "load", "to_toml", "config_hash", "as_data",
           "record"]
