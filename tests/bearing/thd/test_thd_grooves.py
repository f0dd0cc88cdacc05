"""The compiled gradients of ``thd.grooves`` against a plain array implementation.

``land_dissipation`` and ``land_torques`` take the pressure gradient of the cells
beside a groove edge to the edge's true place (module docstring of
:mod:`turborotor.bearing.thd.grooves`). The face and cell gradients are compiled;
here they are written once more with whole-array operations, as the definitions
read, and the two must agree to the last bits on films whose groove edges lie
anywhere in the cells.
"""

import math

import numpy as np
import pytest

from turborotor.bearing.film import FilmGeometry, FilmGrid, solve_film
from turborotor.bearing.film.geometry import Groove, groove_map
from turborotor.bearing.film.problem import groove_edge_ratios
from turborotor.bearing.thd import grooves as thd_grooves

R, L, C, MU = 3.0e-3, 4.3e-3, 7.5e-6, 6.0e-3


def _reference_gradients(p, r_theta, r_z, held, step_theta, step_z, p0, p1):
    """Cell gradients (theta, z) from face gradients, whole arrays (the definitions)."""
    f_theta = (p - np.roll(p, 1, axis=0)) / (step_theta * r_theta)
    f_z = np.empty(r_z.shape)
    f_z[:, 0] = (p[:, 0] - p0) / step_z[0]
    f_z[:, -1] = (p1 - p[:, -1]) / step_z[-1]
    f_z[:, 1:-1] = (p[:, 1:] - p[:, :-1]) / (step_z[None, 1:-1] * r_z[:, 1:-1])
    west, east = f_theta, np.roll(f_theta, -1, axis=0)
    south, north = f_z[:, :-1], f_z[:, 1:]
    g_theta, g_z = 0.5 * (west + east), 0.5 * (south + north)
    film = ~held
    land_s, land_n = np.zeros_like(film), np.zeros_like(film)
    land_s[:, 1:], land_n[:, :-1] = film[:, :-1], film[:, 1:]
    for g, (a, b), (fa, fb) in (
        (g_theta, (np.roll(film, 1, axis=0), np.roll(film, -1, axis=0)), (west, east)),
        (g_z, (land_s, land_n), (south, north)),
    ):
        count = a.astype(float) + b
        total = np.where(a, fa, 0.0) + np.where(b, fb, 0.0)
        one_sided = np.divide(total, count, out=np.zeros(count.shape), where=count > 0)
        g[held] = one_sided[held]
    return g_theta, g_z


def _film(shift):
    grid = FilmGrid(72, 12)
    d_theta, dz = 2 * math.pi / grid.n_theta, L / grid.n_z
    grooves = tuple(
        Groove(
            theta_start=math.radians(35 + 90 * k) + shift * d_theta,
            theta_end=math.radians(55 + 90 * k) + shift * d_theta,
            z_start=L / 8 + shift * dz,
            z_end=7 * L / 8 - 0.5 * shift * dz,
            pressure=2e5,
        )
        for k in range(4)
    )
    geometry = FilmGeometry(radius=R, length=L, clearance=C, grooves=grooves)
    omega = 2e4
    solution = solve_film(
        geometry, viscosity=MU, omega_journal=omega, eccentricity=(0.0, -0.5 * C), grid=grid
    )
    return geometry, grid, solution, omega


@pytest.mark.parametrize("shift", [0.0, 0.3, 0.5])
def test_compiled_gradients_are_those_of_the_array_form(shift):
    geometry, grid, solution, _ = _film(shift)
    owner = groove_map(geometry, grid)
    r_theta, r_z = groove_edge_ratios(geometry, grid, owner)
    rng = np.random.default_rng(5)
    args = (
        rng.normal(1e5, 3e4, grid.shape),  # any pressure field
        r_theta,
        r_z,
        owner >= 0,
        R * grid.d_theta,
        grid.z_face_distances(L),
        1e5,
        1.3e5,
    )
    for got, expected in zip(
        thd_grooves._cell_gradients(*args), _reference_gradients(*args), strict=True
    ):
        np.testing.assert_array_equal(got, expected)
    # and on the solver's pressure, through the class that land_torques uses
    edges = thd_grooves._Edges(solution, geometry, thd_grooves.land_fraction(geometry, grid))
    p0, p1 = geometry.end_pressures
    args = (solution.pressure, r_theta, r_z, owner >= 0, R * grid.d_theta, args[5], p0, p1)
    np.testing.assert_array_equal(edges.theta, _reference_gradients(*args)[0])
    np.testing.assert_array_equal(edges.z, _reference_gradients(*args)[1])
    ones = (np.ones(r_theta.shape), np.ones(r_z.shape))
    solver = _reference_gradients(solution.pressure, *ones, *args[3:])
    np.testing.assert_array_equal(edges.solver[0], solver[0])
    np.testing.assert_array_equal(edges.solver[1], solver[1])


@pytest.mark.parametrize("shift", [0.0, 0.3])
def test_land_dissipation_replaces_exactly_the_edge_cells(shift):
    geometry, grid, solution, omega = _film(shift)
    land = thd_grooves.land_fraction(geometry, grid)
    mu = np.full(grid.shape, MU)
    phi = thd_grooves.land_dissipation(solution, geometry, land, mu, R * omega)
    edges = thd_grooves._Edges(solution, geometry, land)
    cells = edges.cells
    # the cells: groove cells with land, land cells with less land or beside an edge
    assert np.any(cells)
    assert not np.all(cells)
    r_theta, r_z = groove_edge_ratios(geometry, grid, edges.owner)
    near = (r_theta < 1) | np.roll(r_theta < 1, -1, axis=0) | (r_z[:, :-1] < 1) | (r_z[:, 1:] < 1)
    held = edges.owner >= 0
    np.testing.assert_array_equal(cells, np.where(held, (land > 0) & (land < 1), near | (land < 1)))
    np.testing.assert_array_equal(phi[~cells], np.asarray(solution.dissipation)[~cells])
    h = np.asarray(solution.h)
    expected = land * (
        h**3 / (12 * mu) * (edges.theta**2 + edges.z**2)
        + np.asarray(solution.fraction) * mu * (R * omega) ** 2 / h
    )
    np.testing.assert_allclose(phi[cells], expected[cells], rtol=1e-15, atol=0)
