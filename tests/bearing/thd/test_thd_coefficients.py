"""Force coefficients of the films at the THD equilibrium, and their tables for the rotor."""

from __future__ import annotations

import numpy as np
import pytest

from turborotor.bearing.film import solve_film
from turborotor.bearing.thd import THDSettings, coefficient_tables, rpm_to_rad_s, solve_thd
from turborotor.bearing.thd.layout import build_layout
from turborotor.model import CoefficientTable


def test_tables_follow_the_sweep(case_a_sweep):
    tables = coefficient_tables(case_a_sweep)
    assert set(tables) == {"TB", "CB"}
    for bearing, films in tables.items():
        assert set(films) == {"inner", "outer"}
        for film, table in films.items():
            assert isinstance(table, CoefficientTable)
            np.testing.assert_allclose(table.speeds, case_a_sweep["speed_rad_s"].values)
            k, c = table.at(float(case_a_sweep["speed_rad_s"].values[4]))
            one = case_a_sweep.isel(speed=4).sel(bearing=bearing)
            np.testing.assert_allclose(k, one[f"K_{film}"].values)
            np.testing.assert_allclose(c, one[f"C_{film}"].values)


def test_tables_refuse_unconverged(case_a_inputs):
    system, oil, conditions = case_a_inputs
    ds = solve_thd(
        system, oil, conditions, rpm_to_rad_s(90e3), settings=THDSettings(max_iterations=1)
    )
    with pytest.raises(ValueError, match="did not converge at 90000 rpm"):
        coefficient_tables(ds)
    assert set(coefficient_tables(ds, allow_unconverged=True)) == {"TB", "CB"}


def test_inner_coefficients_are_the_derivatives_of_the_film_force(case_a_sweep, case_a_inputs):
    """K_ij = -dF_i/dx_j and C_ij = -dF_i/dv_j of the inner film at the THD equilibrium, on
    the operating clearance and viscosity maps of the result: central differences of the
    film force with steps of 1e-4 c and 1e-4 c Omega.

    Tolerance 1e-4 relative to the largest entry: the central difference error is
    O(step^2) of the force's curvature, about 1e-7 here, and the film is solved to a
    residual of 1e-10; the K and C of the result come from the film solver's
    perturbation of its discrete equations, the same equations.
    """
    system, _, conditions = case_a_inputs
    rpm = 180e3
    omega = rpm_to_rad_s(rpm)
    one = case_a_sweep.sel(speed=rpm, bearing="TB")
    b = build_layout(system, conditions, THDSettings()).bearing("TB")
    geometry = b.inner.geometry(np.asarray(one["inner_clearance_map"].values))
    mu = np.asarray(one["inner_viscosity_map"].values)
    e0 = np.asarray(one["journal_eccentricity"].values)
    c = float(one["inner_clearance"])

    def force(e=e0, v=(0.0, 0.0)):
        return solve_film(
            geometry,
            viscosity=mu,
            omega_journal=omega,
            eccentricity=e,
            squeeze_velocity=v,
            grid=b.inner.grid,
        ).force

    k_fd, c_fd = np.empty((2, 2)), np.empty((2, 2))
    for j in range(2):
        step = np.zeros(2)
        step[j] = 1e-4 * c
        k_fd[:, j] = -(force(e0 + step) - force(e0 - step)) / (2 * step[j])
        step[j] = 1e-4 * c * omega
        c_fd[:, j] = -(force(v=step) - force(v=-step)) / (2 * step[j])
    k, cc = one["K_inner"].values, one["C_inner"].values
    np.testing.assert_allclose(k, k_fd, atol=1e-4 * np.abs(k).max())
    np.testing.assert_allclose(cc, c_fd, atol=1e-4 * np.abs(cc).max())
    # a lightly loaded journal bearing: cross-coupled stiffness dominates (K_xy ~ -K_yx)
    assert abs(k[0, 1]) > 10 * abs(k[0, 0])
    assert k[0, 1] * k[1, 0] < 0
