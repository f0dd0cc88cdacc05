"""The coupling of the ring to its films: the kept ring operator and its face conductances.

Built by :func:`~turborotor.bearing.thd.ring.build_coupling` and kept in the iteration
state (:class:`~turborotor.bearing.thd.state.THDState`) for as long as it suits the
films (:func:`~turborotor.bearing.thd.ring.suits`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from turborotor.bearing.thermal.ring_conduction import RingConductionOperator

__all__ = ["RingCoupling"]


@dataclass(frozen=True, slots=True, kw_only=True)
class RingCoupling:
    """The factorised ring operator and the conductances of its surfaces.

    Attributes
    ----------
    operator : RingConductionOperator
    g_bore, g_outer : ndarray, shape (n_theta_ring, n_z)
        Conductance of each bore / outside face, W/(m^2 K): G of the film above it
        (the area-weighted mean over the film cells the face spans), or H_MB where
        bathed.
    g_face_min, g_face_max : ndarray, shape (n_r, n_theta_ring)
    area_bore, area_outer : ndarray, shape (n_theta_ring, n_z)
        Face areas, m^2.
    area_face : ndarray, shape (n_r, n_theta_ring)
    thrust : bool
        Whether the end faces carry thrust films (else they are bathed).
    """

    operator: RingConductionOperator
    g_bore: np.ndarray
    g_outer: np.ndarray
    g_face_min: np.ndarray
    g_face_max: np.ndarray
    area_bore: np.ndarray
    area_outer: np.ndarray
    area_face: np.ndarray
    thrust: bool
