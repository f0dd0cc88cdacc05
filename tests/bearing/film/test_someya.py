"""Two-axial-groove bearing against Someya's Journal-Bearing Databook (reference file, sec. 4)."""

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from turborotor.bearing.film import Cavitation, FilmGeometry, FilmGrid, Groove, solve_film

R, C_R, MU, OMEGA = 0.025, 50e-6, 0.01, 300.0
L = 0.5 * 2 * R
EPS = 0.5
# x along the load; K = k c / W, B = b c omega / W
S_REF, PHI_REF = 0.517, 51.1
K_REF = np.array([[2.89, 3.57], [-0.924, 2.03]])
B_REF = np.array([[6.81, 2.10], [2.10, 2.60]])
GRID = FilmGrid(360, 16)  # 1 deg around, as the reference file asks


@pytest.fixture(scope="module")
def someya():
    # grooves 10 deg wide at +-90 deg from the load, at ambient pressure; Reynolds
    # (Swift-Stieber) condition. Find the direction of e at |e| = 0.5 c for which the
    # film force lies along -x (the load along +x).
    grooves = tuple(
        Groove(
            theta_start=math.radians(centre - 5),
            theta_end=math.radians(centre + 5),
            z_start=0.0,
            z_end=L,
            pressure=0.0,
        )
        for centre in (90, 270)
    )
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


# measured deviations at 1 deg: K -5.6, +2.5, -18.7, -9.8 %; B -0.6, -4.5, -4.5, -4.6 %
WITHIN_TEN_PERCENT = [
    (0, 0, "K"),
    (0, 1, "K"),
    (1, 1, "K"),
    (0, 0, "B"),
    (0, 1, "B"),
    (1, 0, "B"),
    (1, 1, "B"),
]


@pytest.mark.parametrize(("i", "j", "which"), WITHIN_TEN_PERCENT)
def test_coefficients_within_ten_percent(someya, i, j, which):
    solution, load = someya
    value = solution.K[i, j] * C_R / load if which == "K" else solution.C[i, j] * C_R * OMEGA / load
    ref = (K_REF if which == "K" else B_REF)[i, j]
    # the reference file's band for coefficients: 6-10 %; we hold each to 10 %
    assert value == pytest.approx(ref, rel=0.10)


@pytest.mark.xfail(
    strict=True,
    reason=(
        "K_yx = -0.752 against Someya's -0.924 (-19 %). It is the exact derivative of "
        "the discrete Swift-Stieber force (finite differences agree to 1e-4) and "
        "converges under refinement (-0.740, -0.752, -0.756 at 2, 1, 0.5 deg), so the "
        "gap is in the model or its definition, not in the linearisation: open"
    ),
)
def test_cross_stiffness_yx_within_ten_percent(someya):
    solution, load = someya
    assert solution.K[1, 0] * C_R / load == pytest.approx(K_REF[1, 0], rel=0.10)
