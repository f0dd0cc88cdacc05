"""Critical speeds from a tracked Campbell diagram: order-line crossings, AF and margin.

A critical speed of order n is a shaft speed N_c at which a mode's damped natural
frequency equals n times the shaft speed, ``f(N_c) = n N_c / 2 pi``; it is found
on each tracked mode (:func:`~turborotor.linear.track_modes`) by linear
interpolation between the two computed speeds that bracket a sign change of
``f - n N / 2 pi``. At that speed the table gives, as API 684 [1]_ asks for:

- the amplification factor from the damped eigenvalue,

  .. math::

      AF = \\frac{1}{2 \\zeta},

  the peak of a single-mode response, ``N_c / (N_2 - N_1)`` of its half-power
  points for light damping (not from an imbalance response: that would need
  the response at the mode's peak, which a Campbell diagram does not compute);
- the separation margin from the operating speed range ``[N_min, N_max]``,

  .. math::

      SM = 100 \\frac{N_{min} - N_c}{N_{min}} \\ (N_c < N_{min}), \\qquad
      SM = 100 \\frac{N_c - N_{max}}{N_{max}} \\ (N_c > N_{max}),

  in percent; a critical speed inside the range gets the negative of its
  distance to the nearer end, in percent of that end, so that ``SM < 0`` reads
  "inside the operating range".

References
----------
.. [1] American Petroleum Institute, API Recommended Practice 684: Tutorial on
   the API Standard Paragraphs Covering Rotor Dynamics and Balancing, 2nd ed.
   (2005), Section 1 (amplification factor, separation margin).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import xarray as xr

from turborotor.units import rad_s_to_hz, rad_s_to_rpm

__all__ = ["critical_speeds", "separation_margin"]


def separation_margin(speed: np.ndarray, low: float, high: float) -> np.ndarray:
    """Separation margin (%) of critical speeds from the operating range ``[low, high]``.

    Parameters
    ----------
    speed : ndarray
        Critical speeds, rad/s (any units, the same as ``low`` and ``high``).
    low, high : float
        Ends of the operating range, ``0 <= low <= high``, ``high > 0``.

    Returns
    -------
    ndarray
        Positive outside the range (API 684), negative inside.
    """
    speed = np.asarray(speed, dtype=float)
    if not (0.0 <= low <= high and high > 0.0):
        raise ValueError(
            f"operating range must have 0 <= low <= high, high > 0, got ({low}, {high})"
        )
    with np.errstate(divide="ignore", invalid="ignore"):
        # a range from standstill (low = 0) has no lower margin
        from_low = np.where(low > 0.0, 100.0 * (speed - low) / max(low, 1e-300), np.inf)
        below = 100.0 * (low - speed) / max(low, 1e-300)
    above = 100.0 * (speed - high) / high
    inside = -np.minimum(from_low, 100.0 * (high - speed) / high)
    return np.where(speed < low, below, np.where(speed > high, above, inside))


def _crossings(omega: np.ndarray, f: np.ndarray, order: float):
    """(index before, fraction) of each sign change of ``f - order * omega / 2 pi``."""
    g = f - order * rad_s_to_hz(omega)
    ok = np.isfinite(g[:-1]) & np.isfinite(g[1:])
    change = ok & (np.sign(g[:-1]) != np.sign(g[1:])) & (g[:-1] != 0.0)
    first = np.flatnonzero(change)
    return first, g[first] / (g[first] - g[first + 1])


def critical_speeds(
    ds: xr.Dataset,
    orders: Sequence[float] = (1.0,),
    operating_range: tuple[float, float] | None = None,
) -> xr.Dataset:
    """Crossings of the order lines with every tracked mode, with AF and separation margin.

    Parameters
    ----------
    ds : xarray.Dataset
        A tracked Campbell diagram (:func:`~turborotor.linear.track_modes`):
        ``natural_frequency`` (Hz), ``damping_ratio``, ``whirl`` and (optional)
        ``shape`` on (speed, mode), the coordinates ``speed_rad_s`` and ``mode``
        (the modes' numbers).
    orders : sequence of float
        Multiples of the shaft speed (1: synchronous, the imbalance excitation).
    operating_range : (float, float), optional
        Operating speeds ``(N_min, N_max)``, rad/s; by default the speeds of ``ds``.

    Returns
    -------
    xarray.Dataset
        On the dimension ``critical`` (sorted by speed): ``critical_speed``
        (rad/s, with ``critical_speed_rpm``), ``critical_frequency`` (Hz),
        ``critical_mode`` (the tracked mode's number), ``critical_order``,
        ``critical_whirl``, ``critical_shape``, ``critical_damping_ratio``,
        ``amplification_factor`` (1 / 2 zeta; inf where zeta <= 0) and
        ``separation_margin`` (%). ``attrs`` hold the operating range.
    """
    omega = np.asarray(ds["speed_rad_s"].values, dtype=float)
    freq = np.asarray(ds["natural_frequency"].transpose("speed", "mode").values, dtype=float)
    zeta = np.asarray(ds["damping_ratio"].transpose("speed", "mode").values, dtype=float)
    whirl = np.asarray(ds["whirl"].transpose("speed", "mode").values)
    if "shape" in ds:
        shape = np.asarray(ds["shape"].transpose("speed", "mode").values).astype(str)
    else:
        shape = np.full(freq.shape, "")
    number = np.asarray(ds["mode"].values)
    rows = []
    for order in orders:
        for k in range(freq.shape[1]):
            first, t = _crossings(omega, freq[:, k], float(order))
            for s, frac in zip(first, t, strict=True):
                near = s + int(frac > 0.5)
                rows.append(
                    (
                        omega[s] + frac * (omega[s + 1] - omega[s]),
                        freq[s, k] + frac * (freq[s + 1, k] - freq[s, k]),
                        int(number[k]),
                        float(order),
                        int(whirl[near, k]),
                        shape[near, k],
                        zeta[s, k] + frac * (zeta[s + 1, k] - zeta[s, k]),
                    )
                )
    rows.sort(key=lambda r: r[0])
    speed = np.array([r[0] for r in rows], dtype=float)
    z = np.array([r[6] for r in rows], dtype=float)
    low, high = operating_range if operating_range is not None else (omega.min(), omega.max())
    with np.errstate(divide="ignore"):
        af = np.where(z > 0.0, 1.0 / (2.0 * np.where(z > 0.0, z, 1.0)), np.inf)
    dims = ("critical",)
    data = {
        "critical_speed": (dims, speed, {"units": "rad/s"}),
        "critical_frequency": (dims, np.array([r[1] for r in rows], dtype=float), {"units": "Hz"}),
        "critical_mode": (dims, np.array([r[2] for r in rows], dtype=int), {"units": "1"}),
        "critical_order": (dims, np.array([r[3] for r in rows], dtype=float), {"units": "1"}),
        "critical_whirl": (dims, np.array([r[4] for r in rows], dtype=int), {"units": "1"}),
        "critical_shape": (dims, np.array([r[5] for r in rows], dtype=str), {"units": ""}),
        "critical_damping_ratio": (dims, z, {"units": "1"}),
        "amplification_factor": (
            dims,
            af,
            {"units": "1", "description": "1 / (2 zeta) from the damped eigenvalue"},
        ),
        "separation_margin": (
            dims,
            separation_margin(speed, low, high) if speed.size else speed,
            {"units": "%", "description": "API 684 from the operating range; < 0 inside it"},
        ),
    }
    coords = {"critical_speed_rpm": (dims, rad_s_to_rpm(speed), {"units": "rpm"})}
    attrs = {
        "operating_speed_min": float(low),
        "operating_speed_max": float(high),
        "amplification_factor_from": "damped eigenvalue, AF = 1/(2 zeta)",
    }
    return xr.Dataset(data, coords=coords, attrs=attrs)
