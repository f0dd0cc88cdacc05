"""Unit parsing at the boundary: engineering strings to SI floats."""

import math

import pytest

from turborotor.units import UnitError, parse_quantity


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
