"""Windowed DFT amplitude spectra and the frequency, amplitude and phase of tones.

A segment ``x_n = x(t_0 + n / f_s)``, ``n = 0 .. N-1``, has its mean removed (the
static equilibrium offset is not a vibration), is multiplied by a window ``w_n``
and transformed,

.. math::

    X_k = \\sum_{n=0}^{N-1} w_n (x_n - \\bar x)\\, e^{-2\\pi i k n / N},
    \\qquad f_k = k \\frac{f_s}{N}, \\quad k = 0 \\dots \\lfloor N/2 \\rfloor .

The bins are ``Delta f = f_s / N`` apart (4.9 Hz for the source's 2,048 samples at
0.1 ms). The one-sided 0-pk amplitude is ``A_k = 2 |X_k| / sum(w)`` (``|X_k| / sum(w)``
at 0 Hz and at the Nyquist bin): dividing by the window's sum corrects its coherent
gain (``sum(w) / N`` = 0.5 for Hann), so that a sinusoid of amplitude ``A`` that lies
on a bin reads ``A``. A sinusoid between bins reads less, by the window's
normalised response at the offset ``delta`` (bins) from the nearest bin,

.. math::

    W(\\delta) = \\frac{1}{\\sum w} \\sum_{n} w_n e^{2\\pi i \\delta n / N},

the scalloping loss: at ``delta = 1/2``, ``|W|`` = 0.849 (-1.42 dB) for Hann and
0.637 (-3.92 dB) for the rectangular window [1]_.

Tones are therefore measured in three steps (:func:`estimate_tones`):

1. the offset ``delta`` of each peak bin ``k`` from the ratio of its larger
   neighbour to it, ``alpha = |X_{k +- 1}| / |X_k|``, in closed form: for Hann
   ``delta = (2 alpha - 1) / (alpha + 1)`` (Grandke [2]_, from
   ``|W(delta)| ~ |sin(pi delta)| / (pi delta (1 - delta^2))``); for the
   rectangular window ``delta = alpha / (1 + alpha)`` (Jain et al. [3]_);
2. the complex amplitudes of all tones at once, by a window-weighted least-squares
   fit of sinusoids at those frequencies (plus a constant), which removes the
   leakage of each tone, and of its negative-frequency image, from the others;
3. the offsets again, each from the DFT of the segment less the fitted other tones;
   steps 2-3 are repeated ``n_iter`` times and step 2 closes.

A tone is ``x(t) = Re(Z e^{2 pi i f (t - t_0)})``: ``|Z|`` is its 0-pk amplitude and
``arg Z`` its phase at the segment's first sample ``t_0``.

References
----------
.. [1] F. J. Harris, On the use of windows for harmonic analysis with the discrete
   Fourier transform, Proceedings of the IEEE 66(1) (1978) 51-83.
.. [2] T. Grandke, Interpolation algorithms for discrete Fourier transforms of
   weighted signals, IEEE Transactions on Instrumentation and Measurement 32(2)
   (1983) 350-355.
.. [3] V. K. Jain, W. L. Collins, D. C. Davis, High-accuracy analog measurements via
   interpolated FFT, IEEE Transactions on Instrumentation and Measurement 28(2)
   (1979) 113-122.
"""

from __future__ import annotations

import enum
from functools import lru_cache

import numpy as np
import scipy.signal

__all__ = [
    "Window",
    "amplitude_spectrum",
    "complex_spectrum",
    "estimate_tones",
    "fit_sinusoids",
    "frequencies",
    "interpolate_offset",
    "window_response",
    "window_samples",
]


class Window(enum.Enum):
    """Data windows of the DFT (periodic forms, as spectral analysis uses them)."""

    HANN = "hann"
    RECTANGULAR = "rectangular"


def window_samples(window: Window, n: int) -> np.ndarray:
    """The ``n`` window weights ``w_n``, shape (n,), read-only."""
    if n < 8:
        raise ValueError(f"a spectrum needs at least 8 samples, got {n}")
    if not isinstance(window, Window):
        raise ValueError(f"unknown window {window!r}")
    return _window(window, int(n))


@lru_cache(maxsize=16)
def _window(window: Window, n: int) -> np.ndarray:
    w = scipy.signal.get_window("hann", n, fftbins=True) if window is Window.HANN else np.ones(n)
    w.flags.writeable = False
    return w


def frequencies(n: int, fs: float) -> np.ndarray:
    """Bin frequencies ``k f_s / N`` of the one-sided spectrum, Hz, shape (n // 2 + 1,)."""
    return np.fft.rfftfreq(n, d=1.0 / fs)


def _check_fs(fs: float) -> None:
    if not (np.isfinite(fs) and fs > 0.0):
        raise ValueError(f"the sample rate must be positive and finite, got {fs!r} Hz")


def complex_spectrum(x: np.ndarray, fs: float, *, window: Window = Window.HANN) -> np.ndarray:
    """Calibrated one-sided complex spectrum ``2 X_k / sum(w)`` of segments.

    Parameters
    ----------
    x : ndarray, shape (..., n)
        Uniformly sampled segments, time along the last axis.
    fs : float
        Sample rate, Hz.
    window : Window

    Returns
    -------
    ndarray, complex, shape (..., n // 2 + 1)
        ``Z_k``; ``|Z_k|`` is the 0-pk amplitude of a sinusoid on bin ``k`` and
        ``arg Z_k`` its phase at the first sample. Bins at :func:`frequencies`.
    """
    _check_fs(fs)
    x = np.asarray(x, dtype=float)
    n = x.shape[-1]
    w = window_samples(window, n)
    Z = np.fft.rfft((x - x.mean(axis=-1, keepdims=True)) * w, axis=-1) * (2.0 / w.sum())
    Z[..., 0] *= 0.5
    if n % 2 == 0:
        Z[..., -1] *= 0.5
    return Z


def amplitude_spectrum(x: np.ndarray, fs: float, *, window: Window = Window.HANN) -> np.ndarray:
    """One-sided 0-pk amplitude spectrum ``|Z_k|``, shape (..., n // 2 + 1), units of ``x``.

    See :func:`complex_spectrum`; a sinusoid between bins reads low by the
    scalloping loss ``|W(delta)|`` (use :func:`estimate_tones` for its amplitude).
    """
    return np.abs(complex_spectrum(x, fs, window=window))


def window_response(window: Window, n: int, delta: np.ndarray) -> np.ndarray:
    """Normalised window response ``W(delta)`` at offsets ``delta`` (bins), complex.

    ``W(0) = 1``; ``|W(1/2)|`` is the scalloping loss. Exact for the discrete window
    (a direct sum), any shape of ``delta``.
    """
    w = window_samples(window, n)
    delta = np.asarray(delta, dtype=float)
    phase = np.exp(2j * np.pi * np.multiply.outer(delta, np.arange(n)) / n)
    return phase @ w / w.sum()


def interpolate_offset(
    z_minus: np.ndarray, z_peak: np.ndarray, z_plus: np.ndarray, window: Window = Window.HANN
) -> np.ndarray:
    """Offset ``delta`` (bins, in [-1, 1]) of a tone from its peak bin ``k``.

    Parameters
    ----------
    z_minus, z_peak, z_plus : ndarray
        Spectrum values (complex or magnitudes) at bins ``k - 1``, ``k``, ``k + 1``.
    window : Window
        Hann: Grandke's two-bin closed form ``delta = +-(2 alpha - 1) / (alpha + 1)``;
        rectangular: ``delta = +-alpha / (1 + alpha)`` (Jain et al.), with
        ``alpha = |Z_{k +- 1}| / |Z_k|`` of the larger neighbour and its sign.
    """
    a_m, a_k, a_p = np.abs(z_minus), np.abs(z_peak), np.abs(z_plus)
    side = np.where(a_p >= a_m, 1.0, -1.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        alpha = np.where(a_k > 0.0, np.maximum(a_m, a_p) / a_k, 0.0)
    if window is Window.HANN:
        delta = (2.0 * alpha - 1.0) / (alpha + 1.0)
    elif window is Window.RECTANGULAR:
        delta = alpha / (1.0 + alpha)
    else:
        raise ValueError(f"unknown window {window!r}")
    return side * np.clip(delta, 0.0, 1.0)


def fit_sinusoids(
    x: np.ndarray, fs: float, freqs: np.ndarray, *, window: Window = Window.HANN
) -> np.ndarray:
    """Complex amplitudes of sinusoids at given frequencies, by weighted least squares.

    Minimises ``sum_n w_n (x_n - c - sum_j Re(Z_j e^{2 pi i f_j n / f_s}))^2`` over the
    constant ``c`` and the ``Z_j``, for every segment at once (one factorisation).

    Parameters
    ----------
    x : ndarray, shape (..., n)
    fs : float
        Sample rate, Hz.
    freqs : ndarray, shape (J,)
        Frequencies, Hz, in (0, fs/2), at least about one bin apart.
    window : Window
        The weights ``w_n``.

    Returns
    -------
    ndarray, complex, shape (..., J)
        ``Z_j``: 0-pk amplitude and phase at the first sample.
    """
    _check_fs(fs)
    x = np.asarray(x, dtype=float)
    freqs = np.atleast_1d(np.asarray(freqs, dtype=float))
    n = x.shape[-1]
    lead = x.shape[:-1]
    if freqs.size == 0:
        return np.zeros((*lead, 0), dtype=complex)
    if not np.all((freqs > 0.0) & (freqs < 0.5 * fs)):
        raise ValueError(f"fitted frequencies must lie in (0, {0.5 * fs}) Hz, got {freqs}")
    w = window_samples(window, n)
    arg = 2.0 * np.pi * np.outer(np.arange(n) / fs, freqs)
    basis = np.concatenate([np.ones((n, 1)), np.cos(arg), -np.sin(arg)], axis=1)
    # normal equations: the basis is near-orthogonal for tones a bin or more apart
    # (Gram condition number ~10), and a (2J+1)^2 solve is far cheaper than a QR
    wb = basis * w[:, None]
    coef = np.linalg.solve(wb.T @ basis, wb.T @ x.reshape(-1, n).T)
    J = freqs.size
    Z = coef[1 : 1 + J] + 1j * coef[1 + J :]
    return Z.T.reshape(*lead, J)


def _tone_signal(n: int, fs: float, freqs: np.ndarray, Z: np.ndarray) -> np.ndarray:
    """``sum_j Re(Z_j e^{2 pi i f_j n / f_s})``, shape (J, n): one row per tone."""
    t = np.arange(n) / fs
    return np.real(Z[:, None] * np.exp(2j * np.pi * np.outer(freqs, t)))


def _offset_near(Zk: np.ndarray, k: int, window: Window) -> tuple[int, float]:
    """Peak bin among ``k - 1 .. k + 1`` of ``|Zk|`` and the tone's offset from it."""
    k_top = Zk.size - 3
    k = int(np.clip(k, 2, k_top))
    k = k - 1 + int(np.argmax(np.abs(Zk[k - 1 : k + 2])))
    k = int(np.clip(k, 2, k_top))
    return k, float(interpolate_offset(Zk[k - 1], Zk[k], Zk[k + 1], window))


def estimate_tones(
    x: np.ndarray,
    fs: float,
    bins: np.ndarray,
    *,
    window: Window = Window.HANN,
    n_iter: int = 3,
) -> tuple[np.ndarray, np.ndarray]:
    """Frequencies and complex amplitudes of the tones whose peaks lie at ``bins``.

    Parameters
    ----------
    x : ndarray, shape (n,)
        One segment.
    fs : float
        Sample rate, Hz.
    bins : ndarray of int, shape (J,)
        Peak bins of :func:`amplitude_spectrum`, in [2, n // 2 - 2], at least
        2 bins apart (two tones closer than the main lobe are not resolved).
    window : Window
    n_iter : int
        Leakage-cancelling passes (steps 2-3 of the module notes); 0 keeps the
        plain interpolation for the frequencies.

    Returns
    -------
    freqs : ndarray, shape (J,)
        Hz.
    Z : ndarray, complex, shape (J,)
        0-pk amplitude and phase at the first sample.
    """
    x = np.asarray(x, dtype=float)
    if x.ndim != 1:
        raise ValueError(f"estimate_tones takes one segment of shape (n,), got {x.shape}")
    bins = np.atleast_1d(np.asarray(bins, dtype=int))
    n = x.size
    df = fs / n
    Zk = complex_spectrum(x, fs, window=window)
    freqs = np.empty(bins.size)
    for j, k in enumerate(bins):
        k_j, d_j = _offset_near(Zk, k, window)
        freqs[j] = (k_j + d_j) * df
    Z = fit_sinusoids(x, fs, freqs, window=window)
    for _ in range(n_iter):
        tones = _tone_signal(n, fs, freqs, Z)
        total = tones.sum(axis=0)
        new = freqs.copy()
        for j in range(bins.size):
            Zj = complex_spectrum(x - total + tones[j], fs, window=window)
            k_j, d_j = _offset_near(Zj, round(freqs[j] / df), window)
            new[j] = (k_j + d_j) * df
        if new.size > 1 and np.min(np.diff(np.sort(new))) < df:
            break  # two estimates ran together: keep the last resolvable set
        freqs = new
        Z = fit_sinusoids(x, fs, freqs, window=window)
    return freqs, Z
