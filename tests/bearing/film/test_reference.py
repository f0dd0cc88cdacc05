"""The compiled kernels against the readable NumPy/SciPy reference of the same scheme."""

import math

import numpy as np
import pytest

from turborotor.bearing.film import Cavitation, FilmGeometry, FilmGrid, Groove
from turborotor.bearing.film.blocksolve import SMALL_BLOCK, factor_cyclic, solve_cyclic
from turborotor.bearing.film.force import film_force
from turborotor.bearing.film.numpy_reference import reference_residual, reference_solve
from turborotor.bearing.film.problem import build_problem
from turborotor.bearing.film.reynolds import (
    evaluate,
    make_work,
    set_kinematics,
)

GRID = FilmGrid(24, 6)
MODELS = list(Cavitation)


def _problem(model, omega_bearing=0.0, omega_journal=400.0):
    rng = np.random.default_rng(3)
    feed = Groove(theta_start=2.0, theta_end=2.4, z_start=0.004, z_end=0.008, pressure=3e4)
    geometry = FilmGeometry(
        radius=0.01,
        length=0.012,
        clearance=20e-6,
        clearance_field=20e-6 * (1 + 0.1 * rng.random(GRID.shape)),
        grooves=(feed,),
        ambient_pressure_end=1e4,
    )
    mu = 0.01 * (1 + 0.5 * rng.random(GRID.shape))
    prob, _ = build_problem(
        geometry,
        GRID,
        viscosity=mu,
        omega_journal=omega_journal,
        omega_bearing=omega_bearing,
        cavitation=model,
        squeeze_speed=0.01,
    )
    return prob


E, V = (9e-6, -5e-6), (4e-3, 2e-3)


def _random_state(seed):
    # a mix of full (u > 0) and cavitated (u < 0) cells
    return np.random.default_rng(seed).uniform(-0.6, 1.0, GRID.shape)


@pytest.mark.parametrize("model", MODELS)
@pytest.mark.parametrize("omega_bearing", [0.0, -900.0])
def test_residual_matches_reference(model, omega_bearing):
    # same arithmetic in another order: agreement to round-off (1e-12 of the largest term)
    prob = _problem(model, omega_bearing)
    work = make_work(*GRID.shape)
    u = _random_state(1)
    set_kinematics(prob, work, *E, *V)
    evaluate(prob, work, u)
    ref = reference_residual(prob, E, V, u)
    film = prob.groove < 0
    assert np.allclose(work.res[film], ref[film], rtol=0, atol=1e-12 * np.abs(ref[film]).max())
    assert np.array_equal(work.res[~film], ref[~film])


@pytest.mark.parametrize("model", MODELS)
@pytest.mark.parametrize("omega_bearing", [0.0, -900.0])
def test_jacobian_matches_reference_and_differences(model, omega_bearing, check_jacobian):
    prob = _problem(model, omega_bearing)
    work = make_work(*GRID.shape)
    u = _random_state(2)
    set_kinematics(prob, work, *E, *V)
    evaluate(prob, work, u)
    check_jacobian(prob, work, E, V, u)


@pytest.mark.parametrize("model", MODELS)
def test_solution_matches_reference_solve(model):
    prob = _problem(model)
    work = make_work(*GRID.shape)
    u = np.zeros(GRID.shape)
    out, K, C = np.empty(4), np.empty((2, 2)), np.empty((2, 2))
    status, _, _ = film_force(prob, work, u, *E, *V, 1e-12, 200, 0, out, K, C, False)
    u_ref, _ = reference_solve(prob, E, V, np.zeros(GRID.shape), tol=1e-12)
    assert status == 0
    # both converge to the same piecewise-linear system's root: to solver tolerance
    assert np.allclose(u, u_ref, rtol=0, atol=1e-9)


def _dense(A, Bd, Bl, Bu, C):
    n, m = A.shape
    dense = np.zeros((n * m, n * m))
    for j in range(n):
        for k in range(m):
            i = j * m + k
            dense[i, i] = Bd[j, k]
            dense[i, ((j - 1) % n) * m + k] += A[j, k]
            dense[i, ((j + 1) % n) * m + k] += C[j, k]
            if k > 0:
                dense[i, i - 1] = Bl[j, k]
            if k < m - 1:
                dense[i, i + 1] = Bu[j, k]
    return dense


def _block_solve(A, Bd, Bl, Bu, C, d):
    n, m = A.shape
    Minv, G, S, x = np.empty((n, m, m)), np.empty((n, m, m)), np.empty((m, m)), np.empty((n, m))
    factor_cyclic(A, Bd, Bl, Bu, C, Minv, G, S)
    solve_cyclic(A, C, Minv, G, S, d, x)
    return x


# blocks of up to SMALL_BLOCK rows are factored by compiled loops, wider ones by LAPACK
@pytest.mark.parametrize(
    ("n", "m"), [(3, 1), (4, 3), (17, 5), (9, SMALL_BLOCK), (9, SMALL_BLOCK + 4)]
)
def test_block_cyclic_solver_matches_dense(n, m):
    rng = np.random.default_rng(n * m)
    A, C, Bl, Bu = (-rng.random((n, m)) for _ in range(4))
    Bd = 4.5 + rng.random((n, m))
    d = rng.random((n, m))
    x = _block_solve(A, Bd, Bl, Bu, C, d)
    # a well-conditioned (diagonally dominant) system: round-off level agreement
    dense = _dense(A, Bd, Bl, Bu, C)
    assert np.allclose(x.ravel(), np.linalg.solve(dense, d.ravel()), rtol=1e-12, atol=1e-14)
    assert math.isfinite(float(x.sum()))


@pytest.mark.parametrize("m", [5, SMALL_BLOCK + 4])
def test_block_cyclic_solver_pivots(m):
    # zero leading diagonal entries: the block inverses need row exchanges
    rng = np.random.default_rng(7)
    n = 6
    A, C = (-0.1 * rng.random((n, m)) for _ in range(2))
    Bl, Bu = (3.0 + rng.random((n, m)) for _ in range(2))
    Bd = rng.random((n, m))
    Bd[:, 0] = 0.0
    d = rng.random((n, m))
    dense = _dense(A, Bd, Bl, Bu, C)
    x = _block_solve(A, Bd, Bl, Bu, C, d)
    # without row exchanges the first pivot is zero (inf/nan); with them, agreement to
    # round-off times the condition number (below 1e3 here)
    assert np.linalg.cond(dense) < 1e3
    assert np.allclose(x.ravel(), np.linalg.solve(dense, d.ravel()), rtol=1e-11, atol=1e-13)
