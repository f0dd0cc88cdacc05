"""Speed sweeps of the THD solution, kept per speed as they finish and resumable.

Each speed is solved from the state of the last solved one (warm start:
temperatures, film solutions, thrust land films, ring speed ratio), its
temperatures extrapolated linearly through the two solved speeds before
(:mod:`.continuation`). With a ``store`` (:class:`~turborotor.store.Store`)
every finished speed is saved at once as its own entry ``thd_<index>_<rpm>rpm``,
its result with the continuation the next speed starts from; a rerun loads the
speeds already there and solves only the others. Every speed, resumed or not,
starts from the continuation stored with the speed before it, so a resumed sweep
is bitwise the sweep that ran through.

An entry's fingerprint is that of the inputs (system, oil, conditions, settings)
and of the speeds up to its own (its start depends on them): an entry made from
other inputs is refused (:class:`~turborotor.store.StaleEntryError`, naming it);
a damaged one (:class:`~turborotor.store.DamagedEntryError`) is solved again and
saved over, with a warning naming it.

A speed whose solve fails (:data:`THD_FAILURES`: a clearance that thermal growth
closes, a film equilibrium not found at the first iterate, ...) is recorded with
``converged`` 0, its per-speed ``status`` the message and every other variable
NaN (integers 0), and the sweep goes on from the last good continuation.
"""

from __future__ import annotations

import hashlib
import warnings
from collections.abc import Callable, Sequence

import numpy as np
import xarray as xr

from turborotor.bearing.film import FilmConvergenceError
from turborotor.bearing.thd.continuation import (
    RESTART,
    Continuation,
    continuation_of,
    continuation_variables,
    continued,
    restart_arrays,
)
from turborotor.bearing.thd.films import RingSpeedError
from turborotor.bearing.thd.iterate import StepError
from turborotor.bearing.thd.layout import build_layout
from turborotor.bearing.thd.operating_point import THDError, solve_operating_point
from turborotor.bearing.thd.results import inputs_fingerprint
from turborotor.bearing.thd.thrust_faces import ThrustSolveError
from turborotor.bearing.thermal.growth import ClearanceClosedError
from turborotor.model.bearing import BearingSystem, OperatingConditions
from turborotor.model.lubricant import Lubricant
from turborotor.model.thd_settings import THDSettings
from turborotor.store import DamagedEntryError, Store
from turborotor.units import rad_s_to_rpm

__all__ = ["THD_FAILURES", "part_key", "thd_sweep"]

#: the errors of a THD solve that fail its speed, not the sweep
THD_FAILURES = (
    THDError,
    ClearanceClosedError,
    FilmConvergenceError,
    RingSpeedError,
    ThrustSolveError,
    StepError,
)
_FAILED = "failed: "


def _speeds(speeds: Sequence[float] | np.ndarray) -> np.ndarray:
    values = np.atleast_1d(np.asarray(speeds, dtype=float))
    if values.ndim != 1 or values.size == 0:
        raise ValueError("speeds must be a non-empty 1-D sequence of shaft speeds (rad/s)")
    if not np.all(np.isfinite(values) & (values > 0)):
        raise ValueError(f"speeds must be positive and finite (rad/s), got {values}")
    if np.unique(values).size != values.size:
        raise ValueError("speeds must not repeat")
    return values


def part_key(index: int, speed: float) -> str:
    """The store key of the ``index``-th speed of a sweep (rad/s): ``thd_000_30000rpm``."""
    return f"thd_{index:03d}_{rad_s_to_rpm(speed):.0f}rpm"


def _fingerprint(inputs: str, speeds: np.ndarray) -> str:
    """The fingerprint of a part: the inputs' and the speeds up to its own."""
    text = inputs + ":" + ",".join(repr(float(w)) for w in speeds)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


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


def _rpm_list(rpm: np.ndarray) -> str:
    return ", ".join(f"{x:.0f}" for x in rpm)


def _concat(results: list[xr.Dataset]) -> xr.Dataset:
    out = _stacked(results)
    status = [str(r.attrs["status"]) for r in results]
    text = "how the solve of the speed ended ('failed: ' and the error where it failed)"
    out["status"] = xr.Variable(("speed",), status, {"units": "1", "description": text})
    converged = np.asarray(out["converged"].values, dtype=bool)
    failed = np.array([s.startswith(_FAILED) for s in status])
    out.attrs["converged"] = bool(np.all(converged))
    rpm = np.asarray(out["speed"].values)
    n, bad = rpm.size, ~converged & ~failed
    if converged.all():
        out.attrs["status"] = f"all {n} speeds converged"
    else:
        lines = []
        if failed.any():
            lines.append(f"{failed.sum()} of {n} speeds failed (rpm: {_rpm_list(rpm[failed])})")
        if bad.any():
            lines.append(f"{bad.sum()} of {n} speeds did not converge (rpm: {_rpm_list(rpm[bad])})")
        out.attrs["status"] = (
            "; ".join(lines) + "; see the per-speed variables 'converged' and 'status'"
        )
    if "iterations" in out:
        out.attrs["iterations"] = int(np.sum(out["iterations"].values))
        for name in ("residual_temperature", "residual_position", "residual_heat"):
            values = np.asarray(out[name].values)[~failed]
            out.attrs[name] = float(np.max(values)) if values.size else float("nan")
    return out


def _failed_part(speed: float, message: str) -> xr.Dataset:
    """The part of a speed whose solve failed: its speed, converged 0 and the message."""
    text = " ".join(message.split())
    return xr.Dataset(
        {"converged": (("speed",), np.zeros(1, dtype=np.int8))},
        coords={
            "speed": ("speed", [round(rad_s_to_rpm(speed), 6)], {"units": "rpm"}),
            "speed_rad_s": ("speed", [float(speed)], {"units": "rad/s"}),
        },
        attrs={"converged": False, "status": _FAILED + text},
    )


def _blank(template: xr.Dataset, failed: xr.Dataset) -> xr.Dataset:
    """``template`` (a solved speed's result) with the failed speed's coordinates,
    converged and status, every other variable NaN (integers 0, booleans False)."""

    def filled(v: xr.Variable) -> xr.Variable:
        fill = np.nan if v.dtype.kind in "fc" else 0
        return xr.Variable(v.dims, np.full(v.shape, fill, dtype=v.dtype), v.attrs)

    data = {name: filled(v.variable) for name, v in template.data_vars.items()}
    data["converged"] = failed["converged"].variable
    coords = dict(template.coords)
    for name in ("speed", "speed_rad_s"):
        coords[name] = failed[name].variable.copy()
        coords[name].attrs = template[name].attrs
    return xr.Dataset(data, coords=coords, attrs={**template.attrs, **failed.attrs})


def _solved(problem, speed: float, before: Continuation | None, carried: dict):
    """The result of ``speed`` and the arrays of the continuation after it
    (``carried``, those of ``before``, where it failed)."""
    system, oil, conditions, settings = problem
    try:
        ds, state = solve_operating_point(
            system,
            oil,
            conditions,
            speed,
            settings=settings,
            initial=None if before is None else before.start(speed),
        )
    except THD_FAILURES as exc:
        return _failed_part(speed, f"{type(exc).__name__}: {exc}"), carried
    return ds, continued(state, speed, before)


def _stored(store: Store | None, key: str, fingerprint: str) -> xr.Dataset | None:
    """The part ``key`` from the store, or None where it is absent or damaged (warned)."""
    if store is None or not store.has(key):
        return None
    try:
        return store.load(key, fingerprint)
    except DamagedEntryError as exc:
        warnings.warn(f"{exc}; solving that speed again", stacklevel=3)
        return None


def _loaded(store, key: str, fingerprint: str, layout, settings):
    """(result, restart variables, continuation) of the stored part ``key``, or None
    where it is absent, damaged or holds no usable continuation (warned)."""
    part = _stored(store, key, fingerprint)
    if part is None:
        return None
    names = [k for k in part.variables if str(k).startswith(RESTART)]
    try:
        if "iterations" in part and not names:
            raise ValueError("a solved speed without the continuation after it")
        after = continuation_of(restart_arrays(part.variables), layout, settings)
    except (KeyError, TypeError, ValueError) as exc:
        text = " ".join(str(exc).split())
        warnings.warn(
            f"store entry {key!r} of {store!r}: unusable continuation ({text}); solving it again",
            stacklevel=3,
        )
        return None
    return part.drop_vars(names), {k: part[k].variable for k in names}, after


def thd_sweep(
    system: BearingSystem,
    oil: Lubricant,
    conditions: OperatingConditions,
    speeds: Sequence[float] | np.ndarray,
    *,
    settings: THDSettings | None = None,
    store: Store | None = None,
    progress: Callable[[int, int, float], None] | None = None,
) -> xr.Dataset:
    """Solve the THD problem at every speed (rad/s), each warm-started from the last solved.

    Parameters
    ----------
    system, oil, conditions
        As for :func:`~turborotor.bearing.thd.solve_thd`.
    speeds : sequence of float
        Shaft speeds, rad/s, solved in the given order.
    settings : THDSettings, optional
    store : Store, optional
        Where each finished speed is saved (e.g.
        :class:`turborotor.io.DirectoryStore`); a rerun resumes from what is there
        (module notes).
    progress : callable, optional
        Called as ``progress(i, n, speed)`` after each speed, with ``i`` the number of
        speeds finished so far (1 to n) and ``speed`` the one just finished (rad/s).

    Returns
    -------
    xarray.Dataset
        The per-speed results concatenated along ``speed`` (rpm; ``speed_rad_s``
        beside it), with a per-speed ``status``; ``attrs["converged"]`` is True only
        if every speed converged, ``attrs["status"]`` names those that did not.

    Raises
    ------
    StaleEntryError
        If the store holds a speed computed from other inputs.
    """
    settings = THDSettings() if settings is None else settings
    values = _speeds(speeds)
    if store is not None and not isinstance(store, Store):
        raise TypeError(
            f"store must be a turborotor.store.Store (a folder: "
            f"turborotor.io.DirectoryStore(path)), got {type(store).__name__}"
        )
    inputs = inputs_fingerprint(system, oil, conditions, settings)
    layout = build_layout(system, conditions, settings)
    problem = (system, oil, conditions, settings)
    results: list[xr.Dataset] = []
    before: Continuation | None = None
    restart: dict[str, xr.Variable] = {}
    for i, speed in enumerate(values):
        key, fingerprint = part_key(i, speed), _fingerprint(inputs, values[: i + 1])
        loaded = _loaded(store, key, fingerprint, layout, settings)
        if loaded is None:
            result, flat = _solved(problem, speed, before, restart_arrays(restart))
            restart = continuation_variables(flat)
            if store is not None:
                store.save(key, result.assign(restart), fingerprint)
            # the start of the next speed from the very arrays stored, as on a resume
            before = continuation_of(restart_arrays(restart), layout, settings)
        else:
            result, restart, before = loaded
        results.append(result)
        if progress is not None:
            progress(i + 1, values.size, float(speed))
    template = next((r for r in results if "iterations" in r), None)
    if template is not None:
        results = [r if "iterations" in r else _blank(template, r) for r in results]
    return _concat(results)
