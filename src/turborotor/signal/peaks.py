"""Spectral peaks of a segment: which local maxima count as tones (the peak rules).

The rules, applied in this order to the Hann amplitude spectrum ``A_k`` of
:mod:`~turborotor.signal.spectrum` (bin width ``Delta f = f_s / N``):

1. **Band.** Only bins ``min_bin <= k <= N/2 - 2`` are searched. The mean is removed
   before windowing, but its residue and any slow drift of the retained segment
   leak into the first bins (the Hann main lobe of 0 Hz spans bins 0-1, zero at
   bin 2); ``min_bin = 3`` keeps one bin clear of it. The top bin leaves room for
   the interpolation's neighbour.
2. **Local maxima.** ``A_{k-1} <= A_k > A_{k+1}`` (a plateau counts once). On the
   bin grid a single Hann tone has exactly one local maximum, since its sampled
   side lobes fall monotonically.
3. **Merging.** Maxima closer than ``min_separation`` bins (default 3: the Hann main
   lobe's half width, 2 bins, plus one) are one peak, the larger one; the
   candidates are taken largest first, up to ``max_candidates``.
4. **Estimation.** Each surviving candidate's frequency and complex amplitude are
   estimated (:func:`~turborotor.signal.spectrum.estimate_tones`); an estimate that
   ends within one bin of a larger one is dropped and the rest refitted.
5. **Floors.** A tone is kept when its *estimated* amplitude is at least
   ``rel_floor`` times the reference ``A_ref`` (default 0.01, i.e. -40 dB, which is
   above the noise of a converged transient and far below any SSV that matters),
   above ``abs_floor`` (units of the signal, default 0) and above ``1e-12`` of the
   segment's largest absolute value (the samples' 64-bit rounding, ~1e-16 of their
   magnitude and ~1e-14 after the transform, is never a tone). ``A_ref`` is the
   largest of the estimated amplitudes and of the spectrum at any bin, so that the
   skirt of a large component outside the band (0 Hz drift, a tone on bin 1) is not
   ranked against itself. The floors act on estimated amplitudes, so a tone's
   standing does not depend on where it falls between bins; to let no tone that
   passes rule 5 be missed at rule 3, candidates are pre-screened at
   ``|W(1/2)| rel_floor`` of the largest bin (the worst scalloping). A relative
   floor alone ranks even pure noise: set ``abs_floor`` where a segment may carry
   no vibration at all.

The classification of the kept tones into 1X, SSV and supersynchronous components
(the fields ``tol_1x_bins``, ``max_ssv``, ``max_super``) is
:mod:`~turborotor.signal.components`'s.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from turborotor.signal.spectrum import (
    Window,
    amplitude_spectrum,
    estimate_tones,
    fit_sinusoids,
    window_response,
)

__all__ = ["PeakRules", "Tones", "find_tones"]

#: amplitudes below this fraction of the segment's largest |sample| are rounding
_ROUNDING = 1e-12


@dataclass(frozen=True, slots=True, kw_only=True)
class PeakRules:
    """Peak and component rules (see the module notes and :mod:`.components`).

    Parameters
    ----------
    rel_floor : float
        Smallest amplitude kept, as a fraction of the largest tone's, in [0, 1).
    abs_floor : float
        Smallest amplitude kept, units of the signal (m for displacements).
    min_bin : int
        Lowest bin searched (>= 2).
    min_separation : int
        Local maxima closer than this many bins are merged (>= 2).
    max_candidates : int
        Most local maxima estimated per segment.
    tol_1x_bins : float
        The 1X component is the tone nearest the shaft frequency within this many
        bins (default 2: the Hann main lobe's half width).
    max_ssv, max_super : int
        Most subsynchronous / supersynchronous components kept, largest first.
    n_iter : int
        Leakage-cancelling passes of the estimator.
    """

    rel_floor: float = 0.01
    abs_floor: float = 0.0
    min_bin: int = 3
    min_separation: int = 3
    max_candidates: int = 24
    tol_1x_bins: float = 2.0
    max_ssv: int = 3
    max_super: int = 4
    n_iter: int = 3

    def __post_init__(self) -> None:
        if not 0.0 <= self.rel_floor < 1.0:
            raise ValueError(f"rel_floor must lie in [0, 1), got {self.rel_floor}")
        if not (np.isfinite(self.abs_floor) and self.abs_floor >= 0.0):
            raise ValueError(f"abs_floor must be finite and >= 0, got {self.abs_floor}")
        if self.min_bin < 2:
            raise ValueError(f"min_bin must be >= 2, got {self.min_bin}")
        if self.min_separation < 2:
            raise ValueError(f"min_separation must be >= 2, got {self.min_separation}")
        if not (np.isfinite(self.tol_1x_bins) and self.tol_1x_bins > 0.0):
            raise ValueError(f"tol_1x_bins must be positive, got {self.tol_1x_bins}")
        for name in ("max_candidates", "max_ssv", "max_super"):
            if getattr(self, name) < 1:
                raise ValueError(f"{name} must be >= 1, got {getattr(self, name)}")
        if self.n_iter < 0:
            raise ValueError(f"n_iter must be >= 0, got {self.n_iter}")


@dataclass(frozen=True, slots=True, kw_only=True)
class Tones:
    """Tones of one segment, in increasing frequency.

    Attributes
    ----------
    frequency : ndarray, shape (J,)
        Hz.
    amplitude : ndarray, shape (J,)
        0-pk, units of the signal.
    complex_amplitude : ndarray, complex, shape (J,)
        ``Z`` with ``x(t) = Re(Z e^{2 pi i f (t - t_0)})``.
    bin_width : float
        ``f_s / N``, Hz.
    """

    frequency: np.ndarray
    amplitude: np.ndarray
    complex_amplitude: np.ndarray
    bin_width: float


def _candidates(A: np.ndarray, rules: PeakRules, window: Window) -> np.ndarray:
    """Peak bins after rules 1-3, largest first, shape (<= max_candidates,)."""
    n_bins = A.size
    k = np.arange(max(rules.min_bin, 1), n_bins - 2)
    if k.size == 0:
        return k
    is_max = (A[k] >= A[k - 1]) & (A[k] > A[k + 1]) & (A[k] > 0.0)
    k = k[is_max]
    if k.size == 0:
        return k
    screen = abs(window_response(window, 2 * (n_bins - 1), 0.5)) * rules.rel_floor
    k = k[A[k] >= screen * A.max()]
    kept: list[int] = []
    for kk in k[np.argsort(-A[k], kind="stable")]:
        if all(abs(kk - q) >= rules.min_separation for q in kept):
            kept.append(int(kk))
            if len(kept) == rules.max_candidates:
                break
    return np.asarray(kept, dtype=int)


def _distinct(
    x: np.ndarray, fs: float, freqs: np.ndarray, Z: np.ndarray, window: Window
) -> tuple[np.ndarray, np.ndarray]:
    """Drop estimates within one bin of a larger one (a skirt maximum that converged
    onto its parent tone) and refit the rest."""
    df = fs / x.size
    keep: list[int] = []
    for j in np.argsort(-np.abs(Z), kind="stable"):
        if all(abs(freqs[j] - freqs[q]) >= df for q in keep):
            keep.append(int(j))
    if len(keep) == freqs.size:
        return freqs, Z
    freqs = freqs[np.sort(keep)]
    return freqs, fit_sinusoids(x, fs, freqs, window=window)


def find_tones(
    x: np.ndarray,
    fs: float,
    *,
    rules: PeakRules | None = None,
    window: Window = Window.HANN,
) -> Tones:
    """The tones of one segment under the peak rules.

    Parameters
    ----------
    x : ndarray, shape (n,)
        One uniformly sampled segment (finite values).
    fs : float
        Sample rate, Hz.
    rules : PeakRules, optional
    window : Window

    Returns
    -------
    Tones
    """
    rules = PeakRules() if rules is None else rules
    x = np.asarray(x, dtype=float)
    if x.ndim != 1:
        raise ValueError(f"find_tones takes one segment of shape (n,), got {x.shape}")
    if not np.all(np.isfinite(x)):
        raise ValueError("the segment holds non-finite values")
    df = fs / x.size
    A = amplitude_spectrum(x, fs, window=window)
    bins = _candidates(A, rules, window)
    freqs, Z = estimate_tones(x, fs, bins, window=window, n_iter=rules.n_iter)
    freqs, Z = _distinct(x, fs, freqs, Z, window)
    amp = np.abs(Z)
    if amp.size:
        a_ref = max(amp.max(), A.max())
        floor = max(rules.abs_floor, _ROUNDING * np.abs(x).max())
        keep = (amp >= rules.rel_floor * a_ref) & (amp > floor)
        freqs, Z, amp = freqs[keep], Z[keep], amp[keep]
    order = np.argsort(freqs)
    return Tones(
        frequency=freqs[order], amplitude=amp[order], complex_amplitude=Z[order], bin_width=df
    )
