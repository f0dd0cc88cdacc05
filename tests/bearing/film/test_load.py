"""The equilibrium search: the eccentricity at which the film carries a given load."""

import math

import numpy as np
import pytest

from turborotor.bearing.film import (
    Cavitation,
    FilmConvergenceError,
    FilmGeometry,
    FilmGrid,
    Groove,
    solve_film,
)
from turborotor.bearing.film.solve import force_scale

R, C_R, MU, OMEGA = 0.003, 7.5e-6, 6.39e-3, 25000.0  # Case A inner film scale, 240 krpm
L = 4.3e-3


@pytest.mark.parametrize("model", [Cavitation.JFO, Cavitation.SWIFT_STIEBER])
@pytest.mark.parametrize("load", [(0.0, -2.0), (0.0, -30.0), (15.0, -60.0)])
def test_load_is_balanced_and_consistent_with_the_position_solve(
    model, load, case_a_inner_geometry
):
    geometry = case_a_inner_geometry
    grid = FilmGrid(72, 12)
    kwargs = {"viscosity": MU, "omega_journal": OMEGA, "cavitation": model, "grid": grid}
    found = solve_film(geometry, load=load, **kwargs)
    assert found.converged
    # the search stops at 1e-8 (load_tol) of its force scale: the larger of the load
    # and the grooves' push (p_g - p_a) 2 R L (5.2 N here)
    scale = force_scale(geometry, load, 0.0)
    push = (3e5 - geometry.ambient_pressure) * 2 * geometry.radius * geometry.length
    assert scale == pytest.approx(max(np.hypot(*load), push), rel=1e-12)
    assert np.allclose(found.force, -np.array(load), rtol=0, atol=1e-8 * scale)
    # the same eccentricity solved directly gives the same film: both solves stop at
    # the residual tolerance (1e-10 of the row conductance; chord steps stop just
    # below it rather than at round-off), so the forces agree to that order of the
    # film's force scale P_s R L (~30 N here), far inside 1e-9 of the load
    direct = solve_film(geometry, eccentricity=found.eccentricity, **kwargs)
    assert np.allclose(direct.force, found.force, rtol=0, atol=1e-9 * np.hypot(*load))
    assert 0 < found.eccentricity_ratio < 1


def test_zero_load_centres_a_symmetric_journal(case_a_inner_geometry):
    solution = solve_film(
        case_a_inner_geometry,
        viscosity=MU,
        omega_journal=OMEGA,
        load=(0.0, 0.0),
        grid=FilmGrid(72, 12),
    )
    # four symmetric grooves: the centred journal carries nothing; "zero" is met
    # to 1e-6 of the force scale P_s R L (load_tol times the floor of the scale)
    assert np.hypot(*solution.eccentricity) < 1e-6 * C_R


def test_warm_start_from_a_previous_solution_takes_fewer_steps(case_a_inner_geometry):
    kwargs = {"viscosity": MU, "omega_journal": OMEGA, "grid": FilmGrid(72, 12)}
    cold = solve_film(case_a_inner_geometry, load=(0.0, -30.0), **kwargs)
    warm = solve_film(case_a_inner_geometry, load=(0.0, -30.3), initial=cold, **kwargs)
    assert warm.converged
    assert warm.iterations < cold.iterations


def test_a_film_without_wedge_or_supply_cannot_carry_a_load_and_says_so(case_a_inner_geometry):
    # no rotation, no squeeze, grooves at ambient pressure: p = ambient everywhere,
    # no capacity at any position (a pinned ring's outer film, spec 02). (With the
    # grooves at 3 bar the film would carry load hydrostatically.) The search must
    # fail loudly, with the state attached.
    geometry = FilmGeometry(
        radius=R,
        length=L,
        clearance=C_R,
        grooves=tuple(
            g.__class__(
                theta_start=g.theta_start,
                theta_end=g.theta_end,
                z_start=g.z_start,
                z_end=g.z_end,
                pressure=0.0,
            )
            for g in case_a_inner_geometry.grooves
        ),
    )
    with pytest.raises(FilmConvergenceError, match="singular") as info:
        solve_film(
            geometry,
            viscosity=MU,
            omega_journal=0.0,
            load=(0.0, -1.0),
            grid=FilmGrid(24, 4),
            cavitation=Cavitation.SWIFT_STIEBER,
            max_load_steps=10,
        )
    assert info.value.solution is not None
    assert not info.value.solution.converged


def test_a_hydrostatic_film_carries_load_without_rotation(case_a_inner_geometry):
    solution = solve_film(
        case_a_inner_geometry,
        viscosity=MU,
        omega_journal=0.0,
        load=(0.0, -1.0),
        grid=FilmGrid(24, 4),
    )
    # the displaced journal narrows the gap below and restricts the supply there
    assert solution.converged
    assert solution.eccentricity[1] < 0


@pytest.mark.parametrize("load", [0.5, 2.0, 5.0])
def test_equilibrium_when_the_supply_groove_outweighs_the_load(load):
    # Case A outer film (D = 10.92 mm, L = 7 mm, c = 40 um) with the 140 deg
    # half-moon casing groove at 3 bar under the ring and the equivalent ring spin
    # 0.01 x 240 krpm of spec page 02: the groove alone lifts the ring with ~15 N,
    # several times the load, so the ring settles high on the other side. The
    # search must start from the load the wedge carries, W + F(0), not from W.
    length, clearance = 7e-3, 40e-6
    groove = Groove(
        theta_start=math.radians(200),
        theta_end=math.radians(340),
        z_start=0.25 * length,
        z_end=0.75 * length,
        pressure=3e5,
    )
    geometry = FilmGeometry(radius=5.46e-3, length=length, clearance=clearance, grooves=(groove,))
    solution = solve_film(
        geometry, viscosity=4.3e-3, omega_journal=251.3, load=(0.0, -load), grid=FilmGrid(72, 8)
    )
    assert solution.converged
    # balanced to load_tol (1e-8) of the search's force scale, the groove's push here
    push = (3e5 - geometry.ambient_pressure) * 2 * geometry.radius * length
    assert np.allclose(solution.force, [0.0, load], rtol=0, atol=1e-8 * max(load, push))
    # above the centre, against the groove (a force-map scan puts it at eps 0.9-0.95)
    assert solution.eccentricity[1] > 0
    assert 0.85 < solution.eccentricity_ratio < 0.97
