"""A full floating ring with its own spin state: torque balance, Jacobian, polar inertia.

The model is the floating-ring Jeffcott rotor of examples/frb_jeffcott_peer.toml on
held films (the peer's clearances and viscosities).
"""

import dataclasses
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import brentq

from turborotor.bearing.film.short_bearing import short_bearing_loads
from turborotor.io import load_model
from turborotor.model import Body, Disk, Material, ShaftElement
from turborotor.nonlinear import Method, derivative, integrate, state_matrix, static_equilibrium
from turborotor.nonlinear.build import build_transient, polar_inertia, thd_films
from turborotor.nonlinear.held_films import held_films, petroff_ring_ratio

ROOT = Path(__file__).parents[2]
INNER = (0.01, 0.0125, 0.02, 50e-6)  # mu, R, L, c of the peer's films
OUTER = (0.02, 0.02, 0.02, 70e-6)
SPEED = 2 * np.pi * 150.0  # below the whirl onset (~390 Hz in the run-up)


@pytest.fixture(scope="module")
def peer():
    model = load_model(ROOT / "examples" / "frb_jeffcott_peer.toml")
    ratio = petroff_ring_ratio(INNER, OUTER)
    thd = held_films(model, [10.0, 2e4], inner_clearance=INNER[3], outer_clearance=OUTER[3],
                     inner_viscosity=INNER[0], outer_viscosity=OUTER[0],
                     ring_speed_ratio=ratio)  # fmt: skip
    films, _ = thd_films(model, thd, SPEED)
    tm = build_transient(model, films, SPEED, ring_speed_ratio=ratio, free_ring=True)
    return model, tm, ratio


def test_polar_inertia_of_a_tube_and_disks():
    steel = Material(name="steel", density=7850.0, young_modulus=2.1e11, poisson_ratio=0.3)
    tube = ShaftElement(length=0.05, outer_diameter=0.04, inner_diameter=0.025, material=steel)
    body = Body(
        name="ring", elements=(tube,), disks=(Disk(station=0, mass=0.1, polar_inertia=2e-6),)
    )
    # a thin-walled or thick tube: m (D^2 + d^2) / 8
    expected = tube.mass * (0.04**2 + 0.025**2) / 8 + 2e-6
    assert polar_inertia(body) == pytest.approx(expected, rel=1e-14)


def test_the_ring_gets_a_spin_state_with_its_inertia_and_films(peer):
    _, tm, _ = peer
    s = tm.system
    assert s.spin_inertia == pytest.approx((2e-5,))  # two ends of 1e-5 kg m^2 (the model)
    for film, name in zip(s.films, tm.film_names, strict=True):
        if name.endswith("inner"):  # journal at the shaft speed, ring surface: the state
            assert (film.inner_speed_ratio, film.inner_spin, film.outer_spin) == (1.0, -1, 0)
        else:  # ring surface: the state, the casing still
            assert (film.inner_speed_ratio, film.inner_spin, film.outer_speed_ratio) == (
                0.0,
                0,
                0.0,
            )
    np.testing.assert_allclose(s.ring_gyroscopic[0], -s.ring_gyroscopic[0].T)


def test_the_jacobian_of_the_spin_state_matches_finite_differences(peer):
    _, tm, ratio = peer
    s = tm.system
    n = s.n
    q = static_equilibrium(s, omega=np.array([ratio * SPEED]))
    rng = np.random.default_rng(3)
    y = np.r_[q, 1e-3 * rng.standard_normal(n), 0.9 * ratio * SPEED]
    A = state_matrix(s, y)
    arrays = s.arrays()
    f0, f1 = np.empty(s.n_state), np.empty(s.n_state)
    # a position, a velocity and the spin state, each with a step far above round-off
    # (the accelerations reach 1e5 m/s^2) and far below the films' scales
    for j, h in ((n - 1, 1e-9), (2 * n - 1, 1e-5), (2 * n, 1e-3)):
        yp, ym = y.copy(), y.copy()
        yp[j] += h
        ym[j] -= h
        derivative(0.0, yp, arrays, f1)
        derivative(0.0, ym, arrays, f0)
        fd = (f1 - f0) / (2 * h)
        # central differences: truncation h^2 and round-off eps |f| / h, below 1e-7 of the column
        np.testing.assert_allclose(A[:, j], fd, rtol=1e-6, atol=1e-7 * np.abs(fd).max())


def _torque_balance(tm, y) -> float:
    """Ring speed ratio at which the short films' torques on the ring cancel at ``y``."""
    n = tm.system.n
    rel = tm.film_relative(y[:n])
    out, jac = np.empty(4), np.empty((4, 6))

    def torque(omega_r):
        total = 0.0
        for film, (ex, ey) in zip(tm.system.films, rel, strict=True):
            inner = film.inner_spin < 0
            wj, wb = (SPEED, omega_r) if inner else (omega_r, 0.0)
            p = (film.viscosity, film.radius, film.length, film.clearance)
            assert short_bearing_loads(ex, ey, 0.0, 0.0, wj, wb, *p, out, jac, False) == 0
            total += out[3] if inner else out[2]
        return total

    return brentq(torque, 1e-3 * SPEED, SPEED, xtol=1e-12) / SPEED


def test_the_ring_speed_settles_at_the_torque_balance_of_its_films(peer):
    _, tm, ratio = peer
    s = dataclasses.replace(tm.system, imbalance=None)
    n = s.n
    q = static_equilibrium(s, omega=np.array([ratio * SPEED]))
    # started at half the balance; the slowest mode of the state (ring speed with the
    # films' eccentricities) decays at 34 1/s, e^-27 over the 0.8 s
    y0 = np.r_[q, np.zeros(n), 0.5 * ratio * SPEED]
    r = integrate(s, y0, t1=0.8, sample_rate=2000.0, rtol=1e-8, atol=1e-12, method=Method.ROS34PW2)
    assert r.attrs["ok"] == 1
    y_end = r["y"].values[-1]
    settled = y_end[2 * n] / SPEED
    balance = _torque_balance(tm, y_end)
    # the state has settled: the remaining difference is the integration tolerance, 1e-8
    assert settled == pytest.approx(balance, rel=1e-6)
    # the Petroff ratio of centred films (the THD's start, and the peer's model) differs by
    # the eccentricity factor 1 / sqrt(1 - eps^2) of each film and the pressure torque
    # -(e x F) / 2: a few per cent at these eccentricities (0.1-0.2)
    assert settled == pytest.approx(ratio, rel=0.05)
