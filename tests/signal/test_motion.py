"""Total motion, orbits and deflected shapes of histories with known content."""

import numpy as np
import pytest

from turborotor.signal import (
    deflected_shape,
    mode_shape,
    orbit,
    orbit_radius,
    peak_excursion,
    select_node,
    total_motion,
)

N = 2048


def test_commensurate_crests_add():
    # A1 cos(w t) + A2 cos(2 w t) over whole revolutions, sampled at t = 0: both crests
    # coincide at the samples k = 8 m, so the 0-pk is exactly A1 + A2, whatever the
    # static offset; the mean of whole periods is exactly the offset
    t = np.arange(N) / 8.0  # 8 samples per revolution, 256 revolutions
    x = 15e-6 + 3e-6 * np.cos(2 * np.pi * t) + 1e-6 * np.cos(4 * np.pi * t)
    assert peak_excursion(x) == pytest.approx(4e-6, rel=1e-9)


def test_opposed_tones_cancel():
    # the 0-pk of a sum is not the sum of the amplitudes: two equal tones in
    # antiphase (e.g. two nodes' contributions) give no motion at all
    t = np.arange(N) / 10.3
    x = 2e-6 * np.cos(2 * np.pi * t) + 2e-6 * np.cos(2 * np.pi * t + np.pi)
    # rounding only: cos(th + pi) = -cos(th) to ~th eps at th <= 1,300 rad
    assert peak_excursion(x) < 1e-18


def test_incommensurate_sum_against_dense_maximum():
    # 1X + 0.43X + 2.1X at 25 samples per revolution vs the same sum sampled 64 times
    # denser. Near the true crest t* (x' = 0), the nearest sample lies within
    # h/2 = 1/(2 fs), so it reads low by at most max|x''| (h/2)^2 / 2
    # <= sum A_j (pi f_j / fs)^2 / 2; it can never read high
    f = np.array([1.0, 0.43, 2.1])
    A = np.array([5e-6, 3e-6, 1e-6])
    phase = np.array([0.3, 1.7, -0.4])
    fs = 25.0

    def x(t):
        return (A * np.cos(2 * np.pi * np.outer(t, f) + phase)).sum(axis=1)

    coarse = x(np.arange(N) / fs)
    dense_t = np.arange(64 * (N - 1) + 1) / (64 * fs)
    mean = coarse.mean()
    dense_max = np.max(np.abs(x(dense_t) - mean))
    bound = (A * (np.pi * f / fs) ** 2).sum() / 2
    got = peak_excursion(coarse)
    assert dense_max - bound <= got <= dense_max + 1e-18
    assert got < A.sum()  # the crests of incommensurate tones do not all meet here


def test_orbit_radius_of_circle_and_ellipse():
    # a forward circular orbit of radius r about an offset centre: r; an ellipse of
    # semi-axes a > b: a (sampled at its vertices, 16 samples per revolution)
    th = 2 * np.pi * np.arange(N) / 16
    r = 4e-6
    x, y = 1e-5 + r * np.cos(th), -2e-5 + r * np.sin(th)
    assert orbit_radius(x, y) == pytest.approx(r, rel=1e-12)
    a, b = 5e-6, 2e-6
    assert orbit_radius(a * np.cos(th + 0.1), b * np.sin(th + 0.1)) == pytest.approx(
        a,
        rel=(2 * np.pi / 16) ** 2,  # sampled 0.1 rad from the vertex: 1 - cos-like
    )


def _shapes():
    # a known complex SSV shape over 4 nodes and 2 directions (forward conical-like
    # whirl: y lags x by 90 deg) and a different 1X shape
    ssv = np.array([[3.0, -3.0j], [1.0 + 1.0j, 1.0 - 1.0j], [-2.0, 2.0j], [0.5j, 0.5]]) * 1e-6
    one_x = np.array([[5.0, -5.0j], [4.0, -4.0j], [3.0, -3.0j], [1.0, -1.0j]]) * 1e-6
    return ssv, one_x


def test_mode_shape_recovers_a_known_complex_shape():
    # phase relative to node 0, direction y; 1X fitted jointly (4.3 bins of SSV
    # separation would otherwise leak 1X's skirt in); noise 0.01 um moves an amplitude
    # by ~sigma sqrt(3/N) = 0.4 nm, 0.1 % of the smallest (0.5 um): bounds 1 %
    ssv, one_x = _shapes()
    fs, shaft = 20_000.0, 1000.0
    f_ssv = 0.42 * shaft
    t = np.arange(N) / fs
    q = np.real(ssv[..., None] * np.exp(2j * np.pi * f_ssv * t))
    q += np.real(one_x[..., None] * np.exp(2j * np.pi * shaft * t))
    q += 0.01e-6 * np.random.default_rng(7).standard_normal(q.shape)
    Z = mode_shape(q, fs, f_ssv, reference=(0, 1), others=(shaft,))
    expect = ssv * np.conj(ssv[0, 1]) / abs(ssv[0, 1])
    np.testing.assert_allclose(np.abs(Z), np.abs(expect), rtol=0.01)
    np.testing.assert_allclose(np.angle(Z / expect), 0.0, atol=0.01)
    assert np.angle(Z[0, 1]) == pytest.approx(0.0, abs=1e-12)


def test_deflected_shape_dataset(synth):
    ssv, one_x = _shapes()
    shaft = np.array([800.0, 1200.0])
    fs = 20_000.0
    ds = synth.transient_dataset(shaft, fs, {1.0: one_x, 0.45: ssv})
    out = deflected_shape(ds, [0.45 * shaft[0], np.nan], reference_node=0)
    expect = ssv * np.conj(ssv[0, 1]) / abs(ssv[0, 1])
    # noise-free: only the estimator's leakage bias, ~1e-9
    np.testing.assert_allclose(out["shape"].values[0], expect, rtol=0, atol=1e-14)
    assert np.isnan(out["amplitude"].values[1]).all()  # no SSV frequency: no shape
    assert out["amplitude"].attrs["units"] == "m"
    assert out.attrs["reference_direction"] == "y"


def test_total_motion_dataset(synth):
    # 1X and 2X at 16 samples per rev over 128 whole revolutions: in x both crests sit
    # at the samples t = 0, 16, ... (cosines), so the 0-pk is |1X| + |2X|; in y (sines,
    # 3 sin th + sin 2 th) they do not meet and the 0-pk is less. The forward circular
    # orbits of both orders are farthest out where they align, at th = 0: r = sum
    one_x = np.array([[3e-6, -3e-6j], [1e-6, -1e-6j]])
    two_x = np.array([[1e-6, -1e-6j], [0.5e-6, -0.5e-6j]])
    ds = synth.transient_dataset(np.array([1000.0]), 16_000.0, {1.0: one_x, 2.0: two_x})
    out = total_motion(ds)
    motion = out["total_motion"].values[0]
    np.testing.assert_allclose(motion[:, 0], [4e-6, 1.5e-6], rtol=1e-12)
    assert np.all(motion[:, 1] < 0.9 * motion[:, 0])
    np.testing.assert_allclose(out["orbit_radius"].values[0], [4e-6, 1.5e-6], rtol=1e-12)
    assert out["total_motion"].attrs["units"] == "m"
    assert out["orbit_radius"].dims == ("speed", "node")


def test_orbit_and_node_selection(synth):
    one_x = np.array([[3e-6, -3e-6j], [1e-6, -1e-6j], [2e-6, -2e-6j]])
    ds = synth.transient_dataset(np.array([1000.0, 2000.0]), 20_000.0, {1.0: one_x})
    ring = orbit(ds, body="ring_tb", station=0)
    assert set(ring.data_vars) == {"x", "y"}
    assert ring["x"].dims == ("speed", "time")
    np.testing.assert_allclose(np.hypot(ring["x"], ring["y"]), 2e-6, rtol=1e-12)
    assert int(select_node(ds, body="rotor", station=1)["node"]) == 1
    with pytest.raises(ValueError, match="0 nodes"):
        select_node(ds, body="rotor", station=9)


def test_failed_history_gives_nan_motion(synth):
    # a NaN sample (failed integration) makes that history's motion NaN, not the
    # maximum of the samples that remain
    one_x = np.array([[3e-6, -3e-6j], [1e-6, -1e-6j]])
    ds = synth.transient_dataset(np.array([1000.0, 2000.0]), 16_000.0, {1.0: one_x})
    ds["displacement"][1, 5, 0, 1] = np.nan
    out = total_motion(ds)
    assert np.isnan(out["total_motion"].values[1, 0, 1])
    assert np.isnan(out["orbit_radius"].values[1, 0])
    assert np.isfinite(out["total_motion"].values[0]).all()
