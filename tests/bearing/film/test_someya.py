"""Two-axial-groove bearing against Someya's Journal-Bearing Databook (reference file, sec. 4).

The table's stiffness is that of the film with its boundaries held relative to the
line of centres (it obeys the rotation identity of such a film to its rounding), so
it is compared with :func:`line_of_centres_stiffness`; the solver's own K, with the
grooves fixed in the bearing, differs from it in the tangential column.
"""

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from turborotor.bearing.film import (
    Cavitation,
    FilmGeometry,
    FilmGrid,
    line_of_centres_stiffness,
    solve_film,
)

R, C_R, MU, OMEGA = 0.025, 50e-6, 0.01, 300.0
L = 0.5 * 2 * R
EPS = 0.5
# x along the load; K = k c / W, B = b c omega / W
S_REF, PHI_REF = 0.517, 51.1
K_REF = np.array([[2.89, 3.57], [-0.924, 2.03]])
B_REF = np.array([[6.81, 2.10], [2.10, 2.60]])
GRID = FilmGrid(360, 16)  # 1 deg around, as the reference file asks


@pytest.fixture(scope="module")
def someya(axial_grooves):
    # grooves 10 deg wide at +-90 deg from the load, at ambient pressure; Reynolds
    # (Swift-Stieber) condition. Find the direction of e at |e| = 0.5 c for which the
    # film force lies along -x (the load along +x).
    grooves = axial_grooves((90, 270), 10.0, L, 0.0)
    geometry = FilmGeometry(radius=R, length=L, clearance=C_R, grooves=grooves)
    last = {}

    def solve(psi, coefficients=False):
        e = EPS * C_R * np.array([math.cos(psi), math.sin(psi)])
        last["s"] = solve_film(
            geometry,
            viscosity=MU,
            omega_journal=OMEGA,
            eccentricity=e,
            cavitation=Cavitation.SWIFT_STIEBER,
            grid=GRID,
            coefficients=coefficients,
            initial=last.get("s"),
        )
        return last["s"]

    psi = brentq(lambda a: solve(a).force[1], math.radians(30), math.radians(70), xtol=1e-12)
    solution = solve(psi, coefficients=True)
    load = -solution.force[0]
    return solution, load


def test_sommerfeld_number_and_attitude(someya):
    solution, load = someya
    s = MU * OMEGA / (2 * math.pi) * L * 2 * R * (R / C_R) ** 2 / load
    # reference file: 1 % on S (measured -0.6 %); attitude to the 1 deg of sec. 1
    assert s == pytest.approx(S_REF, rel=0.01)
    assert math.degrees(solution.attitude_angle) == pytest.approx(PHI_REF, abs=1.0)


def _tangential_response(K, attitude):
    """``K (eps e_t)`` for the dimensionless ``K``: force per radian of turn, units of W."""
    e_t = np.array([-math.sin(attitude), math.cos(attitude)])
    return K @ (EPS * e_t)


def test_reference_table_holds_the_line_of_centres_identity():
    # Turning the film with its boundaries about the bearing axis turns the force:
    # K (z x e) = -z x F = (0, W) with F = -W x, i.e. K (eps e_t) = (0, 1) with the
    # dimensionless K. Someya's table meets it to its rounding: K to 3 figures (+-0.005 on
    # each of two terms of weight ~0.39 and ~0.31) and phi to 0.1 deg (+-0.05 deg
    # on |K e_r| ~ 4.6) bound the residual by about 0.006; measured (-0.004, -0.003)
    residual = _tangential_response(K_REF, math.radians(PHI_REF)) - np.array([0.0, 1.0])
    assert np.abs(residual).max() < 0.01


def test_fixed_grooves_break_the_identity(someya):
    # with the grooves fixed in the bearing, a tangential displacement also moves the
    # line of centres relative to the upstream groove (measured (+0.090, -0.132) at
    # 1 deg): the reason the fixed-groove K_yx is -0.752 against the table's -0.924
    solution, load = someya
    K = solution.K * C_R / load
    residual = _tangential_response(K, solution.attitude_angle) - np.array([0.0, 1.0])
    assert np.all(np.abs(residual) > 0.05)
    assert K[1, 0] == pytest.approx(-0.752, abs=0.01)  # 2, 1, 0.5 deg: -0.740, -0.752, -0.756


# measured deviations at 1 deg, line-of-centres K: -0.8, -0.7, +3.5, -1.6 %;
# B (the same in both definitions): -0.6, -4.5, -4.5, -4.6 %
COEFFICIENTS = [(i, j, which) for which in ("K", "B") for i in range(2) for j in range(2)]


@pytest.mark.parametrize(("i", "j", "which"), COEFFICIENTS)
def test_coefficients_within_ten_percent(someya, i, j, which):
    solution, load = someya
    if which == "K":
        K = line_of_centres_stiffness(solution.K, solution.eccentricity, solution.force)
        value = K[i, j] * C_R / load
    else:
        value = solution.C[i, j] * C_R * OMEGA / load
    ref = (K_REF if which == "K" else B_REF)[i, j]
    # the reference file's band for coefficients: 6-10 %; we hold each to 10 %
    assert value == pytest.approx(ref, rel=0.10)
