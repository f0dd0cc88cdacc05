"""Global energy balance of the thrust film (spec 02): closure, limits, carry-over."""

from __future__ import annotations

from dataclasses import dataclass

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from turborotor.bearing.thrust import ThrustGrid, solve_thrust_pad, thrust_energy
from turborotor.model.lubricant import lubricant


@dataclass(frozen=True)
class Oil:
    """Case A 10W30 thermal data (spec page 05)."""

    density: float = 875.0
    specific_heat: float = 1901.0


@pytest.fixture(scope="module")
def pad(case_a, omega_240):
    return solve_thrust_pad(
        case_a, c_min=10e-6, viscosity=2.6e-3, omega=omega_240, grid=ThrustGrid(n_r=11, n_theta=51)
    )


def balance(pad, **kw):
    args = {
        "inlet_temperature": 130.0,
        "carry_over": 0.8,
        "collar_temperature": 213.0,
        "ring_temperature": 160.0,
        "h_collar": 5e3,
        "h_ring": 5e3,
        "oil": Oil(),
        **kw,
    }
    return thrust_energy(pad, **args)


@settings(max_examples=40, deadline=None)
@given(
    t_in=st.floats(20.0, 200.0),
    k=st.floats(0.0, 1.0),
    t_s=st.floats(20.0, 300.0),
    t_r=st.floats(20.0, 300.0),
    h_s=st.floats(0.0, 1e5),
    h_r=st.floats(0.0, 1e5),
)
def test_balance_closes_to_round_off(pad, t_in, k, t_s, t_r, h_s, h_r):
    e = balance(
        pad,
        inlet_temperature=t_in,
        carry_over=k,
        collar_temperature=t_s,
        ring_temperature=t_r,
        h_collar=h_s,
        h_ring=h_r,
    )
    scale = e.drag_power + abs(e.heat_from_collar) + abs(e.heat_to_ring) + abs(e.heat_carried)
    # E + Q(th->R) - P - Q(S->th) of a closed-form solution of the linear balance: round-off
    # of a few products and sums, i.e. a few ulps of the largest term
    assert abs(e.residual) < 1e-12 * scale
    # the mean film temperature lies between inlet mix and exit (linear rise)
    lo, hi = sorted((e.mixed_inlet_temperature, e.exit_temperature))
    assert lo - 1e-9 <= e.mean_temperature <= hi + 1e-9


def test_adiabatic_film_without_carry_over(pad):
    e = balance(pad, carry_over=0.0, h_collar=0.0, h_ring=0.0)
    rho_c = 875.0 * 1901.0
    # all the drag power heats the oil that crosses the leading edge (4 pads)
    expected = e.drag_power / (rho_c * 4 * pad.pad_flows.inflow_leading)
    assert e.temperature_rise == pytest.approx(expected, rel=1e-13)
    assert e.mixed_inlet_temperature == e.inlet_temperature
    assert e.heat_to_ring == e.heat_from_collar == 0.0


def test_carry_over_heats_the_film(pad):
    # adiabatic: dT = P / (rho c (Q_lead - k Q_trail)), growing with the hot share k
    rises = [
        balance(pad, carry_over=k, h_collar=0.0, h_ring=0.0).temperature_rise for k in (0.0, 0.8)
    ]
    q_lead, q_trail = pad.pad_flows.inflow_leading, pad.pad_flows.outflow_trailing
    assert rises[1] / rises[0] == pytest.approx(q_lead / (q_lead - 0.8 * q_trail), rel=1e-13)
    e = balance(pad, carry_over=0.8, h_collar=0.0, h_ring=0.0)
    m = 0.8 * q_trail / q_lead
    assert e.mixed_inlet_temperature - e.inlet_temperature == pytest.approx(
        m * e.temperature_rise, rel=1e-13
    )


def test_strong_wall_coupling_pins_the_film_between_the_walls(pad):
    # H -> infinity: the film takes the H-weighted wall temperature. The oil and drag terms
    # (~200 W per pad) over A (H_S + H_R) = 5e7 W/K shift it by ~4e-6 K; tolerance 1e-3 K
    e = balance(pad, h_collar=3e12, h_ring=1e12)
    assert e.mean_temperature == pytest.approx((3 * 213.0 + 160.0) / 4, abs=1e-3)


def test_heat_flows_have_physical_signs(pad):
    e = balance(pad, collar_temperature=213.0, ring_temperature=120.0)
    assert e.drag_power > 0
    assert e.heat_to_ring > 0  # the hot film heats the ring face
    assert e.heat_carried > 0
    assert e.exit_temperature > e.inlet_temperature


def test_inlet_flow_flags_starvation_and_bypass(pad):
    drawn = balance(pad).fresh_flow
    starved = balance(pad, inlet_flow=0.5 * drawn)
    assert starved.starved
    plenty = balance(pad, inlet_flow=2.0 * drawn)
    assert not plenty.starved
    assert plenty.bypass_flow == pytest.approx(drawn, rel=1e-14)


def test_accepts_the_lubricant_class(pad):
    e = balance(pad, oil=lubricant("10W30 THD"))
    assert e.exit_temperature == balance(pad).exit_temperature
    ds = e.to_dataset()
    assert ds["exit_temperature"].attrs["units"] == "degC"


@pytest.mark.parametrize(
    ("kwargs", "error", "message"),
    [
        ({"carry_over": 1.5}, ValueError, "carry_over"),
        ({"h_ring": -1.0}, ValueError, "h_ring"),
        ({"inlet_temperature": float("nan")}, ValueError, "inlet_temperature"),
        ({"oil": object()}, TypeError, "density"),
    ],
)
def test_bad_input(pad, kwargs, error, message):
    with pytest.raises(error, match=message):
        balance(pad, **kwargs)


def test_reversed_collar_is_rejected(case_a):
    sol = solve_thrust_pad(case_a, c_min=10e-6, viscosity=2.6e-3, omega=-1e4)
    with pytest.raises(ValueError, match="omega > 0"):
        balance(sol)
