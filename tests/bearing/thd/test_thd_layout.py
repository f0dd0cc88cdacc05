"""Film and ring grids, their maps, and the land of the cells that groove edges cross."""

from __future__ import annotations

import math

import numpy as np
import pytest

from turborotor.bearing.film import FilmGeometry, FilmGrid, Groove, solve_film
from turborotor.bearing.film.geometry import groove_map
from turborotor.bearing.thd import THDSettings
from turborotor.bearing.thd.grooves import land_dissipation, land_fraction, land_torques
from turborotor.bearing.thd.layout import build_layout
from turborotor.bearing.thd.transfer_maps import theta_maps


@pytest.fixture(scope="module")
def layout(case_a_inputs):
    system, _, conditions = case_a_inputs
    # the union grid on the films' theta cells: every ring surface cell lies in one film cell
    return build_layout(
        system, conditions, THDSettings(ring_section_cells=None, ring_theta_cells=None)
    )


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


def test_case_a_grooves_sit_where_drawn(layout):
    """The bore grooves (20 deg at 45 deg + k 90 deg) and the 140 deg casing groove about
    270 deg keep their drawn places on any grid (the solver puts their edges between cells)."""
    groove = layout.bearings[0].inner.template.grooves[0]
    assert math.degrees(groove.theta_start) == pytest.approx(35.0)
    assert math.degrees(groove.theta_end) == pytest.approx(55.0)
    casing = layout.bearings[0].outer.template.grooves[0]
    assert math.degrees(casing.theta_start) == pytest.approx(200.0)
    assert math.degrees(casing.theta_end) == pytest.approx(340.0)
    length = layout.bearings[0].outer.length
    assert casing.z_start == pytest.approx(0.25 * length)
    assert casing.z_end == pytest.approx(0.75 * length)


def _one_groove(grid, start, end, z0, z1, *, length=4e-3, pressure=1e5, r=3e-3, c=10e-6):
    groove = Groove(theta_start=start, theta_end=end, z_start=z0, z_end=z1, pressure=pressure)
    return FilmGeometry(radius=r, length=length, clearance=c, grooves=(groove,))


def test_land_fraction_area():
    """Groove cells hold the pressure; their area outside the drawn groove is land."""
    grid = FilmGrid(36, 8)
    step = grid.d_theta
    geometry = _one_groove(grid, 2.5 * step, 6.5 * step, 0.75e-3, 3.25e-3)
    land = land_fraction(geometry, grid)
    groove_area = (4 * step) * (2.5e-3)  # in theta x z, per unit radius
    cell = step * 0.5e-3
    assert np.sum(1.0 - land) * cell == pytest.approx(groove_area, rel=1e-12)
    # interior groove cells 0, edge cells half land, corner cells three quarters
    assert set(np.unique(np.round(land, 12))) == {0.0, 0.5, 0.75, 1.0}


def test_land_fraction_of_partly_covered_land_cells():
    """A groove edge between a land cell's centre and its face takes that share of the land
    cell too (the cell stays a land cell of the solver): the groove area is exact and each
    edge cell has the share the edge leaves it."""
    grid = FilmGrid(36, 8)
    step, dz = grid.d_theta, 0.5e-3
    # theta edges 0.2 of a cell beyond the centres of land cells 2 and 7, their outer
    # 0.3 and 0.2 covered; z edges 0.4 of a cell beyond the centres of land cells 1 and 6
    start, end = 2.7 * step, 7.2 * step
    z0, z1 = 1.9 * dz, 6.1 * dz
    geometry = _one_groove(grid, start, end, z0, z1)
    land = land_fraction(geometry, grid)
    held = groove_map(geometry, grid) >= 0
    assert np.sum(1.0 - land) * step * dz == pytest.approx((end - start) * (z1 - z0), rel=1e-12)
    np.testing.assert_array_equal(np.flatnonzero(held.any(axis=1)), [3, 4, 5, 6])
    np.testing.assert_array_equal(np.flatnonzero(held.any(axis=0)), [2, 3, 4, 5])
    k, j = 4, 4  # a row and a column inside the groove
    np.testing.assert_allclose(land[1:9, k], [1.0, 0.7, 0.0, 0.0, 0.0, 0.0, 0.8, 1.0], atol=1e-12)
    np.testing.assert_allclose(land[j, :], [1.0, 0.9, 0, 0, 0, 0, 0.9, 1.0], atol=1e-12)
    # corners: the product of the shares
    assert land[2, 1] == pytest.approx(1.0 - 0.3 * 0.1, rel=1e-12)
    assert land[7, 6] == pytest.approx(1.0 - 0.2 * 0.1, rel=1e-12)


@pytest.mark.parametrize("shift", [0.0, 0.15, 0.4, 0.7])
def test_land_corrected_drag_is_petroff(shift):
    """A centred journal, grooves held at the ambient pressure: no pressure flow, so the
    drag power is the Couette dissipation of the land, mu U^2 / c x (2 pi R L - groove area),
    exactly on the grid (round-off) once each cell a groove edge crosses gets the dissipation
    and shear of its land share, wherever the edges lie (the grooves moved by ``shift``
    cells around and along)."""
    grid = FilmGrid(108, 12)
    r, length, c, mu, omega = 3e-3, 4.3e-3, 8e-6, 3e-3, 20000.0
    d_theta, dz = grid.d_theta, grid.d_z(length)
    grooves = tuple(
        Groove(
            theta_start=math.radians(35 + 90 * k) + shift * d_theta,
            theta_end=math.radians(55 + 90 * k) + shift * d_theta,
            z_start=length / 8 + shift * dz,
            z_end=7 * length / 8 - 0.5 * shift * dz,
            pressure=0.0,
        )
        for k in range(4)
    )
    geometry = FilmGeometry(radius=r, length=length, clearance=c, grooves=grooves)
    sol = solve_film(
        geometry, viscosity=mu, omega_journal=omega, eccentricity=(0.0, 0.0), grid=grid
    )
    land = land_fraction(geometry, grid)
    viscosity = np.full(grid.shape, mu)
    phi = land_dissipation(sol, geometry, land, viscosity, r * omega)
    power = float(phi.sum()) * r * d_theta * dz
    groove_length = 0.75 * length - 1.5 * shift * dz
    area = 2 * math.pi * r * length - 4 * r * math.radians(20.0) * groove_length
    expected = mu * (r * omega) ** 2 / c * area
    assert power == pytest.approx(expected, rel=1e-9)
    # the torque on the journal does the same work (U = R omega)
    t_j, _ = land_torques(sol, geometry, land, viscosity, r * omega)
    assert -t_j * omega == pytest.approx(expected, rel=1e-9)
    if shift == 0.0:
        # edges on centres: the film solver alone omits the land half of every groove
        # edge cell (5.9 % here)
        assert sol.power_loss < 0.97 * power


@pytest.mark.parametrize("fraction", [0.5, 0.37, 0.61])
def test_hydrostatic_flow_sees_the_exact_land_length(fraction):
    """Hydrostatic flow from a full-circumference groove through two lands to ambient ends:
    Q = 2 pi R c^3 p / (12 mu) (1 / l_1 + 1 / l_2), exact for the linear pressure of each land
    (round-off) wherever the groove edges lie between the cells."""
    grid = FilmGrid(36, 10)
    r, length, c, mu, p = 5e-3, 5e-3, 30e-6, 5e-3, 2e5
    z0 = 0.5 * (1 - fraction) * length - 0.013 * length
    z1 = 0.5 * (1 + fraction) * length + 0.021 * length
    groove = Groove(theta_start=0.0, theta_end=2 * math.pi, z_start=z0, z_end=z1, pressure=p)
    geometry = FilmGeometry(radius=r, length=length, clearance=c, grooves=(groove,))
    sol = solve_film(geometry, viscosity=mu, omega_journal=0.0, eccentricity=(0.0, 0.0), grid=grid)
    g = 2 * math.pi * r * c**3 * p / (12 * mu)
    np.testing.assert_allclose(sol.side_flow, [g / z0, g / (length - z1)], rtol=1e-9)


# Ring grids of their own: films 108 x 20 / 108 x 18 on ring sections of about 5 cells,
# so that ring cells span several film cells and film cells straddle ring edges (axially;
# the theta maps are tested below).
_OWN = THDSettings(
    inner_grid=FilmGrid(108, 20),
    outer_grid=FilmGrid(108, 18),
    ring_section_cells=5,
    ring_theta_cells=None,
)
# Round-off of sums and products of O(1) weights over a few tens of cells.
_ROUND_OFF = 1e-12


@pytest.fixture(scope="module")
def own_layout(case_a_inputs):
    system, _, conditions = case_a_inputs
    return build_layout(system, conditions, _OWN)


def _films(layout):
    return [film for b in layout.bearings for film in (b.inner, b.outer)]


def test_own_ring_grid_is_not_nested(own_layout):
    """The case the general maps are for: in every film some ring cell spans several film
    cells, and in some film a film cell lies under two ring cells (the CB inner film's 20
    cells happen to nest in its 4 ring cells)."""
    straddled = []
    for film in _films(own_layout):
        assert np.max(np.count_nonzero(film.weights, axis=1)) > 1, film.label
        straddled.append(np.max(np.count_nonzero(film.weights, axis=0)) > 1)
    assert sum(straddled) >= 2


def test_own_ring_grid_edges(own_layout, case_a_inputs):
    """Edges at the ring ends, the section planes and every film's ends, about
    ``ring_section_cells`` cells per section, the main body as before."""
    system = case_a_inputs[0]
    edges = own_layout.ring_grid.z_edges
    tol = 1e-9 * system.ring_length

    def is_edge(z):
        return np.min(np.abs(edges - z)) < tol

    for b in own_layout.bearings:
        assert is_edge(b.plane)
        for film in (b.inner, b.outer):
            assert is_edge(film.z_start)
            assert is_edge(film.z_start + film.length)
        n = b.section.stop - b.section.start
        # one stretch per film end inside the section, each rounded to whole cells
        assert abs(n - _OWN.ring_section_cells) <= 2, (b.name, n)
    assert edges[0] == 0.0
    assert edges[-1] == system.ring_length
    mb = own_layout.main_body
    assert mb.stop - mb.start == _OWN.ring_main_body_cells
    # no slivers beyond the stretches the film ends make: the thinnest cell is the
    # 0.6 mm between the CB films' ends (inner 4.4 mm, outer 5 mm)
    assert np.min(own_layout.ring_grid.dz) == pytest.approx(0.6e-3, rel=1e-9)


def test_own_ring_grid_surface_is_film_or_bath(own_layout):
    """A ring surface cell is wholly under a film (its cells cover the film exactly) or
    wholly bathed."""
    grid = own_layout.ring_grid
    for b in own_layout.bearings:
        for film, bathed in ((b.inner, own_layout.bore_bathed), (b.outer, own_layout.outer_bathed)):
            covered = float(np.sum(grid.dz[film.cells]))
            assert covered == pytest.approx(film.length, rel=_ROUND_OFF)
            assert not np.any(bathed[film.cells])
    under = np.zeros(grid.n_z, dtype=bool)
    for b in own_layout.bearings:
        under[b.inner.cells] = True
    np.testing.assert_array_equal(own_layout.bore_bathed, ~under)


def test_own_maps_share_exactly(own_layout):
    """weights: columns sum to 1 (share of each film cell); shares: rows sum to 1 (share
    of each ring cell); both are the overlap lengths, the one over the film cell's
    length, the other over the ring cell's."""
    grid = own_layout.ring_grid
    for film in _films(own_layout):
        np.testing.assert_allclose(film.weights.sum(axis=0), 1.0, rtol=_ROUND_OFF)
        np.testing.assert_allclose(film.shares.sum(axis=1), 1.0, rtol=_ROUND_OFF)
        np.testing.assert_allclose(film.means.sum(axis=0), 1.0, rtol=_ROUND_OFF)
        overlap = film.weights * (film.length / film.grid.n_z)
        np.testing.assert_allclose(
            overlap, film.shares * grid.dz[film.cells][:, None], rtol=1e-10, atol=1e-18
        )


def test_own_maps_conserve_heat(own_layout):
    """Film cell totals spread to the ring cells sum back to each film cell's total and
    to the film's total (round-off), and a ring cell gets the film heat of its overlap."""
    rng = np.random.default_rng(2)
    for film in _films(own_layout):
        totals = rng.normal(size=film.grid.shape)
        spread = film.spread(totals)
        np.testing.assert_allclose(spread.sum(axis=1), totals.sum(axis=1), rtol=_ROUND_OFF)
        assert spread.sum() == pytest.approx(totals.sum(), rel=_ROUND_OFF, abs=1e-12)
        # a uniform flux (W per length) reaches every ring cell as that flux
        dz = own_layout.ring_grid.dz[film.cells]
        flux = film.spread(np.ones((1, film.grid.n_z)) * film.length / film.grid.n_z)
        np.testing.assert_allclose(flux[0] / dz, 1.0, rtol=_ROUND_OFF)


def test_own_maps_keep_linear_fields(own_layout):
    """to_film of a ring field linear in z is the film cells' centre values (exact: the
    linear reconstruction in each ring cell); to_ring of a constant is that constant;
    to_ring of a film field linear in z keeps the film's length-weighted mean."""
    grid = own_layout.ring_grid
    rng = np.random.default_rng(3)
    a, b = rng.normal(size=(grid.n_theta, 1)), rng.normal(size=(grid.n_theta, 1))
    surface = a + b * (grid.z / grid.z_edges[-1])[None, :]
    for film in _films(own_layout):
        expected = a + b * (film.z_ring() / grid.z_edges[-1])[None, :]
        np.testing.assert_allclose(film.to_film(surface), expected, rtol=0, atol=_ROUND_OFF)
        field = np.full(film.grid.shape, 7.5)
        np.testing.assert_allclose(film.to_ring(field), 7.5, rtol=_ROUND_OFF)
        linear = a + b * (film.z_ring() / grid.z_edges[-1])[None, :]
        dz = grid.dz[film.cells]
        ring_mean = film.to_ring(linear) @ dz / np.sum(dz)
        np.testing.assert_allclose(ring_mean, linear.mean(axis=1), rtol=0, atol=_ROUND_OFF)


def test_union_grid_unchanged_by_the_general_maps(layout):
    """ring_section_cells = None: every ring cell lies in one film cell, to_film is the
    length-weighted mean and to_ring copies (the maps of the union grid)."""
    for film in _films(layout):
        np.testing.assert_array_equal(film.means, film.weights)
        np.testing.assert_array_equal(film.shares, (film.weights > 0).astype(float))


def test_graded_film_maps(case_a_inputs):
    """Graded film grids (breaks at the groove edges) under ring sections of their own: the
    weights share out each film cell by its overlap over its own length dz_k, the shares
    each ring cell by its length; a ring field linear in z reaches the film cells' centres
    exactly, and a film field keeps its length-weighted mean on the ring."""
    system, _, conditions = case_a_inputs
    settings = THDSettings(
        inner_grid=None, outer_grid=None, ring_section_cells=5, ring_theta_cells=None
    )
    graded = build_layout(system, conditions, settings)
    grid = graded.ring_grid
    rng = np.random.default_rng(4)
    a, b = rng.normal(size=(grid.n_theta, 1)), rng.normal(size=(grid.n_theta, 1))
    surface = a + b * (grid.z / grid.z_edges[-1])[None, :]
    for film in _films(graded):
        assert not film.grid.uniform
        dz_film, dz_ring = film.dz(), grid.dz[film.cells]
        np.testing.assert_allclose(film.weights.sum(axis=0), 1.0, rtol=_ROUND_OFF)
        np.testing.assert_allclose(
            film.weights * dz_film[None, :], film.shares * dz_ring[:, None], rtol=1e-10, atol=1e-18
        )
        expected = a + b * (film.z_ring() / grid.z_edges[-1])[None, :]
        np.testing.assert_allclose(film.to_film(surface), expected, rtol=0, atol=_ROUND_OFF)
        field = rng.normal(size=film.grid.shape)
        on_ring = film.to_ring(field) @ dz_ring / np.sum(dz_ring)
        np.testing.assert_allclose(on_ring, field @ dz_film / np.sum(dz_film), atol=_ROUND_OFF)
        totals = rng.normal(size=film.grid.shape)
        np.testing.assert_allclose(film.spread(totals).sum(axis=1), totals.sum(axis=1), rtol=1e-12)


# Ring theta cells of their own (THDSettings.ring_theta_cells): divisors of the films'
# count, others (overlaps that straddle ring faces) and a ring finer than the films.
_THETA_PAIRS = [(180, 60), (180, 45), (180, 40), (108, 50), (36, 72), (180, 7)]


def _seam_free(weights: np.ndarray) -> np.ndarray:
    """Film theta cells whose ring cells and their neighbours do not cross theta = 0
    (where a field linear in theta jumps)."""
    n_ring = weights.shape[0]
    inner = np.zeros(n_ring, dtype=bool)
    inner[1:-1] = True
    return np.all(np.where(weights > 0, inner[:, None], True), axis=0)


@pytest.mark.parametrize(("n_film", "n_ring"), _THETA_PAIRS)
def test_theta_maps_share_exactly(n_film, n_ring):
    """Theta weights: columns sum to 1 (each film cell shared out); shares: rows sum to 1;
    both the overlap lengths, over the film cell's and the ring cell's width; means: columns
    sum to 1 (a constant passes exactly)."""
    weights, means, shares = theta_maps(n_film, n_ring)
    assert weights.shape == means.shape == shares.shape == (n_ring, n_film)
    np.testing.assert_allclose(weights.sum(axis=0), 1.0, rtol=_ROUND_OFF)
    np.testing.assert_allclose(shares.sum(axis=1), 1.0, rtol=_ROUND_OFF)
    np.testing.assert_allclose(means.sum(axis=0), 1.0, rtol=_ROUND_OFF)
    np.testing.assert_allclose(weights * (2 * math.pi / n_film), shares * (2 * math.pi / n_ring))
    constant = np.full((n_ring, 3), 4.25)
    np.testing.assert_allclose(means.T @ constant, 4.25, rtol=_ROUND_OFF)
    np.testing.assert_allclose(shares @ np.full((n_film, 3), 4.25), 4.25, rtol=_ROUND_OFF)


@pytest.mark.parametrize(("n_film", "n_ring"), _THETA_PAIRS)
def test_theta_maps_conserve_and_keep_linear_fields(n_film, n_ring):
    """Heat spread to the ring cells sums back to each film cell's (round-off); a ring field
    linear in theta reaches the film cells' centres exactly away from the periodic seam; a
    film field keeps its mean over the circumference on the ring."""
    weights, means, shares = theta_maps(n_film, n_ring)
    rng = np.random.default_rng(5)
    totals = rng.normal(size=(n_film, 4))
    spread = weights @ totals
    np.testing.assert_allclose(spread.sum(axis=0), totals.sum(axis=0), rtol=_ROUND_OFF)
    np.testing.assert_allclose(weights.T @ np.ones(n_ring), 1.0, rtol=_ROUND_OFF)
    theta_ring = (np.arange(n_ring) + 0.5) * 2 * math.pi / n_ring
    theta_film = (np.arange(n_film) + 0.5) * 2 * math.pi / n_film
    a, b = rng.normal(size=2)
    film = means.T @ (a + b * theta_ring)
    free = _seam_free(weights)
    assert free.sum() >= n_film // 2
    np.testing.assert_allclose(film[free], (a + b * theta_film)[free], rtol=0, atol=1e-12)
    field = rng.normal(size=n_film)
    assert np.mean(shares @ field) == pytest.approx(np.mean(field), rel=_ROUND_OFF, abs=1e-14)
    if n_ring > n_film:
        # ring cells inside film cells: a film cell takes the mean of its ring cells
        np.testing.assert_array_equal(means, weights)


def test_theta_maps_of_one_grid_are_none():
    assert theta_maps(180, 180) is None


_RING_THETA = THDSettings(ring_theta_cells=50)


@pytest.fixture(scope="module")
def theta_layout(case_a_inputs):
    system, _, conditions = case_a_inputs
    return build_layout(system, conditions, _RING_THETA)


def test_ring_theta_grid(theta_layout):
    grid = theta_layout.ring_grid
    assert grid.n_theta == 50
    for film in _films(theta_layout):
        assert film.grid.n_theta == 180
        assert film.theta_weights.shape == (50, 180)
        assert film.to_ring(np.ones(film.grid.shape)).shape == (
            50,
            film.cells.stop - film.cells.start,
        )


def test_ring_theta_maps_conserve_heat(theta_layout):
    """The product maps: film cell totals spread to the ring's theta x z cells sum back
    to each film cell's (round-off), whatever the overlaps in theta and z."""
    rng = np.random.default_rng(6)
    for film in _films(theta_layout):
        totals = rng.normal(size=film.grid.shape)
        spread = film.spread(totals)
        assert spread.sum() == pytest.approx(totals.sum(), rel=_ROUND_OFF, abs=1e-12)
        # a film cell's heat, alone, reaches the ring whole; film cell 3 (6 to 8 deg)
        # straddles the ring face at 7.2 deg
        k = (3, film.grid.n_z // 2)
        one = np.zeros(film.grid.shape)
        one[k] = 2.5
        assert film.spread(one).sum() == pytest.approx(2.5, rel=_ROUND_OFF)
        assert np.count_nonzero(film.spread(one)) >= 2  # it straddles a ring face here


def test_ring_theta_maps_keep_linear_fields(theta_layout):
    """A ring field a + b theta + c z + d theta z reaches the film cells' centres exactly
    (away from the periodic seam), constants pass both ways, and a film field keeps its
    area mean on the ring."""
    grid = theta_layout.ring_grid
    rng = np.random.default_rng(7)
    a, b, c, d = rng.normal(size=4)
    length = grid.z_edges[-1]

    def bilinear(theta, z):
        t, s = theta[:, None], (z / length)[None, :]
        return a + b * t + c * s + d * t * s

    surface = bilinear(grid.theta, grid.z)
    for film in _films(theta_layout):
        free = _seam_free(film.theta_weights)
        expected = bilinear(film.grid.theta(), film.z_ring())
        np.testing.assert_allclose(film.to_film(surface)[free], expected[free], rtol=0, atol=1e-11)
        np.testing.assert_allclose(film.to_ring(np.full(film.grid.shape, 3.0)), 3.0, rtol=1e-12)
        np.testing.assert_allclose(
            film.to_film(np.full((grid.n_theta, grid.n_z), 3.0)), 3.0, rtol=1e-12
        )
        field = rng.normal(size=film.grid.shape)
        dz_ring = grid.dz[film.cells]
        on_ring = np.mean(film.to_ring(field) @ dz_ring) / np.sum(dz_ring)
        assert on_ring == pytest.approx(np.mean(field @ film.dz()) / film.length, rel=1e-12)


@pytest.mark.parametrize("setting", [None, 180])
def test_ring_theta_none_keeps_the_old_maps(case_a_inputs, layout, setting):
    """ring_theta_cells None (or the films' 180): no theta maps, and every map is the axial
    one alone, bit for bit; the pads are the old mask of cell centres on a pad."""
    system, _, conditions = case_a_inputs
    same = build_layout(
        system, conditions, THDSettings(ring_section_cells=None, ring_theta_cells=setting)
    )
    grid = same.ring_grid
    assert grid.n_theta == 180
    rng = np.random.default_rng(8)
    surface = rng.normal(size=(grid.n_theta, grid.n_z))
    default = build_layout(system, conditions, THDSettings(ring_section_cells=None))
    assert default.ring_grid.n_theta == 40
    for film, old, own in zip(_films(same), _films(layout), _films(default), strict=True):
        # the axial maps do not depend on the theta cells
        for name in ("weights", "means", "shares"):
            np.testing.assert_array_equal(getattr(own, name), getattr(film, name))
        assert film.theta_weights is None
        assert film.theta_means is None
        assert film.theta_shares is None
        np.testing.assert_array_equal(film.weights, old.weights)
        np.testing.assert_array_equal(film.means, old.means)
        field = rng.normal(size=film.grid.shape)
        np.testing.assert_array_equal(film.to_film(surface), surface[:, film.cells] @ film.means)
        np.testing.assert_array_equal(film.to_ring(field), field @ film.shares.T)
        np.testing.assert_array_equal(film.spread(field), field @ film.weights.T)
    pitch = 2 * math.pi / 4
    old_pads = np.mod(grid.theta, pitch) < math.radians(70.0)
    np.testing.assert_array_equal(same.pads, old_pads.astype(float))


@pytest.mark.parametrize("n_ring", [180, 60, 50, 45, 36, 7])
def test_pad_cover(case_a_inputs, n_ring):
    """The pads (4 x 70 deg from 0 deg) cover their share of each ring theta cell: 280 deg
    in all, a cell a pad edge crosses in part."""
    system, _, conditions = case_a_inputs
    lay = build_layout(system, conditions, THDSettings(ring_theta_cells=n_ring))
    pads, step = lay.pads, lay.ring_grid.dtheta
    assert np.all((pads >= 0.0) & (pads <= 1.0))
    assert pads.sum() * step == pytest.approx(math.radians(280.0), rel=1e-12)
    assert pads[0] == 1.0
    if step <= math.radians(20.0):
        # the cell holding the first pad's trailing edge (70 deg), no other pad in it
        j = int(math.radians(70.0) // step)
        edge_share = (math.radians(70.0) - j * step) / step
        assert pads[j] == pytest.approx(edge_share if edge_share > 1e-9 else 0.0, abs=1e-12)
