"""Sector pad solve: grid convergence, mass and energy conservation, scaling, results."""

from __future__ import annotations

import math

import numpy as np
import pytest
import xarray as xr
from hypothesis import given, settings
from hypothesis import strategies as st

from turborotor.bearing.thrust import (
    EdgeCondition,
    ThrustGrid,
    ThrustPadGeometry,
    solve_thrust_pad,
)
from turborotor.bearing.thrust.reynolds import build_operator

C_MIN = 10e-6
MU = 2.6e-3  # the Case A 10W30 near 150 degC


def observed_order(values: list[float]) -> float:
    """Order from three solutions on grids refined by 2: log2 of the ratio of differences."""
    return math.log2((values[1] - values[0]) / (values[2] - values[1]))


def test_load_and_torque_converge_at_second_order(case_a, omega_240):
    grids = [ThrustGrid(n_r=11, n_theta=51), ThrustGrid(n_r=21, n_theta=101)]
    grids.append(ThrustGrid(n_r=41, n_theta=201))
    sols = [
        solve_thrust_pad(case_a, c_min=C_MIN, viscosity=MU, omega=omega_240, grid=g) for g in grids
    ]
    # midpoint fluxes and exact film integrals make the scheme second order; the kink of the
    # film falls on a node of all three grids. Measured 1.990 (load) and 1.978 (torque);
    # +-0.1 allows for the coarsest grid not being fully asymptotic.
    assert observed_order([s.load for s in sols]) == pytest.approx(2.0, abs=0.1)
    assert observed_order([s.friction_torque for s in sols]) == pytest.approx(2.0, abs=0.1)
    # edge flows converge more slowly: the corner volumes, where the edges meet at a pressure
    # kink, are booked whole to the leading/trailing edge. Measured 1.72, rising with
    # refinement; the bound 1.5 still fails a first-order scheme.
    assert observed_order([s.flows.inflow_leading for s in sols]) > 1.5


@pytest.mark.parametrize(
    ("inner", "outer"),
    [
        (EdgeCondition.AMBIENT, EdgeCondition.AMBIENT),
        (EdgeCondition.SUPPLY, EdgeCondition.AMBIENT),
        (EdgeCondition.SEALED, EdgeCondition.AMBIENT),
        (EdgeCondition.AMBIENT, EdgeCondition.SEALED),
    ],
)
def test_mass_balance_closes_to_round_off(case_a_fields, omega_240, inner, outer):
    geometry = ThrustPadGeometry(
        **case_a_fields,
        taper_height=40e-6,
        inner_edge=inner,
        outer_edge=outer,
        supply_pressure=3e5,
    )
    grid = ThrustGrid(n_r=21, n_theta=101)
    rng = np.random.default_rng(3)
    field = MU * rng.uniform(0.5, 2.0, (grid.n_r, grid.n_theta))
    sol = solve_thrust_pad(geometry, c_min=C_MIN, viscosity=field, omega=omega_240, grid=grid)
    assert not sol.cavitated.any()
    flows = sol.pad_flows
    scale = abs(flows.inflow_leading) + abs(flows.outflow_trailing) + abs(flows.side_leakage)
    # the discrete scheme conserves face by face; what is left is the round-off of one sparse
    # direct solve and of summing ~10^3 edge fluxes (measured ~1e-15)
    assert abs(flows.imbalance) < 1e-12 * scale
    if inner is EdgeCondition.SUPPLY:
        assert flows.leakage_inner < 0.0  # the supply feeds the pad through its inner edge
    for name, edge in (("leakage_inner", inner), ("leakage_outer", outer)):
        if edge is EdgeCondition.SEALED:
            assert abs(getattr(flows, name)) < 1e-12 * scale


def test_drag_power_equals_dissipation(case_a, omega_240):
    """Discrete energy identity: pressure work of the collar = Poiseuille dissipation.

    With p = 0 on every edge, ``int (h Omega/2) dp/dtheta r dr dtheta`` equals
    ``int h^3 |grad p|^2 / (12 mu) dA`` (the pressure part of spec 02's
    dissipation function); the scheme keeps this exactly (summation by parts).
    """
    grid = ThrustGrid(n_r=21, n_theta=101)
    sol = solve_thrust_pad(case_a, c_min=C_MIN, viscosity=MU, omega=omega_240, grid=grid)
    op = build_operator(case_a, grid, c_min=C_MIN, fluidity=1.0 / sol.viscosity, omega=omega_240)
    p = sol.pressure
    dissipation = np.sum(op.theta_conductance * np.diff(p, axis=1) ** 2) + np.sum(
        op.radial_conductance * np.diff(p, axis=0) ** 2
    )
    # Couette part in closed form: mu Omega^2 (R_o^4 - R_i^4)/4 * int dtheta / h
    delta, c = case_a.taper_height, C_MIN
    int_inv_h = (
        case_a.taper_arc * math.log((c + delta) / c) / delta
        + (case_a.pad_arc - case_a.taper_arc) / c
    )
    couette = MU * omega_240**2 * (case_a.outer_radius**4 - case_a.inner_radius**4) / 4.0
    pressure_work = sol.drag_power / case_a.n_pads - couette * int_inv_h
    # exact in the discrete scheme (summation by parts, exact film integrals); round-off
    # of the two sums and of cancelling the Couette part (~90 % of the power) remains
    assert pressure_work == pytest.approx(dissipation, rel=1e-10)


@settings(max_examples=15, deadline=None)
@given(
    mu=st.floats(1e-3, 1e-1),
    omega=st.floats(1e2, 1e5),
    scale=st.floats(0.2, 5.0),
)
def test_pressure_scales_as_mu_omega_over_film_squared(case_a_fields, mu, omega, scale):
    """Reynolds similarity: p ~ mu Omega / h^2 when every film scales together."""
    grid = ThrustGrid(n_r=7, n_theta=21)
    base = ThrustPadGeometry(**case_a_fields, taper_height=40e-6)
    scaled = ThrustPadGeometry(**case_a_fields, taper_height=40e-6 * scale)
    ref = solve_thrust_pad(base, c_min=C_MIN, viscosity=1e-2, omega=1e4, grid=grid)
    sol = solve_thrust_pad(scaled, c_min=C_MIN * scale, viscosity=mu, omega=omega, grid=grid)
    factor = (mu * omega) / (1e-2 * 1e4) / scale**2
    # the discrete operator scales exactly; only round-off differs
    assert sol.load == pytest.approx(ref.load * factor, rel=1e-10)
    assert sol.flows.inflow_leading == pytest.approx(
        ref.flows.inflow_leading * omega / 1e4 * scale, rel=1e-10
    )


def test_uniform_viscosity_field_equals_scalar(case_a, omega_240):
    grid = ThrustGrid(n_r=11, n_theta=51)
    a = solve_thrust_pad(case_a, c_min=C_MIN, viscosity=MU, omega=omega_240, grid=grid)
    b = solve_thrust_pad(
        case_a, c_min=C_MIN, viscosity=np.full((11, 51), MU), omega=omega_240, grid=grid
    )
    np.testing.assert_array_equal(a.pressure, b.pressure)


def test_load_per_pad_and_power(case_a, omega_240):
    sol = solve_thrust_pad(case_a, c_min=C_MIN, viscosity=MU, omega=omega_240)
    assert sol.load_per_pad * 4 == pytest.approx(sol.load, rel=1e-15)
    assert sol.drag_power == pytest.approx(sol.friction_torque * omega_240, rel=1e-15)
    assert sol.specific_load == pytest.approx(sol.load / (4 * case_a.pad_area), rel=1e-15)
    assert sol.mean_viscosity == pytest.approx(MU, rel=1e-14)
    assert sol.cavitated.sum() == 0


def test_dataset_round_trip(case_a, omega_240, tmp_path):
    sol = solve_thrust_pad(case_a, c_min=C_MIN, viscosity=MU, omega=omega_240)
    ds = sol.to_dataset()
    assert ds["pressure"].dims == ("r", "theta")
    assert ds["pressure"].attrs["units"] == "Pa"
    assert ds.attrs["converged"] == 1
    path = tmp_path / "pad.nc"
    ds.to_netcdf(path, engine="h5netcdf")
    with xr.open_dataset(path, engine="h5netcdf") as back:
        np.testing.assert_array_equal(back["pressure"].values, sol.pressure)
        assert float(back["load"]) == sol.load


def test_solution_arrays_are_read_only(case_a, omega_240):
    field = np.full((11, 51), MU)
    sol = solve_thrust_pad(
        case_a, c_min=C_MIN, viscosity=field, omega=omega_240, grid=ThrustGrid(n_r=11, n_theta=51)
    )
    with pytest.raises(ValueError, match="read-only"):
        sol.pressure[0, 0] = 1.0
    field[0, 0] = 1.0  # the caller's array stays the caller's
    assert sol.viscosity[0, 0] == MU


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"c_min": 0.0}, "c_min"),
        ({"c_min": -1e-6}, "c_min"),
        ({"viscosity": np.ones((3, 3))}, "shape"),
        ({"viscosity": -1.0}, "viscosity"),
        ({"omega": math.inf}, "omega"),
        ({"cavitation_pressure": 1e5}, "cavitation_pressure"),
    ],
)
def test_bad_solve_input(case_a, kwargs, message):
    args = {"c_min": C_MIN, "viscosity": MU, "omega": 1e4, **kwargs}
    with pytest.raises(ValueError, match=message):
        solve_thrust_pad(case_a, **args)


def test_taper_that_gives_a_negative_film_is_rejected_by_the_solver(case_a_fields):
    geometry = ThrustPadGeometry(**case_a_fields, taper_height=-20e-6)
    with pytest.raises(ValueError, match="non-positive film"):
        solve_thrust_pad(geometry, c_min=C_MIN, viscosity=MU, omega=1e4)
