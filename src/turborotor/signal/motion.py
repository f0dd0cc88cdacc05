"""Total motion, orbits and deflected shapes of the time histories.

**Total motion** (0-pk) of a direction is the largest excursion from the segment's
mean, and that of an orbit the largest distance from its mean centre,

.. math::

    q_{0pk} = \\max_n |q_n - \\bar q|, \\qquad
    r_{0pk} = \\max_n \\sqrt{(x_n - \\bar x)^2 + (y_n - \\bar y)^2},

the upper bound of all components together that qualifies a turbocharger (in
general less than the sum of the components' amplitudes, which only add where
their crests coincide). Both are maxima over the samples: where the samples
straddle a crest they read low, by at most ``1 - cos(pi f / f_s)`` for a single
tone of frequency ``f`` (7.6 % at 8 samples per period, 0.8 % at 25); over many
periods of incommensurate tones the samples come close to the crests.

The **deflected shape** at a frequency ``f`` (e.g. the SSV's) is the complex
amplitude ``Z`` of every node and direction at ``f``, from the window-weighted
least-squares fit of :func:`~turborotor.signal.spectrum.fit_sinusoids` (jointly with
the shaft frequency, so that 1X does not leak into it), rotated so that a
reference node and direction has phase zero:
``q(t) = Re(Z e^{2 pi i f (t - t_0)})``.
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from turborotor.signal._dataset import coords_on, sample_rate, shaft_hz, time_last
from turborotor.signal.spectrum import Window, fit_sinusoids

__all__ = [
    "deflected_shape",
    "mode_shape",
    "orbit",
    "orbit_radius",
    "peak_excursion",
    "select_node",
    "total_motion",
]


def peak_excursion(q: np.ndarray, axis: int = -1) -> np.ndarray:
    """``max |q - mean(q)|`` along ``axis`` (time); shape of ``q`` without it."""
    q = np.asarray(q, dtype=float)
    return np.max(np.abs(q - q.mean(axis=axis, keepdims=True)), axis=axis)


def orbit_radius(x: np.ndarray, y: np.ndarray, axis: int = -1) -> np.ndarray:
    """Largest distance of the orbit ``(x, y)`` from its mean centre, along ``axis``."""
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    dx = x - x.mean(axis=axis, keepdims=True)
    dy = y - y.mean(axis=axis, keepdims=True)
    return np.max(np.hypot(dx, dy), axis=axis)


def mode_shape(
    q: np.ndarray,
    fs: float,
    frequency: float,
    *,
    reference: tuple[int, ...],
    others: np.ndarray | tuple[float, ...] = (),
    window: Window = Window.HANN,
) -> np.ndarray:
    """Complex amplitudes at ``frequency`` of many histories, phase of ``reference`` zero.

    Parameters
    ----------
    q : ndarray, shape (..., n)
        Time histories (e.g. (node, direction, n)).
    fs : float
        Sample rate, Hz.
    frequency : float
        Hz.
    reference : tuple of int
        Index into ``q.shape[:-1]`` of the history whose phase is set to zero
        (left as it is if its amplitude is zero).
    others : array_like of float
        Other tone frequencies (Hz) fitted jointly and discarded; those within one
        bin of ``frequency`` are dropped.
    window : Window

    Returns
    -------
    ndarray, complex, shape (...)
        ``Z`` with ``q(t) = Re(Z e^{2 pi i f (t - t_0)})``, rotated.
    """
    q = np.asarray(q, dtype=float)
    df = fs / q.shape[-1]
    others = np.asarray(others, dtype=float).ravel()
    others = others[np.isfinite(others) & (np.abs(others - frequency) > df)]
    Z = fit_sinusoids(q, fs, np.concatenate([[frequency], others]), window=window)[..., 0]
    z_ref = Z[reference]
    return Z * np.conj(z_ref) / abs(z_ref) if abs(z_ref) > 0.0 else Z


def total_motion(transient: xr.Dataset, *, variable: str = "displacement") -> xr.Dataset:
    """Total motion 0-pk per direction and of the orbit, for every other dim.

    Returns
    -------
    xarray.Dataset
        ``total_motion`` (dims of ``variable`` less ``time``) and ``orbit_radius``
        (less ``time`` and ``direction``), units of ``variable``; NaN where the
        history holds a NaN (a failed computation).
    """
    da = transient[variable]
    units = da.attrs.get("units", "m")
    # skipna=False: a failed integration's NaN stays a NaN, never a partial maximum
    dev = da - da.mean("time", skipna=False)
    radius = np.hypot(dev.sel(direction="x"), dev.sel(direction="y")).max("time", skipna=False)
    return xr.Dataset(
        {
            "total_motion": abs(dev)
            .max("time")
            .assign_attrs(units=units, long_name="total motion, 0-pk (max |q - mean q|)"),
            "orbit_radius": radius.drop_vars("direction", errors="ignore").assign_attrs(
                units=units, long_name="orbit radius, 0-pk (max distance from mean centre)"
            ),
        },
        attrs={"analysis": "total_motion"},
    )


def select_node(ds: xr.Dataset | xr.DataArray, *, body: str, station: int):
    """The node of ``body`` at ``station`` (by the ``body``/``station`` coordinates)."""
    hit = np.flatnonzero(
        (np.asarray(ds["body"].values) == body) & (np.asarray(ds["station"].values) == station)
    )
    if hit.size != 1:
        raise ValueError(f"{hit.size} nodes of body {body!r} at station {station}")
    return ds.isel(node=int(hit[0]))


def orbit(
    transient: xr.Dataset, *, body: str, station: int, variable: str = "displacement"
) -> xr.Dataset:
    """The orbit of one node: ``x`` and ``y`` over ``time`` (and ``speed``), units of q."""
    da = select_node(transient[variable], body=body, station=station)
    units = da.attrs.get("units", "m")
    out = {
        d: da.sel(direction=d).drop_vars("direction").assign_attrs(units=units) for d in ("x", "y")
    }
    return xr.Dataset(out, attrs={"analysis": "orbit", "body": body, "station": station})


def deflected_shape(
    transient: xr.Dataset,
    frequency,
    *,
    reference_node: int,
    reference_direction: str = "y",
    variable: str = "displacement",
    window: Window = Window.HANN,
) -> xr.Dataset:
    """Deflected shape at ``frequency`` (per speed) over all nodes and directions.

    Parameters
    ----------
    transient : xarray.Dataset
        Dims ``speed``, ``time``, ``node``, ``direction``.
    frequency : array_like or xarray.DataArray, shape (speed,)
        Hz (e.g. ``freq_ssv`` of the reference node); NaN gives a NaN shape.
    reference_node : int
        Position along ``node`` of the zero-phase reference.
    reference_direction : {"x", "y"}

    Returns
    -------
    xarray.Dataset
        ``shape`` (complex), ``amplitude`` and ``phase`` (deg) on (speed, node,
        direction), ``shape_frequency`` on speed. A NaN frequency or a non-finite
        history at a speed gives a NaN shape there.
    """
    dims = ("speed", "node", "direction")
    da = transient[variable]
    fs = sample_rate(da)
    q = time_last(da, dims)
    freq = np.broadcast_to(np.asarray(frequency, dtype=float), (q.shape[0],))
    f_shaft = shaft_hz(transient)
    d_ref = list(np.asarray(da["direction"].values)).index(reference_direction)
    Z = np.full(q.shape[:-1], np.nan + 0j)
    for s in range(q.shape[0]):
        if np.isfinite(freq[s]) and np.all(np.isfinite(q[s])):
            Z[s] = mode_shape(
                q[s],
                fs,
                freq[s],
                reference=(reference_node, d_ref),
                others=(f_shaft[s],),
                window=window,
            )
    units = da.attrs.get("units", "m")
    data = {
        "shape": (dims, Z, {"units": units, "long_name": "complex 0-pk amplitude"}),
        "amplitude": (dims, np.abs(Z), {"units": units, "long_name": "0-pk amplitude"}),
        "phase": (dims, np.degrees(np.angle(Z)), {"units": "deg"}),
        "shape_frequency": (("speed",), freq, {"units": "Hz", "long_name": "frequency"}),
    }
    attrs = {
        "analysis": "deflected_shape",
        "reference_node": int(reference_node),
        "reference_direction": reference_direction,
        "convention": "q(t) = Re(Z exp(2 pi i f (t - t0))), phase of the reference zero",
        "window": window.value,
    }
    return xr.Dataset(data, coords=coords_on(transient, dims), attrs=attrs)
