"""Rub detection: the minimum film thickness of each film against its clearance.

A plain film of radial clearance ``c`` whose journal sits at the eccentricity ratio
``epsilon = e / c`` is thinnest opposite the eccentricity, ``h = c (1 - epsilon)``
[1]_. Over a retained segment the minimum film thickness and the rub flag are

.. math::

    h_{min} = c \\,\\bigl(1 - \\min(1, \\max_t \\epsilon(t))\\bigr), \\qquad
    \\text{rub} = h_{min} < \\phi\\, c ,

with the fraction ``phi`` an input, by default 0.05: for the 5-15 um clearances of
turbocharger floating rings that is 0.25-0.75 um, of the order of the combined
surface roughness of a ground journal and a bored ring.
An eccentricity ratio at or above 1 (the integrator let the journal reach or cross
the wall) gives ``h_min = 0`` and a rub, never a NaN; non-finite inputs (a failed
computation) are refused rather than read as a film thickness.

References
----------
.. [1] B. J. Hamrock, S. R. Schmid, B. O. Jacobson, Fundamentals of Fluid Film
   Lubrication, 2nd ed., Marcel Dekker (2004) (the journal bearing film shape
   ``h = c (1 + epsilon cos theta)``).
"""

from __future__ import annotations

import numpy as np
import xarray as xr

__all__ = [
    "DEFAULT_RUB_FRACTION",
    "eccentricity_ratio",
    "min_film_from_eccentricity",
    "min_film_from_thickness",
    "rub_detection",
    "rub_flag",
]

#: default fraction of the clearance below which a film is reported as rubbing
DEFAULT_RUB_FRACTION = 0.05


def _finite(name: str, a: np.ndarray) -> np.ndarray:
    a = np.asarray(a, dtype=float)
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} holds non-finite values (a failed computation?)")
    return a


def _clearance(c) -> np.ndarray:
    c = _finite("the clearance", c)
    if np.any(c <= 0.0):
        raise ValueError("clearances must be positive")
    return c


def eccentricity_ratio(dx: np.ndarray, dy: np.ndarray, clearance) -> np.ndarray:
    """``sqrt(dx^2 + dy^2) / c`` of the relative journal displacement, any shape."""
    return np.hypot(_finite("dx", dx), _finite("dy", dy)) / _clearance(clearance)


def min_film_from_eccentricity(eps: np.ndarray, clearance, axis: int = -1) -> np.ndarray:
    """``h_min = c (1 - min(1, max_t eps))``, m; always finite and in [0, c].

    Parameters
    ----------
    eps : ndarray, shape (..., n_time)
        Eccentricity ratios (>= 0) over time along ``axis``.
    clearance : float or ndarray, broadcastable to ``eps`` without ``axis``
        Radial clearance, m.
    """
    eps_max = np.max(_finite("the eccentricity ratio", eps), axis=axis)
    if np.any(eps_max < 0.0):
        raise ValueError("eccentricity ratios must be >= 0")
    return _clearance(clearance) * (1.0 - np.minimum(eps_max, 1.0))


def min_film_from_thickness(h: np.ndarray, axis: int = -1) -> np.ndarray:
    """``max(0, min_t h)``: smallest film thickness over time (m), a negative one as 0."""
    return np.maximum(np.min(_finite("the film thickness", h), axis=axis), 0.0)


def rub_flag(h_min: np.ndarray, clearance, fraction: float = DEFAULT_RUB_FRACTION) -> np.ndarray:
    """``h_min < fraction * c``, boolean, the broadcast shape of ``h_min`` and ``c``."""
    if not 0.0 < fraction < 1.0:
        raise ValueError(f"the rub fraction must lie in (0, 1), got {fraction}")
    return _finite("h_min", h_min) < fraction * _clearance(clearance)


def rub_detection(
    clearance,
    *,
    eccentricity: xr.DataArray | None = None,
    film_thickness: xr.DataArray | None = None,
    fraction: float = DEFAULT_RUB_FRACTION,
) -> xr.Dataset:
    """Minimum film thickness and rub flag of each film, e.g. per (speed, film).

    Parameters
    ----------
    clearance : float or xarray.DataArray
        Radial clearance, m, broadcastable against the history without ``time``
        (e.g. per film, or per speed and film for the operating clearances).
    eccentricity : xarray.DataArray, optional
        Eccentricity ratios with a ``time`` dim (and e.g. ``speed``, ``film``).
    film_thickness : xarray.DataArray, optional
        Minimum film thickness over the film at each time, m, instead of
        ``eccentricity`` (exactly one of the two).
    fraction : float
        Rub threshold as a fraction of the clearance.

    Returns
    -------
    xarray.Dataset
        ``min_film`` (m), ``min_film_ratio`` (``h_min / c``) and ``rub`` (bool) on
        the dims of the history less ``time``; finite everywhere.
    """
    if (eccentricity is None) == (film_thickness is None):
        raise ValueError("give exactly one of eccentricity and film_thickness")
    hist = (eccentricity if film_thickness is None else film_thickness).transpose(..., "time")
    reduced = (
        min_film_from_eccentricity(hist.values, 1.0)
        if film_thickness is None
        else min_film_from_thickness(hist.values)
    )
    red = xr.DataArray(
        reduced,
        dims=hist.dims[:-1],
        coords={k: v for k, v in hist.coords.items() if "time" not in v.dims},
    )
    c = clearance if isinstance(clearance, xr.DataArray) else xr.DataArray(clearance)
    red_b, c_b = xr.broadcast(red, c)
    cv = _clearance(c_b.values)
    # from eccentricity the reduction is h_min / c, from thickness h_min itself
    h = cv * red_b.values if film_thickness is None else red_b.values
    rub = rub_flag(h, cv, fraction)
    dims = red_b.dims
    return xr.Dataset(
        {
            "min_film": (dims, h, {"units": "m", "long_name": "minimum film thickness"}),
            "min_film_ratio": (dims, h / cv, {"units": "1", "long_name": "h_min / c"}),
            "rub": (dims, rub, {"long_name": f"h_min < {fraction:g} c"}),
        },
        coords=red_b.coords,
        attrs={"analysis": "rub_detection", "rub_fraction": float(fraction)},
    )
