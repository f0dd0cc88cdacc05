"""Field paths into a model file, and what a study may write there.

A study names the fields it changes by their path in the model file, as the
file's reader names them in its messages: ``"bearing.ring_bore"``,
``"bearing.bearings[1].inner_length"``, ``"rotor.imbalances[2].phase"``. A value
is written as the model file writes it (``"6.012 mm"``, ``"10W40"``, a number or
an array). This module parses the paths, checks a value against the base file's
value at that path (same kind; a quantity of the same dimension), and writes
the changes of a case as a model file that ``extends`` the base.
"""

from __future__ import annotations

import itertools
import json
import math
import re
from typing import Any

__all__ = ["FieldError", "check_value", "format_value", "overlay_text", "parse_path", "quantity"]

_PART = re.compile(r"([A-Za-z_][A-Za-z0-9_-]*)((?:\[\d+\])*)$")
_INDEX = re.compile(r"\[(\d+)\]")
_NUMBER = re.compile(r"\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(.*)$")

Path = tuple[str | int, ...]


class FieldError(ValueError):
    """A field path or value that a study may not use; the message says why."""


def parse_path(text: str) -> Path:
    """``"bearing.bearings[1].inner_length"`` -> ``("bearing", "bearings", 1, "inner_length")``."""
    if not isinstance(text, str) or not text.strip():
        raise FieldError(f"a field is a path such as 'bearing.ring_bore', got {text!r}")
    out: list[str | int] = []
    for part in text.strip().split("."):
        match = _PART.match(part)
        if match is None:
            raise FieldError(
                f"{text!r} is not a field path (keys joined by '.', array entries as [n], "
                f"e.g. 'bearing.bearings[1].inner_length')"
            )
        out.append(match.group(1))
        out.extend(int(i) for i in _INDEX.findall(match.group(2)))
    return tuple(out)


def format_path(path: Path) -> str:
    text = ""
    for part in path:
        text += f"[{part}]" if isinstance(part, int) else (f".{part}" if text else part)
    return text


def lookup(data: dict[str, Any], path: Path) -> Any:
    """The value at ``path`` in the model file's tables; FieldError naming the part missing.

    The last key may be absent where its table exists (an optional field the base
    file leaves at its default): the model reader then decides whether it is known.
    Returns ``None`` for such a key.
    """
    import difflib

    node: Any = data
    for depth, part in enumerate(path):
        where = format_path(path[:depth]) or "the top level"
        last = depth == len(path) - 1
        if isinstance(part, int):
            if not isinstance(node, list):
                raise FieldError(f"{where} is not an array of tables: drop the [{part}]")
            if part >= len(node):
                raise FieldError(f"{where} has {len(node)} entries, no [{part}]")
            node = node[part]
            continue
        if not isinstance(node, dict):
            raise FieldError(f"{where} is a value, not a table with a key {part!r}")
        if part not in node:
            if last:
                return None
            close = difflib.get_close_matches(part, [str(k) for k in node], n=1)
            hint = f" (did you mean {close[0]!r}?)" if close else ""
            raise FieldError(f"the base model file has no {part!r} in {where}{hint}")
        node = node[part]
    return node


def quantity(text: Any):
    """``text`` as a pint Quantity where it is a number followed by a known unit, else None."""
    if not isinstance(text, str):
        return None
    match = _NUMBER.match(text)
    if match is None or not match.group(2).strip():
        return None
    from turborotor.units import registry

    ureg = registry()
    try:
        return ureg.Quantity(float(match.group(1)), match.group(2).strip())
    except Exception:  # pint raises several unrelated types for text that is no unit
        return None


def check_value(base: Any, value: Any) -> None:
    """Refuse a ``value`` of another kind than the base file's, or of another dimension."""
    if base is None:
        return  # an optional field the base leaves out: the model reader checks it
    base_q, value_q = quantity(base), quantity(value)
    if base_q is not None:
        if value_q is None:
            raise FieldError(
                f"expected a quantity with a unit like the base file's {base!r}, got {value!r}"
            )
        if value_q.dimensionality != base_q.dimensionality:
            raise FieldError(
                f"{value!r} has the wrong units: the base file writes {base!r} "
                f"({base_q.dimensionality}), this is {value_q.dimensionality}"
            )
        return
    if isinstance(base, bool) or isinstance(value, bool):
        if type(base) is not type(value):
            raise FieldError(f"expected true or false like the base file's, got {value!r}")
        return
    if isinstance(base, int | float) and not isinstance(value, int | float):
        raise FieldError(f"expected a number like the base file's {base!r}, got {value!r}")
    if isinstance(base, str) and not isinstance(value, str):
        raise FieldError(f"expected a string like the base file's {base!r}, got {value!r}")
    if isinstance(value, float) and not math.isfinite(value):
        raise FieldError(f"expected a finite number, got {value!r}")


def format_value(value: Any) -> str:
    """``value`` as TOML (strings, numbers, booleans, arrays, inline tables)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int | float):
        if isinstance(value, float) and not math.isfinite(value):
            raise FieldError(f"cannot write {value!r} to a model file")
        return repr(value)
    if isinstance(value, str):
        return json.dumps(value)
    if isinstance(value, list | tuple):
        return "[" + ", ".join(format_value(v) for v in value) + "]"
    if isinstance(value, dict):
        items = ", ".join(f"{json.dumps(str(k))} = {format_value(v)}" for k, v in value.items())
        return "{" + items + "}"
    raise FieldError(f"cannot write a {type(value).__name__} to a model file")


def _nest(changes: dict[Path, Any]) -> dict[str, Any]:
    """The changes as the nested tables ``extends`` merges (array entries by index)."""
    root: dict[str, Any] = {}
    for path, value in changes.items():
        node: Any = root
        for part, following in itertools.pairwise(path):
            empty: Any = [] if isinstance(following, int) else {}
            if isinstance(part, int):
                while len(node) <= part:
                    node.append({})
                if not node[part] and isinstance(empty, list):
                    node[part] = empty
                node = node[part]
            else:
                node = node.setdefault(part, empty)
        last = path[-1]
        if isinstance(last, int):
            while len(node) <= last:
                node.append({})
        node[last] = value
    return root


def overlay_text(base: str, changes: dict[Path, Any], comment: str = "") -> str:
    """A model file that extends ``base`` (a path) with ``changes`` ({path: value})."""
    lines = [f"# {line}" for line in comment.splitlines()]
    lines.append(f"extends = {json.dumps(base)}")
    for key, value in _nest(changes).items():
        lines.append(f"{json.dumps(key)} = {format_value(value)}")
    return "\n".join(lines) + "\n"
