"""Shared builders of the film tests."""

import math

import numpy as np
import pytest

from turborotor.bearing.film import FilmGeometry, FilmGrid, Groove


def _line_groove(grid: FilmGrid, length: float, pressure: float = 0.0) -> tuple[Groove, float]:
    """An axial line held at ``pressure`` through the centre of cell column 0."""
    theta0 = 0.5 * grid.d_theta
    groove = Groove(
        theta_start=theta0, theta_end=theta0, z_start=0.0, z_end=length, pressure=pressure
    )
    return groove, theta0


@pytest.fixture
def top_fed_bearing():
    """Plain 360 deg bearing fed at ambient pressure on the maximum-film line.

    Returns ``build(l_over_d, eps, grid) -> (geometry, eccentricity)``; the journal
    is displaced away from the line through cell column 0, as the reference file
    asks for Raimondi & Boyd's attitude angles.
    """

    def build(l_over_d, eps, grid, *, radius=0.025, clearance=50e-6, pressure=0.0):
        length = l_over_d * 2 * radius
        groove, theta0 = _line_groove(grid, length, pressure)
        geometry = FilmGeometry(
            radius=radius, length=length, clearance=clearance, grooves=(groove,)
        )
        direction = theta0 + math.pi
        e = eps * clearance * np.array([math.cos(direction), math.sin(direction)])
        return geometry, e

    return build
