"""Checked access to the tables of a parsed TOML model file.

Every value is read through a :class:`Table`, which knows its field path, marks
the keys it has read (so that the ones left over are reported as unknown), and
turns every problem into a :class:`ModelFileError` that names the file, the
line, the field path and the problem.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, NoReturn

from turborotor.io._limits import MAX_INTEGER, MAX_SPEEDS, PLAUSIBLE, TEMPERATURE_MIN_C
from turborotor.io._toml_lines import LineMap, Locations, Path
from turborotor.units import UnitError, parse_quantity

__all__ = [
    "MISSING",
    "Context",
    "ModelFileError",
    "Table",
    "check_magnitude",
    "check_speeds",
    "format_path",
]

MISSING: Any = object()


def format_path(path: Path) -> str:
    """``("rotor", "segments", 3, "length")`` -> ``"rotor.segments[3].length"``."""
    out = ""
    for part in path:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += f".{part}" if out else part
    return out or "(top level)"


class ModelFileError(ValueError):
    """A model file that cannot be read, with where and why.

    Attributes
    ----------
    file : str
        The file (as given to the reader).
    field : str
        The field path, e.g. ``"rotor.segments[3].outer_diameter"``.
    line : int or None
        The line where the field (or its nearest parent) is written.
    problem : str
        What is wrong.
    """

    def __init__(self, file: str, field: str, problem: str, line: int | None = None) -> None:
        self.file = file
        self.field = field
        self.problem = problem
        self.line = line
        where = f"{file}:{line}" if line is not None else file
        super().__init__(f"{where}: {field}: {problem}")


@dataclass(frozen=True, slots=True)
class Context:
    """The file being read: its name and the lines of its keys (with the files of its
    ``extends`` chain, :class:`Locations`: an error in a base names the base)."""

    file: str
    lines: LineMap | Locations

    def error(self, path: Path, problem: str) -> ModelFileError:
        """A :class:`ModelFileError` for ``path``."""
        if isinstance(self.lines, Locations):
            file, line = self.lines.where(path)
        else:
            file, line = self.file, self.lines.line(path) or 1  # the top level: line 1
        return ModelFileError(file, format_path(path), problem, line)


def _type_name(value: object) -> str:
    return {str: "a string", bool: "a boolean", int: "an integer", float: "a number"}.get(
        type(value), "a table" if isinstance(value, dict) else "an array"
    )


class Table:
    """A TOML table (or inline table) being read.

    Parameters
    ----------
    ctx : Context
    data : dict
        The table's contents.
    path : tuple
        Its field path.
    """

    def __init__(self, ctx: Context, data: dict[str, Any], path: Path) -> None:
        self.ctx = ctx
        self.data = data
        self.path = path
        self._read: set[str] = set()

    # -- errors -------------------------------------------------------------
    def fail(self, key: str | int | Path | None, problem: str) -> NoReturn:
        """Raise a :class:`ModelFileError` for ``key`` (or a sub-path) of this table."""
        if key is None:
            key = ()
        raise self.ctx.error((*self.path, *(key if isinstance(key, tuple) else (key,))), problem)

    def finish(self) -> None:
        """Report the first key that was never read as an unknown field."""
        for key in self.data:
            if key not in self._read:
                # every key the parser asked for, present or not, is a known one
                hint = _nearest(key, sorted(self._read))
                extra = f" (did you mean {hint!r}?)" if hint else ""
                self.fail(key, f"unknown field {key!r}{extra}")

    # -- raw access ---------------------------------------------------------
    def has(self, key: str) -> bool:
        """True if ``key`` is written in this table."""
        return key in self.data

    def raw(self, key: str, default: Any = MISSING) -> Any:
        """The value of ``key`` as TOML gave it; missing and required is an error."""
        self._read.add(key)
        if key not in self.data:
            if default is MISSING:
                unread = [k for k in self.data if k not in self._read]
                near = _nearest(key, unread)
                if near:  # a misspelt required key: point at the line that has it
                    self.fail(near, f"unknown field {near!r} (did you mean {key!r}?)")
                self.fail(None, f"missing required field {key!r}")
            return default
        return self.data[key]

    def _typed(self, key: str, default: Any, kinds: tuple[type, ...], what: str) -> Any:
        value = self.raw(key, default)
        if value is default and key not in self.data:
            return value
        if isinstance(value, bool) and bool not in kinds:
            self.fail(key, f"expected {what}, got {_type_name(value)} {value!r}")
        if not isinstance(value, kinds):
            self.fail(key, f"expected {what}, got {_type_name(value)} {value!r}")
        return value

    # -- typed access -------------------------------------------------------
    def string(self, key: str, default: Any = MISSING) -> str:
        """A string value."""
        return self._typed(key, default, (str,), "a string")

    def boolean(self, key: str, default: Any = MISSING) -> bool:
        """A true/false value."""
        return self._typed(key, default, (bool,), "true or false")

    def integer(
        self,
        key: str,
        default: Any = MISSING,
        *,
        minimum: int | None = None,
        maximum: int = MAX_INTEGER,
    ) -> int:
        """An integer value, optionally bounded below; at most ``maximum``."""
        value = self._typed(key, default, (int,), "an integer")
        if minimum is not None and value is not None and value < minimum:
            self.fail(key, f"must be at least {minimum}, got {value}")
        if value is not None and value > maximum:
            self.fail(key, f"must be at most {maximum}, got {value}")
        return value

    def number(self, key: str, default: Any = MISSING, *, positive: bool = False) -> float:
        """A plain (dimensionless) number."""
        value = self._typed(key, default, (int, float), "a number")
        if value is None:
            return value
        value = float(value)
        check_value(self, key, value, "positive" if positive else "finite")
        return value

    def quantity(
        self, key: str, dimension: str, default: Any = MISSING, *, sign: str = "finite"
    ) -> float:
        """A quantity with a unit, returned in SI.

        ``sign`` is ``"finite"``, ``"positive"`` or ``"nonnegative"``.
        """
        value = self.raw(key, default)
        if key not in self.data:
            return value
        return self.convert(key, value, dimension, sign=sign)

    def convert(
        self, key: str | int | Path, value: Any, dimension: str, *, sign: str = "finite"
    ) -> float:
        """Parse ``value`` (found at ``key``) as a quantity of ``dimension``."""
        try:
            result = parse_quantity(value, dimension)
        except UnitError as exc:
            self.fail(key, str(exc))
        check_value(self, key, result, sign, text=value)
        check_magnitude(self, key, result, dimension, text=value)
        return result

    def table(self, key: str, default: Any = MISSING) -> Table | None:
        """A sub-table; ``default`` (usually ``None``) if absent."""
        value = self._typed(key, default, (dict,), "a table")
        if key not in self.data:
            return value
        return Table(self.ctx, value, (*self.path, key))

    def tables(self, key: str, *, required: bool = False) -> list[Table]:
        """An array of tables (``[[key]]``); empty if absent and not required."""
        value = self.raw(key, MISSING if required else [])
        if isinstance(value, dict) or not isinstance(value, list):
            self.fail(key, f"expected an array of tables ([[{key}]]), got {_type_name(value)}")
        if required and not value:
            self.fail(key, "must hold at least one entry")
        out = []
        for index, item in enumerate(value):
            if not isinstance(item, dict):
                self.fail(key, f"entry {index} is {_type_name(item)}, expected a table")
            out.append(Table(self.ctx, item, (*self.path, key, index)))
        return out

    def array(self, key: str, default: Any = MISSING) -> list[Any]:
        """An array value."""
        return self._typed(key, default, (list,), "an array")

    def sub_error(self, key: str, build: Callable[[], Any]) -> Any:
        """Call ``build``; turn a ``ValueError`` it raises into an error at ``key``."""
        try:
            return build()
        except ModelFileError:
            raise
        except ValueError as exc:
            self.fail(key, str(exc))


def check_value(
    table: Table, key: str | int | Path, value: float, sign: str, text: Any = None
) -> None:
    """Raise at ``key`` unless ``value`` is finite and has the required sign."""
    shown = repr(text) if text is not None else f"{value:g}"
    if not math.isfinite(value):
        table.fail(key, f"must be finite, got {shown}")
    if sign == "positive" and value <= 0:
        table.fail(key, f"must be positive, got {shown}")
    if sign == "nonnegative" and value < 0:
        table.fail(key, f"must not be negative, got {shown}")


def check_magnitude(
    table: Table, key: str | int | Path, value: float, dimension: str, text: Any
) -> None:
    """Raise at ``key`` unless ``value`` (SI) lies in the physical range of ``dimension``.

    Temperatures (degC) must lie above absolute zero; other non-zero magnitudes
    within :data:`~turborotor.io._limits.PLAUSIBLE`.
    """
    if dimension == "temperature":
        if value <= TEMPERATURE_MIN_C:
            table.fail(key, f"must lie above absolute zero (-273.15 degC), got {text!r}")
        if value > 1e4:
            table.fail(key, f"{text!r} lies above 10,000 degC, far outside any bearing")
        return
    if dimension not in PLAUSIBLE or value == 0:
        return
    low, high = PLAUSIBLE[dimension]
    if not low <= abs(value) <= high:
        table.fail(
            key,
            f"{text!r} lies outside the physical range of a {dimension.replace('_', ' ')} "
            f"({low:g} to {high:g} in SI units)",
        )


def _nearest(key: str, candidates: list[str]) -> str | None:
    """The candidate ``key`` most likely misspells: one that differs only in case
    first (``get_close_matches`` would rank another field above it), else the closest
    by spelling, ignoring case."""
    import difflib

    folded = {c.lower(): c for c in candidates}
    if key.lower() in folded:
        return folded[key.lower()]
    near = difflib.get_close_matches(key.lower(), list(folded), n=1)
    return folded[near[0]] if near else None


def check_speeds(table: Table, key: str, speeds, written: list[Any] | None = None) -> None:
    """Raise at ``key`` unless ``speeds`` are non-negative and strictly increasing.

    ``written`` are the values as the file gives them, quoted in the message.
    """
    shown = written if written is not None else [f"{s:g} rad/s" for s in speeds]
    if len(speeds) == 0:
        table.fail(key, "must hold at least one speed")
    if len(speeds) > MAX_SPEEDS:
        table.fail(key, f"{len(speeds)} speeds; a sweep may hold at most {MAX_SPEEDS}")
    for i, speed in enumerate(speeds):
        if not math.isfinite(speed) or speed > PLAUSIBLE["speed"][1]:
            table.fail(key, f"entry {i} ({shown[i]!r}) is not a speed a rotor reaches")
    if speeds[0] < 0:
        table.fail(key, f"speeds must not be negative, got {shown[0]!r}")
    for i in range(1, len(speeds)):
        if speeds[i] <= speeds[i - 1]:
            table.fail(
                key,
                f"speeds must be strictly increasing; entry {i} ({shown[i]!r}) does not "
                f"exceed entry {i - 1} ({shown[i - 1]!r})",
            )
