"""Spectra of a continuous run-up: sliding Hann windows, each labelled by its mean speed.

:func:`continuous_windows` cuts the history of
:func:`~.continuous.continuous_run_up` into windows of ``L`` samples overlapping by
the fraction ``p`` (:func:`~turborotor.signal.sliding_windows`; ``L`` from the
settings' ``window``, ``p`` from the ramp's ``overlap``). The windows are laid out
as the segments of a stepped run-up (dim ``speed``, one entry per window at its
mean shaft speed, with ``window_time`` its mean time), so :func:`continuous_spectra`
is :func:`~.spectra.runup_spectra` of them: the spectrogram (waterfall over speed),
1X and SSV components per window, total motion, minimum film and rub flag.

A window's 1X reads the mean of an amplitude that changes over the window, and the
sweep of the shaft frequency within it, ``alpha L / (2 pi f_s)`` Hz, smears the
line (:mod:`turborotor.signal.waterfall`): keep it within a bin or two.
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from turborotor.model import StationRef, Turbocharger
from turborotor.nonlinear.spectra import forward_mode_frequencies, runup_spectra
from turborotor.signal import sliding_windows
from turborotor.signal._dataset import sample_rate
from turborotor.signal.waterfall import window_starts

__all__ = ["continuous_spectra", "continuous_windows", "whirl_onset"]


def continuous_windows(
    transient: xr.Dataset, *, length: int | None = None, overlap: float | None = None
) -> xr.Dataset:
    """The windows of a continuous run-up, in the layout of a stepped run-up.

    Parameters
    ----------
    transient : xarray.Dataset
        Of :func:`~.continuous.continuous_run_up`.
    length : int, optional
        Samples per window (default: the run's ``window_s`` times its sample rate).
    overlap : float, optional
        Fraction in [0, 1) (default: the run's ``overlap``).

    Returns
    -------
    xarray.Dataset
        ``displacement`` (speed, node, direction, time), ``eccentricity_ratio``
        (speed, time, film), ``clearance`` (speed, film, the window's mean),
        ``ring_speed_ratio`` (speed, the window's mean); ``speed`` (rpm),
        ``speed_rad_s``, ``window_time`` (s) on ``speed``; ``time`` from 0.
    """
    fs = sample_rate(transient)
    if length is None:
        length = round(float(transient.attrs["window_s"]) * fs)
    if overlap is None:
        overlap = float(transient.attrs.get("overlap", 0.5))
    out = sliding_windows(transient, length=length, overlap=overlap)
    starts = window_starts(transient.sizes["time"], length, overlap)
    take = starts[:, None] + np.arange(length)
    eps = transient["eccentricity_ratio"].transpose("time", "film").values[take]
    clear = transient["clearance"].transpose("time", "film").values[take].mean(axis=1)
    ring = np.asarray(transient["ring_speed_ratio"].values)[take].mean(axis=1)
    out["eccentricity_ratio"] = (("speed", "time", "film"), eps, {"units": "1"})
    out["clearance"] = (("speed", "film"), clear, {"units": "m"})
    out["ring_speed_ratio"] = (("speed",), ring, {"units": "1", "long_name": "ring / shaft"})
    return out.assign_coords(film=transient["film"].values)


def continuous_spectra(
    transient: xr.Dataset,
    *,
    model: Turbocharger | None = None,
    rub_fraction: float = 0.05,
    allowed_amplitude: float | None = None,
    allowed_station: StationRef | None = None,
    length: int | None = None,
    overlap: float | None = None,
) -> xr.Dataset:
    """The ``spectra`` Dataset of a continuous run-up, one entry of ``speed`` per window.

    ``model`` (optional) gives the linear forward-mode frequencies at the windows'
    speeds (:func:`~.spectra.forward_mode_frequencies`). The variables are those of
    :func:`~.spectra.runup_spectra`, plus ``ring_speed_ratio`` and ``window_time``
    on ``speed``.
    """
    windows = continuous_windows(transient, length=length, overlap=overlap)
    modes = None
    if model is not None:
        modes = forward_mode_frequencies(model, windows["speed_rad_s"].values)
    out = runup_spectra(
        windows,
        forward_modes=modes,
        rub_fraction=rub_fraction,
        allowed_amplitude=allowed_amplitude,
        allowed_station=allowed_station,
    )
    out["ring_speed_ratio"] = windows["ring_speed_ratio"]
    out = out.assign_coords(window_time=windows["window_time"])
    out.attrs.update(
        mode="continuous",
        title="turborotor continuous run-up spectra: sliding windows, 1X, SSV, total motion",
        window_length=int(windows.attrs["window_length"]),
        overlap=float(windows.attrs["overlap"]),
        hop=int(windows.attrs["hop"]),
    )
    return out


def whirl_onset(
    spectra: xr.Dataset, *, node: int, direction: str = "y", threshold: float = 5e-6
) -> tuple[float, float]:
    """Speeds (rad/s) of the first and last windows in large subsynchronous whirl.

    A window whirls where its largest SSV component exceeds both its 1X component
    and ``threshold`` (m, 0-pk) at ``node`` and ``direction``.

    Returns
    -------
    onset, end : float
        NaN, NaN where no window whirls.
    """
    one = spectra.isel(node=node).sel(direction=direction)
    ssv = np.asarray(one["amp_ssv"].values, dtype=float)
    one_x = np.asarray(one["amp_1x"].values, dtype=float)
    whirl = np.flatnonzero(np.isfinite(ssv) & (ssv > np.nan_to_num(one_x)) & (ssv > threshold))
    if whirl.size == 0:
        return float("nan"), float("nan")
    w = np.asarray(spectra["speed_rad_s"].values, dtype=float)
    return float(w[whirl[0]]), float(w[whirl[-1]])
