"""Minimum film thickness and the rub flag: exact values, never a NaN."""

import numpy as np
import pytest
import xarray as xr
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from turborotor.signal import (
    DEFAULT_RUB_FRACTION,
    eccentricity_ratio,
    min_film_from_eccentricity,
    min_film_from_thickness,
    rub_detection,
    rub_flag,
)

C = 10e-6  # a 10 um clearance


def test_min_film_of_a_known_orbit():
    # a circular orbit of radius 0.6 c about an offset 0.3 c: eps_max = 0.9 exactly at
    # the sample where both align, h_min = 0.1 c
    th = 2 * np.pi * np.arange(64) / 64
    dx, dy = 0.3 * C + 0.6 * C * np.cos(th), 0.6 * C * np.sin(th)
    eps = eccentricity_ratio(dx, dy, C)
    assert eps.max() == pytest.approx(0.9, rel=1e-12)
    assert min_film_from_eccentricity(eps, C) == pytest.approx(0.1 * C, rel=1e-10)


@pytest.mark.parametrize(
    ("eps_max", "h_min", "rub"),
    [(0.5, 0.5 * C, False), (0.96, 0.04 * C, True), (1.0, 0.0, True), (1.7, 0.0, True)],
)
def test_rub_flag_and_wall_contact(eps_max, h_min, rub):
    # an eccentricity ratio at or beyond the wall is h_min = 0 and a rub, not a NaN
    eps = np.array([0.1, eps_max, 0.2])
    h = min_film_from_eccentricity(eps, C)
    assert np.isfinite(h)
    assert h == pytest.approx(h_min, abs=1e-18)
    assert bool(rub_flag(h, C)) is rub


def test_threshold_and_default_fraction():
    assert DEFAULT_RUB_FRACTION == 0.05
    assert not rub_flag(0.05 * C, C)  # strictly below the fraction is a rub
    assert rub_flag(0.0499 * C, C)
    assert not rub_flag(0.0499 * C, C, fraction=0.04)


def test_film_thickness_input():
    h = np.array([[3e-6, 1e-6, 2e-6], [5e-6, -0.2e-6, 4e-6]])  # a negative gap: contact
    np.testing.assert_array_equal(min_film_from_thickness(h), [1e-6, 0.0])


def test_non_finite_history_is_refused():
    with pytest.raises(ValueError, match="non-finite"):
        min_film_from_eccentricity(np.array([0.2, np.nan]), C)
    with pytest.raises(ValueError, match="positive"):
        min_film_from_eccentricity(np.array([0.2]), 0.0)


def test_rub_detection_per_speed_and_film():
    # 3 speeds x 2 films (inner, outer clearances), the 3rd speed's inner film at
    # eps = 1.2 (through the wall): min_film 0 and a rub there only
    eps = np.zeros((3, 2, 50))
    eps[..., :] = np.linspace(0.0, 1.0, 50)
    peak = np.array([[0.5, 0.3], [0.8, 0.6], [1.2, 0.9]])
    eps *= peak[..., None]
    clearance = xr.DataArray([10e-6, 50e-6], dims="film", coords={"film": ["inner", "outer"]})
    hist = xr.DataArray(
        eps,
        dims=("speed", "film", "time"),
        coords={"speed": [30e3, 60e3, 90e3], "film": ["inner", "outer"]},
    )
    out = rub_detection(clearance, eccentricity=hist)
    expect = clearance.values * (1 - np.minimum(peak, 1.0))
    np.testing.assert_allclose(out["min_film"].transpose("speed", "film").values, expect)
    assert out["rub"].transpose("speed", "film").values.tolist() == [
        [False, False],
        [False, False],
        [True, False],
    ]
    assert np.isfinite(out["min_film"]).all()
    assert out["min_film"].attrs["units"] == "m"
    # the same from thickness histories
    thick = rub_detection(clearance, film_thickness=clearance * (1 - hist))
    np.testing.assert_allclose(
        thick["min_film"].transpose("speed", "film").values, expect, rtol=0, atol=1e-20
    )
    with pytest.raises(ValueError, match="exactly one"):
        rub_detection(clearance)


@settings(max_examples=60, deadline=None)
@given(
    eps=arrays(np.float64, (4, 16), elements=st.floats(0.0, 5.0)),
    c=st.floats(1e-7, 1e-3),
    fraction=st.floats(0.001, 0.5),
)
def test_rub_is_always_finite_and_consistent(eps, c, fraction):
    # h_min in [0, c], finite for any eps >= 0, and a rub exactly when
    # eps_max > 1 - fraction (up to the rounding of c (1 - eps))
    h = min_film_from_eccentricity(eps, c)
    assert np.all(np.isfinite(h))
    assert np.all((h >= 0.0) & (h <= c))
    rub = rub_flag(h, c, fraction)
    margin = np.abs(eps.max(axis=-1) - (1 - fraction)) > 1e-12
    np.testing.assert_array_equal(rub[margin], (eps.max(axis=-1) > 1 - fraction)[margin])
