"""Warm solves that reuse a stale factorisation (chord steps) and searches that step
with its stiffness reach the solution of a fresh solve; the coefficients returned are
always those of the solved state.

The film is Case A's inner film at 240 krpm (four 20 deg feed grooves at 3 bar, JFO).
Every comparison is against the same film solved with fresh factorisations: both
meet the residual tolerance ``tol`` (1e-10 of the row conductance), so fields and
forces agree to that order of the pressure and force scales.
"""

from dataclasses import replace

import numpy as np
import pytest

from turborotor.bearing.film import (
    Cavitation,
    FilmGrid,
    FilmKernel,
    solve_film,
)
from turborotor.bearing.film.reynolds import CHORD_STEPS, newton, set_kinematics
from turborotor.bearing.film.solve import _Film

MU, OMEGA = 6.39e-3, 25000.0  # Case A inner film at 240 krpm
GRID = FilmGrid(72, 12)
KW = {"viscosity": MU, "omega_journal": OMEGA, "grid": GRID, "cavitation": Cavitation.JFO}


def _fresh(solution):
    """The same warm start without its factorisation (Newton factors anew)."""
    return replace(solution, factorisation=None)


def test_a_small_move_is_solved_by_chord_steps_alone(case_a_inner_geometry):
    """A move of 1e-3 c of a film without cavitation (no active set to change, so the
    contraction is that of the conductances, about 3 |de| / h): the adopted
    factorisation serves every step (the solution's factorisation is still the
    start's, untouched), and the film is the fresh solve's. (Where a move shifts the
    JFO cavitation boundary across a cell centre, the chord step does not contract
    there and Newton takes over, as the next test shows.)"""
    geometry = case_a_inner_geometry
    kw = {**KW, "cavitation": Cavitation.NONE}
    start = solve_film(geometry, eccentricity=(0.0, -3e-6), **kw)
    assert start.factorisation is not None
    e = (7.5e-9, -3e-6)
    chord = solve_film(geometry, eccentricity=e, initial=start, **kw)
    fresh = solve_film(geometry, eccentricity=e, initial=_fresh(start), **kw)
    assert chord.converged
    assert fresh.converged
    assert 1 <= chord.iterations <= CHORD_STEPS
    for a, b in zip(chord.factorisation, start.factorisation, strict=True):
        np.testing.assert_array_equal(a, b)
    scale = np.abs(fresh.pressure).max()
    np.testing.assert_allclose(chord.pressure, fresh.pressure, rtol=0, atol=1e-8 * scale)
    np.testing.assert_allclose(
        chord.force, fresh.force, rtol=0, atol=1e-8 * np.abs(fresh.force).max()
    )


def test_a_factorisation_that_does_not_contract_is_replaced(case_a_inner_geometry):
    """From the other side of the clearance the old factorisation is useless: the solve
    factors anew and still reaches the fresh solve's film."""
    geometry = case_a_inner_geometry
    far = solve_film(geometry, eccentricity=(0.0, 5e-6), **KW)
    e = (1e-6, -5e-6)
    solved = solve_film(geometry, eccentricity=e, initial=far, **KW)
    cold = solve_film(geometry, eccentricity=e, **KW)
    assert solved.converged
    assert not np.array_equal(solved.factorisation[2], far.factorisation[2])
    scale = np.abs(cold.force).max()
    np.testing.assert_allclose(solved.force, cold.force, rtol=0, atol=1e-8 * scale)


def test_patience_gives_up_a_warm_start_whose_cavitation_lies_elsewhere(case_a_inner_geometry):
    """Newton from the state of the opposite position moves the cavitated zone a few
    cells per damped step; with patience 2 it stops after two such steps (not
    converged), where without patience it goes on to the solution."""
    geometry = case_a_inner_geometry
    far = solve_film(geometry, eccentricity=(0.0, 6e-6), **KW)
    film = _Film(
        geometry=geometry,
        grid=GRID,
        viscosity=np.full(GRID.shape, MU),
        omega_journal=OMEGA,
        omega_bearing=0.0,
        cavitation=Cavitation.JFO,
        squeeze_speed=0.0,
        tol=1e-10,
        max_iter=200,
    )
    results = {}
    for patience in (2, -1):
        u = np.array(far.state)
        set_kinematics(film.problem, film.work, 0.0, -6e-6, 0.0, 0.0)
        results[patience] = newton(film.problem, film.work, u, 1e-10, 200, 0, False, patience)
    converged, steps, _ = results[2]
    assert not converged
    assert steps >= 3
    converged, steps_all, _ = results[-1]
    assert converged
    assert steps_all > steps
    # solve_film takes such a start cold instead, and ends at the cold solve's film
    warm = solve_film(geometry, eccentricity=(0.0, -6e-6), initial=far, **KW)
    cold = solve_film(geometry, eccentricity=(0.0, -6e-6), **KW)
    np.testing.assert_allclose(warm.force, cold.force, rtol=0, atol=1e-8 * np.abs(cold.force).max())


def test_search_stiffness_is_close_and_the_returned_coefficients_exact(case_a_inner_geometry):
    """The stiffness a search steps with comes from the factorisation in hand (here two
    moves old, so approximate, and no damping); the K and C a load solve returns are
    those of a fresh solve at its equilibrium."""
    geometry = case_a_inner_geometry
    start = solve_film(geometry, eccentricity=(0.0, -3e-6), **KW)
    step = solve_film(
        geometry, eccentricity=(2e-8, -3.02e-6), initial=start, search_stiffness=True, **KW
    )
    exact = solve_film(geometry, eccentricity=(2e-8, -3.02e-6), coefficients=True, **KW)
    assert step.C is None
    # a stale factorisation of a state 3e-3 c away: K within a per cent
    np.testing.assert_allclose(step.K, exact.K, rtol=0, atol=1e-2 * np.abs(exact.K).max())
    found = solve_film(geometry, load=(0.0, -30.0), initial=start, coefficients=True, **KW)
    at = solve_film(geometry, eccentricity=found.eccentricity, coefficients=True, **KW)
    for got, want in ((found.K, at.K), (found.C, at.C)):
        np.testing.assert_allclose(got, want, rtol=0, atol=1e-7 * np.abs(want).max())


def test_kernel_solution_is_the_solve_and_seed_checks_the_grid(case_a_inner_geometry):
    geometry = case_a_inner_geometry
    start = solve_film(geometry, eccentricity=(0.0, -3e-6), **KW)
    kernel = FilmKernel(geometry, viscosity=MU, omega_journal=OMEGA, grid=GRID, tol=1e-10)
    kernel.seed(start)
    for e in ((1e-8, -3e-6), (5e-7, -3.5e-6)):
        got = kernel.solution(e, coefficients=True)
        want = solve_film(geometry, eccentricity=e, coefficients=True, **KW)
        scale = np.abs(want.force).max()
        np.testing.assert_allclose(got.force, want.force, rtol=0, atol=1e-8 * scale)
        np.testing.assert_allclose(got.K, want.K, rtol=0, atol=1e-7 * np.abs(want.K).max())
    other = solve_film(geometry, eccentricity=(0.0, -3e-6), **{**KW, "grid": FilmGrid(36, 6)})
    with pytest.raises(ValueError, match="grid"):
        kernel.seed(other)


def test_a_solution_on_another_grid_starts_the_solve(case_a_inner_geometry, monkeypatch):
    """A solution on the grid of half the cells starts a solve on GRID from its state,
    interpolated linearly, with no solve from scratch (the nested grids of a cold
    solve are not visited): the same film as a cold solve (both meet ``tol``). A load
    search starts from the coarse solution's state and position as well (its steps
    may still solve from scratch where a warm solve stalls)."""
    geometry = case_a_inner_geometry
    e = (1.5e-6, -5e-6)
    coarse = solve_film(geometry, eccentricity=e, **{**KW, "grid": FilmGrid(36, 6)})
    cold = solve_film(geometry, eccentricity=e, **KW)

    def no_cold_solve(*args):
        raise AssertionError("solved from scratch")

    with monkeypatch.context() as m:
        m.setattr(_Film, "cold_solve", no_cold_solve)
        warm = solve_film(geometry, eccentricity=e, initial=coarse, **KW)
    assert warm.converged
    assert cold.converged
    assert warm.iterations <= cold.iterations
    scale = np.abs(cold.pressure).max()
    np.testing.assert_allclose(warm.pressure, cold.pressure, rtol=0, atol=1e-8 * scale)
    load = (0.0, -0.9)
    found = solve_film(geometry, load=load, initial=coarse, **KW)
    np.testing.assert_allclose(found.force, -np.asarray(load), rtol=0, atol=1e-5)
