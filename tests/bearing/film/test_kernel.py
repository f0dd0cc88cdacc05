"""The compiled force kernel for time integration agrees with the steady solve."""

import math

import numba as nb
import numpy as np
import pytest

from turborotor.bearing.film import (
    Cavitation,
    FilmGeometry,
    FilmGrid,
    FilmKernel,
    Groove,
    film_force,
    solve_film,
    with_speeds,
)

R, C_R, MU, L = 0.005, 20e-6, 0.01, 0.006
GRID = FilmGrid(48, 8)


def _geometry():
    feed = Groove(theta_start=2.8, theta_end=3.3, z_start=0.0, z_end=L, pressure=1e5)
    return FilmGeometry(radius=R, length=L, clearance=C_R, grooves=(feed,))


@pytest.mark.parametrize("model", list(Cavitation))
def test_kernel_matches_solve_film_along_an_orbit(model):
    kernel = FilmKernel(
        _geometry(),
        viscosity=MU,
        omega_journal=2000.0,
        omega_bearing=100.0,
        cavitation=model,
        grid=GRID,
        tol=1e-12,
    )
    for t in np.linspace(0.0, 2 * math.pi, 7):
        e = C_R * np.array([0.4 + 0.3 * math.cos(t), 0.5 * math.sin(t)])
        v = C_R * 300.0 * np.array([-0.3 * math.sin(t), 0.5 * math.cos(t)])
        loads, K, C = kernel.force(e, v, coefficients=True)
        ref = solve_film(
            _geometry(),
            viscosity=MU,
            omega_journal=2000.0,
            omega_bearing=100.0,
            eccentricity=e,
            squeeze_velocity=v,
            cavitation=model,
            grid=GRID,
            coefficients=True,
            tol=1e-12,
        )
        # the same kernels on the same grid; the two differ only in the pressure
        # scale (which sets the residual units) and the start: both converge to
        # 1e-12, so 1e-9 of each quantity's scale
        scale = np.abs(ref.force).max()
        assert np.allclose(loads[:2], ref.force, rtol=0, atol=1e-9 * scale)
        assert loads[2] == pytest.approx(ref.friction_torque_journal, rel=1e-9)
        assert loads[3] == pytest.approx(ref.friction_torque_bearing, rel=1e-9)
        assert np.allclose(K, ref.K, rtol=0, atol=1e-8 * np.abs(ref.K).max())
        assert np.allclose(C, ref.C, rtol=0, atol=1e-8 * np.abs(ref.C).max())


@nb.njit(cache=True)
def _orbit_loop(prob, work, u, radius, n):
    # what a compiled integrator does: evaluate along a trajectory without Python
    out = np.empty(4)
    K = np.empty((2, 2))
    C = np.empty((2, 2))
    total = 0.0
    for i in range(n):
        angle = 2.0 * np.pi * i / n
        status, _, _ = film_force(
            prob,
            work,
            u,
            radius * np.cos(angle),
            radius * np.sin(angle),
            0.0,
            0.0,
            1e-10,
            50,
            1,
            out,
            K,
            C,
            False,
        )
        if status != 0:
            return -1.0
        total += np.hypot(out[0], out[1])
    return total / n


def test_kernel_runs_inside_compiled_code_and_respects_speeds():
    kernel = FilmKernel(_geometry(), viscosity=MU, omega_journal=2000.0, grid=GRID)
    kernel.start((8e-6, 0.0))
    mean = _orbit_loop(kernel.problem, kernel.work, kernel.state, 8e-6, 16)
    assert mean > 0
    # new surface speeds set inside compiled code give the film of a kernel built at
    # those speeds (both converged to 1e-12: agreement to 1e-8)
    fast = with_speeds(kernel.problem, 4000.0, 0.0)
    out, K, C = np.empty(4), np.empty((2, 2)), np.empty((2, 2))
    status, _, _ = film_force(
        fast, kernel.work, kernel.state, 8e-6, 0.0, 0.0, 0.0, 1e-12, 50, 1, out, K, C, False
    )
    assert status == 0
    rebuilt = FilmKernel(_geometry(), viscosity=MU, omega_journal=4000.0, grid=GRID, tol=1e-12)
    ref = rebuilt.force((8e-6, 0.0))
    assert np.allclose(out, ref, rtol=1e-8)


def test_kernel_reports_a_state_outside_the_clearance():
    kernel = FilmKernel(_geometry(), viscosity=MU, omega_journal=2000.0, grid=GRID)
    kernel.force((0.0, 0.0))  # the first call starts the state
    with pytest.raises(ValueError, match="outside the clearance"):
        kernel.force((0.0, -1.01 * C_R))
