"""Short- and long-bearing limits of the finite-length solver against the closed forms."""

import math

import numpy as np
import pytest

from turborotor.bearing.film import (
    Cavitation,
    FilmGeometry,
    FilmGrid,
    long_bearing_force,
    solve_film,
)

# Friswell et al. (2010) Example 5.5.1 (reference file, section 2)
R, C_R, L, MU, W_SPEED, LOAD = 0.05, 0.1e-3, 0.03, 0.1, 157.1, 525.0
EPS_PUBLISHED = 0.2663
K_PUBLISHED = np.array([[12.81, 16.39], [-25.06, 8.815]]) * 1e6
C_PUBLISHED = np.array([[232.9, -81.92], [-81.92, 294.9]]) * 1e3


@pytest.fixture(scope="module")
def short_limit():
    # The example's L/D = 0.3 is not short: solve the same bearing at L/D = 0.015
    # (side flow dominates, the finite-length correction is of order (L/D)^2 ~ 2e-4)
    # and scale with the short-bearing law F ~ L^3 at fixed eps.
    shrink = 0.05
    geometry = FilmGeometry(radius=R, length=L * shrink, clearance=C_R)
    solution = solve_film(
        geometry,
        viscosity=MU,
        omega_journal=W_SPEED,
        load=(0.0, -LOAD * shrink**3),
        cavitation=Cavitation.HALF_SOMMERFELD,
        grid=FilmGrid(144, 32),
        coefficients=True,
    )
    return solution, shrink


def test_short_limit_finds_the_published_eccentricity(short_limit):
    solution, _ = short_limit
    # the axial grid error is second order, ~0.1 % of eps at 32 cells (measured:
    # 2 % at 8, 0.5 % at 16); eps is published to 4 digits: 1e-3 absolute
    assert solution.eccentricity_ratio == pytest.approx(EPS_PUBLISHED, abs=1e-3)
    assert np.allclose(solution.force, [0.0, LOAD * short_limit[1] ** 3], rtol=1e-7, atol=1e-9)


def test_short_limit_coefficients_match_the_published_table(short_limit):
    solution, shrink = short_limit
    K = solution.K / shrink**3
    C = solution.C / shrink**3
    # "within a few %": 2 % of the largest entry covers the remaining axial (0.3 %)
    # and circumferential (0.1 %) grid error and the clipped Gumbel edge
    assert np.allclose(K, K_PUBLISHED, rtol=0, atol=0.02 * np.abs(K_PUBLISHED).max())
    assert np.allclose(C, C_PUBLISHED, rtol=0, atol=0.02 * np.abs(C_PUBLISHED).max())
    # and entry by entry within 2 % of its own size
    assert np.allclose(K, K_PUBLISHED, rtol=0.02)
    assert np.allclose(C, C_PUBLISHED, rtol=0.02)


@pytest.mark.parametrize(
    ("cavitation", "half"), [(Cavitation.NONE, False), (Cavitation.HALF_SOMMERFELD, True)]
)
@pytest.mark.parametrize("eps", [0.3, 0.7])
def test_long_limit_midplane_force_matches_sommerfeld(cavitation, half, eps):
    # L/D = 10: the end effect decays like exp(-z / R), so at mid-length it is
    # ~exp(-10) = 5e-5 of the pressure; 21 axial cells put a centre on the mid-plane
    geometry = FilmGeometry(radius=R, length=20 * R, clearance=C_R)
    grid = FilmGrid(144, 21)
    solution = solve_film(
        geometry,
        viscosity=MU,
        omega_journal=W_SPEED,
        eccentricity=(eps * C_R, 0.0),
        cavitation=cavitation,
        grid=grid,
    )
    p = solution.pressure[:, grid.n_z // 2]
    if half:
        p = np.maximum(p, 0.0)
    weight = R * grid.d_theta / (MU * W_SPEED * R**3 / C_R**2)
    f_x = -np.sum(p * np.cos(solution.theta)) * weight
    f_y = -np.sum(p * np.sin(solution.theta)) * weight
    f_r, f_t = long_bearing_force(eps, half=half)
    # journal displaced along +x: F_x = -F_r, F_y = +F_t (rotation from x to y).
    # Second-order circumferential error at 144 cells, measured 5e-5 at eps 0.6
    # (3e-4 at 72 cells); 1e-3 of F_t leaves room for eps 0.7
    assert f_y == pytest.approx(f_t, rel=1e-3)
    assert -f_x == pytest.approx(f_r, abs=1e-3 * f_t)
    # ... and the whole film carries less than the infinitely long one (end leakage)
    assert solution.force[1] < f_t * MU * W_SPEED * R**3 / C_R**2 * geometry.length


def test_short_limit_ratio_of_attitude():
    # Ocvirk: tan(phi) = pi sqrt(1 - eps^2) / (4 eps); the solver's attitude at the
    # published eccentricity, L/D = 0.015 (grid error < 0.1 deg)
    eps = 0.5
    geometry = FilmGeometry(radius=R, length=0.015 * 2 * R, clearance=C_R)
    solution = solve_film(
        geometry,
        viscosity=MU,
        omega_journal=W_SPEED,
        eccentricity=(eps * C_R, 0.0),
        cavitation=Cavitation.HALF_SOMMERFELD,
        grid=FilmGrid(144, 32),
    )
    expected = math.atan2(math.pi * math.sqrt(1 - eps**2), 4 * eps)
    assert solution.attitude_angle == pytest.approx(expected, abs=math.radians(0.2))


@pytest.mark.parametrize("eps", [0.0, 0.4])
def test_short_squeeze_film_without_rotation(eps):
    # no rotation: the force comes from the squeeze term alone (a pinned ring's outer
    # film moving); short-bearing Gumbel force of the closed form, L/D = 0.015
    from turborotor.bearing.film import short_bearing_force

    length = 0.015 * 2 * R
    geometry = FilmGeometry(radius=R, length=length, clearance=C_R)
    e, v = (eps * C_R, 0.0), (0.3 * C_R * W_SPEED, -0.2 * C_R * W_SPEED)
    solution = solve_film(
        geometry,
        viscosity=MU,
        omega_journal=0.0,
        eccentricity=e,
        squeeze_velocity=v,
        cavitation=Cavitation.HALF_SOMMERFELD,
        grid=FilmGrid(144, 32),
    )
    expected = short_bearing_force(
        radius=R,
        length=length,
        clearance=C_R,
        viscosity=MU,
        omega=0.0,
        eccentricity=e,
        velocity=v,
    )
    # measured 0.19 % (second-order grid error at 32 axial cells, as when rotating)
    assert np.allclose(solution.force, expected, rtol=0, atol=1e-2 * np.abs(expected).max())
    # the film resists the motion
    assert float(np.dot(solution.force, v)) < 0
