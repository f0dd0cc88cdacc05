"""1X, SSV and supersynchronous components of synthetic histories with known tones.

The issue's check: synthetic signals with known 1X, SSV and noise are decomposed
within 1 % in amplitude and one frequency bin.
"""

import numpy as np
import pytest

from turborotor.signal import PeakRules, components, extract_components

N = 2048

#: shaft frequency (Hz) and samples per revolution: 500-4000 Hz, 8-25 samples per rev.
#: 8 and 16 put 1X on a bin (k = 256, 128); 2048 / 100.5 puts it half-way between bins
#: (the worst scalloping, -1.42 dB for Hann); the others fall at arbitrary offsets.
SPEED_CASES = [
    (500.0, 25.0),
    (750.0, 2048.0 / 100.5),
    (1000.0, 16.0),
    (1500.0, 20.0),
    (2000.0, 12.0),
    (3000.0, 10.0),
    (4000.0, 8.0),
]

#: the issue's requirement; the frequency bound is one bin, f_s / N
AMP_RTOL = 0.01


def _found(c):
    """order -> (frequency, amplitude) of the components the synthetic signal holds."""
    return {
        1.0: (c.freq_1x, c.amp_1x),
        0.45: (c.ssv_frequency[0], c.ssv_amplitude[0]),
        0.23: (c.ssv_frequency[1], c.ssv_amplitude[1]),
        2.0: (c.super_frequency[0], c.super_amplitude[0]),
    }


@pytest.mark.parametrize(("shaft", "spr"), SPEED_CASES)
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_decomposition_within_one_percent_and_one_bin(synth, shaft, spr, seed):
    # 1X 10 um, SSV 0.45X 6 um and 0.23X 3 um, 2X 2 um, white noise 0.05 um, and a
    # 20 um static offset. Noise alone moves an amplitude by ~sigma sqrt(3/N) = 2 nm
    # (0.1 % of the smallest tone), so a 1 % miss would be the estimator's own fault;
    # the frequency bound is the one bin, the estimator's own error ~0.002 bin.
    fs = shaft * spr
    x = synth.tone_signal(fs, shaft, synth.TONES, noise=synth.NOISE, seed=seed, offset=20e-6)
    c = extract_components(x, fs, shaft)
    assert c.has_1x
    assert (c.n_ssv, c.n_super) == (2, 1)
    found = _found(c)
    for order, amp, _ in synth.TONES:
        f, a = found[order]
        assert a == pytest.approx(amp, rel=AMP_RTOL), order
        assert abs(f - order * shaft) < fs / N, order
    # the SSV of the segment is the largest one, 0.45X
    assert c.amp_ssv == c.ssv_amplitude[0]
    assert abs(c.whirl_ratio - 0.45) < (fs / N) / shaft


@pytest.mark.parametrize(("shaft", "spr"), SPEED_CASES[::3])
def test_noise_free_decomposition_is_exact(synth, shaft, spr):
    # without noise the interpolated DFT plus least-squares refit leaves only its own
    # bias: the images' and far skirts' leakage, ~1e-5 bin and ~1e-9 in amplitude
    fs = shaft * spr
    c = extract_components(synth.tone_signal(fs, shaft, synth.TONES), fs, shaft)
    for order, amp, _ in synth.TONES:
        f, a = _found(c)[order]
        assert a == pytest.approx(amp, rel=1e-7)
        assert abs(f - order * shaft) < 1e-3 * fs / N


def test_no_ssv_is_flagged_not_missing(synth):
    shaft, fs = 2000.0, 24_000.0
    x = synth.tone_signal(fs, shaft, [(1.0, 5e-6, 0.0), (2.0, 1e-6, 0.5)], noise=0.01e-6)
    c = extract_components(x, fs, shaft)
    assert c.has_1x
    assert c.amp_1x == pytest.approx(5e-6, rel=AMP_RTOL)
    assert c.n_ssv == 0
    assert np.isnan(c.amp_ssv)
    assert np.isnan(c.freq_ssv)
    assert np.isnan(c.whirl_ratio)


def test_ssv_close_to_1x(synth):
    # 0.95X at 25 samples per rev lies 4.1 bins below 1X, outside the 2-bin 1X
    # tolerance: it is an SSV, and the leakage-cancelling refit keeps both within 1 %
    shaft, fs = 1000.0, 25_000.0
    tones = [(1.0, 10e-6, 0.0), (0.95, 2e-6, 1.0)]
    c = extract_components(synth.tone_signal(fs, shaft, tones, noise=0.01e-6), fs, shaft)
    assert c.amp_1x == pytest.approx(10e-6, rel=AMP_RTOL)
    assert c.n_ssv == 1
    assert c.amp_ssv == pytest.approx(2e-6, rel=AMP_RTOL)
    assert abs(c.freq_ssv - 950.0) < fs / N


def test_1x_missing(synth):
    # a pure subsynchronous limit cycle: no tone within 2 bins of the shaft frequency
    shaft, fs = 3000.0, 30_000.0
    c = extract_components(synth.tone_signal(fs, shaft, [(0.4, 8e-6, 0.2)]), fs, shaft)
    assert not c.has_1x
    assert np.isnan(c.amp_1x)
    assert np.isnan(c.freq_1x)
    assert c.amp_ssv == pytest.approx(8e-6, rel=AMP_RTOL)


def test_1x_tolerance_rule(synth):
    # a tone 1.5 bins above the shaft frequency is 1X; one 3 bins above is not (it
    # is then a supersynchronous tone)
    shaft, fs = 1000.0, 20_480.0  # bin width 10 Hz
    near = extract_components(synth.tone_signal(fs, 1015.0, [(1.0, 1e-6, 0.0)]), fs, shaft)
    assert near.has_1x
    assert near.freq_1x == pytest.approx(1015.0, abs=0.1)
    far = extract_components(synth.tone_signal(fs, 1030.0, [(1.0, 1e-6, 0.0)]), fs, shaft)
    assert not far.has_1x
    assert far.n_super == 1


def test_the_ssv_is_the_largest_and_max_ssv_truncates(synth):
    shaft, fs = 1500.0, 30_000.0
    tones = [(1.0, 4e-6, 0.0), (0.45, 1e-6, 0.0), (0.23, 3e-6, 1.0), (0.7, 2e-6, 2.0)]
    x = synth.tone_signal(fs, shaft, tones)
    c = extract_components(x, fs, shaft, rules=PeakRules(max_ssv=2))
    np.testing.assert_allclose(c.ssv_amplitude, [3e-6, 2e-6], rtol=1e-6)
    assert abs(c.freq_ssv - 0.23 * shaft) < fs / N
    assert c.whirl_ratio == pytest.approx(0.23, abs=1e-4)


def test_supersynchronous_components(synth):
    # 2X and a combination tone 1X + 0.45X, with their orders
    shaft, fs = 1000.0, 12_000.0
    tones = [(1.0, 5e-6, 0.0), (0.45, 2e-6, 0.0), (1.45, 1e-6, 0.0), (2.0, 0.5e-6, 0.0)]
    c = extract_components(synth.tone_signal(fs, shaft, tones), fs, shaft)
    np.testing.assert_allclose(c.super_amplitude[:2], [1e-6, 0.5e-6], rtol=1e-6)
    np.testing.assert_allclose(c.super_frequency[:2] / shaft, [1.45, 2.0], atol=1e-4)
    assert c.n_super == 2
    assert np.isnan(c.super_amplitude[2:]).all()


def test_shaft_above_nyquist_is_refused(synth):
    with pytest.raises(ValueError, match="Nyquist"):
        extract_components(np.ones(N), 1000.0, 600.0)


def test_dataset_components_over_speeds(synth):
    # one sample rate for all speeds (25 kHz): 8 to 25 samples per rev
    shaft = np.array([1000.0, 1700.0, 2400.0, 3125.0])
    fs = 25_000.0
    x_shape = np.array([[10e-6, -10e-6j], [4e-6, -4e-6j], [1e-6, -1e-6j]])
    ssv_shape = np.array([[6e-6, -6e-6j], [-2e-6, 2e-6j], [3e-6, -3e-6j]])
    ds = synth.transient_dataset(shaft, fs, {1.0: x_shape, 0.45: ssv_shape}, noise=0.02e-6, seed=5)
    ds["displacement"][1, 100, 2, 0] = np.nan  # a failed integration at one history
    out = components(ds)
    assert out["amp_1x"].dims == ("speed", "node", "direction")
    assert out["amp_1x"].attrs["units"] == "m"
    ok = out["computed"].values
    assert not ok[1, 2, 0]
    assert ok.sum() == ok.size - 1
    np.testing.assert_allclose(
        out["amp_1x"].values[ok], np.abs(np.broadcast_to(x_shape, ok.shape))[ok], rtol=AMP_RTOL
    )
    np.testing.assert_allclose(
        out["amp_ssv"].values[ok], np.abs(np.broadcast_to(ssv_shape, ok.shape))[ok], rtol=AMP_RTOL
    )
    np.testing.assert_allclose(out["whirl_ratio"].values[ok], 0.45, atol=fs / N / shaft.min())
    # missing computation: NaN with computed False, not a "no SSV"
    assert np.isnan(out["amp_ssv"].values[1, 2, 0])
    assert out["has_ssv"].values[ok].all()
    assert out["shaft_frequency"].values == pytest.approx(shaft)
    assert out["body"].values[-1] == "ring_tb"
    assert out.attrs["rule_tol_1x_bins"] == 2.0
