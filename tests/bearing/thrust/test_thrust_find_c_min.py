"""C_MIN for a load: Case A plausibility, consistency, failures that must be loud."""

from __future__ import annotations

import math

import pytest

from turborotor.bearing.thrust import (
    ThrustPadGeometry,
    ThrustSolveError,
    find_c_min,
    solve_thrust_pad,
    thrust_load,
)

#: assumed effective film temperature of the Case A thrust pads at 240 krpm, degC. The
#: source does not state it; 150 degC lies between the supply (120 degC) and the shaft
#: (213 degC at the turbine side), where a film heated by ~100 W sits.
T_EFFECTIVE = 150.0


def case_a_load(geometry, omega, omega_ref):
    """Spec 05: W/(A_pad N_pad) ~ Omega^2, 0.5 MPa at 240 krpm."""
    return thrust_load(
        omega,
        reference_speed=omega_ref,
        reference_specific_load=0.5e6,
        pad_area=geometry.pad_area,
        n_pads=geometry.n_pads,
    )


def test_case_a_at_240_krpm_is_plausible(case_a, omega_240, case_a_viscosity):
    """Plausibility, not validation: the source states C_MIN = 10 um at 240 krpm with the
    peak pad pressure near the end of the taper at mid-radius (spec 05), but not the film
    temperature, which is assumed here (``T_EFFECTIVE``)."""
    load = case_a_load(case_a, omega_240, omega_240)
    assert load == pytest.approx(0.5e6 * 4 * 12.7e-6, rel=0.004)  # 25.4 N; A_pad to 3 digits
    sol = find_c_min(case_a, load=load, viscosity=case_a_viscosity(T_EFFECTIVE), omega=omega_240)
    # "of order 10 um": a factor 2 either way covers the unknown effective temperature
    # (a +-25 degC change moves mu by a factor 2.1 and C_MIN by about sqrt of that)
    assert 5e-6 < sol.c_min < 20e-6
    # peak near the end of the taper: within 10 % of the taper arc (3 of 78 node spacings
    # on the default grid separate the measured peak from beta_T)
    assert sol.peak_angle == pytest.approx(case_a.taper_arc, rel=0.1)
    # and near mid-radius: within 15 % of the pad width of R_m (the collar is faster
    # outside, which pushes the peak outward a little; measured +5 %)
    width = case_a.outer_radius - case_a.inner_radius
    assert abs(sol.peak_radius - case_a.mean_radius) < 0.15 * width


def test_found_film_carries_the_load(case_a, omega_240):
    sol = find_c_min(case_a, load=25.0, viscosity=2.6e-3, omega=omega_240)
    # Brent's method on ln C_MIN with rtol 1e-10; ln W is smooth, so the load is met to
    # about the same relative accuracy times d ln W / d ln C (~2)
    assert sol.load == pytest.approx(25.0, rel=1e-8)
    again = solve_thrust_pad(case_a, c_min=sol.c_min, viscosity=2.6e-3, omega=omega_240)
    assert again.load == sol.load


def test_c_min_falls_as_speed_rises_under_the_load_law(case_a, omega_240):
    # W ~ Omega^2 while the film's capacity grows only as mu Omega: the film must thin
    films = []
    for krpm in (60.0, 120.0, 240.0):
        omega = krpm * 1e3 * 2 * math.pi / 60
        load = case_a_load(case_a, omega, omega_240)
        films.append(find_c_min(case_a, load=load, viscosity=2.6e-3, omega=omega).c_min)
    assert films[0] > films[1] > films[2]


def test_more_load_thinner_film(case_a, omega_240):
    a = find_c_min(case_a, load=10.0, viscosity=2.6e-3, omega=omega_240)
    b = find_c_min(case_a, load=40.0, viscosity=2.6e-3, omega=omega_240)
    assert a.c_min > b.c_min


def test_flat_pad_fails_loudly(case_a_fields, omega_240):
    flat = ThrustPadGeometry(**case_a_fields, taper_height=0.0)
    with pytest.raises(ThrustSolveError, match="carries"):
        find_c_min(flat, load=25.0, viscosity=2.6e-3, omega=omega_240)


def test_reversed_collar_fails_loudly(case_a):
    with pytest.raises(ThrustSolveError, match="carries"):
        find_c_min(case_a, load=25.0, viscosity=2.6e-3, omega=-2.5e4)


def test_load_beyond_the_bounds_fails_loudly(case_a, omega_240):
    with pytest.raises(ThrustSolveError, match="no c_min"):
        find_c_min(case_a, load=25.0, viscosity=2.6e-3, omega=omega_240, bounds=(1e-5, 1e-3))


@pytest.mark.parametrize("load", [0.0, -1.0])
def test_load_must_be_positive(case_a, load):
    with pytest.raises(ValueError, match="load"):
        find_c_min(case_a, load=load, viscosity=2.6e-3, omega=1e4)
