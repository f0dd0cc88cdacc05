"""Monte Carlo samples of model-file fields from their distributions, with a seed.

A field's distribution is written with its parameters in one unit, as the model
file writes the field::

    "bearing.ring_bore" = { distribution = "uniform", low = "6.012 mm", high = "6.018 mm" }
    "bearing.operating.supply_temperature" = { distribution = "normal", mean = "120 degC",
                                               std = "4 degC" }

A sample is drawn in that unit and written back as ``"<value> <unit>"``, so the
model reader converts it exactly as it converts the file's own values. The
samples come from one ``numpy.random.Generator(PCG64(seed))``, field by field in
the order written, so a study file and its seed give the same cases everywhere.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass
from typing import Any

import numpy as np

from turborotor.study.fields import FieldError, quantity

__all__ = ["Distribution", "Kind", "draw"]


class Kind(enum.Enum):
    """The distributions a field may be sampled from."""

    UNIFORM = "uniform"
    NORMAL = "normal"
    TRIANGULAR = "triangular"


_PARAMETERS = {
    Kind.UNIFORM: ("low", "high"),
    Kind.NORMAL: ("mean", "std"),
    Kind.TRIANGULAR: ("low", "mode", "high"),
}


@dataclass(frozen=True, slots=True, kw_only=True)
class Distribution:
    """One field's distribution: its kind, parameters (in ``unit``) and that unit."""

    kind: Kind
    parameters: tuple[float, ...]
    unit: str

    def __post_init__(self) -> None:
        p = self.parameters
        if self.kind is Kind.UNIFORM and not p[0] < p[1]:
            raise FieldError(f"uniform: low must lie below high, got {p[0]:g} and {p[1]:g}")
        if self.kind is Kind.NORMAL and not p[1] > 0:
            raise FieldError(f"normal: std must be positive, got {p[1]:g}")
        if self.kind is Kind.TRIANGULAR and not p[0] <= p[1] <= p[2] and p[0] < p[2]:
            raise FieldError("triangular: low <= mode <= high (low < high) is required")

    @classmethod
    def read(cls, table: Any) -> Distribution:
        """The distribution of an inline table ``{distribution = ..., <parameters>}``."""
        if not isinstance(table, dict):
            raise FieldError(
                "expected an inline table such as "
                '{ distribution = "uniform", low = "6.012 mm", high = "6.018 mm" }'
            )
        name = table.get("distribution")
        try:
            kind = Kind(name)
        except ValueError:
            known = ", ".join(repr(k.value) for k in Kind)
            raise FieldError(f"distribution must be one of {known}, got {name!r}") from None
        wanted = _PARAMETERS[kind]
        extra = sorted(set(table) - {"distribution", *wanted})
        missing = [k for k in wanted if k not in table]
        if missing or extra:
            raise FieldError(
                f"{kind.value} takes {', '.join(wanted)}"
                + (f"; missing {', '.join(missing)}" if missing else "")
                + (f"; unknown {', '.join(extra)}" if extra else "")
            )
        values, units = [], set()
        for key in wanted:
            q = quantity(table[key])
            if q is None:
                if isinstance(table[key], bool) or not isinstance(table[key], int | float):
                    raise FieldError(f"{key} = {table[key]!r} is neither a number nor a quantity")
                values.append(float(table[key]))
                units.add("")
                continue
            values.append(float(q.magnitude))
            units.add(str(table[key]).split(None, 1)[1].strip() if " " in table[key] else "")
        if len(units) != 1:
            raise FieldError(
                f"write every parameter of the distribution in one unit, got {sorted(units)}"
            )
        return cls(kind=kind, parameters=tuple(values), unit=units.pop())

    def template(self) -> str | float:
        """A value in this distribution's unit, as the model file would write it."""
        return self.written(self.parameters[0])

    def written(self, value: float) -> str | float:
        """``value`` as the model file writes the field: ``"<value> <unit>"``."""
        return f"{value!r} {self.unit}" if self.unit else value

    def sample(self, rng: np.random.Generator, n: int) -> np.ndarray:
        """``n`` draws, in ``unit``."""
        p = self.parameters
        if self.kind is Kind.UNIFORM:
            return rng.uniform(p[0], p[1], n)
        if self.kind is Kind.NORMAL:
            return rng.normal(p[0], p[1], n)
        return rng.triangular(p[0], p[1], p[2], n)


def draw(distributions: dict[str, Distribution], samples: int, seed: int) -> dict[str, np.ndarray]:
    """``samples`` draws of every field (in its distribution's unit), in the order given."""
    rng = np.random.Generator(np.random.PCG64(seed))
    return {field: d.sample(rng, samples) for field, d in distributions.items()}
