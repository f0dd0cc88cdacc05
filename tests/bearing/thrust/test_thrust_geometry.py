"""Thrust pad geometry: Case A derived quantities, exact film integrals, bad input."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from scipy.integrate import quad

from turborotor.bearing.thrust import EdgeCondition, ThrustGrid, ThrustPadGeometry


def test_case_a_taper_height_and_area(case_a):
    # spec 05 note: delta = alpha R_m beta_T = 0.040 mm, A_pad = 12.7 mm^2, both printed to
    # two and three digits: tolerances are half a unit of the last printed digit
    assert case_a.taper_height == pytest.approx(0.040e-3, abs=0.0005e-3)
    assert case_a.pad_area == pytest.approx(12.7e-6, abs=0.05e-6)
    assert case_a.taper_arc == pytest.approx(math.radians(54.6))


def test_taper_height_and_angle_give_the_same_pad(case_a, case_a_fields):
    from_height = ThrustPadGeometry(**case_a_fields, taper_height=case_a.taper_height)
    assert from_height.taper_angle == pytest.approx(case_a.taper_angle, rel=1e-14)
    both = ThrustPadGeometry(
        **case_a_fields, taper_angle=case_a.taper_angle, taper_height=case_a.taper_height
    )
    assert both == case_a


def test_film_shape(case_a):
    c = 10e-6
    theta = np.array([0.0, case_a.taper_arc, case_a.pad_arc])
    h = case_a.film(theta, c)
    assert h[0] == pytest.approx(c + case_a.taper_height, rel=1e-14)
    assert h[1] == h[2] == c


@pytest.mark.parametrize("power", [3, -1])
@pytest.mark.parametrize(("a", "b"), [(0.0, 0.3), (0.5, 1.2), (0.9, 0.96), (0.0, 1.2217)])
def test_film_integrals_match_quadrature(case_a, power, a, b):
    c = 10e-6
    exact = case_a.film_integral(np.array(a), np.array(b), c, power)
    numeric, _ = quad(
        lambda t: float(case_a.film(t, c)) ** power, a, b, points=[case_a.taper_arc], epsabs=0
    )
    # adaptive quadrature of a polynomial / rational function: agrees to ~1e-14
    assert float(exact) == pytest.approx(numeric, rel=1e-11)


def test_film_integral_of_a_flat_pad_has_no_cancellation(case_a_fields):
    flat = ThrustPadGeometry(**case_a_fields, taper_height=1e-18)
    c = 10e-6
    got = flat.film_integral(np.array(0.0), np.array(flat.pad_arc), c, -1)
    assert float(got) == pytest.approx(flat.pad_arc / c, rel=1e-12)


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"inner_radius": 6e-3}, "inner_radius"),
        ({"inner_radius": 5.46e-3}, "inner_radius"),
        ({"taper_fraction": 1.1}, "beta_T > beta"),
        ({"taper_fraction": 0.0}, "taper_fraction"),
        ({"pad_arc": math.radians(100.0)}, "overlap"),
        ({"n_pads": 0}, "n_pads"),
        ({"outer_radius": -1.0}, "outer_radius"),
    ],
)
def test_bad_geometry_names_the_field(case_a_fields, change, message):
    with pytest.raises(ValueError, match=message):
        ThrustPadGeometry(**{**case_a_fields, **change}, taper_height=40e-6)


def test_taper_inputs_must_be_given_and_agree(case_a_fields):
    with pytest.raises(ValueError, match="taper_angle"):
        ThrustPadGeometry(**case_a_fields)
    with pytest.raises(ValueError, match="disagree"):
        ThrustPadGeometry(**case_a_fields, taper_angle=math.radians(0.57), taper_height=0.40e-3)
    with pytest.raises(ValueError, match="taper_angle"):
        ThrustPadGeometry(**case_a_fields, taper_angle=2.0)


def test_edge_condition_must_be_the_enum(case_a_fields):
    with pytest.raises(ValueError, match="inner_edge"):
        ThrustPadGeometry(**case_a_fields, taper_height=40e-6, inner_edge="supply")


def test_negative_taper_that_gives_a_negative_film_is_rejected(case_a_fields):
    diverging = ThrustPadGeometry(**case_a_fields, taper_height=-20e-6)
    diverging.check_film(25e-6)  # film 5 um at the leading edge: allowed
    with pytest.raises(ValueError, match="non-positive film"):
        diverging.check_film(10e-6)


@pytest.mark.parametrize("c_min", [0.0, -1e-6, math.nan])
def test_c_min_must_be_positive(case_a, c_min):
    with pytest.raises(ValueError, match="c_min"):
        case_a.check_film(c_min)


@pytest.mark.parametrize("n", [2, 2.5, True])
def test_grid_validation(n):
    with pytest.raises(ValueError, match="n_r"):
        ThrustGrid(n_r=n)


def test_geometry_is_frozen(case_a):
    with pytest.raises(dataclasses.FrozenInstanceError):
        case_a.n_pads = 3
    assert case_a.inner_edge is EdgeCondition.AMBIENT
