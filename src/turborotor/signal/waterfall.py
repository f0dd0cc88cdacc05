"""Waterfalls: amplitude spectra stacked over speed, and spectrograms of a run-up.

The stepped run-up gives one retained segment per speed; its waterfall is the
0-pk amplitude spectrum (:func:`~turborotor.signal.spectrum.amplitude_spectrum`)
of each, with the lines of the orders 1X, 1/2X and 1/4X (``order * f_s``) beside
them for plotting.

A continuous run-up is one long history with the shaft speed ``Omega(t)``. It is
cut into windows of ``L`` samples that overlap by a fraction ``p``: window ``m``
starts at sample ``m H``, ``H = max(1, round(L (1 - p)))``, and only whole windows
are kept. Each window's speed is the mean of ``Omega`` over it, its time the mean
of its samples' times. :func:`sliding_windows` returns the windows in the layout of
a stepped run-up (a ``speed`` dim, local ``time`` from 0), so that the spectra,
components and total motion of the stepped run-up apply to it unchanged;
:func:`spectrogram` is the waterfall of those windows. A window's spectrum smears
1X over the speed change within it, ``Delta Omega / 2 pi`` Hz, and a tone whose
frequency sweeps at the rate ``r`` (Hz/s) reads low, by the factor
``|sum_n w_n e^{i pi r tau_n^2}| / sum_n w_n`` (``tau_n`` from the window's centre;
0.92 for Hann over a sweep of 3.4 bins): choose ``L`` so that the sweep
``r L^2 / f_s^2`` stays within a bin or two.
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from turborotor.signal._dataset import coords_on, sample_rate, time_last
from turborotor.signal.spectrum import Window, amplitude_spectrum, frequencies
from turborotor.units import rad_s_to_hz, rad_s_to_rpm

__all__ = [
    "ORDERS",
    "order_lines",
    "sliding_windows",
    "spectrogram",
    "waterfall",
    "window_starts",
]

#: the orders drawn over a waterfall
ORDERS = (1.0, 0.5, 0.25)


def window_starts(n_total: int, length: int, overlap: float) -> np.ndarray:
    """First sample of each whole window, shape (n_windows,).

    Parameters
    ----------
    n_total : int
        Samples in the history.
    length : int
        Samples per window, >= 8.
    overlap : float
        Fraction of a window shared with the next, in [0, 1).
    """
    if length < 8 or length > n_total:
        raise ValueError(f"window length must lie in [8, {n_total}] samples, got {length}")
    if not 0.0 <= overlap < 1.0:
        raise ValueError(f"overlap must lie in [0, 1), got {overlap}")
    hop = max(1, round(length * (1.0 - overlap)))
    return np.arange(0, n_total - length + 1, hop)


def order_lines(speed_rad_s: np.ndarray, orders=ORDERS) -> xr.DataArray:
    """Frequencies (Hz) of ``orders`` of the shaft speed, dims (speed, order)."""
    f = np.atleast_1d(rad_s_to_hz(np.asarray(speed_rad_s, dtype=float)))
    return xr.DataArray(
        np.outer(f, orders),
        dims=("speed", "order"),
        coords={
            "order": (
                "order",
                np.asarray(orders, dtype=float),
                {"units": "1", "long_name": "order (frequency / shaft frequency)"},
            )
        },
        attrs={"units": "Hz", "long_name": "order lines (order x shaft frequency)"},
    )


def waterfall(
    transient: xr.Dataset, *, variable: str = "displacement", window: Window = Window.HANN
) -> xr.Dataset:
    """Amplitude spectra of every segment, stacked over speed.

    Returns
    -------
    xarray.Dataset
        ``amplitude`` (0-pk, units of ``variable``) on (speed, frequency, node,
        direction), ``frequency`` in Hz (bin width ``f_s / N``), and
        ``order_frequency`` on (speed, order) for the orders 1, 1/2, 1/4.
    """
    dims = ("speed", "node", "direction")
    da = transient[variable]
    fs = sample_rate(da)
    q = time_last(da, dims)
    A = np.moveaxis(amplitude_spectrum(q, fs, window=window), -1, 1)
    units = da.attrs.get("units", "m")
    freq = frequencies(q.shape[-1], fs)
    coords = {
        **coords_on(transient, dims),
        "frequency": ("frequency", freq, {"units": "Hz", "long_name": "frequency"}),
    }
    out = xr.Dataset(
        {
            "amplitude": (
                ("speed", "frequency", "node", "direction"),
                A,
                {"units": units, "long_name": "amplitude spectrum, 0-pk"},
            ),
        },
        coords=coords,
        attrs={
            "analysis": "waterfall",
            "window": window.value,
            "sample_rate_hz": fs,
            "bin_width_hz": fs / q.shape[-1],
        },
    )
    lines = order_lines(np.asarray(transient["speed_rad_s"].values, dtype=float))
    out["order_frequency"] = lines.assign_coords(speed=out["speed"])
    return out


def sliding_windows(
    runup: xr.Dataset, *, length: int, overlap: float = 0.5, variable: str = "displacement"
) -> xr.Dataset:
    """Windows of a continuous run-up, laid out as a stepped run-up.

    Parameters
    ----------
    runup : xarray.Dataset
        Dims ``time`` (uniform), ``node``, ``direction``; ``variable`` on them and
        ``speed_rad_s`` (rad/s) on ``time``.
    length : int
        Samples per window (the bin width is ``f_s / length``).
    overlap : float
        Fraction in [0, 1).

    Returns
    -------
    xarray.Dataset
        ``variable`` on (speed, time, node, direction); ``speed`` (rpm, mean of the
        window), ``speed_rad_s`` and ``window_time`` (s, mean time) on ``speed``;
        ``time`` from 0 within a window.
    """
    dims = ("node", "direction")
    fs = sample_rate(runup)
    q = time_last(runup[variable], dims)
    omega = np.asarray(runup["speed_rad_s"].transpose("time").values, dtype=float)
    t = np.asarray(runup["time"].values, dtype=float)
    starts = window_starts(t.size, length, overlap)
    take = starts[:, None] + np.arange(length)
    segs = np.moveaxis(q[..., take], 2, 0)  # (window, node, direction, time)
    w_speed = omega[take].mean(axis=1)
    coords = {
        **coords_on(runup, dims),
        "speed": ("speed", rad_s_to_rpm(w_speed), {"units": "rpm"}),
        "speed_rad_s": ("speed", w_speed, {"units": "rad/s"}),
        "window_time": ("speed", t[take].mean(axis=1), {"units": "s"}),
        "time": ("time", np.arange(length) / fs, {"units": "s"}),
    }
    return xr.Dataset(
        {variable: (("speed", "node", "direction", "time"), segs, dict(runup[variable].attrs))},
        coords=coords,
        attrs={
            "analysis": "sliding_windows",
            "window_length": int(length),
            "overlap": float(overlap),
            "hop": int(starts[1] - starts[0]) if starts.size > 1 else int(length),
        },
    )


def spectrogram(
    runup: xr.Dataset,
    *,
    length: int,
    overlap: float = 0.5,
    variable: str = "displacement",
    window: Window = Window.HANN,
) -> xr.Dataset:
    """Waterfall of a continuous run-up from sliding windows (see the module notes)."""
    windows = sliding_windows(runup, length=length, overlap=overlap, variable=variable)
    out = waterfall(windows, variable=variable, window=window)
    out.attrs.update(analysis="spectrogram", window_length=int(length), overlap=float(overlap))
    return out
