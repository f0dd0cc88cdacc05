"""Speed sweeps of the THD solution, written as they go and resumable.

Each speed is solved from the state of the one before (warm start: temperatures,
film solutions, thrust land films and the factorised ring operator), its
temperatures extrapolated linearly through the two speeds before. With a
``store`` folder every finished speed is written at once to its own netCDF file
(``thd_<index>_<rpm>rpm.nc``, written to a temporary name and renamed, so that an
interrupted write leaves no half file); a rerun reads the speeds already there,
checks that they were made from the same inputs (a fingerprint of system, oil,
conditions and settings in the file's attributes) and solves only the others,
warm-starting from the nearest finished speed before them.
"""

from __future__ import annotations

import math
import os
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np
import xarray as xr

from turborotor.bearing.thd.operating_point import solve_operating_point
from turborotor.bearing.thd.results import inputs_fingerprint
from turborotor.bearing.thd.state import THDState, pack_temperatures, unpack_temperatures
from turborotor.model.bearing import BearingSystem, OperatingConditions
from turborotor.model.lubricant import Lubricant
from turborotor.model.thd_settings import THDSettings

__all__ = ["thd_sweep"]


def _speeds(speeds: Sequence[float] | np.ndarray) -> np.ndarray:
    values = np.atleast_1d(np.asarray(speeds, dtype=float))
    if values.ndim != 1 or values.size == 0:
        raise ValueError("speeds must be a non-empty 1-D sequence of shaft speeds (rad/s)")
    if not np.all(np.isfinite(values) & (values > 0)):
        raise ValueError(f"speeds must be positive and finite (rad/s), got {values}")
    if np.unique(values).size != values.size:
        raise ValueError("speeds must not repeat")
    return values


def _path(store: Path, index: int, speed: float) -> Path:
    rpm = speed * 60.0 / (2.0 * math.pi)
    return store / f"thd_{index:03d}_{rpm:.0f}rpm.nc"


def _load(path: Path, speed: float, fingerprint: str) -> xr.Dataset:
    from turborotor.io.results import open_dataset

    ds = open_dataset(path)
    if ds.attrs.get("inputs_hash") != fingerprint:
        raise ValueError(
            f"{path} was computed from other inputs (fingerprint {ds.attrs.get('inputs_hash')!r}, "
            f"these inputs {fingerprint!r}); use another store folder or remove the file"
        )
    if not math.isclose(float(ds["speed_rad_s"].values[0]), speed, rel_tol=1e-12):
        raise ValueError(f"{path} holds another speed than {speed:g} rad/s")
    ds.attrs["converged"] = bool(ds.attrs.get("converged", 0))
    return ds


def _save(ds: xr.Dataset, path: Path) -> None:
    from turborotor.io.results import save_dataset

    partial = path.with_name(path.name + ".partial")
    save_dataset(ds, partial)
    os.replace(partial, path)


#: how the speeds' Datasets join: every variable along speed, the other
#: coordinates and all attributes the first's
JOIN = {
    "dim": "speed",
    "data_vars": "all",
    "coords": "minimal",
    "compat": "override",
    "join": "override",
    "combine_attrs": "override",
}


def _stacked(results: list[xr.Dataset]) -> xr.Dataset:
    """The speeds' Datasets along ``speed``, as ``xr.concat`` with :data:`JOIN`:
    where every variable and coordinate of each has the same dims, its arrays are
    joined with numpy directly (about a tenth of the time of ``xr.concat``'s
    alignment)."""
    first = results[0]

    def dims_of(ds: xr.Dataset) -> dict:
        return {name: v.dims for name, v in ds.variables.items()}

    shape = dims_of(first)
    if not all("speed" in v.dims for v in first.data_vars.values()) or any(
        dims_of(ds) != shape for ds in results[1:]
    ):
        return xr.concat(results, **JOIN)

    def joined(name: str) -> xr.Variable:
        v = first.variables[name]
        if "speed" not in v.dims:
            return v
        axis = v.dims.index("speed")
        values = np.concatenate([ds.variables[name].values for ds in results], axis)
        return xr.Variable(v.dims, values, v.attrs, v.encoding)

    data = {name: joined(name) for name in first.data_vars}
    coords = {name: joined(name) for name in first.coords}
    return xr.Dataset(data, coords=coords, attrs=dict(first.attrs))


def _concat(results: list[xr.Dataset]) -> xr.Dataset:
    out = _stacked(results)
    converged = np.asarray(out["converged"].values, dtype=bool)
    out.attrs["converged"] = bool(np.all(converged))
    rpm = np.asarray(out["speed"].values)
    failed = ", ".join(f"{x:.0f}" for x in rpm[~converged])
    out.attrs["status"] = (
        f"all {rpm.size} speeds converged"
        if not failed
        else f"{(~converged).sum()} of {rpm.size} speeds did not converge (rpm: {failed}); "
        f"see the per-speed variable 'converged' and each speed's residuals"
    )
    out.attrs["iterations"] = int(np.sum(out["iterations"].values))
    for name in ("residual_temperature", "residual_position", "residual_heat"):
        out.attrs[name] = float(np.max(out[name].values))
    return out


def _predicted(history: list[tuple[float, THDState]], speed: float) -> THDState:
    """The last state with its temperatures extrapolated linearly in speed.

    Temperatures vary smoothly with speed, so the secant through the last two
    speeds starts the next one closer than the last state alone (positions and
    film solutions are those of the last state).
    """
    (w0, s0), (w1, s1) = history
    x0, x1 = pack_temperatures(s0), pack_temperatures(s1)
    return unpack_temperatures(s1, x1 + (x1 - x0) * (speed - w1) / (w1 - w0))


def thd_sweep(
    system: BearingSystem,
    oil: Lubricant,
    conditions: OperatingConditions,
    speeds: Sequence[float] | np.ndarray,
    *,
    settings: THDSettings | None = None,
    store: str | Path | None = None,
    progress: Callable[[int, int, float], None] | None = None,
) -> xr.Dataset:
    """Solve the THD problem at every speed (rad/s), each warm-started from the previous.

    Parameters
    ----------
    system, oil, conditions
        As for :func:`~turborotor.bearing.thd.solve_thd`.
    speeds : sequence of float
        Shaft speeds, rad/s, solved in the given order.
    settings : THDSettings, optional
    store : str or Path, optional
        Folder in which each finished speed is written (module notes); a rerun
        resumes from what is there.
    progress : callable, optional
        Called as ``progress(i, n, speed)`` after each speed, with ``i`` the number of
        speeds finished so far (1 to n) and ``speed`` the one just finished (rad/s).

    Returns
    -------
    xarray.Dataset
        The per-speed results concatenated along ``speed`` (rpm; ``speed_rad_s``
        beside it); ``attrs["converged"]`` is True only if every speed converged.
    """
    settings = THDSettings() if settings is None else settings
    values = _speeds(speeds)
    fingerprint = inputs_fingerprint(system, oil, conditions, settings)
    folder = None if store is None else Path(store)
    if folder is not None:
        folder.mkdir(parents=True, exist_ok=True)
    results: list[xr.Dataset] = []
    start: THDState | xr.Dataset | None = None
    history: list[tuple[float, THDState]] = []
    for i, speed in enumerate(values):
        path = None if folder is None else _path(folder, i, speed)
        if path is not None and path.exists():
            ds = _load(path, speed, fingerprint)
            start, history = ds, []
        else:
            ds, state = solve_operating_point(
                system,
                oil,
                conditions,
                speed,
                settings=settings,
                initial=_predicted(history, speed) if len(history) == 2 else start,
            )
            history = [*history[-1:], (float(speed), state)]
            start = state
            if path is not None:
                _save(ds, path)
        results.append(ds)
        if progress is not None:
            progress(i + 1, values.size, float(speed))
    return _concat(results)
