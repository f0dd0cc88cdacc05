"""Reading the transient's time histories: sample rate, shaft frequency, coordinates.

The stepped run-up's Dataset has dims ``speed`` (rpm, with ``speed_rad_s`` on it),
``time`` (s, uniform), ``node`` (coordinates ``body``, ``station``, ``z``) and
``direction`` (``x``, ``y``), and a variable ``displacement`` (m).
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from turborotor.units import rad_s_to_hz

#: relative spread of the time steps accepted as uniform sampling
_UNIFORM_RTOL = 1e-6


def sample_rate(ds: xr.Dataset | xr.DataArray) -> float:
    """Sample rate, Hz, of the uniform ``time`` coordinate (s)."""
    if "time" not in ds.coords:
        raise ValueError("the time histories need a 'time' coordinate (s)")
    t = np.asarray(ds["time"].values, dtype=float)
    if t.ndim != 1 or t.size < 8:
        raise ValueError(f"'time' must be 1-D with at least 8 samples, got shape {t.shape}")
    dt = np.diff(t)
    step = (t[-1] - t[0]) / (t.size - 1)
    if not (step > 0.0 and np.all(np.abs(dt - step) <= _UNIFORM_RTOL * step)):
        raise ValueError("'time' must be increasing and uniformly sampled")
    return 1.0 / step


def shaft_hz(ds: xr.Dataset) -> np.ndarray:
    """Shaft rotation frequency, Hz, per ``speed``, from the ``speed_rad_s`` coordinate."""
    if "speed_rad_s" not in ds.coords and "speed_rad_s" not in ds:
        raise ValueError("the Dataset needs 'speed_rad_s' (rad/s) on the 'speed' dim")
    return np.atleast_1d(rad_s_to_hz(np.asarray(ds["speed_rad_s"].values, dtype=float)))


def time_last(da: xr.DataArray, dims: tuple[str, ...]) -> np.ndarray:
    """Values of ``da`` in the order ``dims + ("time",)``, as float."""
    missing = [d for d in (*dims, "time") if d not in da.dims]
    if missing:
        raise ValueError(f"{da.name!r} lacks the dims {missing}; it has {da.dims}")
    extra = [d for d in da.dims if d not in (*dims, "time")]
    if extra:
        raise ValueError(f"{da.name!r} has unexpected dims {extra}")
    return np.asarray(da.transpose(*dims, "time").values, dtype=float)


def coords_on(ds: xr.Dataset | xr.DataArray, dims: tuple[str, ...]) -> dict[str, xr.DataArray]:
    """The coordinates of ``ds`` that lie on ``dims`` only (node labels, speeds)."""
    return {name: c for name, c in ds.coords.items() if c.dims and set(c.dims) <= set(dims)}
