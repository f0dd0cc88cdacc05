"""The film API of design tables: groove builders, a film at a given eccentricity
ratio, and the dimensionless numbers S, K c / W, B c omega / W.

References are the short-bearing closed forms (Ocvirk; Friswell et al., Example
5.5.1) and the tables of the reference file (/work/shared/reference/journal_bearing.md:
Raimondi & Boyd, sec. 1; Someya, sec. 4).
"""

import math

import numpy as np
import pytest

from turborotor.bearing.film import (
    Cavitation,
    FilmGeometry,
    FilmGrid,
    axial_grooves,
    cell_feed_line,
    circumferential_groove,
    dimensionless_damping,
    dimensionless_stiffness,
    film_at_eccentricity,
    load_frame,
    short_bearing_coefficients,
    short_bearing_force,
    short_bearing_load,
    short_bearing_sommerfeld,
    sommerfeld_number,
)

# Friswell et al., Dynamics of Rotating Machines, Example 5.5.1 (reference file, sec. 2):
# x horizontal, y up, the load along -y
FRISWELL = {"R": 0.05, "c": 1e-4, "L": 0.03, "mu": 0.1, "omega": 157.1, "W": 525.0}
K_FRISWELL = np.array([[12.81, 16.39], [-25.06, 8.815]]) * 1e6  # N/m
C_FRISWELL = np.array([[232.9, -81.92], [-81.92, 294.9]]) * 1e3  # N s/m
EPS_FRISWELL = 0.2663
N_THETA = 200_000  # points of the short-bearing force's circumferential integral


def test_short_bearing_coefficients_reproduce_the_published_example():
    f = FRISWELL
    k, b = short_bearing_coefficients(EPS_FRISWELL)
    K = k * f["W"] / f["c"]
    C = b * f["W"] / (f["c"] * f["omega"])
    # the example prints 4 figures and eps to 4 figures (0.2663: +-5e-5 moves K by
    # < 2e-4 relative): 1e-3 covers both roundings
    assert np.allclose(K, K_FRISWELL, rtol=1e-3, atol=0)
    assert np.allclose(C, C_FRISWELL, rtol=1e-3, atol=0)


@pytest.mark.parametrize("eps", [0.1, 0.4, 0.7, 0.9])
def test_short_bearing_coefficients_are_the_derivatives_of_the_short_bearing_force(eps):
    """Centred differences of the pi-film force (its own integration, with squeeze)."""
    R, c, L, mu, w = 0.05, 1e-4, 0.03, 0.1, 157.1
    W = mu * w * R * L**3 / c**2 * float(short_bearing_load(eps))
    angle = -0.5 * math.pi + math.atan2(math.pi * math.sqrt(1 - eps**2), 4 * eps)
    e0 = eps * c * np.array([math.cos(angle), math.sin(angle)])

    def force(e, v=(0.0, 0.0)):
        return short_bearing_force(
            radius=R, length=L, clearance=c, viscosity=mu, omega=w,
            eccentricity=tuple(e), velocity=tuple(v), n_theta=N_THETA,
        )  # fmt: skip

    assert force(e0) == pytest.approx([0.0, W], abs=1e-6 * W)  # the equilibrium: load along -y
    K, C = np.zeros((2, 2)), np.zeros((2, 2))
    h, u = 1e-5 * c, 1e-5 * c * w
    for j in range(2):
        d = np.eye(2)[j]
        K[:, j] = -(force(e0 + h * d) - force(e0 - h * d)) / (2 * h)
        C[:, j] = -(force(e0, u * d) - force(e0, -u * d)) / (2 * u)
    k, b = short_bearing_coefficients(eps)
    # centred differences: O(h^2) ~ 1e-10 relative; the midpoint rule cuts the
    # cavitation edge to within a cell, so the derivatives carry O(1 / n_theta) = 5e-6
    # of the largest coefficient (measured up to 3e-6 relative): 2e-5 of the largest
    tol = 4.0 / N_THETA
    assert np.allclose(K * c / W, k, rtol=0, atol=tol * np.abs(k).max())
    assert np.allclose(C * c * w / W, b, rtol=0, atol=tol * np.abs(b).max())


def test_dimensionless_numbers_of_the_published_example():
    f = FRISWELL
    k, b = short_bearing_coefficients(EPS_FRISWELL)
    assert dimensionless_stiffness(K_FRISWELL, f["c"], f["W"]) == pytest.approx(k, rel=1e-3)
    assert dimensionless_damping(C_FRISWELL, f["c"], f["omega"], (0.0, -f["W"])) == pytest.approx(
        b, rel=1e-3
    )
    s = sommerfeld_number(viscosity=f["mu"], omega=f["omega"], radius=f["R"], length=f["L"],
                          clearance=f["c"], load=f["W"])  # fmt: skip
    # the example's load and eps: S of the closed form at eps = 0.2663 (4 figures)
    assert s == pytest.approx(short_bearing_sommerfeld(EPS_FRISWELL, f["L"] / (2 * f["R"])),
                              rel=1e-3)  # fmt: skip


def test_load_frame_of_a_load_along_minus_y():
    # x' = -y and y' = +x (a quarter turn ahead with rotation from x to y)
    k = np.array([[1.0, 2.0], [3.0, 4.0]])
    assert load_frame(k, (0.0, -5.0)) == pytest.approx(np.array([[4.0, -3.0], [-2.0, 1.0]]))
    assert load_frame(k, (7.0, 0.0)) == pytest.approx(k)


@pytest.mark.parametrize(("eps", "s_ref", "phi_ref"), [(0.4, 2.835, 61.2), (0.8, 0.263, 31.3)])
def test_film_at_eccentricity_against_raimondi_boyd(eps, s_ref, phi_ref):
    """L/D = 1/4, the feed line at the maximum film (reference file, sec. 1)."""
    grid = FilmGrid(180, 30)
    radius, clearance = 0.025, 50e-6
    length = 0.25 * 2 * radius
    line, theta0 = cell_feed_line(grid, length)
    geometry = FilmGeometry(radius=radius, length=length, clearance=clearance, grooves=(line,))
    film = film_at_eccentricity(geometry, eps, viscosity=0.01, omega_journal=300.0,
                                line_of_centres=theta0 + math.pi,
                                cavitation=Cavitation.SWIFT_STIEBER, grid=grid)  # fmt: skip
    # the reference file's tolerances: 2 % on S, 1 deg on phi
    assert film.sommerfeld == pytest.approx(s_ref, rel=0.02)
    assert math.degrees(film.attitude_angle) == pytest.approx(phi_ref, abs=1.0)
    assert film.solution.converged


def test_film_at_eccentricity_turns_the_load_into_gravity_against_someya():
    """Two 10 deg grooves at +-90 deg from the load (L/D 0.5, eps 0.5; sec. 4), the load
    along -y: the journal is turned until the film carries it there."""
    R, c, mu, omega = 0.025, 50e-6, 0.01, 300.0
    length = 0.5 * 2 * R
    grooves = axial_grooves([0.0, math.pi], math.radians(10.0), length, 0.0)
    geometry = FilmGeometry(radius=R, length=length, clearance=c, grooves=grooves)
    film = film_at_eccentricity(geometry, 0.5, viscosity=mu, omega_journal=omega,
                                cavitation=Cavitation.SWIFT_STIEBER,
                                grid=FilmGrid(360, 16))  # fmt: skip
    assert math.atan2(film.load[1], film.load[0]) == pytest.approx(-0.5 * math.pi, abs=1e-7)
    # reference file: 1 % on S, the 1 deg of sec. 1 on phi
    assert film.sommerfeld == pytest.approx(0.517, rel=0.01)
    assert math.degrees(film.attitude_angle) == pytest.approx(51.1, abs=1.0)
    # B in the frame of the load, 10 % (the reference file's band is 6-10 %)
    b_ref = np.array([[6.81, 2.10], [2.10, 2.60]])
    assert np.allclose(film.damping, b_ref, rtol=0.10, atol=0)


def test_groove_builders_place_the_regions():
    g = axial_grooves(np.radians([45, 135]), math.radians(20), 4e-3, 3e5, z_start=1e-3)
    assert [round(math.degrees(x.theta_start), 9) for x in g] == [35.0, 125.0]
    assert all(x.z_start == 1e-3 and x.z_end == 4e-3 and x.pressure == 3e5 for x in g)
    ring = circumferential_groove(1e-3, 2e-3, 2e5)
    assert ring.width == pytest.approx(2 * math.pi)
    grid = FilmGrid(36, 4)
    line, theta = cell_feed_line(grid, 1e-2)
    assert list(line.theta_cells(grid)) == [0]
    assert theta == pytest.approx(math.radians(5.0))
