"""The compiled short-bearing transient force against closed forms, quadrature and itself.

References: Ocvirk's steady load and attitude (``closed_form``); the pi-film force
in the line-of-centres frame with squeeze and whirl (Childs, Turbomachinery
Rotordynamics, 1993, ch. 3), whose derivatives give the linearised coefficients;
Friswell et al. (2010) Example 5.5.1 for a published coefficient table.
"""

import math

import numpy as np
import pytest

from turborotor.bearing.film import short_bearing_attitude, short_bearing_force, short_bearing_load
from turborotor.bearing.film.short_bearing import (
    OK,
    OUTSIDE_CLEARANCE,
    short_bearing_batch,
    short_bearing_loads,
)

# Friswell, Penny, Garvey, Lees (2010), Example 5.5.1
R, C_R, L, MU, W_SPEED = 0.05, 0.1e-3, 0.03, 0.1, 157.1
K_PUBLISHED = np.array([[12.81, 16.39], [-25.06, 8.815]]) * 1e6
C_PUBLISHED = np.array([[232.9, -81.92], [-81.92, 294.9]]) * 1e3


def _loads(x, *, want_jac=False, c=C_R):
    out, jac = np.empty(4), np.empty((4, 6))
    status = short_bearing_loads(*x, MU, R, L, c, out, jac, want_jac)
    return status, out, jac


def _static_state(eps, omega_j=W_SPEED, omega_b=0.0):
    # load along -y on the journal; the line of centres leads it by the attitude angle
    direction = -math.pi / 2 + float(short_bearing_attitude(eps))
    e = eps * C_R * np.array([math.cos(direction), math.sin(direction)])
    return np.array([e[0], e[1], 0.0, 0.0, omega_j, omega_b]), direction


@pytest.mark.parametrize("eps", [0.01, 0.2, 0.5, 0.8, 0.95, 0.99])
def test_steady_force_is_ocvirk_load_and_attitude(eps):
    # the journal spins, the sleeve turns the other way: only the sum entrains the film
    x, _ = _static_state(eps, omega_j=0.7 * W_SPEED, omega_b=0.3 * W_SPEED)
    status, out, _ = _loads(x)
    assert status == OK
    expected = MU * W_SPEED * R * L**3 / C_R**2 * short_bearing_load(eps)
    # both closed forms: round-off (the 1/(1-eps^2)^k factors cost digits near 1)
    assert out[1] == pytest.approx(expected, rel=1e-12 / (1 - eps**2))
    assert abs(out[0]) < 1e-12 / (1 - eps**2) * expected


@pytest.mark.parametrize(
    ("e", "v"),
    [
        ((3e-5, -2e-5), (0.0, 0.0)),
        ((3e-5, -2e-5), (1e-3, -2e-3)),
        ((0.0, 0.0), (1e-3, 2e-4)),
        ((-6e-5, 4e-5), (-3e-3, 1e-3)),
        ((2e-6, 1e-6), (0.0, -5e-2)),
    ],
)
def test_squeeze_force_matches_quadrature_of_the_clipped_pressure(e, v):
    _, out, _ = _loads(np.array([*e, *v, W_SPEED, 0.0]))
    ref = short_bearing_force(
        radius=R, length=L, clearance=C_R, viscosity=MU, omega=W_SPEED, eccentricity=e, velocity=v
    )
    # midpoint rule on 20000 points with a clipped edge: relative error of order
    # n^-2 = 2.5e-9 times the integrand's curvature, 1e-7 of |F| at eps <= 0.72
    assert np.allclose(out[:2], ref, rtol=0, atol=1e-7 * np.abs(ref).max())


@pytest.mark.parametrize(
    "x",
    [
        (3e-5, -2e-5, 0.0, 0.0, W_SPEED, 0.0),
        (3e-5, -2e-5, 1e-3, -2e-3, 0.8 * W_SPEED, 0.2 * W_SPEED),
        (-6e-5, 4e-5, -3e-3, 1e-3, W_SPEED, 30.0),
        (1e-6, 2e-6, 2e-4, 0.0, W_SPEED, -20.0),
        (9.0e-5, 2e-5, 1e-4, 3e-4, W_SPEED, 0.0),
    ],
)
def test_jacobian_matches_central_differences(x):
    x = np.array(x)
    status, _, jac = _loads(x, want_jac=True)
    assert status == OK
    fd = np.empty((4, 6))
    for k in range(6):
        # step 1e-6 of each variable's scale: truncation ~1e-12, round-off ~1e-10
        scale = C_R if k < 2 else (C_R * W_SPEED if k < 4 else W_SPEED)
        d = 1e-6 * scale
        xp, xm = x.copy(), x.copy()
        xp[k] += d
        xm[k] -= d
        fd[:, k] = (_loads(xp)[1] - _loads(xm)[1]) / (2 * d)
    # each row relative to its largest entry, times the variable's scale (1e-6 asked)
    scales = np.array([C_R, C_R, C_R * W_SPEED, C_R * W_SPEED, W_SPEED, W_SPEED])
    a, b = jac * scales, fd * scales
    assert np.all(np.abs(a - b) <= 1e-6 * np.abs(b).max(axis=1, keepdims=True))


def _polar_coefficients(eps):
    """Linearised pi-film coefficients in the (radial, tangential) frame.

    From Childs' line-of-centres forces with ``s = mu R L^3 / c^2``, ``q = 1 - eps^2``:
    ``F_r = -s [eps^2 (w - 2 psi') / q^2 + pi (1 + 2 eps^2) eps' / (2 q^2.5)]`` and
    ``F_t = s [pi eps (w - 2 psi') / (4 q^1.5) + 2 eps eps' / q^2]``; a tangential
    displacement turns the force with the line of centres.
    """
    s, q, w, c = MU * R * L**3 / C_R**2, 1 - eps**2, W_SPEED, C_R
    fr = -s * w * eps**2 / q**2
    ft = s * w * math.pi * eps / (4 * q**1.5)
    e = eps * c
    K = np.array(
        [
            [s * w / c * 2 * eps * (1 + eps**2) / q**3, ft / e],
            [-s * w / c * math.pi / 4 * (1 + 2 * eps**2) / q**2.5, -fr / e],
        ]
    )
    C = np.array(
        [
            [s / c * math.pi * (1 + 2 * eps**2) / (2 * q**2.5), -2 * s * eps / (c * q**2)],
            [-2 * s * eps / (c * q**2), s / c * math.pi / (2 * q**1.5)],
        ]
    )
    return K, C


@pytest.mark.parametrize("eps", [0.05, 0.2663, 0.5, 0.7, 0.9])
def test_linearised_coefficients_match_the_closed_forms(eps):
    x, direction = _static_state(eps)
    _, _, jac = _loads(x, want_jac=True)
    rot = np.array(
        [[math.cos(direction), math.sin(direction)], [-math.sin(direction), math.cos(direction)]]
    )
    K = -rot @ jac[:2, :2] @ rot.T
    C = -rot @ jac[:2, 2:4] @ rot.T
    K_ref, C_ref = _polar_coefficients(eps)
    # closed form against closed form: round-off amplified by 1/(1-eps^2)^3.5
    tol = 1e-11 / (1 - eps**2) ** 3.5
    assert np.allclose(K, K_ref, rtol=0, atol=tol * np.abs(K_ref).max())
    assert np.allclose(C, C_ref, rtol=0, atol=tol * np.abs(C_ref).max())


def test_coefficients_match_the_published_table():
    x, _ = _static_state(0.2663)
    _, _, jac = _loads(x, want_jac=True)
    # four significant digits and a rounded eps (see test_closed_form): 0.2 % of the
    # largest entry
    assert np.allclose(-jac[:2, :2], K_PUBLISHED, rtol=0, atol=2e-3 * np.abs(K_PUBLISHED).max())
    assert np.allclose(-jac[:2, 2:4], C_PUBLISHED, rtol=0, atol=2e-3 * np.abs(C_PUBLISHED).max())


def test_torques_are_petroff_plus_the_moment_of_the_force():
    eps = 0.6
    x, _ = _static_state(eps, omega_j=W_SPEED, omega_b=0.25 * W_SPEED)
    _, out, _ = _loads(x)
    # the torques balance the moment of the force on the journal exactly
    moment = x[0] * out[1] - x[1] * out[0]
    assert out[2] + out[3] == pytest.approx(-moment, rel=1e-14)
    # the Couette part is Petroff's torque with the eccentricity factor
    petroff = 2 * math.pi * MU * R**3 * L * 0.75 * W_SPEED / C_R
    assert 0.5 * (out[3] - out[2]) == pytest.approx(petroff / math.sqrt(1 - eps**2), rel=1e-14)


def test_centred_journal_has_no_steady_force_and_finite_jacobian():
    status, out, jac = _loads(np.array([0.0, 0.0, 0.0, 0.0, W_SPEED, 0.0]), want_jac=True)
    assert status == OK
    assert np.all(out[:2] == 0.0)
    assert np.all(np.isfinite(jac))
    # the centred short bearing: K = (pi/4) s w / c * [[0, 1], [-1, 0]] (Childs, eps -> 0)
    s = MU * R * L**3 / C_R**2
    assert -jac[0, 1] == pytest.approx(math.pi / 4 * s * W_SPEED / C_R, rel=1e-13)


def test_outside_the_clearance_is_a_status_and_nan():
    for eps in (1.0, 1.2, np.nan):
        status, out, jac = _loads(np.array([eps * C_R, 0.0, 0.0, 0.0, W_SPEED, 0.0]), want_jac=True)
        assert status == OUTSIDE_CLEARANCE
        assert np.all(np.isnan(out))
        assert np.all(np.isnan(jac))
    # just inside: finite, and the force grows without bound
    status, out, _ = _loads(np.array([(1 - 1e-9) * C_R, 0.0, 0.0, 0.0, W_SPEED, 0.0]))
    assert status == OK
    assert np.all(np.isfinite(out))
    assert abs(out[0]) > 1e12


def test_batch_equals_single_evaluations():
    rng = np.random.default_rng(3)
    n = 16
    e = rng.uniform(-0.6, 0.6, (n, 2)) * C_R
    v = rng.normal(size=(n, 2)) * C_R * W_SPEED
    wj, wb = np.full(n, W_SPEED), rng.uniform(0, 50, n)
    e[3] = (1.1 * C_R, 0.0)
    out, jac = np.empty((n, 4)), np.empty((n, 4, 6))
    status = short_bearing_batch(e, v, wj, wb, MU, R, L, C_R, out, jac, True)
    assert status[3] == OUTSIDE_CLEARANCE
    for k in range(n):
        st, o, j = _loads(np.array([*e[k], *v[k], wj[k], wb[k]]), want_jac=True)
        assert st == status[k]
        np.testing.assert_array_equal(o, out[k])
        np.testing.assert_array_equal(j, jac[k])
