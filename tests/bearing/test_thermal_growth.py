"""Thermal growth of the film clearances: Case A, similarity, signs, closing."""

from __future__ import annotations

import doctest

import numpy as np
import pytest

from turborotor.bearing.thd import case_a
from turborotor.bearing.thermal import growth as thermal_growth
from turborotor.bearing.thermal.growth import (
    ClearanceClosedError,
    grown_radius,
    inner_clearance,
    operating_clearances,
    outer_clearance,
    radial_clearance,
)

# Case A (spec 05): radii from the diameters 6, 6.015, 10.920, 11 mm; materials at 20 degC
R_S, R_I, R_O, R_C = 3.0e-3, 3.0075e-3, 5.46e-3, 5.5e-3
A_S, A_R, A_C = 1.24e-5, 1.80e-5, 1.25e-5
C_I0, C_O0, T_REF = 7.5e-6, 40e-6, 20.0

# The formulas are linear; the only error is round-off on c = c0 + O(R alpha dT) with
# R alpha dT ~ 1e-5 m against c ~ 1e-5 m: a few eps relative, so 1e-12.
RTOL = 1e-12


def _c_i(t_s, t_ri):
    return inner_clearance(
        C_I0,
        shaft_radius=R_S,
        shaft_expansion=A_S,
        shaft_temperature=t_s,
        ring_bore_radius=R_I,
        ring_expansion=A_R,
        ring_bore_temperature=t_ri,
        reference_temperature=T_REF,
    )


def _c_o(t_ro, t_c):
    return outer_clearance(
        C_O0,
        ring_outer_radius=R_O,
        ring_expansion=A_R,
        ring_outer_temperature=t_ro,
        casing_radius=R_C,
        casing_expansion=A_C,
        casing_temperature=t_c,
        reference_temperature=T_REF,
    )


def test_docstring_examples():
    result = doctest.testmod(thermal_growth, raise_on_error=False)
    assert result.attempted > 0
    assert result.failed == 0


@pytest.mark.parametrize(
    ("t_s", "expected_um"),
    [
        # TB: 7.5 + 3.0075e-3 * 1.8e-5 * 100 - 3e-3 * 1.24e-5 * 193 (m, in um)
        #   = 7.5 + 5.4135 - 7.1796 = 5.7339 um
        (213.0, 5.7339),
        # CB: 7.5 + 5.4135 - 3e-3 * 1.24e-5 * 175 = 7.5 + 5.4135 - 6.51 = 6.4035 um
        (195.0, 6.4035),
    ],
)
def test_case_a_inner_clearance_with_the_ring_at_supply_temperature(t_s, expected_um):
    # published shaft temperatures (spec 05); ring at T_SUP = 120 degC, the coolest it can be
    c = _c_i(t_s, 120.0)
    assert c * 1e6 == pytest.approx(expected_um, rel=RTOL)
    assert c < C_I0  # the hot steel shaft closes the clearance


def test_case_a_outer_clearance():
    # 40 + 5.5e-3 * 1.25e-5 * 100 - 5.46e-3 * 1.8e-5 * 100 = 40 + 6.875 - 9.828 = 37.047 um
    assert _c_o(120.0, 120.0) * 1e6 == pytest.approx(37.047, rel=RTOL)


@pytest.mark.parametrize("t_s", [195.0, 213.0])
def test_break_even_ring_bore_temperature(t_s):
    # brass outgrows steel: at T_Ri* = T_ref + R_S a_S (T_S - T_ref) / (R_i a_R) the growths
    # cancel; hotter bores open the clearance, cooler ones close it
    t_star = T_REF + R_S * A_S * (t_s - T_REF) / (R_I * A_R)
    assert _c_i(t_s, t_star) == pytest.approx(C_I0, rel=RTOL)
    assert _c_i(t_s, t_star + 10.0) > C_I0 > _c_i(t_s, t_star - 10.0)


def test_reference_temperature_gives_the_cold_clearances():
    assert _c_i(T_REF, T_REF) == C_I0
    assert _c_o(T_REF, T_REF) == C_O0


@pytest.mark.parametrize("dt", [-40.0, 50.0, 300.0])
def test_same_material_same_temperature_scales_the_gap(dt):
    # free isotropic expansion of one material at one temperature is a similarity map of
    # the geometry: every length, the gap included, scales by 1 + alpha dT
    c = radial_clearance(
        R_I - R_S,
        outer_radius=R_I,
        outer_expansion=A_R,
        outer_temperature=T_REF + dt,
        inner_radius=R_S,
        inner_expansion=A_R,
        inner_temperature=T_REF + dt,
        reference_temperature=T_REF,
    )
    # R_I - R_S loses ~ 3e-3/7.5e-6 * eps = 1e-13 relative to cancellation: 1e-12 holds
    assert c == pytest.approx((R_I - R_S) * (1 + A_R * dt), rel=RTOL)


def test_clearance_is_the_difference_of_grown_radii():
    t_out, t_in = 150.0, 210.0
    c = radial_clearance(
        R_I - R_S,
        outer_radius=R_I,
        outer_expansion=A_R,
        outer_temperature=t_out,
        inner_radius=R_S,
        inner_expansion=A_S,
        inner_temperature=t_in,
        reference_temperature=T_REF,
    )
    diff = grown_radius(R_I, A_R, t_out, reference_temperature=T_REF) - grown_radius(
        R_S, A_S, t_in, reference_temperature=T_REF
    )
    # the grown radii ~ 3e-3 m and R_I - R_S lose 3e-3 * eps = 7e-19 m each to round-off,
    # together 2e-13 of c ~ 1e-5 m: 1e-12
    assert c == pytest.approx(diff, rel=1e-12)


@pytest.mark.parametrize(
    ("which", "slope"),
    [
        ("shaft", -R_S * A_S),  # a hotter shaft closes the inner film
        ("ring_bore", R_I * A_R),  # a hotter ring bore opens it
        ("ring_outer", -R_O * A_R),  # a hotter ring outside closes the outer film
        ("casing", R_C * A_C),  # a hotter casing opens it
    ],
)
def test_sign_and_size_of_each_temperature_effect(which, slope):
    base = {"shaft": 200.0, "ring_bore": 150.0, "ring_outer": 140.0, "casing": 120.0}
    hot = {**base, which: base[which] + 1.0}

    def clearance(t):
        if which in ("shaft", "ring_bore"):
            return _c_i(t["shaft"], t["ring_bore"])
        return _c_o(t["ring_outer"], t["casing"])

    # linear in each temperature: the 1 K difference is the coefficient R alpha. Both
    # clearances (~1e-5 m) carry a few eps of round-off, ~1e-20 m, which is 2e-13 of the
    # slope (~4e-8 m/K): 1e-12.
    assert clearance(hot) - clearance(base) == pytest.approx(slope, rel=1e-12)


def test_fields_broadcast_and_follow_the_local_temperature():
    rng = np.random.default_rng(2)
    t_ri = rng.uniform(130.0, 190.0, (36, 20))  # a bore field (n_theta, n_z)
    c = _c_i(213.0, t_ri)
    assert c.shape == t_ri.shape
    assert np.unravel_index(np.argmax(c), c.shape) == np.unravel_index(np.argmax(t_ri), c.shape)
    np.testing.assert_allclose(c, [[_c_i(213.0, t) for t in row] for row in t_ri], rtol=RTOL)


def test_closing_clearance_raises_and_names_it():
    # with the ring bore at 120 degC, c_i reaches 0 at
    # T_S = 20 + (7.5e-6 + 5.4135e-6) / (3e-3 * 1.24e-5) = 367.1 degC
    t_close = T_REF + (C_I0 + R_I * A_R * 100.0) / (R_S * A_S)
    assert _c_i(t_close - 1.0, 120.0) > 0
    with pytest.raises(ClearanceClosedError, match="inner clearance closes"):
        _c_i(t_close + 1.0, 120.0)
    field = np.full((4, 3), 200.0)
    field[2, 1] = 500.0
    with pytest.raises(ClearanceClosedError, match=r"smallest at index \(2, 1\)"):
        _c_i(field, 120.0)
    # a ring outside much hotter than the casing closes the outer film
    with pytest.raises(ClearanceClosedError, match="outer clearance closes"):
        _c_o(120.0 + 45e-6 / (R_O * A_R), 120.0)


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"cold_clearance": 0.0}, "cold clearance must be a positive number"),
        ({"inner_radius": -1.0}, "inner_radius must be a positive number"),
        ({"outer_temperature": np.nan}, "outer_temperature must be finite"),
        ({"inner_expansion": np.inf}, "inner_expansion must be finite"),
    ],
)
def test_bad_input_is_named(kwargs, message):
    base = {
        "cold_clearance": C_I0,
        "outer_radius": R_I,
        "outer_expansion": A_R,
        "outer_temperature": 150.0,
        "inner_radius": R_S,
        "inner_expansion": A_S,
        "inner_temperature": 200.0,
        "reference_temperature": T_REF,
    }
    args = {**base, **kwargs}
    with pytest.raises(ValueError, match=message):
        radial_clearance(args.pop("cold_clearance"), **args)


def test_operating_clearances_of_a_bearing_system():
    system, _, _ = case_a()  # the Case A system: the diameters and materials above
    assert system.reference_temperature == T_REF
    got = operating_clearances(
        system,
        shaft_temperature=213.0,
        ring_bore_temperature=150.0,
        ring_outer_temperature=140.0,
        casing_temperature=120.0,
    )
    # the system's cold clearances come from diameters, (2 R_I - 2 R_S) / 2, equal to C_I0 to
    # the round-off of 6e-3 m numbers (~1e-18 m, 1e-13 of c): 1e-12
    assert got.inner == pytest.approx(_c_i(213.0, 150.0), rel=1e-12)
    assert got.outer == pytest.approx(_c_o(140.0, 120.0), rel=1e-12)
