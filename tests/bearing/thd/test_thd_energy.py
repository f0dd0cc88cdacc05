"""Energy checks of the coupled THD solution (issue "Bearing THD model", check "Energy").

Every film's energy balance and the ring's balance must close to below 0.5 % of
the total energy flow (drag power plus heat from the shaft) on Case A at 45 and
240 krpm, and the heat leaving the system must equal that total.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from turborotor.bearing.thd import rpm_to_rad_s, solve_thd

# The criterion. The iteration stops when films and ring agree to 1e-4 of
# the total energy flow (THDSettings.heat_tol), so a correct coupling meets it with
# a margin of 50; a wrong sign or a lost path gives residuals of the order of the
# heat flows themselves (tens of per cent).
SHARE = 5e-3


def _total(one) -> float:
    return float(one["total_energy_flow"].sum())


@pytest.mark.parametrize("rpm", [45e3, 240e3])
def test_every_balance_closes(case_a_sweep, rpm):
    """Each film (inner, outer, thrust), each section, the ring and the whole system."""
    one = case_a_sweep.sel(speed=rpm)
    total = _total(one)
    residuals = one["balance_residual"]
    labels = [str(x) for x in residuals["balance"].values]
    assert {"TB inner", "CB outer", "TB thrust", "ring", "total"} <= set(labels)
    for label, value in zip(labels, residuals.values, strict=True):
        assert abs(value) < SHARE * total, f"{label}: residual {value:.3g} W of {total:.1f} W"
    # the per-section variable of the results contract is the section balance
    for bearing in ("TB", "CB"):
        section = float(one["energy_balance_residual"].sel(bearing=bearing))
        assert section == float(residuals.sel(balance=f"{bearing} section"))


@pytest.mark.parametrize("rpm", [45e3, 240e3])
def test_heat_leaving_equals_drag_plus_shaft_heat(case_a_sweep, rpm):
    """Oil enthalpy rise + heat into the casing + heat into the bath = P + Q(shaft)."""
    one = case_a_sweep.sel(speed=rpm)
    leaving = float(
        one["heat_carried_by_oil"].sum()
        + one["heat_outer_to_casing"].sum()
        + one["heat_ring_to_bath"].sum()
        + one["heat_main_body_to_bath"]
    )
    assert leaving == pytest.approx(_total(one), rel=SHARE)


@pytest.mark.parametrize("rpm", [45e3, 240e3])
def test_oil_enthalpy_matches_the_film_solver_flows(case_a_sweep, case_a_inputs, rpm):
    """The heat carried by the oil from the reported flows and exit temperatures.

    Inner and outer films are fed at the supply temperature and leave through their
    ends only, so E_i + E_o = rho c_p [Q_i (T_exit,i - T_SUP) + Q_o (T_exit,o - T_SUP)],
    with Q from the film solver's side flows and T_exit the mixing temperatures of the
    energy solution; the thrust pads add rho c_p Q_th (T_th,exit - T_th,inlet). The
    two sides come from different solvers (Reynolds flows, energy streams), so this
    holds only if the energy transport conserves the film solver's mass flows; the
    tolerance, 1e-6, is the round-off of flows that balance to the film solver's
    1e-10 residual.
    """
    _, oil, conditions = case_a_inputs
    one = case_a_sweep.sel(speed=rpm)
    rho_cp = oil.density * oil.specific_heat
    t_sup = conditions.supply_temperature
    films = rho_cp * (
        one["flow_inner"] * (one["inner_exit_temperature"] - t_sup)
        + one["flow_outer"] * (one["outer_exit_temperature"] - t_sup)
    )
    thrust = (
        rho_cp
        * one["flow_thrust"]
        * (one["thrust_exit_temperature"] - one["thrust_inlet_temperature"])
    )
    np.testing.assert_allclose(films + thrust, one["heat_carried_by_oil"], rtol=1e-6)


def test_sections_exchange_through_an_adiabatic_main_body(case_a_inputs):
    """With H_MB = 0 the main body stores no heat: Q_TB(R->MB) = Q_CB(MB->R) (spec 02).

    Without a bath every section surface that no film covers is insulated, so what
    one section conducts into the main body must come out on the other side; the
    ring's discrete conservation makes this exact up to the coupling tolerance
    (1e-4 of the total energy flow, THDSettings.heat_tol).
    """
    system, oil, conditions = case_a_inputs
    adiabatic = dataclasses.replace(system, main_body_htc=0.0)
    one = solve_thd(adiabatic, oil, conditions, rpm_to_rad_s(150e3)).isel(speed=0)
    assert one.attrs["converged"]
    to_mb = one["heat_ring_to_main_body"].values
    assert abs(to_mb[0]) > 1.0  # a real exchange, W
    assert to_mb[0] + to_mb[1] == pytest.approx(0.0, abs=1e-4 * _total(one))
    np.testing.assert_allclose(one["heat_ring_to_bath"].values, 0.0, atol=1e-9)
