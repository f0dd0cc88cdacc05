"""What one coupled iterate gives each bearing's films: geometry and viscosity, clearance."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from turborotor.bearing.film.geometry import FilmGeometry

__all__ = ["FilmInputs"]


@dataclass(frozen=True, slots=True, kw_only=True)
class FilmInputs:
    """The inner and outer film of one bearing at one iterate (fields (n_theta, n_z)).

    Attributes
    ----------
    inner_geometry, outer_geometry : FilmGeometry
        The films' templates with the operating clearance fields.
    inner_viscosity, outer_viscosity : ndarray
        Viscosity of each film cell, Pa s.
    inner_clearance, outer_clearance : ndarray
        Operating radial clearance of each film cell, m.
    """

    inner_geometry: FilmGeometry
    outer_geometry: FilmGeometry
    inner_viscosity: np.ndarray
    outer_viscosity: np.ndarray
    inner_clearance: np.ndarray
    outer_clearance: np.ndarray
