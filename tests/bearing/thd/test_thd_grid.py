"""Grid study of the coupled THD solution at the default grid (issue "Bearing THD model").

The measure is the relative change of each result when one grid is refined (the
film grids from 108 x 12 / 108 x 10 to 180 x 20 / 180 x 18, the ring from 3 to 6
radial cells, the main body from 6 to 12 axial cells, the thrust pad from 11 x 51
to 21 x 101 nodes); temperatures are compared as rises above the supply temperature.
The numbers, and the quantities that converge at first order only, are in
``docs/design/thd.md``.
"""

from __future__ import annotations

import numpy as np
import pytest

from turborotor.bearing.film import FilmGrid
from turborotor.bearing.thd import THDSettings, rpm_to_rad_s, solve_thd
from turborotor.bearing.thrust import ThrustGrid

T_SUP = 120.0
#: converged to 1 % at the default grid under every refinement
CONVERGED = (
    "inner_temperature_mean",
    "inner_temperature_max",
    "ring_bore_temperature_mean",
    "ring_bore_temperature_max",
    "ring_outer_temperature_mean",
    "thrust_temperature_mean",
    "drag_power_inner",
    "drag_power_outer",
    "drag_power_thrust",
    "thrust_c_min",
    "heat_inner_to_ring",
    "heat_ring_to_outer",
    "heat_carried_by_oil",
    "flow_outer",
    "K_inner",
    "C_inner",
    "C_outer",
)
#: converge at first order in the film cell size (module docstring of test_first_order)
FIRST_ORDER = ("outer_temperature_mean", "inner_exit_temperature_thrust_side", "flow_inner")


def _values(ds, names) -> dict[str, np.ndarray]:
    out = {}
    for name in names:
        x = np.asarray(ds[name].values, dtype=float)
        if name[:2] in ("K_", "C_"):
            x = np.abs(x).max(axis=(-1, -2))  # the largest coefficient of each film
        if "temperature" in name:
            x = x - T_SUP
        out[name] = x.ravel()
    return out


def _changes(case_a_inputs, rpm, refined: THDSettings) -> dict[str, float]:
    system, oil, conditions = case_a_inputs
    base = _values(solve_thd(system, oil, conditions, rpm_to_rad_s(rpm)), CONVERGED)
    fine = _values(
        solve_thd(system, oil, conditions, rpm_to_rad_s(rpm), settings=refined), CONVERGED
    )
    return {k: float(np.max(np.abs(base[k] - fine[k]) / np.abs(fine[k]))) for k in base}


def test_ring_and_thrust_grids(case_a_inputs):
    """Short form: the ring and thrust pad grids change no result by 1 %."""
    refined = THDSettings(ring_radial_cells=6, thrust_grid=ThrustGrid(n_r=21, n_theta=101))
    changes = _changes(case_a_inputs, 45e3, refined)
    assert max(changes.values()) < 0.01, changes


@pytest.mark.slow
@pytest.mark.parametrize("rpm", [45e3, 240e3])
@pytest.mark.parametrize(
    "refined",
    [
        THDSettings(inner_grid=FilmGrid(180, 20), outer_grid=FilmGrid(180, 18)),
        THDSettings(ring_radial_cells=6),
        THDSettings(ring_main_body_cells=12),
        THDSettings(thrust_grid=ThrustGrid(n_r=21, n_theta=101)),
    ],
    ids=["films", "ring", "main body", "thrust"],
)
def test_default_grid_converged_to_one_percent(case_a_inputs, rpm, refined):
    changes = _changes(case_a_inputs, rpm, refined)
    assert max(changes.values()) < 0.01, changes


@pytest.mark.slow
def test_first_order(case_a_inputs):
    """Three quantities converge at first order in the axial film cell size.

    The energy transport is upwinded (first order) and the oil entering the lands
    from a groove or leaving at a film end relaxes to the walls over about 0.2 mm,
    less than two default cells; the inner film flow also carries the groove
    corners' singular pressure gradient. Successive differences between 12, 20 and
    28 axial cells then shrink by (1/20 - 1/28) / (1/12 - 1/20) = 0.43 for first
    order (0.27 for second): asserted between 0.3 and 0.65.
    """
    system, oil, conditions = case_a_inputs
    runs = []
    for n_i, n_o in ((12, 10), (20, 18), (28, 26)):
        settings = THDSettings(inner_grid=FilmGrid(108, n_i), outer_grid=FilmGrid(108, n_o))
        runs.append(
            _values(
                solve_thd(system, oil, conditions, rpm_to_rad_s(240e3), settings=settings),
                FIRST_ORDER,
            )
        )
    for name in FIRST_ORDER:
        ratio = np.abs(runs[2][name] - runs[1][name]) / np.abs(runs[1][name] - runs[0][name])
        assert np.all((ratio > 0.3) & (ratio < 0.65)), (name, ratio)
