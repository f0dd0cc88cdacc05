"""The closed forms against the published short-bearing example (Friswell et al. 5.5.1)."""

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from turborotor.bearing.film import short_bearing_attitude, short_bearing_force, short_bearing_load

# Friswell, Penny, Garvey, Lees, Dynamics of Rotating Machines (2010), Example 5.5.1,
# as restated in the reference file (section 2)
R, C_R, L, MU, W_SPEED, LOAD = 0.05, 0.1e-3, 0.03, 0.1, 157.1, 525.0
EPS_PUBLISHED = 0.2663
K_PUBLISHED = np.array([[12.81, 16.39], [-25.06, 8.815]]) * 1e6
C_PUBLISHED = np.array([[232.9, -81.92], [-81.92, 294.9]]) * 1e3


def _force(e, v=(0.0, 0.0)):
    return short_bearing_force(
        radius=R,
        length=L,
        clearance=C_R,
        viscosity=MU,
        omega=W_SPEED,
        eccentricity=e,
        velocity=v,
    )


def _static_eccentricity(eps):
    # load along -y on the journal; the line of centres leads it by phi with rotation
    direction = -math.pi / 2 + float(short_bearing_attitude(eps))
    return eps * C_R * np.array([math.cos(direction), math.sin(direction)])


def test_eccentricity_from_the_published_load():
    scale = MU * W_SPEED * R * L**3 / C_R**2
    eps = brentq(lambda x: scale * short_bearing_load(x) - LOAD, 1e-6, 0.99)
    # the published eps has four digits: half a unit of the last is 5e-5
    assert eps == pytest.approx(EPS_PUBLISHED, abs=5e-5)


def test_quadrature_force_matches_ocvirk_load_and_attitude():
    eps = 0.5
    force = _force(_static_eccentricity(eps))
    expected = MU * W_SPEED * R * L**3 / C_R**2 * short_bearing_load(eps)
    # the film force balances a load along -y: |F| = W, F along +y; midpoint rule on
    # 20000 points: relative error ~ n^-2 = 2.5e-9, well inside 1e-7
    assert force[1] == pytest.approx(expected, rel=1e-7)
    assert abs(force[0]) < 1e-7 * expected


def test_coefficients_match_the_published_table():
    e = _static_eccentricity(EPS_PUBLISHED)
    K, C = np.empty((2, 2)), np.empty((2, 2))
    de, dv = 1e-9, 1e-6
    for a in range(2):
        step = np.eye(2)[a]
        K[:, a] = -(_force(e + de * step) - _force(e - de * step)) / (2 * de)
        C[:, a] = -(_force(e, dv * step) - _force(e, -dv * step)) / (2 * dv)
    # the table has four significant digits, and eps = 0.2663 is itself rounded (a
    # change of 5e-5 in eps moves the coefficients by up to ~0.05 %): 0.2 % on each
    # entry, relative to the largest entry of the matrix
    assert np.allclose(K, K_PUBLISHED, rtol=0, atol=2e-3 * np.abs(K_PUBLISHED).max())
    assert np.allclose(C, C_PUBLISHED, rtol=0, atol=2e-3 * np.abs(C_PUBLISHED).max())
