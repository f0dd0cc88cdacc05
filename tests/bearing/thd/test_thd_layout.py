"""Film and ring grids, their maps, and the grooves placed on cell centres."""

from __future__ import annotations

import math

import numpy as np
import pytest

from turborotor.bearing.film import FilmGeometry, FilmGrid, Groove, solve_film
from turborotor.bearing.thd import THDSettings
from turborotor.bearing.thd.grooves import land_dissipation, land_fraction, snap
from turborotor.bearing.thd.layout import build_layout


@pytest.fixture(scope="module")
def layout(case_a_inputs):
    system, _, conditions = case_a_inputs
    return build_layout(system, conditions, THDSettings())


def test_ring_edges_contain_every_film_cell_edge(layout):
    """Film fields map onto ring surface cells by index: no ring cell straddles a film cell."""
    edges = layout.ring_grid.z_edges
    for b in layout.bearings:
        for film in (b.inner, b.outer):
            for z in film.z_start + film.grid.z_faces(film.length):
                assert np.min(np.abs(edges - z)) < 1e-12, (film.label, z)
            np.testing.assert_allclose(film.weights.sum(axis=0), 1.0, rtol=1e-12)
            assert np.all(np.count_nonzero(film.weights, axis=1) == 1)


def test_maps_conserve_heat_and_keep_fields(layout):
    rng = np.random.default_rng(1)
    for b in layout.bearings:
        for film in (b.inner, b.outer):
            totals = rng.normal(size=film.grid.shape)
            spread = film.spread(totals)
            # summed back per film cell, the heat is what the film gave (round-off)
            np.testing.assert_allclose(spread @ (film.weights > 0), totals, rtol=1e-12)
            field = rng.normal(size=film.grid.shape)
            surface = np.zeros((layout.ring_grid.n_theta, layout.ring_grid.n_z))
            surface[:, film.cells] = film.to_ring(field)
            np.testing.assert_allclose(film.to_film(surface), field, rtol=1e-12)


def test_sections_and_bath(layout):
    grid = layout.ring_grid
    tb, cb = layout.bearing("TB"), layout.bearing("CB")
    assert cb.plane == pytest.approx(5.0e-3)
    assert tb.plane == pytest.approx(27.48e-3 - 7.0e-3)
    assert grid.z_edges[cb.section.stop] == pytest.approx(cb.plane)
    assert grid.z_edges[tb.section.start] == pytest.approx(tb.plane)
    # the TB bore from 20.48 to 23.18 mm (outer film 7 mm, inner 4.3 mm) is bathed
    z = grid.z
    assert np.all(layout.bore_bathed[(z > 20.48e-3) & (z < 23.18e-3)])
    assert not np.any(layout.bore_bathed[z > 23.18e-3])
    # pads cover 4 x 70 deg of the face
    assert layout.pads.sum() * grid.dtheta == pytest.approx(math.radians(280.0))
    assert layout.ring_weight == pytest.approx(
        8500 * 9.80665 * math.pi * (5.46e-3**2 - 3.0075e-3**2) * 27.48e-3
    )


@pytest.mark.parametrize(
    ("start", "end", "step"),
    [(0.6109, 0.9599, 2 * math.pi / 108), (3.49, 5.93, 2 * math.pi / 108), (0.5, 3.5, 0.25)],
)
def test_snap_puts_edges_on_centres(start, end, step):
    s, e = snap(start, end, step)
    assert ((s / step) - 0.5) % 1 == pytest.approx(0.0, abs=1e-9) or (
        ((s / step) - 0.5) % 1 == pytest.approx(1.0, abs=1e-9)
    )
    assert abs(s - start) <= 0.5 * step + 1e-12
    assert (e - s) == pytest.approx(round((end - start) / step) * step)


def test_case_a_grooves_sit_on_centres(layout):
    """The default grid puts the bore grooves (20 deg at 45 deg + k 90 deg) on centres unmoved;
    the 140 deg casing groove moves by half a cell (1.67 deg) to reach centres."""
    groove = layout.bearings[0].inner.template.grooves[0]
    assert math.degrees(groove.theta_start) == pytest.approx(35.0)
    assert math.degrees(groove.theta_end) == pytest.approx(55.0)
    casing = layout.bearings[0].outer.template.grooves[0]
    assert math.degrees(casing.theta_end - casing.theta_start) == pytest.approx(140.0)
    assert abs(math.degrees(0.5 * (casing.theta_start + casing.theta_end)) - 270.0) <= 1.67


def test_land_fraction_area():
    """Groove cells hold the pressure; their area outside the drawn groove is land."""
    grid = FilmGrid(36, 8)
    step = grid.d_theta
    geometry = FilmGeometry(
        radius=3e-3,
        length=4e-3,
        clearance=10e-6,
        grooves=(
            Groove(
                theta_start=2.5 * step,
                theta_end=6.5 * step,
                z_start=0.75e-3,
                z_end=3.25e-3,
                pressure=1e5,
            ),
        ),
    )
    land = land_fraction(geometry, grid)
    groove_area = (4 * step) * (2.5e-3)  # in theta x z, per unit radius
    cell = step * 0.5e-3
    assert np.sum(1.0 - land) * cell == pytest.approx(groove_area, rel=1e-12)
    # interior groove cells 0, edge cells half land, corner cells three quarters
    assert set(np.unique(np.round(land, 12))) == {0.0, 0.5, 0.75, 1.0}


def test_land_corrected_drag_is_petroff():
    """A centred journal, grooves held at the ambient pressure: no pressure flow, so the
    drag power is the Couette dissipation of the land, mu U^2 / c x (2 pi R L - groove area),
    exactly on the grid (round-off) once the land of the groove edge cells is added."""
    grid = FilmGrid(108, 12)
    r, length, c, mu, omega = 3e-3, 4.3e-3, 8e-6, 3e-3, 20000.0
    grooves = tuple(
        Groove(
            theta_start=math.radians(35 + 90 * k),
            theta_end=math.radians(55 + 90 * k),
            z_start=length / 8,
            z_end=7 * length / 8,
            pressure=0.0,
        )
        for k in range(4)
    )
    geometry = FilmGeometry(radius=r, length=length, clearance=c, grooves=grooves)
    sol = solve_film(
        geometry, viscosity=mu, omega_journal=omega, eccentricity=(0.0, 0.0), grid=grid
    )
    land = land_fraction(geometry, grid)
    phi = land_dissipation(sol, geometry, land, np.full(grid.shape, mu), r * omega)
    power = float(phi.sum()) * r * grid.d_theta * grid.d_z(length)
    area = 2 * math.pi * r * length - 4 * r * math.radians(20.0) * 0.75 * length
    assert power == pytest.approx(mu * (r * omega) ** 2 / c * area, rel=1e-9)
    # the film solver alone omits the land of the edge cells (about 5 % here)
    assert sol.power_loss < 0.97 * power


def test_groove_on_centres_gives_the_exact_land_length():
    """Hydrostatic flow from a full-circumference groove through two lands to ambient ends:
    Q = 2 x 2 pi R c^3 p / (12 mu l), exact for the linear pressure of each land when the
    groove edges lie on cell centres (the solver's pressure boundary)."""
    grid = FilmGrid(36, 10)
    r, length, c, mu, p = 5e-3, 5e-3, 30e-6, 5e-3, 2e5
    z0, z1 = snap(0.25 * length, 0.75 * length, grid.d_z(length), low=0.0, high=length)
    groove = Groove(theta_start=0.0, theta_end=2 * math.pi, z_start=z0, z_end=z1, pressure=p)
    geometry = FilmGeometry(radius=r, length=length, clearance=c, grooves=(groove,))
    sol = solve_film(geometry, viscosity=mu, omega_journal=0.0, eccentricity=(0.0, 0.0), grid=grid)
    land = 0.25 * length
    expected = 2 * 2 * math.pi * r * c**3 * p / (12 * mu * land)
    assert float(np.sum(sol.side_flow)) == pytest.approx(expected, rel=1e-9)
