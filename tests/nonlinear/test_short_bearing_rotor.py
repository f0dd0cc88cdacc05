"""A rigid rotor on two short-bearing films: linear limit, oil whirl, integrator agreement.

The reference is the linear analysis at the static equilibrium: the damped
eigenvalues of the state matrix with the films' analytic stiffness and damping
(``state_matrix``, checked against finite differences and the closed-form
coefficients in ``tests/bearing/film/test_short_bearing.py``).
"""

import numpy as np
import pytest
from scipy.optimize import brentq

from turborotor.nonlinear import Method, integrate, state_matrix, static_equilibrium


def _linear(build, speed):
    system = build(speed)
    q = static_equilibrium(system)
    y_eq = np.r_[q, np.zeros(4)]
    lam, V = np.linalg.eig(state_matrix(system, y_eq))
    k = np.argmax(lam.real)  # the forward whirl mode (the least damped)
    return system, y_eq, lam[k], V[:, k], np.linalg.inv(V)[k]


def _observed_eigenvalue(build, speed, method=Method.DOPRI5, duration=0.04):
    """Growth rate and frequency of a small perturbation along the whirl mode."""
    system, y_eq, lam, v, w_left = _linear(build, speed)
    mode = np.real(v) / np.abs(v[:2]).max()
    y0 = y_eq + 1e-3 * system.films[0].clearance * mode
    r = integrate(
        system, y0, t1=duration, sample_rate=50 * speed / (2 * np.pi), rtol=1e-10,
        atol=1e-17, method=method,
    )  # fmt: skip
    # modal coordinate of the motion: z = w^H (y - y_eq) ~ z0 exp(lambda t)
    z = (r.y.values - y_eq) @ w_left
    t = r.time.values
    keep = t > 0.25 * duration  # let the other modes die out
    growth = np.polyfit(t[keep], np.log(np.abs(z[keep])), 1)[0]
    omega = np.polyfit(t[keep], np.unwrap(np.angle(z[keep])), 1)[0]
    return lam, growth + 1j * omega, r


@pytest.mark.parametrize("speed", [800.0, 1500.0])
def test_small_perturbation_follows_the_linear_eigenvalue(rotor_on_short_bearings, speed):
    lam, observed, r = _observed_eigenvalue(rotor_on_short_bearings, speed)
    assert r.attrs["ok"] == 1
    # a stable (800 rad/s) and an unstable (1500 rad/s) whirl: growth rate and
    # frequency within 2 % (asked); the perturbation of 1e-3 c leaves the film
    # linear to ~1e-3
    assert np.sign(observed.real) == np.sign(lam.real)
    assert observed.real == pytest.approx(lam.real, rel=0.02)
    assert observed.imag == pytest.approx(lam.imag, rel=0.02)


def _threshold(build):
    return brentq(lambda w: _linear(build, w)[2].real, 900.0, 1400.0, xtol=1e-3)


def test_oil_whirl_onset_and_half_speed_whirl(rotor_on_short_bearings):
    onset_linear = _threshold(rotor_on_short_bearings)
    speeds = np.array([0.95, 1.05]) * onset_linear
    growth = []
    for speed in speeds:
        _, observed, _ = _observed_eigenvalue(rotor_on_short_bearings, speed, duration=0.05)
        growth.append(observed.real)
        # the whirl is subsynchronous, near half speed (short bearing: 0.47-0.52)
        assert 0.4 < observed.imag / speed < 0.55
    assert growth[0] < 0 < growth[1]
    # onset from the integrations: the growth rate's zero, linearly interpolated
    onset = speeds[0] - growth[0] * (speeds[1] - speeds[0]) / (growth[1] - growth[0])
    # within 2 % of the linear threshold (asked); the interpolation over +-5 % of
    # speed adds the curvature of Re(lambda), a few 1e-3
    assert onset == pytest.approx(onset_linear, rel=0.02)


def test_implicit_and_explicit_agree_on_the_whirl(rotor_on_short_bearings):
    # an unstable speed: the whirl grows from 5 % of the clearance to a large orbit
    system, y_eq, _, v, _ = _linear(rotor_on_short_bearings, 1500.0)
    y0 = y_eq + 0.05 * system.films[0].clearance * np.real(v) / np.abs(v[:2]).max()
    runs = [
        integrate(system, y0, t1=0.05, sample_rate=20_000, rtol=1e-8, atol=1e-15, method=m)
        for m in Method
    ]
    a, b = (r.y.values[:, :4] for r in runs)
    scale = np.abs(a[:, :2] - y_eq[:2]).max()
    # within 1 % (asked) of the largest excursion, and far better at this tolerance
    assert np.abs(a - b)[:, :2].max() < 1e-3 * scale


def test_held_jacobian_agrees_with_the_explicit_method_on_the_whirl(rotor_on_short_bearings):
    # the W-method property: a Jacobian held over up to 20 steps keeps the order, so
    # the held run agrees with Dormand-Prince as the fresh one does
    system, y_eq, _, v, _ = _linear(rotor_on_short_bearings, 1500.0)
    y0 = y_eq + 0.05 * system.films[0].clearance * np.real(v) / np.abs(v[:2]).max()
    kw = {"t1": 0.05, "sample_rate": 20_000, "rtol": 1e-8, "atol": 1e-15}
    held = integrate(system, y0, method=Method.ROS34PW2, jacobian_age=20, **kw)
    fresh = integrate(system, y0, method=Method.ROS34PW2, **kw)
    rk = integrate(system, y0, method=Method.DOPRI5, **kw)
    a, b = held.y.values[:, :2], rk.y.values[:, :2]
    scale = np.abs(b - y_eq[:2]).max()
    # within 1 % (asked) of the largest excursion, and far better at this tolerance
    assert np.abs(a - b).max() < 1e-3 * scale
    assert held.attrs["jacobian_evaluations"] < 0.5 * fresh.attrs["jacobian_evaluations"]
