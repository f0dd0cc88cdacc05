"""Filtered components: 1X, subsynchronous (SSV) and supersynchronous tones.

The tones of a segment (:func:`~turborotor.signal.peaks.find_tones`, rules 1-5) are
classified against the shaft frequency ``f_s`` with the bin width ``Delta f``:

6. **1X** is the tone nearest ``f_s`` if it lies within ``tol_1x_bins Delta f``
   (default 2 bins) of it; otherwise the segment has no 1X.
7. **SSV** components are the other tones below ``f_s``; **supersynchronous**
   components (2X, 3X, and non-integer ones such as 1X + SSV) the other tones
   above it. A tone within the 1X tolerance that is not the nearest falls to the
   side of ``f_s`` it lies on.
8. Each kind is ranked by amplitude, largest first, and the first ``max_ssv`` /
   ``max_super`` are kept. **The** SSV of a segment is the largest SSV tone: its
   amplitude ``amp_ssv``, frequency ``freq_ssv`` and whirl frequency ratio
   ``f_SSV / f_s``, to hold against the forward-mode natural frequency ratios of
   the linear analysis.

NaN marks an absent value, and the flags tell why: where ``computed`` is False the
segment held non-finite values (a failed integration) and nothing was measured;
where ``computed`` is True a NaN ``amp_1x`` means no tone within the 1X tolerance
(``has_1x`` False) and a NaN ``amp_ssv`` no tone below 1X above the floors
(``has_ssv`` False).
"""

from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np
import xarray as xr

from turborotor.signal._dataset import coords_on, sample_rate, shaft_hz, time_last
from turborotor.signal.peaks import PeakRules, Tones, find_tones
from turborotor.signal.spectrum import Window

__all__ = ["Components", "classify_tones", "components", "extract_components"]

_DIMS = ("speed", "node", "direction")


@dataclass(frozen=True, slots=True, kw_only=True)
class Components:
    """Components of one segment; NaN where absent (see the module notes).

    Attributes
    ----------
    shaft_frequency : float
        ``f_s``, Hz.
    freq_1x, amp_1x : float
        Hz, units of the signal (0-pk).
    ssv_frequency, ssv_amplitude : ndarray, shape (max_ssv,)
        SSV tones, largest first, NaN-padded.
    super_frequency, super_amplitude : ndarray, shape (max_super,)
        Supersynchronous tones, largest first, NaN-padded.
    """

    shaft_frequency: float
    freq_1x: float
    amp_1x: float
    ssv_frequency: np.ndarray
    ssv_amplitude: np.ndarray
    super_frequency: np.ndarray
    super_amplitude: np.ndarray

    @property
    def has_1x(self) -> bool:
        return bool(np.isfinite(self.amp_1x))

    @property
    def n_ssv(self) -> int:
        return int(np.isfinite(self.ssv_amplitude).sum())

    @property
    def n_super(self) -> int:
        return int(np.isfinite(self.super_amplitude).sum())

    @property
    def freq_ssv(self) -> float:
        """Frequency of the largest SSV tone, Hz (NaN if none)."""
        return float(self.ssv_frequency[0])

    @property
    def amp_ssv(self) -> float:
        """Amplitude of the largest SSV tone (NaN if none)."""
        return float(self.ssv_amplitude[0])

    @property
    def whirl_ratio(self) -> float:
        """``f_SSV / f_s`` of the largest SSV tone (NaN if none)."""
        return self.freq_ssv / self.shaft_frequency


def _ranked(freq: np.ndarray, amp: np.ndarray, size: int) -> tuple[np.ndarray, np.ndarray]:
    """The ``size`` largest tones, largest first, NaN-padded to ``size``."""
    order = np.argsort(-amp, kind="stable")[:size]
    f_out, a_out = np.full(size, np.nan), np.full(size, np.nan)
    f_out[: order.size], a_out[: order.size] = freq[order], amp[order]
    return f_out, a_out


def classify_tones(tones: Tones, shaft_frequency: float, rules: PeakRules) -> Components:
    """Rules 6-8: the 1X, SSV and supersynchronous components of ``tones``.

    Parameters
    ----------
    tones : Tones
    shaft_frequency : float
        ``f_s``, Hz, > 0.
    rules : PeakRules
        ``tol_1x_bins``, ``max_ssv``, ``max_super``.
    """
    if not (np.isfinite(shaft_frequency) and shaft_frequency > 0.0):
        raise ValueError(f"the shaft frequency must be positive, got {shaft_frequency} Hz")
    f, a = tones.frequency, tones.amplitude
    is_1x = np.zeros(f.size, dtype=bool)
    if f.size:
        j = int(np.argmin(np.abs(f - shaft_frequency)))
        is_1x[j] = abs(f[j] - shaft_frequency) <= rules.tol_1x_bins * tones.bin_width
    below = ~is_1x & (f < shaft_frequency)
    above = ~is_1x & (f >= shaft_frequency)
    ssv_f, ssv_a = _ranked(f[below], a[below], rules.max_ssv)
    sup_f, sup_a = _ranked(f[above], a[above], rules.max_super)
    return Components(
        shaft_frequency=float(shaft_frequency),
        freq_1x=float(f[is_1x][0]) if is_1x.any() else np.nan,
        amp_1x=float(a[is_1x][0]) if is_1x.any() else np.nan,
        ssv_frequency=ssv_f,
        ssv_amplitude=ssv_a,
        super_frequency=sup_f,
        super_amplitude=sup_a,
    )


def extract_components(
    x: np.ndarray,
    fs: float,
    shaft_frequency: float,
    *,
    rules: PeakRules | None = None,
    window: Window = Window.HANN,
) -> Components:
    """1X, SSV and supersynchronous components of one segment.

    Parameters
    ----------
    x : ndarray, shape (n,)
        Finite samples, uniformly spaced.
    fs : float
        Sample rate, Hz; ``shaft_frequency`` must lie below the Nyquist ``fs / 2``.
    shaft_frequency : float
        Hz.
    rules : PeakRules, optional
    window : Window
    """
    rules = PeakRules() if rules is None else rules
    if not shaft_frequency < 0.5 * fs:
        raise ValueError(
            f"the shaft frequency {shaft_frequency} Hz is not below the Nyquist frequency "
            f"{0.5 * fs} Hz: the segment cannot show 1X"
        )
    return classify_tones(find_tones(x, fs, rules=rules, window=window), shaft_frequency, rules)


def _empty(shaft_frequency: float, rules: PeakRules) -> Components:
    nan = np.nan
    return Components(
        shaft_frequency=shaft_frequency,
        freq_1x=nan,
        amp_1x=nan,
        ssv_frequency=np.full(rules.max_ssv, nan),
        ssv_amplitude=np.full(rules.max_ssv, nan),
        super_frequency=np.full(rules.max_super, nan),
        super_amplitude=np.full(rules.max_super, nan),
    )


def components(
    transient: xr.Dataset,
    *,
    variable: str = "displacement",
    rules: PeakRules | None = None,
    window: Window = Window.HANN,
) -> xr.Dataset:
    """Components of every (speed, node, direction) time history of a stepped run-up.

    Parameters
    ----------
    transient : xarray.Dataset
        Dims ``speed`` (with ``speed_rad_s``), ``time`` (uniform), ``node``,
        ``direction``; ``variable`` on them.
    variable : str
    rules : PeakRules, optional
    window : Window

    Returns
    -------
    xarray.Dataset
        On (speed, node, direction): ``amp_1x``, ``freq_1x``, ``amp_ssv``,
        ``freq_ssv``, ``whirl_ratio``, flags ``computed``, ``has_1x``, ``has_ssv``,
        counts ``n_ssv``, ``n_super``; on an extra ``ssv`` (rank) dim
        ``ssv_amplitude``, ``ssv_frequency``; on ``supersync`` (rank)
        ``super_amplitude``, ``super_frequency``, ``super_order`` (``f / f_s``).
        ``shaft_frequency`` on ``speed``. NaN only where absent (module notes).
    """
    rules = PeakRules() if rules is None else rules
    da = transient[variable]
    fs = sample_rate(da)
    f_shaft = shaft_hz(transient)
    q = time_last(da, _DIMS)
    S, Nn, D, _ = q.shape
    comps = np.empty((S, Nn, D), dtype=object)
    computed = np.all(np.isfinite(q), axis=-1)
    for s, n, d in np.ndindex(S, Nn, D):
        comps[s, n, d] = (
            extract_components(q[s, n, d], fs, f_shaft[s], rules=rules, window=window)
            if computed[s, n, d]
            else _empty(float(f_shaft[s]), rules)
        )
    return _to_dataset(comps, computed, transient, da, f_shaft, fs, rules, window)


def _field(comps: np.ndarray, name: str) -> np.ndarray:
    return np.array([getattr(c, name) for c in comps.ravel()]).reshape(
        *comps.shape, *np.shape(getattr(comps.flat[0], name))
    )


def _to_dataset(comps, computed, transient, da, f_shaft, fs, rules, window) -> xr.Dataset:
    units = da.attrs.get("units", "m")
    hz = {"units": "Hz"}
    amp = {"units": units}
    ratio = f_shaft[:, None, None, None]
    data = {
        "amp_1x": (_DIMS, _field(comps, "amp_1x"), {**amp, "long_name": "1X amplitude, 0-pk"}),
        "freq_1x": (_DIMS, _field(comps, "freq_1x"), {**hz, "long_name": "1X frequency"}),
        "amp_ssv": (_DIMS, _field(comps, "amp_ssv"), {**amp, "long_name": "largest SSV, 0-pk"}),
        "freq_ssv": (
            _DIMS,
            _field(comps, "freq_ssv"),
            {**hz, "long_name": "frequency of the largest SSV"},
        ),
        "whirl_ratio": (
            _DIMS,
            _field(comps, "whirl_ratio"),
            {"units": "1", "long_name": "whirl frequency ratio f_SSV / f_shaft"},
        ),
        "computed": (_DIMS, computed, {"long_name": "segment finite and analysed"}),
        "has_1x": (_DIMS, _field(comps, "has_1x"), {"long_name": "a 1X tone was found"}),
        "has_ssv": (_DIMS, _field(comps, "n_ssv") > 0, {"long_name": "an SSV tone was found"}),
        "n_ssv": (_DIMS, _field(comps, "n_ssv"), {"units": "1", "long_name": "SSV tones kept"}),
        "n_super": (
            _DIMS,
            _field(comps, "n_super"),
            {"units": "1", "long_name": "supersync. tones kept"},
        ),
        "ssv_amplitude": ((*_DIMS, "ssv"), _field(comps, "ssv_amplitude"), amp),
        "ssv_frequency": ((*_DIMS, "ssv"), _field(comps, "ssv_frequency"), hz),
        "super_amplitude": ((*_DIMS, "supersync"), _field(comps, "super_amplitude"), amp),
        "super_frequency": ((*_DIMS, "supersync"), _field(comps, "super_frequency"), hz),
        "super_order": (
            (*_DIMS, "supersync"),
            _field(comps, "super_frequency") / ratio,
            {"units": "1", "long_name": "frequency / shaft frequency"},
        ),
        "shaft_frequency": (("speed",), f_shaft, {**hz, "long_name": "shaft frequency"}),
    }
    coords = {**coords_on(transient, _DIMS)}
    one = {"units": "1"}
    coords["ssv"] = ("ssv", np.arange(rules.max_ssv), {"long_name": "rank by amplitude", **one})
    coords["supersync"] = (
        "supersync",
        np.arange(rules.max_super),
        {"long_name": "rank by amplitude", **one},
    )
    attrs = {
        "analysis": "components",
        "window": window.value,
        "sample_rate_hz": fs,
        "bin_width_hz": fs / da.sizes["time"],
        "estimator": "interpolated DFT (Grandke / Jain) + weighted least-squares refit",
        **{f"rule_{f.name}": getattr(rules, f.name) for f in fields(PeakRules)},
    }
    return xr.Dataset(data, coords=coords, attrs=attrs)
