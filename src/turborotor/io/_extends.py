"""Variant model files: ``extends = "base.toml"`` and only the fields that differ.

A variant file names a base file (relative to itself) and writes the fields it
changes; the two are merged before reading: tables merge key by key, arrays of
tables (``[[bearing.bearings]]``) entry by entry (a variant entry changes the
base entry at the same index; extra entries are appended), and any other value
replaces the base's. Bases may themselves extend others, up to
:data:`~turborotor.io._limits.MAX_EXTENDS_DEPTH` files.

Every file of a chain is checked here, before any of the numerical stack is
imported: it must be a regular, UTF-8 text file of sane size, valid TOML, nested
no deeper than :data:`~turborotor.io._limits.MAX_NESTING`, and hold finite
numbers only. Each refusal names the file and line it concerns (a base file's
own, not the variant's).
"""

from __future__ import annotations

import math
import os
import re
import stat
import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from turborotor.io._limits import MAX_EXTENDS_DEPTH, MAX_FILE_BYTES, MAX_NESTING
from turborotor.io._reader import ModelFileError, format_path
from turborotor.io._toml_lines import LineMap, Locations, too_deep

__all__ = ["Loaded", "load_toml", "read_text"]

_KINDS = {
    stat.S_IFDIR: "a directory",
    stat.S_IFIFO: "a named pipe (FIFO)",
    stat.S_IFSOCK: "a socket",
    stat.S_IFCHR: "a character device",
    stat.S_IFBLK: "a block device",
}


@dataclass(frozen=True, slots=True)
class Loaded:
    """The merged TOML data of a model file and its ``extends`` chain.

    Attributes
    ----------
    data : dict
        The merged tables.
    sources : str
        The texts of every file involved, the variant first, each headed by its
        path, for the results' attributes (so a result names all its inputs).
    locations : Locations
        File and line of every key, for error messages.
    """

    data: dict[str, Any]
    sources: str
    locations: Locations


def read_text(path: str, *, field: str = "(file)", at: tuple[str, int | None] | None = None) -> str:
    """The text of the model file ``path``, refusing anything but a text file.

    A FIFO would block the read forever and a device or a huge file would fill
    memory, so the kind and size are checked before the file is opened.
    ``at`` (file, line) is where the refusal is reported (the ``extends`` line of
    a variant for its base), default ``path`` itself.
    """
    where, line = at if at is not None else (path, None)

    def refuse(problem: str, bad_line: int | None = None) -> ModelFileError:
        return ModelFileError(where, field, problem, bad_line if at is None else line)

    shown = "" if at is None else f"{path}: "
    try:
        info = os.stat(path)
    except OSError as exc:
        raise refuse(f"{shown}cannot read the file: {exc.strerror or exc}") from None
    if not stat.S_ISREG(info.st_mode):
        kind = _KINDS.get(stat.S_IFMT(info.st_mode), "not a regular file")
        raise refuse(f"{shown}is {kind}, not a model file")
    if info.st_size > MAX_FILE_BYTES:
        raise refuse(f"{shown}is {info.st_size} bytes; a model file may hold {MAX_FILE_BYTES}")
    try:
        with open(path, "rb") as handle:
            raw = handle.read(MAX_FILE_BYTES + 1)
    except OSError as exc:
        raise refuse(f"{shown}cannot read the file: {exc.strerror or exc}") from None
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        bad = raw[: exc.start].count(b"\n") + 1
        raise refuse(f"{shown}not a text file (byte {exc.start} is not UTF-8)", bad) from None
    if "\x00" in text:
        bad = text[: text.index("\x00")].count("\n") + 1
        raise refuse(f"{shown}not a text file (it holds NUL bytes)", bad)
    return text


def _loads(text: str, path: str) -> dict[str, Any]:
    deep = too_deep(text, MAX_NESTING)
    if deep is not None:
        raise ModelFileError(
            path, "(syntax)", f"tables or arrays nested deeper than {MAX_NESTING} levels", deep
        )
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        match = re.search(r"line (\d+)", str(exc))
        # "at end of document": the last line
        line = int(match.group(1)) if match else max(len(text.splitlines()), 1)
        raise ModelFileError(path, "(syntax)", f"not valid TOML: {exc}", line) from None
    except RecursionError:
        raise ModelFileError(path, "(syntax)", "nested too deeply to read", None) from None


def _check_values(data: dict[str, Any], path: str, lines: LineMap) -> None:
    """Refuse non-finite numbers, integers beyond 64 bits (TOML's range; a float of
    them overflows) and nesting deeper than :data:`MAX_NESTING`."""
    stack: list[tuple[tuple[str | int, ...], Any]] = [((), data)]
    while stack:
        where, value = stack.pop()
        if len(where) > MAX_NESTING:
            raise ModelFileError(
                path,
                format_path(where[:MAX_NESTING]),
                f"tables nested deeper than {MAX_NESTING} levels",
                lines.line(where),
            )
        if isinstance(value, dict):
            stack.extend(((*where, key), item) for key, item in value.items())
        elif isinstance(value, list):
            stack.extend(((*where, index), item) for index, item in enumerate(value))
        elif isinstance(value, float) and not math.isfinite(value):
            raise ModelFileError(
                path, format_path(where), f"must be finite, got {value!r}", lines.line(where)
            )
        elif isinstance(value, int) and not -(2**63) <= value < 2**63:
            raise ModelFileError(
                path,
                format_path(where),
                "an integer outside TOML's 64-bit range",
                lines.line(where),
            )


def _merge(base: Any, variant: Any) -> Any:
    if isinstance(base, dict) and isinstance(variant, dict):
        out = dict(base)
        for key, value in variant.items():
            out[key] = _merge(base[key], value) if key in base else value
        return out
    if (
        isinstance(base, list)
        and isinstance(variant, list)
        and all(isinstance(item, dict) for item in base + variant)
    ):
        merged = [_merge(b, v) for b, v in zip(base, variant, strict=False)]
        return merged + base[len(variant) :] + variant[len(base) :]
    return variant


def load_toml(text: str, path: str) -> Loaded:
    """The TOML data of ``text`` (the file ``path``) with its ``extends`` chain merged in.

    Returns
    -------
    Loaded
        The merged data, the texts of every file, and where each key is written.

    Raises
    ------
    ModelFileError
        For a file of the chain that is not a readable TOML text with finite
        numbers, a missing base, a cycle or a chain longer than
        :data:`MAX_EXTENDS_DEPTH`; located in the file concerned.
    """
    chain: list[tuple[str, str, dict[str, Any], LineMap]] = []
    seen: set[str] = set()
    current_text, current_path, written = text, path, None
    while True:
        data = _loads(current_text, current_path)
        lines = LineMap(current_text)
        _check_values(data, current_path, lines)
        base_name = data.pop("extends", None)
        chain.append((current_path, current_text, data, lines))
        if base_name is None:
            break
        at = (current_path, lines.line(("extends",)))
        if not isinstance(base_name, str):
            raise ModelFileError(
                at[0], "extends", f"expected a file name, got {base_name!r}", at[1]
            )
        if len(chain) >= MAX_EXTENDS_DEPTH:
            raise ModelFileError(
                at[0], "extends", f"a chain of more than {MAX_EXTENDS_DEPTH} files", at[1]
            )
        seen.add(str(Path(current_path).resolve()))
        base_path = os.path.normpath(os.path.join(os.path.dirname(current_path), base_name))
        if str(Path(base_path).resolve()) in seen:
            raise ModelFileError(at[0], "extends", f"{base_name!r} extends itself (a cycle)", at[1])
        try:
            current_text = read_text(base_path, field="extends", at=at)
        except ModelFileError as exc:
            problem = exc.problem.replace("cannot read the file", "cannot read the base file")
            raise ModelFileError(exc.file, exc.field, problem, exc.line) from None
        written = (written or []) + [(base_name, base_path)]
        current_path = base_path
    merged: dict[str, Any] = chain[-1][2]
    for _, _, data, _ in reversed(chain[:-1]):
        merged = _merge(merged, data)
    sources = chain[0][1]
    for (name, base_path), (_, base_text, _, _) in zip(written or [], chain[1:], strict=True):
        sources += f"\n# ---- extends {name}: {Path(base_path).name} ----\n{base_text}"
    return Loaded(merged, sources, Locations([(p, lines) for p, _, _, lines in chain]))
