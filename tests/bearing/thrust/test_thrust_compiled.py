"""Compiled pad solve (banded Cholesky, active set, operator, torque, flows) against references."""

from __future__ import annotations

import numpy as np
import pytest

from turborotor.bearing.thrust import EdgeCondition, ThrustGrid, ThrustPadGeometry, solve_thrust_pad
from turborotor.bearing.thrust import solve as thrust_solve
from turborotor.bearing.thrust.complementarity import solve_complementarity, solve_fixed_banded
from turborotor.bearing.thrust.numpy_reference import (
    build_operator_reference,
    solve_complementarity_reference,
    solve_fixed_reference,
)
from turborotor.bearing.thrust.reynolds import (
    PadOperator,
    build_operator,
    film_integral_at,
    flux_residual,
    pad_statics,
)


def random_operator(rng, n_r, n_t):
    g_t = rng.uniform(0.5, 2.0, (n_r, n_t - 1)) * 10.0 ** rng.uniform(-2, 2, (n_r, n_t - 1))
    g_r = rng.uniform(0.5, 2.0, (n_r - 1, n_t))
    c_t = rng.normal(size=(n_r, n_t - 1))
    return PadOperator(g_t, g_r, c_t, np.ones((n_r, n_t)))


def edges(n_r, n_t, *, radial=True):
    fixed = np.zeros((n_r, n_t), dtype=bool)
    fixed[:, 0] = fixed[:, -1] = True
    if radial:
        fixed[0] = fixed[-1] = True
    return fixed


@pytest.mark.parametrize(("n_r", "n_t"), [(3, 3), (6, 9), (11, 51), (9, 5), (40, 7), (21, 101)])
@pytest.mark.parametrize("seed", [0, 1])
def test_banded_solve_matches_spsolve(n_r, n_t, seed):
    rng = np.random.default_rng(seed)
    op = random_operator(rng, n_r, n_t)
    p_fixed = rng.normal(size=(n_r, n_t))
    for fixed in (
        edges(n_r, n_t),
        edges(n_r, n_t, radial=False),
        edges(n_r, n_t) | (rng.random((n_r, n_t)) < 0.3),  # scattered fixed nodes
    ):
        args = (op.theta_conductance, op.radial_conductance, op.couette_flux)
        p = solve_fixed_banded(*args, fixed, p_fixed)
        ref = solve_fixed_reference(op, fixed, p_fixed)
        assert np.array_equal(p[fixed], p_fixed[fixed])
        np.testing.assert_allclose(p, ref, rtol=0, atol=1e-12 * np.max(np.abs(ref)))
        # the free nodes conserve their flux: the residual of the solved system vanishes
        lam = flux_residual(*args, p)
        scale = max(np.max(args[0]), np.max(args[1])) * np.max(np.abs(p)) + np.max(np.abs(args[2]))
        assert np.max(np.abs(lam[~fixed])) < 1e-12 * scale


def test_banded_solve_with_every_node_fixed():
    rng = np.random.default_rng(3)
    op = random_operator(rng, 4, 5)
    p_fixed = rng.normal(size=(4, 5))
    fixed = np.ones((4, 5), dtype=bool)
    args = (op.theta_conductance, op.radial_conductance, op.couette_flux)
    assert np.array_equal(solve_fixed_banded(*args, fixed, p_fixed), p_fixed)


@pytest.fixture(scope="module")
def cavitating(case_a_fields):
    """A supplied pad under a reversed collar: the film ruptures over part of the pad."""
    return ThrustPadGeometry(
        **case_a_fields, taper_height=40e-6, inner_edge=EdgeCondition.SUPPLY, supply_pressure=3e5
    )


@pytest.mark.parametrize(("n_r", "n_t"), [(7, 15), (11, 51), (21, 101), (61, 11)])
def test_active_set_matches_reference(cavitating, n_r, n_t):
    grid = ThrustGrid(n_r=n_r, n_theta=n_t)
    rng = np.random.default_rng(n_r)
    fluidity = 1.0 / (2.6e-3 * rng.uniform(0.5, 2.0, (n_r, n_t)))
    op = build_operator(cavitating, grid, c_min=10e-6, fluidity=fluidity, omega=-2.5e4)
    fixed, p_edge = thrust_solve._edge_pressures(cavitating, grid)
    new = solve_complementarity(op, fixed, p_edge, p_cav=0.0)
    ref = solve_complementarity_reference(op, fixed, p_edge, p_cav=0.0)
    assert new.converged
    assert ref.converged
    assert 0 < np.count_nonzero(new.cavitated) < new.cavitated.size
    assert new.iterations == ref.iterations
    assert np.array_equal(new.cavitated, ref.cavitated)
    np.testing.assert_allclose(new.pressure, ref.pressure, rtol=0, atol=1e-12 * 3e5)


def test_active_set_reports_an_unsettled_set(cavitating):
    grid = ThrustGrid(n_r=11, n_theta=51)
    op = build_operator(
        cavitating, grid, c_min=10e-6, fluidity=np.full((11, 51), 400.0), omega=-2.5e4
    )
    fixed, p_edge = thrust_solve._edge_pressures(cavitating, grid)
    full = solve_complementarity(op, fixed, p_edge, p_cav=0.0)
    assert full.iterations >= 2
    capped = solve_complementarity(op, fixed, p_edge, p_cav=0.0, max_iter=1)
    ref = solve_complementarity_reference(op, fixed, p_edge, p_cav=0.0, max_iter=1)
    assert not capped.converged
    assert not ref.converged
    assert capped.iterations == ref.iterations == 1
    np.testing.assert_allclose(capped.pressure, ref.pressure, rtol=0, atol=1e-12 * 3e5)


def geometries(case_a_fields):
    fields = dict(case_a_fields)
    return [
        ThrustPadGeometry(**fields, taper_height=40e-6),
        ThrustPadGeometry(**fields, taper_height=-4e-6),  # a diverging taper
        ThrustPadGeometry(**fields, taper_height=1e-13),  # all but flat: the 0/0 branches
        ThrustPadGeometry(**{**fields, "taper_fraction": 1.0}, taper_height=20e-6),  # no land
        ThrustPadGeometry(**{**fields, "taper_fraction": 0.7731}, taper_height=40e-6),  # kink
    ]


@pytest.mark.parametrize("which", range(5))
@pytest.mark.parametrize("grid", [ThrustGrid(n_r=11, n_theta=51), ThrustGrid(n_r=5, n_theta=37)])
def test_compiled_operator_matches_numpy(case_a_fields, which, grid):
    geometry = geometries(case_a_fields)[which]
    rng = np.random.default_rng(which)
    fluidity = rng.uniform(100.0, 1000.0, (grid.n_r, grid.n_theta))
    kwargs = {"c_min": 7e-6, "fluidity": fluidity, "omega": 2.5e4}
    new = build_operator(geometry, grid, **kwargs)
    ref = build_operator_reference(geometry, grid, **kwargs)
    for name in ("theta_conductance", "radial_conductance", "couette_flux", "cell_area"):
        a, b = getattr(new, name), getattr(ref, name)
        np.testing.assert_allclose(a, b, rtol=1e-14, atol=0, err_msg=name)


@pytest.mark.parametrize("which", range(5))
@pytest.mark.parametrize("power", [3, -1])
def test_scalar_film_integral_matches_geometry(case_a_fields, which, power):
    geometry = geometries(case_a_fields)[which]
    st = pad_statics(geometry, ThrustGrid(n_r=5, n_theta=37))
    ref = geometry.film_integral(st.th_w, st.th_e, 7e-6, power)
    new = [
        film_integral_at(a, b, 7e-6, geometry.slope, geometry.taper_arc, power)
        for a, b in zip(st.th_w, st.th_e, strict=True)
    ]
    np.testing.assert_allclose(new, ref, rtol=1e-14, atol=0)


def test_pad_statics_are_cached_and_read_only(case_a):
    grid = ThrustGrid(n_r=11, n_theta=51)
    st = pad_statics(case_a, grid)
    assert pad_statics(case_a, ThrustGrid(n_r=11, n_theta=51)) is st
    r, theta = grid.nodes(case_a)
    assert np.array_equal(st.r, r)
    assert np.array_equal(st.theta, theta)
    np.testing.assert_allclose(st.column_area, st.cell_area.sum(axis=0), rtol=1e-15)
    with pytest.raises(ValueError, match="read-only"):
        st.cell_area[0, 0] = 1.0


@pytest.mark.parametrize("which", range(5))
def test_compiled_torque_and_flows_match_numpy(case_a_fields, cavitating, which):
    geometry = [*geometries(case_a_fields), cavitating][which]
    grid = ThrustGrid(n_r=9, n_theta=41)
    rng = np.random.default_rng(which)
    mu = 2.6e-3 * rng.uniform(0.7, 1.3, (9, 41))
    sol = solve_thrust_pad(geometry, c_min=7e-6, viscosity=mu, omega=2.5e4, grid=grid)
    torque = thrust_solve._friction_torque_reference(
        geometry, grid, c_min=7e-6, omega=2.5e4, viscosity=mu, pressure=sol.pressure
    )
    assert sol.friction_torque == pytest.approx(geometry.n_pads * torque, rel=1e-13)
    op = build_operator_reference(geometry, grid, c_min=7e-6, fluidity=1 / mu, omega=2.5e4)
    fixed, _ = thrust_solve._edge_pressures(geometry, grid)
    net = flux_residual(op.theta_conductance, op.radial_conductance, op.couette_flux, sol.pressure)
    edge = np.where(fixed, net, 0.0)
    scale = np.max(np.abs(op.couette_flux))
    flows = sol.pad_flows
    assert flows.inflow_leading == pytest.approx(np.sum(edge[:, 0]), rel=0, abs=1e-13 * scale)
    assert flows.outflow_trailing == pytest.approx(-np.sum(edge[:, -1]), rel=0, abs=1e-13 * scale)
    assert flows.leakage_inner == pytest.approx(-np.sum(edge[0, 1:-1]), rel=0, abs=1e-13 * scale)
    assert flows.leakage_outer == pytest.approx(-np.sum(edge[-1, 1:-1]), rel=0, abs=1e-13 * scale)


def test_means_are_numpy_averages(case_a):
    grid = ThrustGrid(n_r=9, n_theta=41)
    mu = 2.6e-3 * np.random.default_rng(5).uniform(0.7, 1.3, (9, 41))
    sol = solve_thrust_pad(case_a, c_min=7e-6, viscosity=mu, omega=2.5e4, grid=grid)
    r_s, r_n, th_w, th_e = (
        np.maximum(sol.r - 0.5 * (sol.r[1] - sol.r[0]), case_a.inner_radius),
        np.minimum(sol.r + 0.5 * (sol.r[1] - sol.r[0]), case_a.outer_radius),
        np.maximum(sol.theta - 0.5 * (sol.theta[1] - sol.theta[0]), 0.0),
        np.minimum(sol.theta + 0.5 * (sol.theta[1] - sol.theta[0]), case_a.pad_arc),
    )
    area = 0.5 * (r_n**2 - r_s**2)[:, None] * (th_e - th_w)[None, :]
    assert sol.mean_viscosity == np.average(mu, weights=area)
    assert sol.mean_film == np.average(sol.film, weights=area.sum(axis=0))


def test_scalar_viscosity_checks(case_a):
    for bad in (0.0, -1e-3, float("nan"), float("inf")):
        with pytest.raises(ValueError, match="positive and finite"):
            solve_thrust_pad(case_a, c_min=7e-6, viscosity=bad, omega=2.5e4)
    a = solve_thrust_pad(case_a, c_min=7e-6, viscosity=2.6e-3, omega=2.5e4)
    b = solve_thrust_pad(case_a, c_min=7e-6, viscosity=np.float64(2.6e-3), omega=2.5e4)
    c = solve_thrust_pad(case_a, c_min=7e-6, viscosity=np.array(2.6e-3), omega=2.5e4)
    assert a.load == b.load == c.load
