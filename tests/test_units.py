"""Unit parsing at the boundary: engineering strings to SI floats."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from turborotor.units import (
    UnitError,
    parse_quantity,
    rad_s_to_hz,
    rad_s_to_rpm,
    rpm_to_rad_s,
)


@pytest.mark.parametrize(
    ("text", "dimension", "expected"),
    [
        ("6 mm", "length", 6e-3),
        ("7.5 um", "length", 7.5e-6),
        ("22 g", "mass", 22e-3),
        ("28 g*cm^2", "inertia", 28e-7),
        ("0.015 g*mm", "imbalance", 1.5e-8),
        ("240 krpm", "speed", 240e3 * 2 * math.pi / 60),
        ("4 kHz", "speed", 4e3 * 2 * math.pi),  # a shaft speed in Hz is revolutions per second
        ("500 rad/s", "speed", 500.0),
        ("205 GPa", "modulus", 205e9),
        ("6.39 cP", "viscosity", 6.39e-3),
        ("3 bar", "pressure", 3e5),
        ("120 degC", "temperature", 120.0),
        ("393.15 K", "temperature", 120.0),
        ("1.8e-5 1/degC", "expansion", 1.8e-5),
        ("58.1 W/(m*degC)", "conductivity", 58.1),
        ("90 deg", "angle", math.pi / 2),
        ("80 %", "dimensionless", 0.8),
    ],
)
def test_parse_quantity_to_si(text, dimension, expected):
    assert parse_quantity(text, dimension) == pytest.approx(expected, rel=1e-12)


@pytest.mark.parametrize(
    ("text", "dimension", "message"),
    [
        ("6", "length", "has no unit"),
        (6.0, "length", "has no unit"),
        ("6 kg", "length", "is not a length"),
        ("6 furlongz", "length", "unknown unit"),
        ("mm", "length", "cannot read a number"),
    ],
)
def test_bad_units_name_the_problem(text, dimension, message):
    with pytest.raises(UnitError, match=message):
        parse_quantity(text, dimension)


# -- shaft speeds: rpm <-> rad/s <-> Hz -------------------------------------------
_RPM_WRITTEN = st.builds(
    lambda mantissa, exponent: float(f"{mantissa}e{exponent}"),
    st.integers(min_value=0, max_value=10**12 - 1),
    st.integers(min_value=-9, max_value=0),
)


@given(_RPM_WRITTEN)
@settings(max_examples=500, deadline=None)
def test_rpm_written_with_up_to_12_digits_comes_back_exactly(rpm):
    # a decimal of at most 12 significant digits is the nearest 12-digit decimal to
    # the quotient rad/s / RAD_S_PER_RPM, whose error is a few units of the 16th digit
    assert rad_s_to_rpm(rpm_to_rad_s(rpm)) == rpm


@given(st.floats(min_value=1e-6, max_value=1e7))
@settings(max_examples=500, deadline=None)
def test_rad_s_to_rpm_rounds_below_the_12th_digit(speed):
    # rounding to 12 significant digits moves a value by at most half a unit in the
    # 12th digit, 5e-12 relative; the two products add a few 1e-16
    assert rpm_to_rad_s(rad_s_to_rpm(speed)) == pytest.approx(speed, rel=5.1e-12, abs=0.0)


def test_speed_conversions_keep_scalars_and_arrays():
    rpm = np.array([[0.0, 30e3], [60.0, 240e3]])
    speed = rpm_to_rad_s(rpm)
    assert speed.shape == rpm.shape
    assert np.array_equal(rad_s_to_rpm(speed), rpm)
    assert isinstance(rpm_to_rad_s(30e3), float)
    assert isinstance(rad_s_to_rpm(3e3), float)
    # a shaft speed of 60 rpm is one revolution per second
    assert rpm_to_rad_s(60.0) == pytest.approx(2 * math.pi, rel=1e-15)
    assert rad_s_to_hz(rpm_to_rad_s(60.0)) == pytest.approx(1.0, rel=1e-15)
    assert np.allclose(rad_s_to_hz(speed), rpm / 60.0, rtol=1e-15, atol=0.0)


@pytest.mark.parametrize(
    ("spellings", "dimension", "expected"),
    [
        (["240 rpm", "240 RPM", "240 Rpm", "240 rev/min", "240 r/min", "240 REV/MIN"], "speed",
         240 * 2 * math.pi / 60),
        (["240 krpm", "240 kRPM", "240 KRPM"], "speed", 240e3 * 2 * math.pi / 60),
        (["4 rps", "4 RPS", "4 rev/s", "4 r/s"], "speed", 4 * 2 * math.pi),
        (["7800 kg/m^3", "7800 kg/m3", "7800 KG/M3", "7800 kg m^-3", "7800 kg/m**3"], "density",
         7800.0),
        (["7.8 g/cm3", "7.8 g/cc"], "density", 7800.0),
        (["120 degC", "120 DEGC", "120 °C", "120 °c", "120 deg C", "120 C", "120 celsius"],
         "temperature", 120.0),
        (["90 deg", "90 DEG", "90 degrees", "90 °"], "angle", math.pi / 2),
        (["28 g*cm^2", "28 g*cm2", "28 g.cm2"], "inertia", 28e-7),
        (["1.5 N*s/m", "1.5 Ns/m", "1.5 N.s/m"], "damping", 1.5),
        (["6.39 mPa*s", "6.39 mPa.s", "6.39 mpas"], "viscosity", 6.39e-3),
        (["3 bar", "3 BAR"], "pressure", 3e5),
    ],
)  # fmt: skip
def test_common_unit_spellings_read_alike(spellings, dimension, expected):
    """Every spelling an engineer writes for one unit gives the same SI value (the
    conversion factors are exact: 2 pi / 60 per rpm, 1000 kg/m^3 per g/cm^3)."""
    for text in spellings:
        assert parse_quantity(text, dimension) == pytest.approx(expected, rel=1e-12), text


@pytest.mark.parametrize(("text", "expected"), [("7 MPa", 7e6), ("7 mPa", 7e-3)])
def test_si_prefixes_stay_case_sensitive(text, expected):
    # mega and milli differ only in case: no alias may fold them together
    assert parse_quantity(text, "pressure") == pytest.approx(expected, rel=1e-12)


# -- the own unit table against pint ----------------------------------------------
@pytest.mark.parametrize(
    ("unit", "dimension"),
    [
        ("mm", "length"),
        ("um", "length"),
        ("µm", "length"),
        ("in", "length"),
        ("g", "mass"),
        ("lb", "mass"),
        ("g*cm^2", "inertia"),
        ("kg*m**2", "inertia"),
        ("g*mm", "imbalance"),
        ("kg/m^3", "density"),
        ("GPa", "modulus"),
        ("psi", "pressure"),
        ("bar", "pressure"),
        ("MN/m", "stiffness"),
        ("N/um", "stiffness"),
        ("N*s/m", "damping"),
        ("N s/mm", "damping"),
        ("cP", "viscosity"),
        ("mPa*s", "viscosity"),
        ("W/(m*K)", "conductivity"),
        ("W/(m*degC)", "conductivity"),
        ("J/(kg*K)", "specific_heat"),
        ("1/K", "expansion"),
        ("1/degC", "expansion"),
        ("W/(m^2*K)", "heat_transfer"),
        ("W/m^2/K", "heat_transfer"),
        ("kW", "power"),
        ("mm/s", "velocity"),
        ("m/s^2", "acceleration"),
        ("1/s", "shear_rate"),
        ("l/min", "flow"),
        ("ms", "time"),
        ("min", "time"),
        ("kHz", "frequency"),
        ("deg", "angle"),
        ("lbf", "force"),
    ],
)
def test_unit_table_agrees_with_pint(unit, dimension):
    # pint's definitions are the reference; 1e-15: one rounding in each of the factors
    from turborotor.units import SI_UNITS, registry

    ureg = registry()
    expected = ureg.Quantity(3.7, unit).to(SI_UNITS[dimension]).magnitude
    assert parse_quantity(f"3.7 {unit}", dimension) == pytest.approx(expected, rel=1e-15)


@pytest.mark.parametrize(
    ("text", "hz"),
    [
        ("59760 rpm", 996.0),  # a frequency written as a rotation rate: rev/s, not 2 pi rev/s
        ("59.76 krpm", 996.0),
        ("996 rps", 996.0),
        ("6258.05256570 rad/s", 6258.05256570 / (2 * math.pi)),
        ("996 Hz", 996.0),
    ],
)
def test_frequencies_written_as_rotation_rates_are_revolutions_per_second(text, hz):
    assert parse_quantity(text, "frequency") == pytest.approx(hz, rel=1e-14)


def test_temperatures_and_steps():
    assert parse_quantity("0 K", "temperature") == -273.15
    assert parse_quantity("120 °C", "temperature") == 120.0
    assert parse_quantity("5 degC", "temperature_difference") == 5.0
    # degF goes to pint (not in the table's temperature spellings): 212 degF is 100 degC
    assert parse_quantity("212 degF", "temperature") == pytest.approx(100.0, rel=1e-12)


@pytest.mark.parametrize("unit", ["kg/m3", "cm2", "g*cm2"])
def test_a_name_followed_by_digits_is_not_a_product_with_a_number(unit):
    # "kg/m3" must not become kg/m * 3 (a wrong dimension, or a factor 3 off): the
    # table leaves such spellings to pint
    from turborotor.unit_table import parse_unit

    assert parse_unit(unit) is None


@pytest.mark.parametrize(
    ("text", "dimension", "suggestion"),
    [("6 mmm", "length", "'mm'"), ("3 kNN", "force", "'kN'"), ("2 barr", "pressure", "'bar'")],
)
def test_a_misspelt_unit_is_refused_with_a_did_you_mean_without_pint(text, dimension, suggestion):
    # a fresh interpreter: pint must not be imported to refuse a spelling that
    # neither the own table nor pint's definitions hold (a refusal stays fast)
    import subprocess
    import sys

    code = (
        "import sys\n"
        "from turborotor.units import UnitError, parse_quantity\n"
        "try:\n"
        f"    parse_quantity({text!r}, {dimension!r})\n"
        "except UnitError as exc:\n"
        "    print(exc)\n"
        "print('pint' in sys.modules)\n"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    message, pint_imported = done.stdout.strip().splitlines()
    assert message.startswith(f"unknown unit {text.split()[1]!r}")
    assert f"did you mean {suggestion}" in message
    assert pint_imported == "False"


@pytest.mark.parametrize(("text", "dimension"), [("5 mbar", "pressure"), ("1 kgf", "force")])
def test_units_only_pint_knows_are_still_read(text, dimension):
    # kgf is not in the own table: pint still decides it (9.80665 N, its definition)
    expected = {"5 mbar": 500.0, "1 kgf": 9.80665}[text]
    assert parse_quantity(text, dimension) == pytest.approx(expected, rel=1e-12)
