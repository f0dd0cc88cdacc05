"""How to reduce a model, as an input: :class:`Reduction` and :func:`reduce_model`."""

from __future__ import annotations

import enum
from collections.abc import Mapping
from dataclasses import dataclass, field

from turborotor.model import StationRef
from turborotor.rotor.assembly import AssembledModel
from turborotor.rotor.reduction.craig_bampton import craig_bampton
from turborotor.rotor.reduction.reduced_model import ReducedModel

__all__ = ["Reduction", "ReductionMethod", "reduce_model"]


class ReductionMethod(enum.Enum):
    """Reduction of each body."""

    CRAIG_BAMPTON = "craig_bampton"


@dataclass(frozen=True, slots=True, kw_only=True)
class Reduction:
    """A reduction to apply before an analysis.

    Parameters
    ----------
    method : ReductionMethod
    n_modes : int, mapping or None
        Fixed-interface modes kept per body and bending plane (one number for
        every body, or by body name); None: the defaults of
        :data:`~turborotor.rotor.reduction.craig_bampton.DEFAULT_MODES`.
    output_stations : tuple of StationRef
        Stations kept physical besides those of the connections.
    boundary_rotations : bool
        Keep the rotations of the boundary stations physical; False: only their
        translations, on bodies with two or more boundary stations
        (:func:`~turborotor.rotor.reduction.craig_bampton.craig_bampton`).
    """

    method: ReductionMethod = ReductionMethod.CRAIG_BAMPTON
    n_modes: int | Mapping[str, int] | None = None
    output_stations: tuple[StationRef, ...] = field(default=())
    boundary_rotations: bool = True

    def __post_init__(self) -> None:
        if not isinstance(self.method, ReductionMethod):
            raise TypeError(f"method must be a ReductionMethod, got {self.method!r}")
        object.__setattr__(self, "output_stations", tuple(self.output_stations))
        if not isinstance(self.boundary_rotations, bool):
            raise TypeError(f"boundary_rotations must be a bool, got {self.boundary_rotations!r}")
        if isinstance(self.n_modes, Mapping):
            object.__setattr__(self, "n_modes", dict(self.n_modes))
            values = list(self.n_modes.values())
        else:
            values = [] if self.n_modes is None else [self.n_modes]
        if any(isinstance(k, bool) or not isinstance(k, int) or k < 0 for k in values):
            raise ValueError(f"n_modes must be integers >= 0, got {self.n_modes!r}")


def reduce_model(model: AssembledModel, reduction: Reduction) -> ReducedModel:
    """``model`` reduced as ``reduction`` says."""
    if isinstance(model, ReducedModel):
        raise TypeError("the model is already reduced; pass the AssembledModel")
    if not isinstance(reduction, Reduction):
        raise TypeError(f"reduction must be a Reduction, got {reduction!r}")
    return craig_bampton(
        model,
        reduction.n_modes,
        output_stations=reduction.output_stations,
        boundary_rotations=reduction.boundary_rotations,
    )
