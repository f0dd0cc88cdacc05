"""Small validation helpers shared by the frozen input dataclasses."""

from __future__ import annotations

import math

import numpy as np


def require_positive(name: str, value: float) -> None:
    """Raise ``ValueError`` naming ``name`` unless ``value`` is finite and > 0."""
    if not (isinstance(value, int | float) and math.isfinite(value) and value > 0):
        raise ValueError(f"{name} must be a positive number, got {value!r}")


def require_nonnegative(name: str, value: float) -> None:
    """Raise ``ValueError`` naming ``name`` unless ``value`` is finite and >= 0."""
    if not (isinstance(value, int | float) and math.isfinite(value) and value >= 0):
        raise ValueError(f"{name} must be a non-negative number, got {value!r}")


def require_increasing(name: str, values: np.ndarray) -> None:
    """Raise ``ValueError`` unless ``values`` is strictly increasing."""
    values = np.asarray(values, dtype=float)
    if values.ndim != 1 or values.size == 0:
        raise ValueError(f"{name} must be a non-empty 1-D sequence")
    if np.any(np.diff(values) <= 0):
        bad = int(np.argmax(np.diff(values) <= 0))
        raise ValueError(
            f"{name} must be strictly increasing; entry {bad + 1} ({values[bad + 1]:g}) "
            f"does not exceed entry {bad} ({values[bad]:g})"
        )
