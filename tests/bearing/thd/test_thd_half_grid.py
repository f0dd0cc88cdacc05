"""The half-grid start of a cold THD solve (:mod:`turborotor.bearing.thd.predictor`)."""

from dataclasses import replace

import numpy as np
import pytest

from turborotor.bearing.film import FilmGrid
from turborotor.bearing.thd import THDSettings, rpm_to_rad_s, solve_thd
from turborotor.bearing.thd.predictor import (
    HALF_GRID_TOLERANCES,
    _prolonged,
    half_grid_settings,
)
from turborotor.bearing.thd.results import GRID_STUDY_QUANTITIES
from turborotor.model.thd_settings import ThermalModel


def test_prolongation_is_bilinear_in_the_cell_centres():
    """Half-grid cells (n, m) -> (2n, 2m): a field linear in z is reproduced exactly
    between the outermost centres (and held beyond them); a periodic field in theta
    to second order (linear interpolation a quarter of the way between centres d
    apart: error |f"| (1/4)(3/4) d^2 / 2 = 3 d^2 / 32 for cos)."""
    n, m = 36, 7
    zc = (np.arange(m) + 0.5) / m
    zf = (np.arange(2 * m) + 0.5) / (2 * m)
    fine = _prolonged(np.tile(3.0 + 2.0 * zc, (n, 1)))
    inside = (zf >= zc[0]) & (zf <= zc[-1])
    np.testing.assert_allclose(fine[:, inside], np.tile(3.0 + 2.0 * zf[inside], (2 * n, 1)))
    np.testing.assert_allclose(fine[:, 0], 3.0 + 2.0 * zc[0])
    np.testing.assert_allclose(fine[:, -1], 3.0 + 2.0 * zc[-1])
    d = 2 * np.pi / n
    tc = (np.arange(n) + 0.5) * d
    tf = (np.arange(2 * n) + 0.5) * d / 2
    fine = _prolonged(np.tile(np.cos(tc)[:, None], (1, m)))
    error = np.abs(fine - np.cos(tf)[:, None]).max()
    assert error <= 3 * d**2 / 32


def test_half_grid_settings_apply_to_even_uniform_grids_with_a_ring_grid_of_their_own():
    half = half_grid_settings(THDSettings())
    assert half.inner_grid == FilmGrid(90, 14)
    assert half.outer_grid == FilmGrid(90, 13)
    assert not half.half_grid_start
    for name, value in HALF_GRID_TOLERANCES.items():
        assert getattr(half, name) == value
    assert half.ring_theta_cells == 40
    assert half.max_iterations == THDSettings().max_iterations
    for settings in (
        THDSettings(half_grid_start=False),
        THDSettings(ring_theta_cells=None),
        THDSettings(ring_section_cells=None),
        THDSettings(inner_grid=FilmGrid(180, 27)),
        THDSettings(inner_grid=FilmGrid(60, 12), outer_grid=FilmGrid(60, 12)),
        THDSettings(inner_grid=None),
        THDSettings(thermal_model=ThermalModel.ISOTHERMAL),
    ):
        assert half_grid_settings(settings) is None
    with pytest.raises(ValueError, match="half_grid_start"):
        THDSettings(half_grid_start=1)


def test_half_grid_start_reaches_the_cold_solution(case_a_inputs):
    """Case A at 240 krpm from the cold guess, with and without the half-grid start:
    both stop at the settings' tolerances (position 1e-3, temperature 0.02 K), so
    every grid-study quantity agrees to the iteration error, measured at up to
    7.7e-4 against tightly converged points (``docs/design/thd.md``); 2e-3 leaves
    room for the two errors to add."""
    system, oil, conditions = case_a_inputs
    speed = rpm_to_rad_s(240e3)
    settings = THDSettings()
    with_half = solve_thd(system, oil, conditions, speed, settings=settings)
    without = solve_thd(
        system, oil, conditions, speed, settings=replace(settings, half_grid_start=False)
    )
    assert with_half.attrs["converged"]
    assert without.attrs["converged"]
    assert int(with_half["half_grid_iterations"].values[0]) >= 2
    assert int(without["half_grid_iterations"].values[0]) == 0
    assert "half film grids" in with_half.attrs["status"]
    assert int(with_half["iterations"].values[0]) < int(without["iterations"].values[0])
    for name in GRID_STUDY_QUANTITIES:
        a, b = (np.asarray(ds[name].values, dtype=float) for ds in (with_half, without))
        if name[:2] in ("K_", "C_"):
            a, b = np.abs(a).max(axis=(-1, -2)), np.abs(b).max(axis=(-1, -2))
        if "temperature" in name:
            np.testing.assert_allclose(a, b, rtol=0, atol=0.05, err_msg=name)
        else:
            np.testing.assert_allclose(a, b, rtol=2e-3, err_msg=name)
