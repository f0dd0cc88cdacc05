"""Variant model files: ``extends = "base.toml"`` and only the fields that differ.

A variant file names a base file (relative to itself) and writes the fields it
changes; the two are merged before reading: tables merge key by key, arrays of
tables (``[[bearing.bearings]]``) entry by entry (a variant entry changes the
base entry at the same index; extra entries are appended), and any other value
replaces the base's. Bases may themselves extend others.
"""

from __future__ import annotations

import re
import tomllib
from pathlib import Path
from typing import Any

from turborotor.io._reader import ModelFileError

__all__ = ["load_toml"]


def _loads(text: str, path: str) -> dict[str, Any]:
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        match = re.search(r"line (\d+)", str(exc))
        line = int(match.group(1)) if match else None
        raise ModelFileError(path, "(syntax)", f"not valid TOML: {exc}", line) from None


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


def load_toml(text: str, path: str, _seen: tuple[str, ...] = ()) -> tuple[dict[str, Any], str]:
    """The TOML data of ``text`` with its ``extends`` chain merged in.

    Returns
    -------
    data : dict
        The merged tables.
    sources : str
        The texts of every file involved, the variant first, each headed by its
        path, for the results' attributes (so a result names all its inputs).
    """
    data = _loads(text, path)
    base_name = data.pop("extends", None)
    if base_name is None:
        return data, text
    if not isinstance(base_name, str):
        raise ModelFileError(path, "extends", f"expected a file name, got {base_name!r}")
    base_path = (Path(path).parent / base_name).resolve()
    if str(base_path) in _seen:
        raise ModelFileError(path, "extends", f"{base_name!r} extends itself (a cycle)")
    try:
        base_text = base_path.read_text(encoding="utf-8")
    except OSError as exc:
        raise ModelFileError(path, "extends", f"cannot read the base file: {exc}") from None
    base, base_sources = load_toml(base_text, str(base_path), (*_seen, str(base_path)))
    sources = f"{text}\n# ---- extends {base_name}: {base_path.name} ----\n{base_sources}"
    return _merge(base, data), sources
