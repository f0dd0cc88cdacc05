"""Graded axial grids (``FilmGrid.z_fractions``): faces, the scheme on them, convergence."""

import math

import numpy as np
import pytest

from turborotor.bearing.film import Cavitation, FilmGeometry, FilmGrid, Groove, solve_film
from turborotor.bearing.film.numpy_reference import reference_residual
from turborotor.bearing.film.problem import build_problem
from turborotor.bearing.film.reynolds import evaluate, make_work, set_kinematics

R, C_R, MU, OMEGA = 3e-3, 10e-6, 5e-3, 20000.0
L = 4.3e-3
#: a geometric grading, fine at both ends, with no face at any particular place
GEOMETRIC = FilmGrid(
    36, 9, tuple(0.5 * (1 - np.cos(np.pi * np.arange(10) / 9)) * 0.97 + 0.03 * np.arange(10) / 9)
)


def _bore_grooves(pressure=3e5, z=(0.125 * L, 0.875 * L)):
    """Four 20 deg feed grooves over the central 75 % of the film (Case A's inner film)."""
    return tuple(
        Groove(
            theta_start=math.radians(35 + 90 * k),
            theta_end=math.radians(55 + 90 * k),
            z_start=z[0],
            z_end=z[1],
            pressure=pressure,
        )
        for k in range(4)
    )


def test_segment_faces():
    grid = FilmGrid.segments(48, breaks=(0.125, 0.875), cells=(2, 3, 2))
    assert grid.n_z == 7
    assert not grid.uniform
    expected = [0.0, 0.0625, 0.125, 0.375, 0.625, 0.875, 0.9375, 1.0]
    np.testing.assert_allclose(grid.z_fractions, expected, rtol=0, atol=1e-15)
    # the breaks are faces exactly
    assert grid.z_fractions[2] == 0.125
    assert grid.z_fractions[5] == 0.875
    np.testing.assert_allclose(grid.z_faces(2.0), 2.0 * np.array(expected), atol=1e-15)
    np.testing.assert_allclose(grid.dz(2.0), 2.0 * np.array([1, 1, 4, 4, 4, 1, 1]) / 16, rtol=1e-14)
    np.testing.assert_allclose(grid.z(2.0), 0.5 * (grid.z_faces(2.0)[1:] + grid.z_faces(2.0)[:-1]))
    d = grid.z_face_distances(2.0)
    np.testing.assert_allclose(d, [0.0625, 0.125, 0.3125, 0.5, 0.5, 0.3125, 0.125, 0.0625])
    assert float(d.sum()) == pytest.approx(2.0, rel=1e-14)  # centre to centre, end to end
    with pytest.raises(ValueError, match="graded"):
        grid.d_z(2.0)


def test_uniform_grid_methods_are_unchanged():
    grid = FilmGrid(12, 7)
    assert grid.uniform
    assert grid.z_fractions is None
    step = 0.3 / 7
    assert np.array_equal(grid.z(0.3), (np.arange(7) + 0.5) * step)
    assert np.array_equal(grid.z_faces(0.3), np.arange(8) * step)
    assert np.array_equal(grid.dz(0.3), np.full(7, step))
    assert grid.d_z(0.3) == step
    assert np.array_equal(grid.z_face_distances(0.3)[1:-1], np.full(6, step))


def test_grid_is_hashable_and_validated():
    a = FilmGrid.segments(24, (0.25,), (2, 3))
    b = FilmGrid(24, 5, [0.0, 0.125, 0.25, 0.5, 0.75, 1.0])
    assert a == b
    assert hash(a) == hash(b)
    assert isinstance(b.z_fractions, tuple)
    assert a != FilmGrid(24, 5)
    for fractions, message in [
        ((0.0, 0.5, 1.0), "n_z \\+ 1 = 6"),
        ((0.1, 0.2, 0.3, 0.5, 0.7, 1.0), "start at 0 and end at 1"),
        ((0.0, 0.2, 0.3, 0.5, 0.7, 0.99), "start at 0 and end at 1"),
        ((0.0, 0.2, 0.2, 0.5, 0.7, 1.0), "increase strictly: face 2"),
        ((0.0, 0.2, float("nan"), 0.5, 0.7, 1.0), "finite"),
        ("abcdef", "sequence of numbers"),
    ]:
        with pytest.raises(ValueError, match=message):
            FilmGrid(24, 5, fractions)
    with pytest.raises(ValueError, match="one count per segment"):
        FilmGrid.segments(24, (0.25, 0.75), (2, 3))
    with pytest.raises(ValueError, match="inside \\(0, 1\\)"):
        FilmGrid.segments(24, (0.75, 0.25), (2, 3, 2))
    with pytest.raises(ValueError, match=">= 1"):
        FilmGrid.segments(24, (0.5,), (0, 3))


def test_uniform_fractions_give_the_uniform_solution():
    """Faces given explicitly at k / n_z: the solution of the uniform grid, to round-off."""
    geometry = FilmGeometry(radius=R, length=L, clearance=C_R, grooves=_bore_grooves())
    uniform, explicit = FilmGrid(48, 8), FilmGrid(48, 8, tuple(np.arange(9) / 8))
    e = 0.5 * C_R * np.array([0.6, -0.8])
    a, b = (
        solve_film(
            geometry,
            viscosity=MU,
            omega_journal=OMEGA,
            eccentricity=e,
            grid=g,
            coefficients=True,
        )
        for g in (uniform, explicit)
    )
    # rel 1e-10: the faces k / 8 * L and k * (L / 8) differ by round-off only
    np.testing.assert_allclose(b.pressure, a.pressure, rtol=1e-10, atol=1e-10 * a.pressure.max())
    np.testing.assert_allclose(b.K, a.K, rtol=1e-10)
    np.testing.assert_allclose(b.side_flow, a.side_flow, rtol=1e-10)


def _graded_problem(model):
    rng = np.random.default_rng(5)
    grid = GEOMETRIC
    geometry = FilmGeometry(
        radius=R,
        length=L,
        clearance=C_R,
        clearance_field=C_R * (1 + 0.1 * rng.random(grid.shape)),
        grooves=(
            Groove(theta_start=2.0, theta_end=2.5, z_start=0.3 * L, z_end=0.62 * L, pressure=3e4),
        ),
        ambient_pressure_end=1e4,
    )
    mu = MU * (1 + 0.5 * rng.random(grid.shape))
    prob, _ = build_problem(
        geometry,
        grid,
        viscosity=mu,
        omega_journal=OMEGA,
        omega_bearing=-900.0,
        cavitation=model,
        squeeze_speed=0.01,
    )
    return grid, prob


@pytest.mark.parametrize("model", list(Cavitation))
def test_graded_kernels_match_reference(model, check_jacobian):
    """Residual and Jacobian of the compiled kernels on a graded grid against the NumPy
    reference (the same scheme written with arrays: round-off, 1e-12 of the largest
    term), and the Jacobian against a difference of the piecewise-linear residual."""
    grid, prob = _graded_problem(model)
    e, v = (4e-6, -3e-6), (4e-3, 2e-3)
    work = make_work(*grid.shape)
    u = np.random.default_rng(1).uniform(-0.6, 1.0, grid.shape)
    set_kinematics(prob, work, *e, *v)
    evaluate(prob, work, u)
    ref = reference_residual(prob, e, v, u)
    film = prob.groove < 0
    assert np.allclose(work.res[film], ref[film], rtol=0, atol=1e-12 * np.abs(ref[film]).max())
    check_jacobian(prob, work, e, v, u)


@pytest.mark.parametrize(
    "grid",
    [GEOMETRIC, FilmGrid.segments(12, (0.2113, 0.6571), (3, 2, 5))],
    ids=["geometric", "segments on the edges"],
)
def test_axial_land_flow_is_exact_on_graded_grids(grid):
    """A full-circumference groove between two lands, no rotation: the pressure falls
    linearly over each land, Q = 2 pi R c^3 p / (12 mu l); the scheme holds a linear
    pressure exactly on any spacing, so the side flows are exact to round-off."""
    z0, z1 = 0.2113 * L, 0.6571 * L
    feed = Groove(theta_start=0.0, theta_end=2 * math.pi, z_start=z0, z_end=z1, pressure=1e5)
    geometry = FilmGeometry(radius=R, length=L, clearance=C_R, grooves=(feed,))
    sol = solve_film(geometry, viscosity=MU, omega_journal=0.0, eccentricity=(0.0, 0.0), grid=grid)
    g = 2 * math.pi * R * C_R**3 * 1e5 / (12 * MU)
    # rel 1e-9: round-off of the linear solve (Newton tolerance far below)
    np.testing.assert_allclose(sol.side_flow, [g / z0, g / (L - z1)], rtol=1e-9)
    assert float(sol.groove_flow.sum()) == pytest.approx(float(sol.side_flow.sum()), rel=1e-9)


def test_jfo_conserves_mass_on_a_graded_grid():
    """Cavitated film, squeeze and a graded grid: every cell balances with its own length
    (the fluxes through the faces, area R dtheta dz_k), and so does the whole film."""
    grid = FilmGrid.segments(72, (0.125, 0.875), (5, 4, 3))
    geometry = FilmGeometry(
        radius=R, length=L, clearance=C_R, grooves=_bore_grooves(), ambient_pressure_end=5e3
    )
    v = (2e-3, -1e-3)
    sol = solve_film(
        geometry,
        viscosity=MU,
        omega_journal=OMEGA,
        omega_bearing=-3000.0,
        eccentricity=0.8 * C_R * np.array([0.6, -0.8]),
        squeeze_velocity=v,
        grid=grid,
    )
    assert sol.converged
    assert sol.cavitated.any()
    throughflow = np.abs(sol.flux_theta).max() * L
    imbalance = sol.groove_flow.sum() - sol.side_flow.sum() - sol.squeeze_flow
    # interior faces cancel: the sum of the cell residuals, each below the solver
    # tolerance (1e-10 of the row conductance times P_s): 1e-9 of the throughflow
    assert abs(imbalance) < 1e-9 * throughflow
    r_dth = R * grid.d_theta
    dz = grid.dz(L)[None, :]
    q_t, q_z = sol.flux_theta, sol.flux_z
    outflow = (np.roll(q_t, -1, axis=0) - q_t) * dz + np.diff(q_z, axis=1) * r_dth
    hdot = -(v[0] * np.cos(sol.theta) + v[1] * np.sin(sol.theta))[:, None]
    storage = sol.fraction * hdot * r_dth * dz
    film = ~_held(geometry, grid)  # every cell but the held groove cells
    assert np.abs((outflow + storage)[film]).max() < 1e-9 * throughflow * dz.min() / L


def _held(geometry, grid):
    from turborotor.bearing.film.geometry import groove_map

    return groove_map(geometry, grid) >= 0


def _bearing_values(grid):
    geometry = FilmGeometry(radius=R, length=L, clearance=C_R, grooves=_bore_grooves())
    sol = solve_film(
        geometry,
        viscosity=MU,
        omega_journal=OMEGA,
        eccentricity=0.5 * C_R * np.array([math.cos(-1.2), math.sin(-1.2)]),
        grid=grid,
        coefficients=True,
    )
    return np.array(
        [np.hypot(*sol.force), sol.side_flow.sum(), np.abs(sol.K).max(), np.abs(sol.C).max()]
    )


def test_graded_grid_converges_to_the_uniform_solution():
    """Case A's inner film (four feed grooves over the central 75 %, JFO): graded grids with
    their breaks at the groove edges, every segment refined by 2 each time, converge at
    second order to the uniform grid's solution (same theta cells, 192 axial cells, its
    faces on the groove edges too)."""
    values = []
    for k in (4, 8, 16):
        values.append(_bearing_values(FilmGrid.segments(72, (0.125, 0.875), (k, k, k))))
    reference = _bearing_values(FilmGrid(72, 192))
    errors = np.abs(np.array(values) / reference - 1.0)
    # measured: 2.6-3.6 %, 0.67-1.1 %, 0.14-0.32 % (load, side flow, K, C)
    assert np.all(errors[-1] < 0.004), errors
    # measured orders 1.72-2.25: second order; the reference's own error (some 1/16 of
    # the finest graded grid's) and the side flow's slower start widen the band to 0.4
    orders = np.log2(errors[:-1] / errors[1:])
    assert orders == pytest.approx(2.0, abs=0.4), orders
