"""The peak rules: band, local maxima, merging and the floors on estimated amplitudes."""

import numpy as np
import pytest

from turborotor.signal import PeakRules, Window, find_tones

N = 2048
FS = 20_000.0
DF = FS / N


def _tone(k, amp=1.0, phase=0.0):
    return amp * np.cos(2 * np.pi * k * np.arange(N) / N + phase)


@pytest.mark.parametrize("delta", [0.0, 0.2, 0.5, 0.8])
def test_one_hann_tone_is_one_peak(delta):
    # the sampled Hann side lobes fall monotonically: a lone tone has one local maximum
    tones = find_tones(_tone(300 + delta, 4e-6), FS, rules=PeakRules(rel_floor=1e-6))
    assert tones.frequency.size == 1
    assert tones.frequency[0] / DF == pytest.approx(300 + delta, abs=1e-5)
    assert tones.amplitude[0] == pytest.approx(4e-6, rel=1e-8)
    assert tones.bin_width == DF


@pytest.mark.parametrize("delta", [0.0, 0.5])
def test_relative_floor_acts_on_estimated_amplitudes(delta):
    # a tone 1.1 % of the largest stays whatever its bin offset, although its peak bin
    # reads 0.849 x 1.1 % = 0.93 % at half a bin; one at 0.9 % goes
    big = _tone(400.0, 1.0)
    kept = find_tones(big + _tone(150 + delta, 0.011), FS)
    assert kept.frequency.size == 2
    assert kept.amplitude[0] == pytest.approx(0.011, rel=1e-6)
    dropped = find_tones(big + _tone(150 + delta, 0.009), FS)
    assert dropped.frequency.size == 1


def test_absolute_floor_rejects_noise_alone():
    # pure noise: a relative floor ranks its largest bumps as tones; an absolute floor
    # above the noise's bins (sigma sqrt(3/N) ~ 0.04 sigma each, max over 1,000 bins
    # < 0.2 sigma) leaves nothing
    x = 1e-8 * np.random.default_rng(3).standard_normal(N)
    assert find_tones(x, FS).frequency.size > 0
    assert find_tones(x, FS, rules=PeakRules(abs_floor=1e-8)).frequency.size == 0


def test_zero_signal_has_no_tones():
    tones = find_tones(np.full(N, 7e-6), FS)  # a static offset only
    assert tones.frequency.size == 0


def test_band_starts_at_min_bin():
    # a tone on bin 2 lies in the 0 Hz leakage region and is not searched; on bin 4 it is
    assert find_tones(_tone(2.0), FS).frequency.size == 0
    t4 = find_tones(_tone(4.0), FS)
    assert t4.frequency[0] / DF == pytest.approx(4.0, abs=1e-3)
    assert find_tones(_tone(2.0), FS, rules=PeakRules(min_bin=2)).frequency.size == 1


def test_close_maxima_merge_to_the_larger():
    # two tones 2 bins apart lie within one Hann main lobe: one peak, the larger
    x = _tone(200.0, 1.0) + _tone(202.4, 0.5)
    tones = find_tones(x, FS, rules=PeakRules(rel_floor=1e-6))
    near = tones.frequency[np.abs(tones.frequency / DF - 201) < 3]
    assert near.size == 1


def test_rectangular_window_finds_on_bin_tones():
    x = _tone(100.0, 1.0) + _tone(40.0, 0.5)
    tones = find_tones(x, FS, window=Window.RECTANGULAR)
    np.testing.assert_allclose(tones.frequency / DF, [40.0, 100.0], atol=1e-9)
    np.testing.assert_allclose(tones.amplitude, [0.5, 1.0], rtol=1e-9)


@pytest.mark.parametrize(
    "kwargs",
    [
        {"rel_floor": 1.0},
        {"abs_floor": -1.0},
        {"min_bin": 1},
        {"min_separation": 1},
        {"tol_1x_bins": 0.0},
        {"max_ssv": 0},
        {"n_iter": -1},
    ],
)
def test_rules_are_validated(kwargs):
    with pytest.raises(ValueError, match=next(iter(kwargs))):
        PeakRules(**kwargs)


def test_non_finite_segment_is_refused():
    x = _tone(100.0)
    x[10] = np.nan
    with pytest.raises(ValueError, match="non-finite"):
        find_tones(x, FS)
