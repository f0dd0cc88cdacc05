"""Bad input to the THD solution stops it with a message that names the problem."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from turborotor.bearing.film import FilmGrid
from turborotor.bearing.thd import THDSettings, rpm_to_rad_s, solve_thd
from turborotor.bearing.thermal.growth import ClearanceClosedError
from turborotor.model.bearing import BearingGeometry
from turborotor.model.lubricant import lubricant

SPEED = rpm_to_rad_s(100e3)


def test_clearance_closed_by_thermal_growth(case_a_inputs):
    """A 3 um cold outer clearance: the brass ring outgrows the cast-iron casing bore.

    At the supply temperature (120 degC) the casing bore grows 5.5 mm x 1.25e-5 x
    100 = 6.9 um and the ring outside, at about 145 degC, 5.46 mm x 1.8e-5 x 125 =
    12.3 um: the clearance closes by 5.4 um, more than it has.
    """
    system, oil, conditions = case_a_inputs
    tight = dataclasses.replace(system, casing_bore=system.ring_outer_diameter + 6e-6)
    with pytest.raises(ClearanceClosedError, match=r"bearing (TB|CB) .*outer clearance closes"):
        solve_thd(tight, oil, conditions, SPEED)


def test_unknown_oil(case_a_inputs):
    system, _, conditions = case_a_inputs
    with pytest.raises(ValueError, match="unknown lubricant 'SAE 99W99'"):
        solve_thd(system, lubricant("SAE 99W99"), conditions, SPEED)
    with pytest.raises(ValueError, match="oil must be a Lubricant"):
        solve_thd(system, "10W30", conditions, SPEED)


@pytest.mark.parametrize("speed", [0.0, -10.0, math.nan, math.inf])
def test_speed_must_be_positive(case_a_inputs, speed):
    system, oil, conditions = case_a_inputs
    with pytest.raises(ValueError, match="speed must be a positive shaft speed in rad/s"):
        solve_thd(system, oil, conditions, speed)


def test_bearings_must_be_tb_and_cb(case_a_inputs):
    system, oil, conditions = case_a_inputs
    renamed = dataclasses.replace(
        system,
        bearings=tuple(
            dataclasses.replace(b, name=n) for b, n in zip(system.bearings, "AB", strict=True)
        ),
    )
    with pytest.raises(ValueError, match="exactly the bearings 'TB'"):
        solve_thd(renamed, oil, conditions, SPEED)


def test_overlapping_sections(case_a_inputs):
    """Inner and outer films each fit on the ring, but the longer film of each bearing
    together exceed it: the sections would overlap."""
    system, oil, conditions = case_a_inputs
    cb = BearingGeometry(
        name="CB", inner_length=6e-3, outer_length=2e-3, specific_load=2e3, shaft_theta=0.13
    )
    tb = BearingGeometry(
        name="TB", inner_length=2e-3, outer_length=6e-3, specific_load=36e3, shaft_theta=0.16
    )
    short = dataclasses.replace(system, bearings=(tb, cb), ring_length=10e-3)
    with pytest.raises(ValueError, match=r"sections? .*overlap"):
        solve_thd(short, oil, conditions, SPEED)


def test_settings_are_checked():
    with pytest.raises(ValueError, match=r"inner_grid\.n_theta .* must be equal"):
        THDSettings(inner_grid=FilmGrid(108, 12), outer_grid=FilmGrid(72, 10))
    with pytest.raises(ValueError, match="relaxation must lie in"):
        THDSettings(relaxation=0.0)
    with pytest.raises(ValueError, match="temperature_tol must be a positive number"):
        THDSettings(temperature_tol=-1.0)
    with pytest.raises(ValueError, match="insulation_ramp"):
        THDSettings(insulation_ramp=1.5)


@pytest.mark.parametrize("bad", [0, -3, 4.0, True, "6"])
def test_ring_section_cells_are_checked(bad):
    with pytest.raises(ValueError, match=r"ring_section_cells must be an integer >= 1 or None"):
        THDSettings(ring_section_cells=bad)


@pytest.mark.parametrize("bad", [0, -3, 4.0, True, "6"])
def test_ring_theta_cells_are_checked(bad):
    with pytest.raises(ValueError, match=r"ring_theta_cells must be an integer >= 1 or None"):
        THDSettings(ring_theta_cells=bad)


def test_ring_theta_cells_default_and_accepted():
    assert THDSettings().ring_theta_cells == 40
    assert THDSettings().ring_n_theta == 40
    assert THDSettings(ring_theta_cells=None).ring_n_theta == 180
    assert (
        THDSettings(
            ring_theta_cells=None, film_theta_cells=120, inner_grid=None, outer_grid=None
        ).ring_n_theta
        == 120
    )
    assert THDSettings(ring_theta_cells=50).ring_n_theta == 50
    assert THDSettings(ring_theta_cells=1).ring_n_theta == 1


def test_ring_section_cells_default_and_accepted():
    assert THDSettings().ring_section_cells == 16
    assert THDSettings(ring_section_cells=1).ring_section_cells == 1
    assert THDSettings(ring_section_cells=None).ring_section_cells is None


def test_cavitation_above_ambient(case_a_inputs):
    system, oil, conditions = case_a_inputs
    with pytest.raises(ValueError, match=r"cavitation_pressure .* lies above the ambient"):
        solve_thd(system, oil, conditions, SPEED, settings=THDSettings(cavitation_pressure=1e3))


def test_groove_lengths_are_fractions():
    with pytest.raises(ValueError, match="inner_groove_length is a fraction"):
        BearingGeometry(
            name="TB",
            inner_length=4e-3,
            outer_length=6e-3,
            specific_load=1e3,
            shaft_theta=0.1,
            inner_groove_length=1.2,
        )


def test_initial_state_of_other_grids(case_a_inputs):
    from turborotor.bearing.thd import solve_operating_point

    system, oil, conditions = case_a_inputs
    coarse = THDSettings(inner_grid=FilmGrid(72, 8), outer_grid=FilmGrid(72, 8))
    _, state = solve_operating_point(system, oil, conditions, SPEED, settings=coarse)
    with pytest.raises(ValueError, match="other grids"):
        solve_thd(system, oil, conditions, SPEED, initial=state)


def test_film_grids_are_graded_at_the_groove_edges(case_a_inputs):
    """Without explicit grids every film's grid is uniform within its lands and its groove
    span, the breaks at that film's groove edges; an explicit grid takes precedence (the
    default: uniform grids)."""
    from turborotor.bearing.thd.layout import build_layout

    system, _, conditions = case_a_inputs
    assert THDSettings().inner_grid == FilmGrid(180, 28)
    assert THDSettings().outer_grid == FilmGrid(180, 26)
    settings = THDSettings(inner_grid=None, outer_grid=None)
    layout = build_layout(system, conditions, settings)
    for b, geometry in zip(layout.bearings, system.bearings, strict=True):
        for film, fraction, cells in (
            (b.inner, geometry.inner_groove_length, settings.inner_axial_cells),
            (b.outer, geometry.outer_groove_length, settings.outer_axial_cells),
        ):
            faces = np.array(film.grid.z_fractions)
            assert film.grid.n_theta == settings.film_theta_cells
            assert film.grid.n_z == sum(cells)
            # the groove edges are faces, cells[0] and cells[0] + cells[1] from the start
            assert faces[cells[0]] == pytest.approx(0.5 * (1 - fraction), rel=1e-14)
            assert faces[cells[0] + cells[1]] == pytest.approx(0.5 * (1 + fraction), rel=1e-14)
            dz = film.dz()
            assert float(dz.sum()) == pytest.approx(film.length, rel=1e-14)
            for groove in film.template.grooves:
                assert np.min(np.abs(film.grid.z_faces(film.length) - groove.z_start)) < 1e-15
    explicit = THDSettings(outer_grid=None, inner_axial_cells=(2, 2, 2))
    assert explicit.film_grid("inner", 0.75) == FilmGrid(180, 28)
    assert explicit.film_grid("outer", 0.5).n_z == sum(explicit.outer_axial_cells)
    # a groove over the whole film leaves one uniform segment
    assert settings.film_grid("inner", 1.0) == FilmGrid(180, sum(settings.inner_axial_cells))


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"inner_axial_cells": (6, 6)}, "three cell counts"),
        ({"outer_axial_cells": (6, 0, 6)}, "integers >= 1"),
        ({"outer_axial_cells": (6, 2.5, 6)}, "integers >= 1"),
        ({"inner_axial_cells": "666"}, "three cell counts"),
        ({"film_theta_cells": 2}, "film_theta_cells must be an integer >= 3"),
        (
            {"inner_grid": FilmGrid(108, 12), "outer_grid": None},
            r"inner_grid\.n_theta \(108\) and film_theta_cells",
        ),
        ({"outer_grid": (180, 26)}, "outer_grid must be a FilmGrid or None"),
    ],
)
def test_film_grid_settings_are_checked(kwargs, message):
    with pytest.raises(ValueError, match=message):
        THDSettings(**kwargs)


def test_explicit_grids_bring_their_theta_cells():
    settings = THDSettings(inner_grid=FilmGrid(108, 20), outer_grid=FilmGrid(108, 18))
    assert settings.n_theta == 108
    one = THDSettings(inner_grid=FilmGrid(120, 20), outer_grid=None, film_theta_cells=120)
    assert one.n_theta == 120
    assert THDSettings(inner_axial_cells=[4, 4, 4]).inner_axial_cells == (4, 4, 4)
