"""A film state held at given clearances and viscosities, in the layout of a THD result.

The transient reads from a THD result only each bearing's ``inner_clearance``,
``outer_clearance``, ``inner_viscosity``, ``outer_viscosity`` and the
``ring_speed_ratio`` over speed (:func:`~.build.thd_films`). :func:`held_films`
gives that state held at fixed values, for a run on prescribed films: an isothermal
model, or another code's inputs.
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from turborotor.model import Turbocharger
from turborotor.units import rad_s_to_rpm

__all__ = ["held_films", "petroff_ring_ratio"]


def petroff_ring_ratio(inner: tuple[float, float, float, float], outer: tuple) -> float:
    r"""Ring speed ratio at which the Petroff shear torques of a centred ring balance.

    .. math::

        \frac{\omega_r}{\Omega} = \frac{k_i}{k_i + k_o}, \qquad
        k = \frac{\mu R^3 L}{c}

    Parameters
    ----------
    inner, outer : tuple of float
        ``(mu, R, L, c)`` of each film: viscosity, Pa s; radius, length, clearance, m.
    """
    k_i, k_o = (mu * r**3 * length / c for mu, r, length, c in (inner, outer))
    return float(k_i / (k_i + k_o))


def held_films(
    model: Turbocharger,
    speeds: np.ndarray,
    *,
    inner_clearance: float,
    outer_clearance: float,
    inner_viscosity: float,
    outer_viscosity: float,
    ring_speed_ratio: float = 0.0,
) -> xr.Dataset:
    """The same films at every bearing of ``model`` and every speed (rad/s).

    Returns
    -------
    xarray.Dataset
        ``inner_clearance``, ``outer_clearance`` (m), ``inner_viscosity``,
        ``outer_viscosity`` (Pa s) on (speed, bearing), ``ring_speed_ratio`` on
        ``speed`` (a free ring's start), coordinates ``speed`` (rpm) and
        ``speed_rad_s``; ``attrs["analysis"] = "held films"``.
    """
    if model.bearing is None:
        raise ValueError("held films need the bearings of a [bearing] section")
    w = np.atleast_1d(np.asarray(speeds, dtype=float))
    names = [b.name for b in model.bearing.system.bearings]
    values = {
        "inner_clearance": (inner_clearance, "m"),
        "outer_clearance": (outer_clearance, "m"),
        "inner_viscosity": (inner_viscosity, "Pa s"),
        "outer_viscosity": (outer_viscosity, "Pa s"),
    }
    data = {}
    for name, (value, unit) in values.items():
        if not (np.isfinite(value) and value > 0):
            raise ValueError(f"{name} must be positive, got {value!r}")
        data[name] = (("speed", "bearing"), np.full((w.size, len(names)), value), {"units": unit})
    data["ring_speed_ratio"] = (
        ("speed",),
        np.full(w.size, float(ring_speed_ratio)),
        {"units": "1"},
    )
    return xr.Dataset(
        data,
        coords={
            "speed": ("speed", rad_s_to_rpm(w), {"units": "rpm"}),
            "speed_rad_s": ("speed", w, {"units": "rad/s"}),
            "bearing": ("bearing", names),
        },
        attrs={"analysis": "held films", "inputs_hash": "held"},
    )
