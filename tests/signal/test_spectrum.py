"""Windowed DFT spectra and the interpolated tone estimator against exact sinusoids."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from turborotor.signal import (
    Window,
    amplitude_spectrum,
    complex_spectrum,
    estimate_tones,
    fit_sinusoids,
    frequencies,
    interpolate_offset,
    window_response,
    window_samples,
)

N = 2048
FS = 10_000.0
DF = FS / N


def _tone(k, amp=1.0, phase=0.7, n=N, fs=FS):
    """A sinusoid at ``k`` bins (fractional allowed) of a record of ``n`` samples."""
    return amp * np.cos(2 * np.pi * k * np.arange(n) / n + phase)


def test_bins_are_fs_over_n():
    f = frequencies(N, FS)
    assert f.size == N // 2 + 1
    np.testing.assert_allclose(np.diff(f), FS / N, rtol=1e-12)
    assert f[-1] == pytest.approx(FS / 2)


@pytest.mark.parametrize("window", list(Window))
@pytest.mark.parametrize("k", [3, 100, 511])
def test_tone_on_a_bin_reads_its_amplitude(window, k):
    # coherent gain corrected: 2 |X_k| / sum(w) is exact on a bin for both windows
    # (the negative-frequency image lands on the zeros of the window's response)
    A = amplitude_spectrum(_tone(k, amp=3.5e-6) + 1e-4, FS, window=window)
    assert A[k] == pytest.approx(3.5e-6, rel=1e-12)
    assert np.argmax(A) == k


@pytest.mark.parametrize(
    ("window", "scallop"),
    [(Window.HANN, 8 / (3 * np.pi)), (Window.RECTANGULAR, 2 / np.pi)],
)
def test_half_bin_scalloping(window, scallop):
    # |W(1/2)| = sinc(1/2) / (1 - 1/4) = 8 / (3 pi) (Hann) and 2 / pi (rectangular), the
    # continuous-window limits [Harris 1978]; the discrete window differs by O(1/N^2)
    assert abs(window_response(window, N, 0.5)) == pytest.approx(scallop, rel=1e-6)
    assert window_response(window, N, 0.0) == pytest.approx(1.0, rel=1e-14)
    A = amplitude_spectrum(_tone(200.5), FS, window=window)
    # the peak bin alone reads A |W(1/2)| (plus the image's leakage, < 1e-3 at 400 bins)
    assert A[200] == pytest.approx(scallop, rel=2e-3)


def test_mean_is_removed_before_windowing():
    x = _tone(57.3, amp=1e-6)
    Z0 = complex_spectrum(x, FS)
    Z1 = complex_spectrum(x + 5e-3, FS)  # a static offset 5,000 times the vibration
    # rounding of the offset's 5e-3 at 1e-16 relative, times sqrt(N)
    np.testing.assert_allclose(Z1, Z0, rtol=0, atol=1e-16)


@pytest.mark.parametrize("delta", [0.0, 0.1, 0.25, 0.4, 0.5, 0.75, -0.3])
def test_hann_interpolation_of_a_single_tone(delta):
    # Grandke's ratio (1 + d) / (2 - d) is exact for the continuous Hann window; the
    # discrete window (O(1/N^2)) and the negative-frequency image 200 bins away
    # (Hann leakage ~ 1/(pi m^3)) leave ~1e-7 bin; the least-squares amplitude at so
    # near a frequency is exact to ~1e-12. The bounds give 10x margin.
    k = 100 + delta
    x = _tone(k, amp=2e-6, phase=-1.2)
    f, Z = estimate_tones(x, FS, [round(k)], n_iter=0)
    assert abs(f[0] / DF - k) < 1e-6
    assert abs(Z[0]) == pytest.approx(2e-6, rel=1e-10)
    assert np.angle(Z[0]) == pytest.approx(-1.2, abs=1e-5)


@pytest.mark.parametrize("delta", [0.1, 0.25, 0.5, 0.75])
def test_rectangular_interpolation_of_a_single_tone(delta):
    # Jain et al.'s alpha / (1 + alpha) is exact for one complex exponential; the image
    # of a real tone 200 bins away leaks ~1/(2 pi 200) into the ratio: <= 1e-3 bin
    k = 100 + delta
    f, Z = estimate_tones(_tone(k), FS, [100], window=Window.RECTANGULAR, n_iter=0)
    assert abs(f[0] / DF - k) < 1e-3
    assert abs(Z[0]) == pytest.approx(1.0, rel=1e-5)


def test_interpolation_without_neighbours_is_zero_offset():
    assert interpolate_offset(0.0, 1.0, 0.0) == 0.0
    assert interpolate_offset(0.0, 0.0, 0.0) == 0.0  # an empty bin gives no NaN
    # equal neighbours of a Hann peak: the tone is on the bin's far side only if one
    # neighbour is larger; alpha = 1/2 -> delta = 0
    assert interpolate_offset(0.5, 1.0, 0.5) == pytest.approx(0.0)


def test_leakage_cancelling_passes_resolve_close_tones():
    # 1X and a tone 10 times smaller 4 bins below it: the plain interpolation is
    # biased by the large tone's skirt (0.04 bin, 0.1 % here); the passes remove it
    shaft = 100.3
    x = _tone(shaft, 10.0, 0.3) + _tone(shaft - 4.1, 1.0, 1.0)
    bins = [100, 96]
    f0, _Z0 = estimate_tones(x, FS, bins, n_iter=0)
    f3, Z3 = estimate_tones(x, FS, bins, n_iter=3)
    err0 = abs(f0[1] / DF - (shaft - 4.1))
    err3 = abs(f3[1] / DF - (shaft - 4.1))
    assert err3 < 1e-5 < err0
    assert abs(Z3[1]) == pytest.approx(1.0, rel=1e-6)
    assert abs(Z3[0]) == pytest.approx(10.0, rel=1e-7)


def test_fit_sinusoids_recovers_complex_amplitudes():
    # at the exact frequencies the weighted least squares is exact: rounding only
    n = np.arange(N)
    f = np.array([123.4, 456.7, 1500.02])
    Z = np.array([1.0 + 2.0j, -0.5j, 0.25])
    x = 3.0 + np.real(Z[None, :] * np.exp(2j * np.pi * np.outer(n / FS, f))).sum(axis=1)
    np.testing.assert_allclose(fit_sinusoids(x, FS, f), Z, rtol=0, atol=1e-12)
    # batched: the same fit for every leading index
    X = np.stack([x, 2 * x])
    np.testing.assert_allclose(fit_sinusoids(X, FS, f)[1], 2 * Z, rtol=0, atol=1e-12)


def test_input_checks():
    with pytest.raises(ValueError, match="at least 8"):
        window_samples(Window.HANN, 4)
    with pytest.raises(ValueError, match="sample rate"):
        complex_spectrum(np.ones(64), 0.0)
    with pytest.raises(ValueError, match="one segment"):
        estimate_tones(np.ones((2, 64)), FS, [3])


@settings(max_examples=40, deadline=None)
@given(
    delta=st.floats(-0.5, 0.5),
    shift=st.floats(0.0, 1.0),
    scale=st.floats(1e-9, 1e3),
)
def test_amplitude_is_shift_invariant_and_linear(delta, shift, scale):
    # scaling the record scales the estimate (the estimator is homogeneous of degree 1):
    # to rounding. A time shift changes only the phases, and moves the estimates only
    # by the estimator's phase-dependent residual bias (the images' leakage, ~1e-6 bin,
    # whose amplitude effect is ~1e-10): bounds with 10x margin.
    k = 150 + delta
    base = _tone(k, amp=1.0, phase=0.4) + 0.3 * _tone(0.45 * k, amp=1.0, phase=2.0)
    moved = _tone(k, amp=1.0, phase=0.4 + 2 * np.pi * k * shift / N)
    moved = moved + 0.3 * _tone(0.45 * k, amp=1.0, phase=2.0 + 2 * np.pi * 0.45 * k * shift / N)
    bins = [round(k), round(0.45 * k)]
    f0, Z0 = estimate_tones(base, FS, bins)
    f1, Z1 = estimate_tones(moved, FS, bins)
    fs_, Zs = estimate_tones(moved * scale, FS, bins)
    np.testing.assert_allclose(np.abs(Zs) / scale, np.abs(Z1), rtol=1e-12)
    np.testing.assert_allclose(fs_, f1, rtol=1e-12)
    np.testing.assert_allclose(np.abs(Z1), np.abs(Z0), rtol=1e-8)
    np.testing.assert_allclose(f1 / DF, f0 / DF, rtol=0, atol=1e-5)
    np.testing.assert_allclose(np.abs(Z0), [1.0, 0.3], rtol=1e-8)
