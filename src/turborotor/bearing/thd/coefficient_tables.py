"""Film force coefficients of a THD result as the rotor model's coefficient tables."""

from __future__ import annotations

import numpy as np
import xarray as xr

from turborotor.model.connections import CoefficientTable

__all__ = ["coefficient_tables"]


def coefficient_tables(
    thd: xr.Dataset, *, allow_unconverged: bool = False
) -> dict[str, dict[str, CoefficientTable]]:
    """K and C of every inner and outer film versus speed, for the rotor model.

    Parameters
    ----------
    thd : xarray.Dataset
        A result of :func:`~turborotor.bearing.thd.solve_thd` or
        :func:`~turborotor.bearing.thd.thd_sweep` (variables ``K_inner``,
        ``C_inner``, ``K_outer``, ``C_outer`` on dims speed, bearing, row, col).
    allow_unconverged : bool
        Accept speeds whose THD iteration did not converge (their coefficients are
        those of the last iterate); by default they are refused.

    Returns
    -------
    dict
        ``{bearing: {"inner": CoefficientTable, "outer": CoefficientTable}}`` with
        the tables' speeds in rad/s, increasing (``speed_rad_s``). The inner film
        connects the rotor to the ring (journal relative to ring), the outer film the
        ring to the casing.

    Raises
    ------
    ValueError
        If a variable is missing, speeds repeat, or a speed did not converge (unless
        allowed).
    """
    for name in ("K_inner", "C_inner", "K_outer", "C_outer", "speed_rad_s", "converged"):
        if name not in thd.variables:
            raise ValueError(f"the THD result has no {name!r}: not a solve_thd/thd_sweep result?")
    if not allow_unconverged:
        converged = np.asarray(thd["converged"].values, dtype=bool)
        if not np.all(converged):
            bad = np.asarray(thd["speed"].values)[~converged]
            raise ValueError(
                f"the THD iteration did not converge at {', '.join(f'{x:.0f}' for x in bad)} "
                f"rpm; pass allow_unconverged=True to use their last iterates"
            )
    speeds = np.asarray(thd["speed_rad_s"].values, dtype=float)
    order = np.argsort(speeds)
    if np.unique(speeds).size != speeds.size:
        raise ValueError("the THD result holds a speed more than once")
    tables: dict[str, dict[str, CoefficientTable]] = {}
    for bearing in np.asarray(thd["bearing"].values):
        one = thd.sel(bearing=bearing)
        tables[str(bearing)] = {
            film: CoefficientTable(
                speeds=speeds[order],
                K=np.asarray(one[f"K_{film}"].transpose("speed", "row", "col").values)[order],
                C=np.asarray(one[f"C_{film}"].transpose("speed", "row", "col").values)[order],
            )
            for film in ("inner", "outer")
        }
    return tables
