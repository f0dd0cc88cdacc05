"""Reduction of the rotor and ring model to few coordinates.

==================  ==========================================================
module              contents
==================  ==========================================================
``boundary``        :func:`boundary_stations`: the stations kept physical
                    (connections and output stations)
``craig_bampton``   :func:`craig_bampton`: constraint modes plus
                    fixed-interface modes, body by body
                    (:func:`fixed_interface_modes`, :data:`DEFAULT_MODES`,
                    :data:`TRANSLATION_MODES`)
``reduced_model``   :class:`ReducedModel` (``M``, ``K``, ``G``, ``T``, the
                    connection pattern on the reduced coordinates,
                    ``expand``, ``reduce_forces``); :func:`expand_shapes`,
                    :func:`reduce_forces` for either kind of model
``settings``        :class:`Reduction` (an analysis option,
                    :class:`ReductionMethod`) and :func:`reduce_model`
==================  ==========================================================
"""

from turborotor.rotor.reduction.boundary import boundary_stations
from turborotor.rotor.reduction.craig_bampton import (
    DEFAULT_MODES,
    TRANSLATION_MODES,
    craig_bampton,
    fixed_interface_modes,
)
from turborotor.rotor.reduction.reduced_model import ReducedModel, expand_shapes, reduce_forces
from turborotor.rotor.reduction.settings import Reduction, ReductionMethod, reduce_model

__all__ = [
    "DEFAULT_MODES",
    "TRANSLATION_MODES",
    "ReducedModel",
    "Reduction",
    "ReductionMethod",
    "boundary_stations",
    "craig_bampton",
    "expand_shapes",
    "fixed_interface_modes",
    "reduce_forces",
    "reduce_model",
]
