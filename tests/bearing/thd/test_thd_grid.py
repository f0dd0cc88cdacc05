"""Grid study of the coupled THD solution at the default grid (issue "Bearing THD model").

The measure is the relative change of each result when one grid is refined (the
film grids from 180 x 28 / 180 x 26 to 252 x 44 / 252 x 42, the ring from 4 to 8
radial cells, the bearing sections from 16 to 24 axial ring cells, the main body
from 6 to 12 axial cells, the ring from 40 theta cells to the films' 180, the thrust
pad from 11 x 51 to 21 x 101 nodes), and the departure of the default from the
solution on far finer film grids (252 x 68 / 252 x 34, the ring on their 252 theta
cells); temperatures are compared as rises above the supply
temperature. The issue asks for results converged to 1 %; the measured figures
are in ``docs/design/thd.md`` (largest 0.8 %).
"""

from __future__ import annotations

import numpy as np
import pytest

from turborotor.bearing.film import FilmGrid
from turborotor.bearing.thd import THDSettings, rpm_to_rad_s, solve_thd
from turborotor.bearing.thd.results import GRID_STUDY_QUANTITIES
from turborotor.bearing.thrust import ThrustGrid

T_SUP = 120.0
QUANTITIES = GRID_STUDY_QUANTITIES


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
    base = _values(solve_thd(system, oil, conditions, rpm_to_rad_s(rpm)), QUANTITIES)
    fine = _values(
        solve_thd(system, oil, conditions, rpm_to_rad_s(rpm), settings=refined), QUANTITIES
    )
    return {k: float(np.max(np.abs(base[k] - fine[k]) / np.abs(fine[k]))) for k in base}


def test_ring_and_thrust_grids(case_a_inputs):
    """Short form: the ring and thrust pad grids change no result by 1 %."""
    refined = THDSettings(ring_radial_cells=8, thrust_grid=ThrustGrid(n_r=21, n_theta=101))
    changes = _changes(case_a_inputs, 45e3, refined)
    assert max(changes.values()) < 0.01, changes


@pytest.mark.slow
@pytest.mark.parametrize("rpm", [45e3, 240e3])
@pytest.mark.parametrize(
    "refined",
    [
        THDSettings(inner_grid=FilmGrid(252, 44), outer_grid=FilmGrid(252, 42)),
        # the ring on the fine films' 252 theta cells
        THDSettings(
            inner_grid=FilmGrid(252, 68), outer_grid=FilmGrid(252, 34), ring_theta_cells=None
        ),
        THDSettings(ring_radial_cells=8),
        THDSettings(ring_section_cells=24),
        THDSettings(ring_main_body_cells=12),
        THDSettings(ring_theta_cells=None),
        THDSettings(thrust_grid=ThrustGrid(n_r=21, n_theta=101)),
    ],
    ids=["films", "fine films", "ring", "sections", "main body", "ring theta", "thrust"],
)
def test_default_grid_converged_to_one_percent(case_a_inputs, rpm, refined):
    changes = _changes(case_a_inputs, rpm, refined)
    assert max(changes.values()) < 0.01, changes
