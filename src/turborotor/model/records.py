"""Frozen inputs as plain records (JSON), and back: what a result stores of its settings.

:func:`to_record` turns a frozen input dataclass of :mod:`turborotor.model` (with
its nested dataclasses, enums, tuples and arrays) into JSON-compatible data;
:func:`from_record` rebuilds the very object. A result that stores the record of
the settings it was computed with can then be continued or checked with those
settings, not with whatever the defaults are when it is read.

Only types of :mod:`turborotor.model` are rebuilt: a record cannot name any other
code to import.
"""

from __future__ import annotations

import dataclasses
import enum
import importlib
import json
from typing import Any

import numpy as np

__all__ = ["dumps", "from_record", "loads", "to_record"]

_PACKAGE = "turborotor.model."


def _name(cls: type) -> str:
    return f"{cls.__module__}:{cls.__qualname__}"


def to_record(value: Any) -> Any:
    """JSON-compatible data of ``value`` (see the module notes)."""
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        fields = {
            f.name: to_record(getattr(value, f.name)) for f in dataclasses.fields(value) if f.init
        }
        return {"type": _name(type(value)), "fields": fields}
    if isinstance(value, enum.Enum):
        return {"enum": _name(type(value)), "value": value.value}
    if isinstance(value, tuple):
        return {"tuple": [to_record(v) for v in value]}
    if isinstance(value, list):
        return [to_record(v) for v in value]
    if isinstance(value, np.ndarray):
        return {"array": value.tolist(), "dtype": value.dtype.str}
    if isinstance(value, np.generic):
        return value.item()
    if value is None or isinstance(value, bool | int | float | str):
        return value
    raise TypeError(f"cannot record a {type(value).__name__}: {value!r}")


def _resolve(name: str) -> type:
    module, _, qualname = name.partition(":")
    if not module.startswith(_PACKAGE):
        raise ValueError(f"a record may only name types of turborotor.model, not {name!r}")
    obj: Any = importlib.import_module(module)
    for part in qualname.split("."):
        obj = getattr(obj, part)
    return obj


def from_record(record: Any) -> Any:
    """The object whose :func:`to_record` is ``record``."""
    if isinstance(record, list):
        return [from_record(v) for v in record]
    if not isinstance(record, dict):
        return record
    if "type" in record:
        cls = _resolve(record["type"])
        return cls(**{k: from_record(v) for k, v in record["fields"].items()})
    if "enum" in record:
        return _resolve(record["enum"])(record["value"])
    if "tuple" in record:
        return tuple(from_record(v) for v in record["tuple"])
    if "array" in record:
        return np.asarray(record["array"], dtype=np.dtype(record["dtype"]))
    raise ValueError(f"not a record: {record!r}")


def dumps(value: Any) -> str:
    """``to_record`` as one JSON string (for a netCDF attribute)."""
    return json.dumps(to_record(value), sort_keys=True)


def loads(text: str) -> Any:
    """The object of a :func:`dumps` string."""
    return from_record(json.loads(text))
