"""Validation of the configuration tree by pydantic, with models generated from the dataclasses.

A model is made for each dataclass of the tree from its fields' types alone: it holds no
defaults. A user's partial tree is laid over the full tree of defaults (from the dataclasses'
instances) and the result validated as a whole; an unknown key, a wrong type or an out-of-range
value raises ConfigError naming the key path and the value. Ranges come from the names' units
(a duration, a mass, a count is never negative; a fraction lies in 0..1) and from a few bounds
the commands have always checked.
"""

from __future__ import annotations

import dataclasses
import functools
import math
import types
import typing
from pathlib import Path
from typing import Any, Literal, Mapping, Union

from pydantic import BaseModel, ConfigDict, Field, ValidationError, create_model

from robotstadium.errors import BadInput
from robotstadium.seeds import SEED_MAX

#: a field whose name ends so is never negative (a duration, a force, a mass, a rate, a size...)
NON_NEGATIVE_SUFFIXES = ("_s", "_n", "_kg", "_hz", "_fps", "_mps2", "_px", "_count", "_ticks", "_samples",
                         "_iterations", "_per_tick", "_per_pass", "_std_m", "_std_rad", "_chi2")
FRACTION_SUFFIXES = ("_fraction", "_ratio")
#: the bounds the commands check, by key path (inclusive unless said)
BOUNDS: dict[str, dict[str, float]] = {
    "experiment.time_limit_s": {"gt": 0.0, "le": 3600.0},
    "experiment.seed": {"ge": 0, "le": SEED_MAX},
    "match.seed": {"ge": 0, "le": SEED_MAX},
    "experiment.move_ball_every_s": {"ge": 1.0},
    "experiment.push_every_s": {"ge": 1.0},
    "experiment.goals": {"ge": 1},
    "match.half_s": {"ge": 1.0, "le": 3600.0},
    "match.players_per_team": {"ge": 1, "le": 3},
    "match.camera_fps": {"ge": 1.0, "le": 30.0},
    "match.brain_processes": {"ge": 0, "le": 5},
    "faults.camera_blackout_every_s": {"gt": 0.0},
    "faults.image_noise_std_levels": {"ge": 0.0, "le": 128.0},
    "faults.gc_loss_burst_packets": {"ge": 0.0},
    "faults.team_loss_burst_packets": {"ge": 0.0},
}


#: types with one home in the tree (type -> its key path): a section that nests one (the
#: perceptor's map, a role's kick spots) takes the value from that home, and shows no copy of its own
SHARED_TYPES: dict[type, str] = {}


def _shared(tp: Any, path: str) -> bool:
    return tp in SHARED_TYPES and path != SHARED_TYPES[tp]


class ConfigError(BadInput):
    """The configuration cannot be used: names the key path and the value."""


def _constraints(path: str, name: str, default: Any) -> dict:
    if path in BOUNDS:
        return BOUNDS[path]
    numeric = isinstance(default, (int, float)) and not isinstance(default, bool)
    if not numeric or default < 0:
        return {}
    if name.endswith(FRACTION_SUFFIXES) or "std_rel" in name:
        return {"ge": 0.0, "le": 1.0} if name.endswith(FRACTION_SUFFIXES) else {"ge": 0.0}
    if name.endswith(NON_NEGATIVE_SUFFIXES) or isinstance(default, int):
        return {"ge": 0}
    return {}


def _annotation(tp: Any, default: Any, path: str) -> Any:
    """The field's type with every dataclass in it replaced by its generated model."""
    if dataclasses.is_dataclass(tp):
        return model_for(tp, path)
    origin = typing.get_origin(tp)
    if origin in (Union, types.UnionType):
        return Union[tuple(_annotation(a, default, path) for a in typing.get_args(tp))]  # type: ignore[return-value]
    if tp is Path:
        return str
    return tp


@functools.lru_cache(maxsize=None)
def model_for(cls: type, path: str = "") -> type[BaseModel]:
    """A pydantic model with `cls`'s fields and types (every field required: no defaults here)."""
    hints = typing.get_type_hints(cls)
    sample = _sample(cls)
    fields = {}
    for f in dataclasses.fields(cls):
        key = f"{path}.{f.name}" if path else f.name
        if _shared(hints[f.name], key):
            continue
        default = getattr(sample, f.name) if sample is not None else None
        fields[f.name] = (_annotation(hints[f.name], default, key), Field(..., **_constraints(key, f.name, default)))
    config = ConfigDict(extra="forbid", allow_inf_nan=False, frozen=True, arbitrary_types_allowed=True)
    return create_model(f"{cls.__name__}Model", __config__=config, **fields)


def _sample(cls: type):
    try:
        return cls()
    except TypeError:  # a dataclass without defaults for every field
        return None


def to_data(value: Any, path: str = "") -> Any:
    """A dataclass tree -> plain dicts, lists, numbers, strings (None kept; shared copies left out)."""
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        out = {}
        for f in dataclasses.fields(value):
            key = f"{path}.{f.name}" if path else f.name
            item = getattr(value, f.name)
            if not _shared(type(item), key):
                out[f.name] = to_data(item, key)
        return out
    if isinstance(value, (tuple, list)):
        return [to_data(v, path) for v in value]
    if isinstance(value, Path):
        return str(value)
    return value


def _from_model(cls: type, model: BaseModel) -> Any:
    """The validated model -> an instance of the dataclass it was generated from."""
    hints = typing.get_type_hints(cls)
    values = {}
    for f in dataclasses.fields(cls):
        if f.name not in type(model).model_fields:
            continue  # a shared value: the tree fills it in from its top
        value = getattr(model, f.name)
        values[f.name] = _build(hints[f.name], value)
    return cls(**values)


def _build(tp: Any, value: Any) -> Any:
    if isinstance(value, BaseModel):
        target = tp if dataclasses.is_dataclass(tp) else next(
            a for a in typing.get_args(tp) if dataclasses.is_dataclass(a) and model_for(a).__name__ == type(value).__name__)
        return _from_model(target, value)
    return value


def merge(base: dict, override: dict) -> dict:
    """`override` laid over `base`, section by section (unknown keys kept, so that they are refused)."""
    out = dict(base)
    for key, value in override.items():
        out[key] = merge(base[key], value) if isinstance(value, dict) and isinstance(base.get(key), dict) else value
    return out


def validate(cls: type, data: dict, defaults: Any, options: Mapping[str, str] | None = None) -> Any:
    """`data` (a partial tree) over `defaults` (an instance of `cls`), validated, as a `cls`.
    `options`: the command-line flag that set a key path, named in its error beside the key."""
    try:
        model = model_for(cls).model_validate(merge(to_data(defaults), data))
    except ValidationError as exc:
        raise ConfigError(describe(exc, options)) from None
    return _from_model(cls, model)


def describe(exc: ValidationError, options: Mapping[str, str] | None = None) -> str:
    """One line per problem: the flag (if one set it) and the key path, what is wrong, the value given."""
    problems = []
    for error in exc.errors():
        loc = [str(part) for part in error["loc"] if not _is_union_tag(part)]
        path = ".".join(loc)
        value = error.get("input")
        if error["type"] == "extra_forbidden":
            problems.append(f"unknown configuration key {path} (value {value!r})")
        elif options and path in options:
            problems.append(f"{options[path]} {value!r} (configuration key {path}): {error['msg'].lower()}")
        else:
            problems.append(f"configuration key {path}: {error['msg'].lower()}, got {value!r}")
    return "; ".join(dict.fromkeys(problems))


def _is_union_tag(part: Any) -> bool:
    # pydantic names the branch of a union it tried (e.g. 'float', 'ModelName'): not a key
    return isinstance(part, str) and (part.endswith("Model") or part in ("float", "int", "str", "bool", "none"))


__all__ = ["ConfigError", "model_for", "validate", "to_data", "merge", "describe", "Literal"]
