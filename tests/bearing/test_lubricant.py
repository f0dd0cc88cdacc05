"""Lubricant: exponential viscosity law, Cross shear thinning, presets of spec page 05."""

import dataclasses
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from turborotor.bearing.film.viscosity import cross_viscosity
from turborotor.model.lubricant import (
    DEFAULT_INFINITE_SHEAR_RATIO,
    LUBRICANTS,
    InfiniteShearLaw,
    Lubricant,
    lubricant,
)

# Round-off of exp and a few multiplications: 1e-13 relative leaves two orders of
# margin above double precision and is far below any physical effect.
ROUNDOFF = 1e-13

CROSS_10W30 = lubricant("10W30")


def _oil(**changes):
    base = {
        "name": "test",
        "density": 875.0,
        "specific_heat": 1901.0,
        "conductivity": 0.12,
        "reference_viscosity": 6.39e-3,
        "reference_temperature": 120.0,
        "viscosity_coefficient": 0.03,
        "infinite_shear_viscosity": 2.0e-3,
        "critical_shear_rate": 1.58e5,
    }
    return Lubricant(**(base | changes))


@pytest.mark.parametrize("name", ["10W30 THD", "10W30", "10W40", "5W10"])
def test_exponential_law_ratio_over_any_interval(name):
    # mu_0(T + dT) / mu_0(T) = exp(-a dT) at every T: the defining property of the
    # law of spec page 02, independent of mu_R and T_R.
    oil = LUBRICANTS[name]
    t = np.linspace(20.0, 250.0, 24)
    for dt in (1.0, 10.0, 57.0):
        ratio = oil.low_shear_viscosity(t + dt) / oil.low_shear_viscosity(t)
        np.testing.assert_allclose(ratio, math.exp(-oil.viscosity_coefficient * dt), rtol=ROUNDOFF)
    assert oil.low_shear_viscosity(oil.reference_temperature) == pytest.approx(
        oil.reference_viscosity, rel=ROUNDOFF
    )


def test_exponential_law_halves_at_ln2_over_a():
    # Spec Case A: a = 0.03 1/degC halves the viscosity every ln 2 / 0.03 = 23.1 K.
    oil = lubricant("10W30 THD")
    t_half = oil.reference_temperature + math.log(2.0) / 0.03
    assert oil.viscosity(t_half) == pytest.approx(0.5 * 6.39e-3, rel=ROUNDOFF)


@pytest.mark.parametrize("law", list(InfiniteShearLaw))
@pytest.mark.parametrize("temperature", [80.0, 120.0, 140.0])
def test_cross_law_limits_and_halfway_point(law, temperature):
    oil = dataclasses.replace(CROSS_10W30, infinite_shear_law=law)
    mu_0 = oil.low_shear_viscosity(temperature)
    mu_inf = oil.infinite_shear_viscosity
    if law is InfiniteShearLaw.SCALED:
        mu_inf *= mu_0 / oil.reference_viscosity
    gamma_c = oil.critical_shear_rate
    # Cross law: mu - mu_inf = (mu_0 - mu_inf) / (1 + g/g_c). At g = 1e-6 g_c the
    # distance from mu_0 is (mu_0 - mu_inf) 1e-6: test to 2e-6 of mu_0.
    assert oil.viscosity(temperature, 1e-6 * gamma_c) == pytest.approx(mu_0, rel=2e-6)
    # At g = 1e6 g_c the distance from mu_inf is (mu_0 - mu_inf) 1e-6 / mu_inf
    # relative, at most 1e-6 (mu_0 - mu_inf) / mu_inf < 2e-6 here.
    assert oil.viscosity(temperature, 1e6 * gamma_c) == pytest.approx(mu_inf, rel=2e-6)
    # gamma_c is, by definition, the rate at which mu lies halfway (spec 02).
    halfway = 0.5 * (mu_0 + mu_inf)
    assert oil.viscosity(temperature, gamma_c) == pytest.approx(halfway, rel=ROUNDOFF)
    # The sign of the shear rate is a direction, not a magnitude.
    assert oil.viscosity(temperature, -gamma_c) == pytest.approx(halfway, rel=ROUNDOFF)


def test_cross_law_monotone_thinning():
    gamma = np.logspace(0, 9, 200)
    mu = CROSS_10W30.viscosity(np.full_like(gamma, 150.0), gamma)
    assert np.all(np.diff(mu) < 0)


def test_scaled_plateau_keeps_thinning_when_hot_constant_one_thickens():
    # With a fixed mu_inf the literal Cross form makes oil hotter than the point
    # where mu_0(T) = mu_inf shear-thicken; the SCALED default never does.
    hot = 200.0  # mu_0(200 degC) = 6.4 exp(-0.014 * 80) = 2.09 cP < mu_inf = 4.48 cP
    scaled = CROSS_10W30
    constant = dataclasses.replace(scaled, infinite_shear_law=InfiniteShearLaw.CONSTANT)
    assert scaled.viscosity(hot, 1e7) < scaled.viscosity(hot, 0.0)
    assert constant.viscosity(hot, 1e7) > constant.viscosity(hot, 0.0)


def test_newtonian_oil_ignores_shear_rate():
    oil = lubricant("10W30 THD")
    assert oil.is_newtonian
    gamma = np.logspace(0, 9, 7)
    np.testing.assert_array_equal(oil.viscosity(130.0, gamma), oil.viscosity(130.0))


@settings(max_examples=60, deadline=None)
@given(
    temperature=st.floats(-20.0, 300.0),
    shear_rate=st.floats(-1e9, 1e9),
    name=st.sampled_from(sorted(LUBRICANTS)),
    law=st.sampled_from(list(InfiniteShearLaw)),
)
def test_compiled_kernel_matches_vectorised_method(temperature, shear_rate, name, law):
    oil = dataclasses.replace(LUBRICANTS[name], infinite_shear_law=law)
    compiled = cross_viscosity(temperature, shear_rate, *oil.kernel_parameters)
    assert compiled == pytest.approx(oil.viscosity(temperature, shear_rate), rel=ROUNDOFF)


def test_vectorised_shapes_broadcast():
    t = np.linspace(100.0, 200.0, 12).reshape(3, 4)
    assert CROSS_10W30.viscosity(t, 1e5).shape == (3, 4)
    assert CROSS_10W30.viscosity(t[:, :1], np.ones((1, 4))).shape == (3, 4)
    assert isinstance(CROSS_10W30.viscosity(120.0), float)


# Published values (spec page 05): Case C at T_SUP = 120 degC, with the source's
# negative coefficient converted to a = -alpha; Case A's THD oil.
@pytest.mark.parametrize(
    ("name", "cp", "a", "gamma_c"),
    [
        ("5W10", 1.4, 0.011, 1.0),
        ("10W30", 6.4, 0.014, 1.58e5),
        ("10W40", 11.8, 0.018, 4.17e5),
        ("10W30 THD", 6.39, 0.03, None),
    ],
)
def test_presets_hold_published_values(name, cp, a, gamma_c):
    oil = lubricant(name)
    assert oil.viscosity(120.0) == pytest.approx(cp * 1e-3, rel=ROUNDOFF)
    assert oil.viscosity_coefficient == pytest.approx(a, rel=ROUNDOFF)
    assert oil.critical_shear_rate == gamma_c
    assert (oil.density, oil.specific_heat, oil.conductivity) == (875.0, 1901.0, 0.12)
    if gamma_c is not None:
        assert oil.infinite_shear_viscosity == pytest.approx(
            DEFAULT_INFINITE_SHEAR_RATIO * cp * 1e-3, rel=ROUNDOFF
        )
        assert "mu_inf" in oil.description


def test_5w10_description_warns_about_gamma_c():
    assert "WARNING" in lubricant("5W10").description
    assert "gamma_c = 1 1/s" in lubricant("5W10").description


def test_thd_oil_flash_point():
    assert lubricant("10W30 THD").flash_point == 230.0


@pytest.mark.parametrize("spelling", ["10W30", "10w30", "SAE 10W-30", " sae 10w30 "])
def test_lookup_ignores_case_prefix_and_hyphen(spelling):
    assert lubricant(spelling) is LUBRICANTS["10W30"]


def test_unknown_lubricant_lists_names():
    with pytest.raises(ValueError, match="unknown lubricant 'unknown'") as info:
        lubricant("unknown")
    for name in LUBRICANTS:
        assert repr(name) in str(info.value)


QUANTITIES_SI = {
    "density": "875 kg/m^3",
    "specific_heat": "1901 J/(kg*K)",
    "conductivity": "0.12 W/(m*K)",
    "reference_viscosity": "6.39 cP",
    "reference_temperature": "120 degC",
    "viscosity_coefficient": "0.03 1/K",
    "infinite_shear_viscosity": "2 mPa*s",
    "critical_shear_rate": "1.58e5 1/s",
    "flash_point": "230 degC",
}
QUANTITIES_OTHER = {
    "density": "0.875 g/cm^3",
    "specific_heat": "1.901 kJ/(kg*degC)",
    "conductivity": "0.12 W/(m*degC)",
    "reference_viscosity": "0.00639 Pa*s",
    "reference_temperature": "248 degF",
    "viscosity_coefficient": "0.0166666666666667 1/delta_degF",
    "infinite_shear_viscosity": "0.02 P",
    "critical_shear_rate": "9.48e6 1/min",
    "flash_point": "503.15 K",
}


def test_units_of_input_do_not_change_the_oil():
    si = Lubricant.from_text(name="x", **QUANTITIES_SI)
    other = Lubricant.from_text(name="x", **QUANTITIES_OTHER)
    t = np.linspace(40.0, 220.0, 10)
    gamma = np.logspace(2, 8, 10)
    # Unit conversion factors are exact decimals except degF (5/9), given to 15
    # digits: agreement to 1e-12 relative.
    np.testing.assert_allclose(other.viscosity(t, gamma), si.viscosity(t, gamma), rtol=1e-12)
    for field in QUANTITIES_SI:
        assert getattr(other, field) == pytest.approx(getattr(si, field), rel=1e-12)


@pytest.mark.parametrize(
    ("changes", "message"),
    [
        ({"density": 0.0}, "density must be a positive number"),
        ({"specific_heat": -1.0}, "specific_heat must be a positive number"),
        ({"conductivity": math.nan}, "conductivity must be a positive number"),
        ({"reference_viscosity": 0.0}, "reference_viscosity must be a positive number"),
        ({"viscosity_coefficient": -0.014}, "gives viscosity_coefficient = -alpha"),
        ({"reference_temperature": math.inf}, "reference_temperature must be a finite"),
        ({"critical_shear_rate": 0.0}, "critical_shear_rate must be a positive number"),
        ({"infinite_shear_viscosity": None}, "infinite_shear_viscosity .* is needed"),
        ({"infinite_shear_viscosity": 7e-3}, "must be below reference_viscosity"),
        ({"infinite_shear_viscosity": -1e-3}, "infinite_shear_viscosity must be a non-negative"),
        ({"infinite_shear_law": "scaled"}, "infinite_shear_law must be an InfiniteShearLaw"),
        ({"flash_point": math.nan}, "flash_point must be a finite number"),
    ],
)
def test_bad_input_names_field_and_problem(changes, message):
    with pytest.raises(ValueError, match=message) as info:
        _oil(**changes)
    assert "lubricant 'test'" in str(info.value)


def test_bad_unit_is_refused():
    from turborotor.units import UnitError

    with pytest.raises(UnitError, match="not a viscosity"):
        Lubricant.from_text(name="x", **(QUANTITIES_SI | {"reference_viscosity": "6.39 m"}))


def test_newtonian_variant_by_dropping_gamma_c():
    newtonian = dataclasses.replace(CROSS_10W30, critical_shear_rate=None)
    assert newtonian.viscosity(140.0, 1e8) == pytest.approx(
        CROSS_10W30.low_shear_viscosity(140.0), rel=ROUNDOFF
    )
