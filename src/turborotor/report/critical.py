"""The 1X critical speeds of a Campbell result, in the report's layout.

The ``campbell`` stage stores them (:func:`turborotor.linear.critical_speeds` on the
tracked modes: crossings of each mode with the 1X line by linear interpolation,
amplification factor ``1 / (2 zeta)`` of the damped eigenvalue, API 684 separation
margin); a Campbell Dataset without them gets them found here the same way.
"""

from __future__ import annotations

import xarray as xr

__all__ = ["critical_speeds"]

_NAMES = {
    "critical_speed": "speed_rad_s",
    "critical_frequency": "frequency",
    "critical_mode": "mode",
    "critical_whirl": "whirl",
    "critical_damping_ratio": "damping_ratio",
    "amplification_factor": "amplification",
    "separation_margin": "separation_margin",
}


def critical_speeds(campbell: xr.Dataset) -> xr.Dataset:
    """Every crossing of a mode with the 1X line in a Campbell result.

    Parameters
    ----------
    campbell : xarray.Dataset
        From the ``campbell`` stage (with its ``critical_*`` variables), or any
        Dataset :func:`turborotor.linear.critical_speeds` takes.

    Returns
    -------
    xarray.Dataset
        Along ``crossing`` (by speed): ``speed_rad_s`` (rad/s), ``frequency`` (Hz),
        ``mode`` (the mode's number), ``whirl``, ``damping_ratio``,
        ``amplification`` (``1 / (2 zeta)``, infinite where ``zeta <= 0``) and
        ``separation_margin`` (%).
    """
    if "critical_speed" in campbell:
        found = campbell[[name for name in _NAMES if name in campbell] + ["critical_order"]]
    else:
        from turborotor.linear import critical_speeds as find

        found = find(campbell, orders=(1.0,))
    found = found.where(found["critical_order"] == 1.0, drop=True).load()
    out = xr.Dataset(
        {
            new: ("crossing", found[old].values, found[old].attrs)
            for old, new in _NAMES.items()
            if old != "critical_speed" and old in found
        }
    )
    out = out.assign_coords(
        speed_rad_s=("crossing", found["critical_speed"].values, {"units": "rad/s"})
    )
    out["mode"] = out["mode"].astype(int)
    out["whirl"] = out["whirl"].astype(int)
    out.attrs["method"] = found.attrs.get(
        "amplification_factor_from", "damped eigenvalue, AF = 1/(2 zeta)"
    )
    return out
