"""Isothermal plain 360 deg journal bearing against Raimondi & Boyd (reference file, sec. 1)."""

import math

import numpy as np
import pytest

from turborotor.bearing.film import Cavitation, FilmGrid, solve_film

# (L/D, eps, S, phi in deg); S = mu N L D (R/c)^2 / W with N in rev/s. L/D = 1: S from
# Raimondi & Boyd (1958), phi from an independent finite-difference solution; L/D = 1/2
# and 1/4: independent finite-difference solution consistent with R&B to ~0.5 %
TABLE = [
    (1.0, 0.2, 0.631, 74.0),
    (1.0, 0.4, 0.264, 62.5),
    (1.0, 0.6, 0.121, 50.5),
    (1.0, 0.8, 0.0446, 36.2),
    (1.0, 0.9, 0.0188, 26.5),
    (0.5, 0.2, 2.03, 75.1),
    (0.5, 0.4, 0.784, 61.8),
    (0.5, 0.6, 0.319, 48.0),
    (0.5, 0.8, 0.0915, 32.9),
    (0.5, 0.9, 0.0312, 23.6),
    (0.25, 0.2, 7.56, 75.4),
    (0.25, 0.4, 2.835, 61.2),
    (0.25, 0.6, 1.076, 46.8),
    (0.25, 0.8, 0.263, 31.3),
    (0.25, 0.9, 0.0735, 21.8),
]
MU, OMEGA = 0.01, 300.0
GRID = FilmGrid(180, 30)  # the reference solution's grid


def _sommerfeld(solution, geometry):
    n = OMEGA / (2 * math.pi)
    load = float(np.hypot(*solution.load))
    r, c = geometry.radius, geometry.clearance
    return MU * n * geometry.length * 2 * r * (r / c) ** 2 / load


@pytest.mark.parametrize("cavitation", [Cavitation.SWIFT_STIEBER, Cavitation.JFO])
@pytest.mark.parametrize(("l_over_d", "eps", "s_ref", "phi_ref"), TABLE)
def test_sommerfeld_number_and_attitude(top_fed_bearing, cavitation, l_over_d, eps, s_ref, phi_ref):
    # the feed line at ambient pressure on the maximum-film line, as the reference
    # file instructs; the JFO film, flooded from that line, must agree as well
    geometry, e = top_fed_bearing(l_over_d, eps, GRID)
    solution = solve_film(
        geometry,
        viscosity=MU,
        omega_journal=OMEGA,
        eccentricity=e,
        cavitation=cavitation,
        grid=GRID,
    )
    assert solution.converged
    # tolerances of the reference file: 2 % on S, 1 deg on phi
    assert _sommerfeld(solution, geometry) == pytest.approx(s_ref, rel=0.02)
    assert math.degrees(solution.attitude_angle) == pytest.approx(phi_ref, abs=1.0)


def test_periodic_film_changes_the_attitude_not_the_load(top_fed_bearing):
    # the reference file's remark: without the feed line the film is fully periodic,
    # S nearly the same but phi larger at small eccentricity
    geometry, e = top_fed_bearing(1.0, 0.2, GRID)
    fed = solve_film(
        geometry,
        viscosity=MU,
        omega_journal=OMEGA,
        eccentricity=e,
        cavitation=Cavitation.SWIFT_STIEBER,
        grid=GRID,
    )
    periodic = solve_film(
        geometry.__class__(
            radius=geometry.radius, length=geometry.length, clearance=geometry.clearance
        ),
        viscosity=MU,
        omega_journal=OMEGA,
        eccentricity=e,
        cavitation=Cavitation.SWIFT_STIEBER,
        grid=GRID,
    )
    s_fed, s_periodic = _sommerfeld(fed, geometry), _sommerfeld(periodic, geometry)
    # "nearly the same": within 10 %; "larger": by more than the 1 deg tolerance
    assert s_periodic == pytest.approx(s_fed, rel=0.1)
    assert math.degrees(periodic.attitude_angle - fed.attitude_angle) > 1.0
