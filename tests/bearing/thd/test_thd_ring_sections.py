"""A ring grid of its own in the bearing sections (``THDSettings.ring_section_cells``).

The ring cells then span several film cells and film cells straddle ring edges; the
maps between the grids (tested in ``test_thd_layout.py``) must still hand the ring
exactly the heat the films give, so every energy balance closes as on the union grid.
"""

from __future__ import annotations

import pytest

from turborotor.bearing.film import FilmGrid
from turborotor.bearing.thd import THDSettings, rpm_to_rad_s, solve_operating_point
from turborotor.bearing.thd.layout import build_layout

# The criterion of test_thd_energy.py: every balance below 0.5 % of the total energy flow.
SHARE = 5e-3
# Films 108 x 20 / 108 x 18 on ring sections of about 6 cells.
SETTINGS = THDSettings(
    inner_grid=FilmGrid(108, 20), outer_grid=FilmGrid(108, 18), ring_section_cells=6
)


@pytest.fixture(scope="module")
def solved(case_a_inputs):
    system, oil, conditions = case_a_inputs
    return solve_operating_point(system, oil, conditions, rpm_to_rad_s(240e3), settings=SETTINGS)


@pytest.fixture(scope="module")
def own(solved):
    return solved[0]


def test_converges(own):
    assert own.attrs["converged"], own.attrs["status"]
    # the films and the ring agree on every patch's heat to the iteration's tolerance
    assert own.attrs["residual_heat"] <= SETTINGS.heat_tol
    # CB: 5 cells to the inner film's end at 4.4 mm, 1 to the plane at 5 mm; TB: 2 from
    # the plane to the inner film's start (2.7 mm), 4 under it (4.3 mm); main body 6
    assert own.sizes["z_ring"] == 18


def test_every_balance_closes(own):
    total = float(own["total_energy_flow"].sum())
    residuals = own["balance_residual"].isel(speed=0)
    for label, value in zip(residuals["balance"].values, residuals.values, strict=True):
        assert abs(value) < SHARE * total, f"{label}: residual {value:.3g} W of {total:.1f} W"
    leaving = float(
        own["heat_carried_by_oil"].sum()
        + own["heat_outer_to_casing"].sum()
        + own["heat_ring_to_bath"].sum()
        + own["heat_main_body_to_bath"].sum()
    )
    assert leaving == pytest.approx(total, rel=SHARE)


def test_ring_takes_each_films_heat(solved, case_a_inputs, check_ring_film_heat):
    """The heat into the ring under each film is what the film gives it, to the
    iteration's heat tolerance (1e-4 of the total energy flow, THDSettings.heat_tol),
    though the film's cells and the ring's do not line up."""
    ds, state = solved
    system, _, conditions = case_a_inputs
    check_ring_film_heat(ds, state, build_layout(system, conditions, SETTINGS), SETTINGS)
