"""Grid and geometry inputs: cell selection of grooves and the errors bad input raises."""

import math

import numpy as np
import pytest

from turborotor.bearing.film import Cavitation, FilmGeometry, FilmGrid, Groove, solve_film
from turborotor.bearing.film.geometry import groove_map

R, C_R, L = 0.01, 20e-6, 0.008


def _geometry(**kwargs):
    return FilmGeometry(radius=R, length=L, clearance=C_R, **kwargs)


def _solve(geometry=None, **kwargs):
    args = {
        "viscosity": 0.01,
        "omega_journal": 100.0,
        "eccentricity": (5e-6, 0.0),
        "cavitation": Cavitation.SWIFT_STIEBER,
        "grid": FilmGrid(12, 4),
    }
    args.update(kwargs)
    return solve_film(geometry or _geometry(), **args)


def test_grid_centres_and_faces():
    grid = FilmGrid(8, 4)
    assert np.allclose(grid.theta(), (np.arange(8) + 0.5) * math.pi / 4)
    assert np.allclose(grid.theta_faces(), np.arange(8) * math.pi / 4)
    assert np.allclose(grid.z(2.0), [0.25, 0.75, 1.25, 1.75])
    assert np.allclose(grid.z_faces(2.0), [0, 0.5, 1, 1.5, 2])
    assert FilmGrid(72, 16) == FilmGrid(n_theta=72, n_z=16)


@pytest.mark.parametrize(
    ("groove", "cells"),
    [
        # a region that holds centres takes exactly those
        (Groove(theta_start=0.0, theta_end=math.pi / 2, z_start=0, z_end=L, pressure=0), [0, 1]),
        # wrapping through theta = 0, written either way
        (Groove(theta_start=-0.5, theta_end=0.5, z_start=0, z_end=L, pressure=0), [0, 7]),
        (
            Groove(theta_start=2 * math.pi - 0.5, theta_end=0.5, z_start=0, z_end=L, pressure=0),
            [0, 7],
        ),
        # a line through a centre takes that cell, a line on a face both neighbours
        (
            Groove(theta_start=math.pi / 8, theta_end=math.pi / 8, z_start=0, z_end=L, pressure=0),
            [0],
        ),
        (
            Groove(theta_start=math.pi / 4, theta_end=math.pi / 4, z_start=0, z_end=L, pressure=0),
            [0, 1],
        ),
        # the full circumference
        (
            Groove(theta_start=0.0, theta_end=2 * math.pi, z_start=0, z_end=L, pressure=0),
            list(range(8)),
        ),
    ],
)
def test_groove_theta_cells(groove, cells):
    assert sorted(groove.theta_cells(FilmGrid(8, 4))) == cells


def test_supply_plane_at_mid_length_takes_the_two_cells_beside_it():
    plane = Groove(theta_start=0, theta_end=2 * math.pi, z_start=L / 2, z_end=L / 2, pressure=1)
    owner = groove_map(_geometry(grooves=(plane,)), FilmGrid(8, 4))
    assert np.all(owner[:, [1, 2]] == 0)
    assert np.all(owner[:, [0, 3]] == -1)


def test_overlapping_grooves_are_refused():
    a = Groove(theta_start=0.0, theta_end=1.0, z_start=0, z_end=L, pressure=0)
    b = Groove(theta_start=0.5, theta_end=1.5, z_start=0, z_end=L, pressure=0)
    with pytest.raises(ValueError, match=r"grooves\[0\] and grooves\[1\]"):
        groove_map(_geometry(grooves=(a, b)), FilmGrid(12, 4))


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"clearance": 0.0}, "clearance"),
        ({"clearance": -1e-6}, "clearance"),
        ({"radius": 0.0}, "radius"),
        ({"length": math.nan}, "length"),
        ({"clearance_field": np.zeros((12, 4))}, "clearance_field"),
        ({"cavitation_pressure": 1e5}, "end pressure"),
        (
            {"grooves": (Groove(theta_start=0, theta_end=1, z_start=0, z_end=2 * L, pressure=0),)},
            "grooves[0]",
        ),
    ],
)
def test_bad_geometry_names_the_field(kwargs, field):
    base = {"radius": R, "length": L, "clearance": C_R}
    base.update(kwargs)
    with pytest.raises(ValueError, match=field.replace("[", r"\[").replace("]", r"\]")):
        FilmGeometry(**base)


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"n_theta": 0}, "n_theta"),
        ({"n_theta": 2}, "n_theta"),
        ({"n_z": 0}, "n_z"),
        ({"n_z": 1.5}, "n_z"),
    ],
)
def test_bad_grid_names_the_field(kwargs, field):
    base = {"n_theta": 12, "n_z": 4}
    base.update(kwargs)
    with pytest.raises(ValueError, match=field):
        FilmGrid(**base)


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"eccentricity": (C_R, 0.0)}, "eccentricity"),
        ({"eccentricity": (0.0, -1.2 * C_R)}, "eccentricity"),
        ({"eccentricity": (math.inf, 0.0)}, "eccentricity"),
        ({"viscosity": -0.01}, "viscosity"),
        ({"viscosity": 0.0}, "viscosity"),
        ({"viscosity": np.full((3, 3), 0.01)}, "viscosity"),
        ({"omega_journal": math.nan}, "omega_journal"),
        ({"squeeze_velocity": (1.0,)}, "squeeze_velocity"),
        ({"load": (0.0, -1.0)}, "exactly one"),
        ({"cavitation": "jfo"}, "cavitation"),
    ],
)
def test_bad_solve_input_names_the_field(kwargs, field):
    with pytest.raises(ValueError, match=field):
        _solve(**kwargs)


def test_clearance_field_must_fit_the_grid_and_keep_the_film_open():
    with pytest.raises(ValueError, match="clearance_field"):
        _solve(_geometry(clearance_field=np.full((6, 4), C_R)))
    # a field thinner than |e| somewhere closes the film there
    thin = np.full((12, 4), C_R)
    thin[0, 0] = 4e-6
    with pytest.raises(ValueError, match="eccentricity"):
        _solve(_geometry(clearance_field=thin))
