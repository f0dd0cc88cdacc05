"""The model -> transient system builder: linear limit against the linear analyses.

References: :func:`~turborotor.linear.unbalance_response` on the full (unreduced)
model for the synchronous response; the damped eigenvalues of the linearisation
at the static equilibrium for small free motion.
"""

import dataclasses

import numpy as np
import pytest

from turborotor.linear import unbalance_response
from turborotor.nonlinear import integrate, state_matrix, static_equilibrium, static_estimate
from turborotor.nonlinear.build import build_transient, pin_spin_ratio, thd_films
from turborotor.nonlinear.runup import EQUILIBRIUM_TOL, _synchronous_start
from turborotor.rotor import assemble
from turborotor.units import rad_s_to_hz, rpm_to_rad_s


@pytest.mark.parametrize("rpm", [60e3, 240e3])
def test_linear_films_give_the_linear_imbalance_response(tc_model, rpm):
    """Films kept as the file's coefficient tables: the integrated steady 1X response
    matches the full model's frequency-domain response within 1 % (asked).

    The integration starts on the synchronous orbit of the reduced system and runs 20
    revolutions; the 1X is fitted over the last 10. What remains is the reduction's
    error (0.3 % at 240 krpm, 2e-5 at 60 krpm, measured) and the tolerance's.
    """
    w = rpm_to_rad_s(rpm)
    outputs = tc_model.analysis.unbalance.output_stations
    tm = build_transient(tc_model, {}, w, output_stations=outputs, linear_films=True, gravity=0.0)
    assert tm.system.films == ()
    n = tm.system.n
    duration = 20 / rad_s_to_hz(w)
    r = integrate(
        tm.system,
        _synchronous_start(tm, np.zeros(n)),
        t1=duration,
        sample_rate=64 * rad_s_to_hz(w),
        rtol=1e-8,
        atol=1e-12,
    )
    assert r.attrs["ok"] == 1
    t = r["time"].values
    keep = t > duration / 2
    basis = np.c_[np.cos(w * t[keep]), np.sin(w * t[keep]), np.ones(keep.sum())]
    full = assemble(tc_model.system)
    linear = unbalance_response(full, w)["response"].isel(speed=0)
    for k, ref in enumerate(tm.nodes):
        node = full.dof_map.node(ref.body, ref.station)
        for d in range(2):
            c = np.linalg.lstsq(basis, r["y"].values[keep, tm.node_rows[k, d]], rcond=None)[0]
            expected = complex(linear.isel(node=node, direction=d))
            assert abs(c[0] - 1j * c[1] - expected) <= 0.01 * abs(expected), (ref, d)


def _films_at_equilibrium(model, rpm, held_thd):
    w = rpm_to_rad_s(rpm)
    films, _ = thd_films(model, held_thd(model, [30e3, 240e3]), w)
    tm = build_transient(model, films, w, output_stations=model.analysis.unbalance.output_stations)
    est = static_estimate(model.system, films, w, outer_spin_ratio=pin_spin_ratio(model))
    q = static_equilibrium(tm.system, tm.coordinates(est.displacement), tol=EQUILIBRIUM_TOL)
    return tm, est, q


def test_newton_agrees_with_the_short_bearing_estimate(tc_model, held_thd):
    """The rotor on two bearings is statically determinate: the estimate's bearing
    loads are exact, so Newton on the full nonlinear balance must land on the
    estimate's film positions, but for the ring's sag under its weight, which the
    estimate leaves out (its ring is a straight line): 2e-6 of the inner clearance,
    measured; 1e-5 allowed."""
    tm, est, q = _films_at_equilibrium(tc_model, 120e3, held_thd)
    found = tm.film_relative(q)
    guess = tm.film_relative(tm.coordinates(est.displacement))
    clearance = np.array([f.clearance for f in tm.system.films])
    np.testing.assert_allclose(found, guess, atol=1e-5 * clearance.min())


@pytest.mark.slow
def test_small_motion_follows_the_linearised_eigenvalue(tc_model, held_thd):
    """A perturbation of 1e-4 of the inner clearance along a mode of the linearisation
    grows (or decays) at its rate and turns at its frequency, within 2 % (asked).

    The least damped mode at 120 krpm grows (the oil whirl); the run is cut at 2.5
    e-foldings so that the motion stays within ~1e-3 of the clearance, where the film
    forces are linear to ~1e-3.
    """
    tm, _, q = _films_at_equilibrium(tc_model, 120e3, held_thd)
    y_eq = np.r_[q, np.zeros(tm.system.n)]
    free = dataclasses.replace(tm.system, imbalance=None)
    lam, V = np.linalg.eig(state_matrix(free, y_eq))
    # the least damped mode below the reduction's frequency limit, of a few 100 Hz+
    ok = (np.abs(lam.imag) < 0.5 * tm.reduced.frequency_limit) & (lam.imag > 2 * np.pi * 200)
    k = np.flatnonzero(ok)[np.argmax(lam.real[ok])]
    v, w_left = V[:, k], np.linalg.inv(V)[k]
    scale = 1e-4 * tm.system.films[0].clearance / np.abs(v[: tm.system.n]).max()
    duration = min(30 * 2 * np.pi / lam.imag[k], 2.5 / abs(lam.real[k]))
    r = integrate(
        free, y_eq + scale * np.real(v), t1=duration, sample_rate=40 * lam.imag[k] / (2 * np.pi),
        rtol=1e-8, atol=1e-15,
    )  # fmt: skip
    assert r.attrs["ok"] == 1
    z = (r["y"].values - y_eq) @ w_left
    t = r["time"].values
    keep = t > 0.2 * duration
    growth = np.polyfit(t[keep], np.log(np.abs(z[keep])), 1)[0]
    omega = np.polyfit(t[keep], np.unwrap(np.angle(z[keep])), 1)[0]
    assert growth == pytest.approx(lam.real[k], rel=0.02)
    assert omega == pytest.approx(lam.imag[k], rel=0.02)
