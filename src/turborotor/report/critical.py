"""Critical speeds read from a Campbell diagram: where a mode meets the 1X line.

A synchronous excitation (the imbalance) drives a mode hardest where the mode's
damped natural frequency equals the shaft speed. Between two computed speeds the
difference :math:`g(\\Omega) = f_m(\\Omega) - \\Omega / 2\\pi` is taken as linear,
so a sign change of :math:`g` between :math:`\\Omega_k` and :math:`\\Omega_{k+1}`
gives the crossing

.. math::

    \\Omega_c = \\Omega_k + (\\Omega_{k+1} - \\Omega_k)\\,
    \\frac{g_k}{g_k - g_{k+1}},

with the damping ratio interpolated alike and the amplification factor of a single
mode, :math:`Q = 1 / (2\\zeta)` [1]_.

References
----------
.. [1] API Standard 684, *Tutorial on rotordynamics: lateral critical speeds,
   unbalance response, stability, train torsionals and rotor balancing*, 2nd ed.,
   2005, section 2.7 (amplification factor, critical speeds from the Campbell
   diagram).
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from turborotor.units import rad_s_to_hz

__all__ = ["critical_speeds"]


def _speed_rad_s(campbell: xr.Dataset) -> np.ndarray:
    if "speed_rad_s" in campbell.coords or "speed_rad_s" in campbell:
        return np.asarray(campbell["speed_rad_s"].values, dtype=float)
    from turborotor.units import rpm_to_rad_s

    return rpm_to_rad_s(np.asarray(campbell["speed"].values, dtype=float))


def critical_speeds(campbell: xr.Dataset) -> xr.Dataset:
    """Every crossing of a mode with the 1X line in a Campbell result.

    Parameters
    ----------
    campbell : xarray.Dataset
        From the ``campbell`` stage: ``natural_frequency`` (speed, mode; Hz),
        ``damping_ratio`` (speed, mode), ``whirl`` (speed, mode; +1 forward,
        -1 backward, 0 planar); coordinate ``speed_rad_s`` (or ``speed`` in rpm).

    Returns
    -------
    xarray.Dataset
        Along ``crossing`` (by speed): ``speed_rad_s`` (rad/s), ``frequency`` (Hz,
        equal to the speed in Hz), ``mode`` (index of the mode, sorted by frequency
        at each speed), ``whirl``, ``damping_ratio`` and ``amplification``
        (:math:`1/(2\\zeta)`, infinite where :math:`\\zeta \\le 0`).
    """
    omega = _speed_rad_s(campbell)
    f = np.asarray(campbell["natural_frequency"].values, dtype=float)
    zeta = np.asarray(campbell["damping_ratio"].values, dtype=float)
    whirl = np.asarray(campbell["whirl"].values).astype(int)
    g = f - rad_s_to_hz(omega)[:, None]  # (speed, mode)
    k, m = np.nonzero((g[:-1] * g[1:] <= 0) & (g[:-1] != g[1:]) & np.isfinite(g[:-1] * g[1:]))
    t = g[k, m] / (g[k, m] - g[k + 1, m])
    speed = omega[k] + (omega[k + 1] - omega[k]) * t
    z = zeta[k, m] + (zeta[k + 1, m] - zeta[k, m]) * t
    sense = np.where(t < 0.5, whirl[k, m], whirl[k + 1, m])
    order = np.argsort(speed, kind="stable")
    with np.errstate(divide="ignore"):
        amplification = np.where(z > 0, 0.5 / np.where(z > 0, z, 1.0), np.inf)
    return xr.Dataset(
        {
            "frequency": ("crossing", rad_s_to_hz(speed[order]), {"units": "Hz"}),
            "mode": ("crossing", m[order] + 1, {"units": "1", "note": "1 = lowest"}),
            "whirl": ("crossing", sense[order], {"units": "1"}),
            "damping_ratio": ("crossing", z[order], {"units": "1"}),
            "amplification": ("crossing", amplification[order], {"units": "1"}),
        },
        coords={"speed_rad_s": ("crossing", speed[order], {"units": "rad/s"})},
        attrs={"method": "linear interpolation of f_mode - f_shaft between speeds"},
    )
