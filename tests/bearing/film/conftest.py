"""Shared builders of the film tests."""

import math

import numpy as np
import pytest

from turborotor.bearing.film import FilmGeometry, cell_feed_line
from turborotor.bearing.film import axial_grooves as build_axial_grooves


@pytest.fixture
def top_fed_bearing():
    """Plain 360 deg bearing fed at ambient pressure on the maximum-film line.

    Returns ``build(l_over_d, eps, grid) -> (geometry, eccentricity)``; the journal
    is displaced away from the line through cell column 0, as the reference file
    asks for Raimondi & Boyd's attitude angles.
    """

    def build(l_over_d, eps, grid, *, radius=0.025, clearance=50e-6, pressure=0.0):
        length = l_over_d * 2 * radius
        groove, theta0 = cell_feed_line(grid, length, pressure)
        geometry = FilmGeometry(
            radius=radius, length=length, clearance=clearance, grooves=(groove,)
        )
        direction = theta0 + math.pi
        e = eps * clearance * np.array([math.cos(direction), math.sin(direction)])
        return geometry, e

    return build


@pytest.fixture
def check_jacobian():
    """``check(prob, work, e, v, u)``: the compiled Jacobian blocks of the state ``u``
    equal the NumPy reference Jacobian, and reproduce a step of the residual.

    The blocks are scattered into a dense matrix and compared to 1e-12 of its
    largest entry (round-off). The residual is piecewise linear, so a step that keeps
    every cell on its side of u = 0 is reproduced by the Jacobian up to round-off
    (relative 1e-7 covers the cancellation in the difference at this step size).
    """
    from turborotor.bearing.film.numpy_reference import reference_jacobian, reference_residual
    from turborotor.bearing.film.reynolds import assemble_jacobian

    def check(prob, work, e, v, u):
        assemble_jacobian(prob, work, u)
        jac = reference_jacobian(prob, e, v, u).toarray()
        n, m = u.shape
        dense = np.zeros_like(jac)
        for j in range(n):
            for k in range(m):
                i = j * m + k
                dense[i, i] += work.Bd[j, k]
                dense[i, ((j - 1) % n) * m + k] += work.A[j, k]
                dense[i, ((j + 1) % n) * m + k] += work.C[j, k]
                if k > 0:
                    dense[i, i - 1] += work.Bl[j, k]
                if k < m - 1:
                    dense[i, i + 1] += work.Bu[j, k]
        assert np.allclose(dense, jac, rtol=0, atol=1e-12 * np.abs(jac).max())
        du = np.random.default_rng(4).standard_normal(u.shape) * 1e-6
        du[prob.groove >= 0] = 0.0
        step = reference_residual(prob, e, v, u + du) - reference_residual(prob, e, v, u)
        assert np.allclose(jac @ du.ravel(), step.ravel(), rtol=0, atol=1e-7 * np.abs(step).max())

    return check


def _axial_grooves(centres_deg, width_deg: float, length: float, pressure: float):
    """Grooves ``width_deg`` wide around each centre (deg), over the whole film length."""
    return build_axial_grooves(np.radians(centres_deg), math.radians(width_deg), length, pressure)


@pytest.fixture(scope="session")
def axial_grooves():
    """``build(centres_deg, width_deg, length, pressure)``: full-length axial grooves."""
    return _axial_grooves


@pytest.fixture
def case_a_inner_geometry():
    """Case A's inner film (spec page 05): R 3 mm, L 4.3 mm, c 7.5 um, the ring bore's
    four 20 deg axial feed grooves at 3 bar over the whole length."""
    length = 4.3e-3
    grooves = _axial_grooves((45, 135, 225, 315), 20.0, length, 3e5)
    return FilmGeometry(radius=0.003, length=length, clearance=7.5e-6, grooves=grooves)
