"""The axial half of a mid-plane-symmetric film solves the same discrete film.

Reference: the full film on the same grid (:func:`~turborotor.bearing.film.film_force`
from the same start). The half's equations are the full film's restricted to
mirror-symmetric states, so loads and force coefficients agree to the round-off of
two Newton solves converged to 1e-12 (1e-9 of each quantity's scale).
"""

import math

import numpy as np
import pytest

from turborotor.bearing.film import (
    Cavitation,
    FilmGeometry,
    FilmGrid,
    FilmKernel,
    Groove,
    film_force,
)
from turborotor.bearing.film.reynolds import make_work
from turborotor.bearing.film.symmetry import axial_half, is_axially_symmetric

R, C_R, MU, L = 0.005, 20e-6, 0.01, 0.006
GRID = FilmGrid(48, 8)


def _kernel(grooves, model=Cavitation.JFO, start_pressure=None, grid=GRID):
    geometry = FilmGeometry(
        radius=R, length=L, clearance=C_R, grooves=grooves, ambient_pressure_start=start_pressure
    )
    return FilmKernel(
        geometry, viscosity=MU, omega_journal=2000.0, omega_bearing=300.0,
        cavitation=model, grid=grid, tol=1e-12,
    )  # fmt: skip


def _hole(z_start, z_end):
    return Groove(theta_start=2.9, theta_end=3.2, z_start=z_start, z_end=z_end, pressure=2e5)


def _loads(problem, u, e, v):
    out, K, C = np.empty(4), np.empty((2, 2)), np.empty((2, 2))
    status, _, _ = film_force(
        problem, make_work(*u.shape), u, *e, *v, 1e-12, 100, 1, out, K, C, True
    )
    assert status == 0
    return out, K, C


@pytest.mark.parametrize("model", list(Cavitation))
def test_the_half_of_a_centre_fed_film_gives_the_films_loads_and_coefficients(model):
    # a supply hole across the mid-plane, over the middle half of the length
    kernel = _kernel((_hole(0.25 * L, 0.75 * L),), model)
    half = axial_half(kernel.problem)
    assert half is not None
    assert half.c_cell.shape == (48, 4)
    assert half.dz_f.shape == (5,)
    for t in np.linspace(0.0, 2 * math.pi, 5)[:-1]:
        e = C_R * np.array([0.4 + 0.3 * math.cos(t), 0.5 * math.sin(t)])
        v = C_R * 300.0 * np.array([-0.3 * math.sin(t), 0.5 * math.cos(t)])
        kernel.start(e, v)
        full = _loads(kernel.problem, kernel.state.copy(), e, v)
        part = _loads(half, kernel.state[:, :4].copy(), e, v)
        for a, b in zip(full, part, strict=True):
            assert np.allclose(2.0 * b, a, rtol=0, atol=1e-9 * np.abs(a).max())


def test_a_film_is_halved_only_where_it_is_its_own_mirror_image():
    plain = Cavitation.HALF_SOMMERFELD
    assert is_axially_symmetric(_kernel((), plain).problem)
    assert axial_half(_kernel((_hole(0.0, 0.6 * L),)).problem) is None  # hole off centre
    assert axial_half(_kernel((), plain, 1e5).problem) is None  # unequal end pressures
    assert axial_half(_kernel((), plain, grid=FilmGrid(48, 7)).problem) is None  # odd n_z
