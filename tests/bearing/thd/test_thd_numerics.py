"""The numerical pieces of the THD iteration: Anderson mixing, the equilibrium search near
the wall, the ring transmission coupling."""

from __future__ import annotations

import math

import numpy as np
import pytest

from turborotor.bearing.film import FilmConvergenceError, FilmGrid, solve_film
from turborotor.bearing.thd import THDSettings, rpm_to_rad_s, solve_thd
from turborotor.bearing.thd.acceleration import Anderson
from turborotor.bearing.thd.equilibrium import DiskMap, find_equilibrium
from turborotor.bearing.thd.layout import build_layout


def test_anderson_solves_a_linear_fixed_point_like_gmres():
    """x = A x + b with a contraction of 0.95: plain iteration needs ~ 300 steps for 1e-8;
    Anderson mixing with memory n solves an n-dimensional linear map in n + 1 steps
    (it is GMRES on the residual), here 1e-8 within 12 steps for n = 6 (round-off of
    the least-squares solve allows a few more)."""
    rng = np.random.default_rng(3)
    q, _ = np.linalg.qr(rng.normal(size=(6, 6)))
    a = q @ np.diag([0.95, -0.9, 0.8, 0.5, -0.3, 0.1]) @ q.T
    b = rng.normal(size=6)
    exact = np.linalg.solve(np.eye(6) - a, b)
    mixer, x = Anderson(memory=6, guard=1e6), np.zeros(6)
    steps = 0
    while np.max(np.abs(x - exact)) >= 1e-8 and steps < 12:
        x = mixer.step(x, a @ x + b)
        steps += 1
    assert np.max(np.abs(x - exact)) < 1e-8, steps
    plain = np.zeros(6)
    for _ in range(12):
        plain = a @ plain + b
    assert np.max(np.abs(plain - exact)) > 1e-2


def test_anderson_guard_falls_back_to_the_plain_step():
    mixer = Anderson(memory=3, guard=1.0)
    mixer.step(np.zeros(2), np.array([1.0, 0.0]))
    # a history that asks for a far extrapolation is dropped: the plain step comes back
    out = mixer.step(np.array([1.0, 0.0]), np.array([1.0 + 1e-9, 0.0]))
    np.testing.assert_array_equal(out, [1.0 + 1e-9, 0.0])


def test_disk_map_reaches_the_wall_in_every_direction():
    """Uniform clearance c: the reach is c in every direction, and every q maps inside."""
    from turborotor.bearing.film import FilmGeometry

    grid = FilmGrid(72, 4)
    geometry = FilmGeometry(radius=5e-3, length=5e-3, clearance=30e-6)
    disk = DiskMap(geometry, grid)
    for phi in np.linspace(0, 2 * math.pi, 13):
        assert disk.reach(phi) == pytest.approx(30e-6, rel=1e-8)
    for q in ([1e3, -2e3], [0.3, 0.1], [0.0, 0.0]):
        e, _ = disk.position(np.array(q, dtype=float))
        assert np.hypot(*e) < disk.reach(math.atan2(e[1], e[0]))


def test_equilibrium_of_a_ring_pressed_by_its_groove(case_a_inputs):
    """Case A's TB outer film with the equivalent spin: the supply groove pushes the ring
    with about 15 N against a 1 N load, the equilibrium lies at an eccentricity ratio of
    about 0.9, and the search meets the load to its tolerance: load_tol (1e-6) of its
    force scale, the groove's (p_g - p_a) 2 R L (23 N), as the module explains."""
    system, _, conditions = case_a_inputs
    settings = THDSettings()
    b = build_layout(system, conditions, settings).bearing("TB")
    geometry = b.outer.template
    speeds = {"omega_journal": 0.01 * rpm_to_rad_s(240e3)}
    load = np.array([0.0, -b.ring_load])
    start = solve_film(
        geometry,
        viscosity=3e-3,
        eccentricity=(0.0, 0.0),
        grid=b.outer.grid,
        coefficients=True,
        **speeds,
    )
    assert start.force[1] > 10.0  # the groove's push on the centred ring, N
    sol = find_equilibrium(
        geometry,
        viscosity=3e-3,
        settings=settings,
        load=load,
        grid=b.outer.grid,
        start=start,
        coefficients=True,
        **speeds,
    )
    supply = max(g.pressure - geometry.ambient_pressure for g in geometry.grooves)
    scale = max(b.ring_load, supply * 2 * geometry.radius * geometry.length)
    assert scale > 20.0
    assert np.hypot(*(sol.force + load)) <= settings.load_tol * scale
    assert 0.8 < np.hypot(*sol.eccentricity) / geometry.clearance < 1.0
    # the search steps with an approximate stiffness; the coefficients it returns are
    # those of the film at the equilibrium (a fresh solve there, to round-off)
    exact = solve_film(
        geometry,
        viscosity=3e-3,
        eccentricity=sol.eccentricity,
        grid=b.outer.grid,
        coefficients=True,
        **speeds,
    )
    np.testing.assert_allclose(sol.K, exact.K, rtol=1e-7, atol=1e-9 * np.abs(exact.K).max())
    np.testing.assert_allclose(sol.C, exact.C, rtol=1e-7, atol=1e-9 * np.abs(exact.C).max())


def test_warm_equilibrium_search_starts_where_it_is(case_a_inputs, monkeypatch):
    """Warm-started from its own equilibrium (eccentricity ratio ~0.9, about 0.99 of the
    way to the wall), the search near the wall needs one film solve: it checks the start
    and stops. Pulled back to 0.9 of the reach first, it took five."""
    import turborotor.bearing.thd.equilibrium as equilibrium

    system, _, conditions = case_a_inputs
    settings = THDSettings()
    b = build_layout(system, conditions, settings).bearing("TB")
    geometry = b.outer.template
    speeds = {"omega_journal": 0.01 * rpm_to_rad_s(240e3)}
    load = np.array([0.0, -b.ring_load])
    common = {"viscosity": 3e-3, "grid": b.outer.grid, **speeds}
    start = solve_film(geometry, eccentricity=(0.0, 0.0), coefficients=True, **common)
    common.pop("viscosity")
    found = find_equilibrium(
        geometry, viscosity=3e-3, settings=settings, load=load, start=start, **common
    )
    calls = []
    solve = equilibrium.FilmKernel.solution

    def counted(*args, **kwargs):
        calls.append(1)
        return solve(*args, **kwargs)

    monkeypatch.setattr(equilibrium.FilmKernel, "solution", counted)
    again = find_equilibrium(
        geometry, viscosity=3e-3, settings=settings, load=load, start=found, **common
    )
    assert len(calls) == 1
    supply = max(g.pressure - geometry.ambient_pressure for g in geometry.grooves)
    scale = max(b.ring_load, supply * 2 * geometry.radius * geometry.length)
    assert np.hypot(*(again.force + load)) <= settings.load_tol * scale
    # the same position to round-off of the film solve (tolerance 1e-10 of the residual)
    np.testing.assert_allclose(again.eccentricity, found.eccentricity, rtol=1e-9)


@pytest.mark.parametrize("film", ["inner", "outer"])
def test_cold_search_from_the_half_grid_finds_the_same_equilibrium(
    case_a_inputs, monkeypatch, film
):
    """A cold load search on Case A's TB films (outer: the ring pressed by its groove at
    the equivalent spin) started from its equilibrium on the grid of half the cells
    ends at the equilibrium the search from the centre finds: both meet the load to
    load_tol (1e-6 of the force scale), so the positions agree to that over the
    stiffness, a few 1e-6 of the clearance."""
    import turborotor.bearing.thd.films as films

    system, _, conditions = case_a_inputs
    settings = THDSettings()
    b = build_layout(system, conditions, settings).bearing("TB")
    layout = b.inner if film == "inner" else b.outer
    grid = layout.grid
    # a clearance and a viscosity that vary over the film, as in the THD
    theta = grid.theta()[:, None]
    c = layout.template.clearance * (1.0 + 0.05 * np.cos(theta - 0.3)) * np.ones(grid.shape)
    geometry = layout.geometry(c)
    mu = 4e-3 * (1.0 + 0.2 * np.sin(theta)) * np.ones(grid.shape)
    omega = rpm_to_rad_s(120e3)
    if film == "inner":
        kwargs = {"omega_journal": omega, "omega_bearing": 0.0, "load": (0.0, -b.journal_load)}
    else:
        kwargs = {"omega_journal": 0.01 * omega, "load": (0.0, -b.ring_load)}
    starts = []
    coarse_start = films._coarse_start

    def recorded(*args, **kw):
        starts.append(coarse_start(*args, **kw))
        return starts[-1]

    monkeypatch.setattr(films, "_coarse_start", recorded)
    solved = {}
    for cells in (10**9, films.COARSE_START_CELLS):
        monkeypatch.setattr(films, "COARSE_START_CELLS", cells)
        solved[cells] = films._solve(geometry, mu, settings, None, grid=grid, **kwargs)
    # the half grid was used: the fine search started from its equilibrium
    assert starts[0] is None
    assert starts[-1] is not None
    load = np.array(kwargs["load"])
    supply = max(g.pressure - geometry.ambient_pressure for g in geometry.grooves)
    scale = max(np.hypot(*load), supply * 2.0 * geometry.radius * geometry.length)
    for sol in solved.values():
        assert np.hypot(*(sol.force + load)) <= settings.load_tol * scale
    a, b_ = solved.values()
    assert np.hypot(*(a.eccentricity - b_.eccentricity)) < 1e-5 * geometry.clearance


def test_equilibrium_failure_is_loud(case_a_inputs):
    """A load the film cannot carry (10 kN on the outer film) ends in FilmConvergenceError."""
    system, _, conditions = case_a_inputs
    settings = THDSettings()
    b = build_layout(system, conditions, settings).bearing("TB")
    start = solve_film(
        b.outer.template,
        viscosity=3e-3,
        omega_journal=10.0,
        eccentricity=(0.0, 0.0),
        grid=b.outer.grid,
        coefficients=True,
    )
    with pytest.raises(FilmConvergenceError, match="equilibrium search"):
        find_equilibrium(
            b.outer.template,
            viscosity=3e-3,
            settings=settings,
            load=(0.0, -1e4),
            grid=b.outer.grid,
            start=start,
            omega_journal=10.0,
        )


def test_cold_point_where_the_ring_search_used_to_stall(case_a_inputs):
    # At 120 krpm solve_film's own search for the equivalent-spin ring stopped just
    # short of load_tol in the second iterate (imbalance 1.5e-6 against 1e-6), and the
    # dogleg restart from the same place stalled too: the operating point was
    # reported as not converged. Newton steps from where solve_film stopped now
    # finish the search (every Case A speed and 110-130 krpm converge from cold).
    system, oil, conditions = case_a_inputs
    ds = solve_thd(system, oil, conditions, rpm_to_rad_s(120e3))
    assert ds.attrs["converged"], ds.attrs["status"]


def test_cold_point_where_the_near_wall_search_stopped_short(case_a_inputs):
    # With the ring on the films' theta cells and the film temperatures relaxed by
    # 0.8, the second iterate at 45 krpm searched TB's equivalent-spin ring from a cold
    # start on the fine grids: eight secant steps ended at 1.9e-6 of the force scale
    # (tolerance 1e-6, about 5x per step), twice, and the dogleg then stopped at
    # 1.1e-6 by a criterion of twice the tolerance, so the point was reported as not
    # converged. Twelve steps, and the dogleg stopped by the criterion the search is
    # judged by, finish it.
    system, oil, conditions = case_a_inputs
    settings = THDSettings(ring_theta_cells=None, relaxation=0.8)
    ds = solve_thd(system, oil, conditions, rpm_to_rad_s(45e3), settings=settings)
    assert ds.attrs["converged"], ds.attrs["status"]
