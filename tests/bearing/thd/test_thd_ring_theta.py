"""A ring with theta cells of its own (``THDSettings.ring_theta_cells``).

The ring's theta cells then straddle film cells and the thrust pad edges; the maps
(tested in ``test_thd_layout.py``) must still hand the ring exactly the heat the films
and the pads give, so every energy balance closes as on the films' theta cells.
"""

from __future__ import annotations

import pytest

from turborotor.bearing.film import FilmGrid
from turborotor.bearing.thd import THDSettings, rpm_to_rad_s, solve_operating_point
from turborotor.bearing.thd.layout import build_layout

# The criterion of test_thd_energy.py: every balance below 0.5 % of the total energy flow.
SHARE = 5e-3
# Films 108 x 20 / 108 x 18; 50 ring theta cells (7.2 deg: not a divisor of the films'
# 108, and the pads' trailing edges at 70 deg + k 90 deg fall inside ring cells).
SETTINGS = THDSettings(
    inner_grid=FilmGrid(108, 20), outer_grid=FilmGrid(108, 18), ring_theta_cells=50
)


@pytest.fixture(scope="module")
def solved(case_a_inputs):
    system, oil, conditions = case_a_inputs
    return solve_operating_point(system, oil, conditions, rpm_to_rad_s(240e3), settings=SETTINGS)


def test_converges_on_its_own_theta_cells(solved):
    ds, state = solved
    assert ds.attrs["converged"], ds.attrs["status"]
    assert ds.attrs["residual_heat"] <= SETTINGS.heat_tol
    assert ds.sizes["theta"] == 108
    assert ds.sizes["theta_ring"] == 50
    assert ds["ring_temperature"].dims == ("speed", "r", "theta_ring", "z_ring")
    assert ds["ring_bore_temperature_map"].dims == ("speed", "theta_ring", "z_ring")
    assert ds["ring_face_temperature_map"].dims == ("speed", "bearing", "r", "theta_ring")
    assert ds["inner_temperature_map"].dims == ("speed", "bearing", "theta", "z_inner")
    assert state.surfaces.bore.shape == (50, ds.sizes["z_ring"])


def test_every_balance_closes(solved):
    ds, _ = solved
    total = float(ds["total_energy_flow"].sum())
    residuals = ds["balance_residual"].isel(speed=0)
    for label, value in zip(residuals["balance"].values, residuals.values, strict=True):
        assert abs(value) < SHARE * total, f"{label}: residual {value:.3g} W of {total:.1f} W"


def test_ring_takes_each_films_and_pads_heat(solved, case_a_inputs, check_ring_film_heat):
    """The heat into the ring under each film and through each pad face is what the film
    or the pads give it, to the iteration's heat tolerance, though the cells do not line
    up in theta."""
    ds, state = solved
    system, _, conditions = case_a_inputs
    layout = build_layout(system, conditions, SETTINGS)
    check_ring_film_heat(ds, state, layout, SETTINGS)
    total = float(ds["total_energy_flow"].sum())
    ring = state.ring
    for b, bs in zip(layout.bearings, state.bearings, strict=True):
        face = ring.face_min_heat_total if b.face == "face_min" else ring.face_max_heat_total
        given = bs.thrust.energy.heat_to_ring
        assert abs(face - given) <= SETTINGS.heat_tol * total, (b.name, face, given)
        assert abs(given) > 10 * SETTINGS.heat_tol * total


def test_warm_start_needs_the_same_ring_grid(solved, case_a_inputs):
    ds, _ = solved
    system, oil, conditions = case_a_inputs
    warm, _ = solve_operating_point(
        system, oil, conditions, rpm_to_rad_s(240e3), settings=SETTINGS, initial=ds
    )
    assert warm.attrs["converged"]
    assert int(warm["iterations"][0]) < int(ds["iterations"][0])
    other = THDSettings(
        inner_grid=FilmGrid(108, 20), outer_grid=FilmGrid(108, 18), ring_theta_cells=54
    )
    with pytest.raises(ValueError, match="ring grid"):
        solve_operating_point(
            system, oil, conditions, rpm_to_rad_s(240e3), settings=other, initial=ds
        )
