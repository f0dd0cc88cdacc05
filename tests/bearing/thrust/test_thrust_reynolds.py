"""Compiled Reynolds kernels against their NumPy references; cavitation against Cryer's PSOR."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.sparse as sp

from turborotor.bearing.thrust import EdgeCondition, ThrustGrid, ThrustPadGeometry, solve_thrust_pad
from turborotor.bearing.thrust.numpy_reference import (
    assemble_free_system_reference,
    flux_residual_reference,
)
from turborotor.bearing.thrust.reynolds import assemble_free_system, build_operator, flux_residual


def random_operator(rng, n_r=6, n_t=9):
    g_t = rng.uniform(0.5, 2.0, (n_r, n_t - 1))
    g_r = rng.uniform(0.5, 2.0, (n_r - 1, n_t))
    c_t = rng.normal(size=(n_r, n_t - 1))
    return g_t, g_r, c_t


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_flux_residual_kernel_matches_reference(seed):
    rng = np.random.default_rng(seed)
    g_t, g_r, c_t = random_operator(rng)
    p = rng.normal(size=(6, 9))
    # same sums in a different order: equal to a few ulps of the O(1) terms
    np.testing.assert_allclose(
        flux_residual(g_t, g_r, c_t, p), flux_residual_reference(g_t, g_r, c_t, p), atol=1e-13
    )


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_free_system_kernel_matches_reference(seed):
    rng = np.random.default_rng(seed)
    g_t, g_r, c_t = random_operator(rng)
    fixed = rng.random((6, 9)) < 0.3
    p_fixed = rng.normal(size=(6, 9))
    rows, cols, vals, rhs, index = assemble_free_system(g_t, g_r, c_t, fixed, p_fixed)
    n = rhs.size
    matrix = sp.csr_matrix((vals, (rows, cols)), shape=(n, n))
    ref_matrix, ref_rhs = assemble_free_system_reference(g_t, g_r, c_t, fixed, p_fixed)
    # same free-node numbering (row by row) in both
    assert np.array_equal(index[~fixed], np.arange(n))
    np.testing.assert_allclose(matrix.toarray(), ref_matrix.toarray(), atol=1e-13)
    np.testing.assert_allclose(rhs, ref_rhs, atol=1e-13)


def test_operator_is_symmetric_m_matrix(case_a):
    grid = ThrustGrid(n_r=7, n_theta=15)
    op = build_operator(case_a, grid, c_min=10e-6, fluidity=np.full((7, 15), 400.0), omega=1e4)
    fixed = np.zeros((7, 15), dtype=bool)
    fixed[0] = True  # one Dirichlet edge makes the operator non-singular
    matrix, _ = assemble_free_system_reference(
        op.theta_conductance, op.radial_conductance, op.couette_flux, fixed, np.zeros((7, 15))
    )
    dense = matrix.toarray()
    np.testing.assert_allclose(dense, dense.T, rtol=1e-14)
    assert np.all(dense[~np.eye(dense.shape[0], dtype=bool)] <= 0.0)
    assert np.all(np.linalg.eigvalsh(dense) > 0.0)


def projected_sor(op, fixed, p_fixed, p_cav, omega_sor=1.6, tol=1e-14, max_sweeps=20000):
    """Cryer's projected SOR on the same discrete operator: an independent LCP solver."""
    g_t, g_r, c_t = op.theta_conductance, op.radial_conductance, op.couette_flux
    n_r, n_t = fixed.shape
    p = np.where(fixed, p_fixed, p_cav)
    for _ in range(max_sweeps):
        change = 0.0
        for i in range(n_r):
            for j in range(n_t):
                if fixed[i, j]:
                    continue
                diag = acc = 0.0
                acc += c_t[i, j - 1] if j > 0 else 0.0
                acc -= c_t[i, j] if j < n_t - 1 else 0.0
                for g, q in (
                    (g_t[i, j] if j < n_t - 1 else 0.0, p[i, min(j + 1, n_t - 1)]),
                    (g_t[i, j - 1] if j > 0 else 0.0, p[i, max(j - 1, 0)]),
                    (g_r[i, j] if i < n_r - 1 else 0.0, p[min(i + 1, n_r - 1), j]),
                    (g_r[i - 1, j] if i > 0 else 0.0, p[max(i - 1, 0), j]),
                ):
                    diag += g
                    acc += g * q
                new = max(p_cav, (1 - omega_sor) * p[i, j] + omega_sor * acc / diag)
                change = max(change, abs(new - p[i, j]))
                p[i, j] = new
        if change < tol * np.max(np.abs(p)):
            return p
    raise AssertionError("projected SOR did not converge")


def test_swift_stieber_matches_projected_sor(case_a_fields):
    # collar run backwards over a supplied pad: the film diverges over the taper, the
    # supply holds pressure near the inner edge, so part of the pad ruptures
    geometry = ThrustPadGeometry(
        **case_a_fields,
        taper_height=40e-6,
        inner_edge=EdgeCondition.SUPPLY,
        supply_pressure=3e5,
    )
    grid = ThrustGrid(n_r=7, n_theta=15)
    sol = solve_thrust_pad(geometry, c_min=10e-6, viscosity=2.6e-3, omega=-2.5e4, grid=grid)
    assert sol.converged
    assert 0 < np.count_nonzero(sol.cavitated) < sol.cavitated.size // 2
    op = build_operator(
        geometry, grid, c_min=10e-6, fluidity=np.full((7, 15), 1 / 2.6e-3), omega=-2.5e4
    )
    fixed = np.zeros((7, 15), dtype=bool)
    fixed[0] = fixed[-1] = True
    fixed[:, 0] = fixed[:, -1] = True
    p_fixed = np.zeros((7, 15))
    p_fixed[0, 1:-1] = 3e5
    reference = projected_sor(op, fixed, p_fixed, 0.0)
    # the LCP has one solution; PSOR stops at 1e-14 relative change, the active set is exact
    np.testing.assert_allclose(sol.pressure, reference, rtol=0, atol=1e-9 * 3e5)


def test_complementarity_conditions_hold(case_a_fields):
    geometry = ThrustPadGeometry(
        **case_a_fields, taper_height=40e-6, inner_edge=EdgeCondition.SUPPLY, supply_pressure=3e5
    )
    grid = ThrustGrid(n_r=21, n_theta=101)
    sol = solve_thrust_pad(geometry, c_min=10e-6, viscosity=2.6e-3, omega=-2.5e4, grid=grid)
    op = build_operator(geometry, grid, c_min=10e-6, fluidity=1.0 / sol.viscosity, omega=-2.5e4)
    lam = flux_residual(op.theta_conductance, op.radial_conductance, op.couette_flux, sol.pressure)
    q_scale = np.max(np.abs(op.couette_flux))
    interior = np.zeros_like(sol.cavitated)
    interior[1:-1, 1:-1] = True
    free = interior & ~sol.cavitated
    assert np.all(sol.pressure >= 0.0)
    # free nodes: conservation to round-off of the direct solve (relative to the largest
    # face flux); cavitated nodes: outflow >= 0 (the Swift-Stieber multiplier)
    assert np.max(np.abs(lam[free])) < 1e-10 * q_scale
    assert np.all(lam[sol.cavitated] > -1e-12 * q_scale)
    assert np.all(sol.pressure[sol.cavitated] == 0.0)
    # Swift-Stieber creates the oil it loses from the books: imbalance = -sum(multipliers)
    created = geometry.n_pads * np.sum(lam[sol.cavitated])
    assert sol.flows.imbalance == pytest.approx(-created, rel=1e-9)


def test_reversed_collar_on_ambient_pad_cavitates_everywhere(case_a):
    # the land is now upstream (no wedge) and the taper diverges: p = p_cav everywhere
    sol = solve_thrust_pad(case_a, c_min=10e-6, viscosity=2.6e-3, omega=-2.5e4)
    assert sol.converged
    assert np.all(sol.pressure == 0.0)
    assert sol.load == 0.0
