r"""What a speed sweep hands from one speed to the next, as arrays kept with each speed.

Each speed of a sweep starts from the state the last solved speed ended in, its
temperatures extrapolated linearly in speed through the good speed before that
(:meth:`Continuation.start`). For a resumed sweep to give bitwise the result of an
uninterrupted one, that start must be a function of what is stored with the
speed before. A :class:`Continuation` therefore holds only what can be written as
arrays and is written with every speed (:func:`continuation_variables`, the
``restart__*`` variables of a stored part); every run, interrupted or not, rebuilds
the next start from those arrays (:func:`continuation_of`), so both start every
speed from the same numbers.

Kept: every film's temperature, shear rate and clearance fields and its last
solution (the universal variable and position a warm solve starts from, with
every other field of the solution), the ring surface temperatures, the last ring
solution, the thrust faces' mean temperature, land film, load search slope and
pad solution, and the ring speed ratio.

Dropped: the factorisations, which depend on the path of the iterates and not on
the state alone: the films' last Newton factorisations (a warm film solve starts
its chord steps with them) and the factorised ring operator (kept within a speed
while its conductances suit the films, :func:`~.ring.suits`). Every speed
therefore factorises its films and its ring operator afresh at its first iterate;
on Case A's 15-speed sweep that took no longer than carrying them (the fresh ring
operator even saved 4 of 62 iterations). Also dropped is what no iterate reads
back: the film and thrust energy solutions and the viscosity fields.
"""

from __future__ import annotations

import math
from collections.abc import Hashable, Mapping
from dataclasses import dataclass, fields
from typing import Any

import numpy as np
import xarray as xr

from turborotor.bearing.film import FilmSolution
from turborotor.bearing.thd.layout import THDLayout
from turborotor.bearing.thd.state import (
    BearingState,
    FilmState,
    RingSurfaces,
    THDState,
    ThrustState,
    pack_temperatures,
    unpack_temperatures,
)
from turborotor.bearing.thermal import RingTemperature
from turborotor.bearing.thrust import ThrustPadFlows, ThrustPadSolution
from turborotor.model.thd_settings import THDSettings

__all__ = [
    "RESTART",
    "Continuation",
    "continuation_of",
    "continuation_variables",
    "continued",
    "restart_arrays",
]

#: prefix of the variables of a stored part that hold its continuation
RESTART = "restart__"
_SOLUTION_GIVEN = ("grid", "cavitation", "factorisation")


@dataclass(frozen=True, slots=True, kw_only=True)
class Continuation:
    """The start of the next speed: the last good state and the temperatures before it.

    Attributes
    ----------
    state : THDState
        The final state of the last solved speed, without what cannot be stored
        (module notes).
    speed : float
        Its speed, rad/s.
    previous_speed : float or None
        The solved speed before it, rad/s (None at the first).
    previous_temperatures : ndarray or None
        :func:`~.state.pack_temperatures` of that speed's final state.
    """

    state: THDState
    speed: float
    previous_speed: float | None = None
    previous_temperatures: np.ndarray | None = None

    def start(self, speed: float) -> THDState:
        """The state that ``speed`` (rad/s) starts from.

        Temperatures vary smoothly with speed, so the secant through the last two
        speeds starts the next one closer than the last state alone (positions and
        film solutions are those of the last state).
        """
        if self.previous_speed is None or self.previous_temperatures is None:
            return self.state
        w0, w1 = self.previous_speed, self.speed
        x0, x1 = self.previous_temperatures, pack_temperatures(self.state)
        return unpack_temperatures(self.state, x1 + (x1 - x0) * (speed - w1) / (w1 - w0))


def continued(state: THDState, speed: float, before: Continuation | None) -> dict[str, Any]:
    """The arrays of the continuation after a solved ``speed`` that ended in ``state``
    (``before``: the continuation it started from), named as in
    :func:`continuation_variables`."""
    flat: dict[str, Any] = {"speed": float(speed)}
    if before is not None:
        flat["previous_speed"] = before.speed
        flat["previous_temperatures"] = pack_temperatures(before.state)
    _state_arrays(flat, state)
    return flat


def continuation_variables(flat: dict[str, Any]) -> dict[str, xr.Variable]:
    """The arrays of :func:`continued` as a few Dataset variables, one per dtype:
    ``restart__float64`` (dim ``restart_float64``) and so on, each the arrays of that
    dtype raveled end to end, their ``names`` and ``shapes`` in its attributes (a few
    variables write and read far faster than one per array)."""
    groups: dict[str, list[tuple[str, np.ndarray]]] = {}
    for name, value in flat.items():
        a = np.asarray(value)
        groups.setdefault(a.dtype.name, []).append((name, a))
    out = {}
    for kind, items in groups.items():
        values = np.concatenate([a.ravel() for _, a in items])
        attrs = {"names": [n for n, _ in items], "shapes": [list(a.shape) for _, a in items]}
        out[RESTART + kind] = xr.Variable((f"restart_{kind}",), values, attrs)
    return out


def restart_arrays(variables: Mapping[Hashable, xr.Variable]) -> dict[str, np.ndarray]:
    """The arrays held by the ``restart__*`` ones of ``variables`` (those of
    :func:`continuation_variables`, or a stored part's ``variables``), by name."""
    flat = {}
    for key, v in variables.items():
        if not str(key).startswith(RESTART):
            continue
        values, pos = np.asarray(v.values), 0
        for name, shape in zip(v.attrs["names"], v.attrs["shapes"], strict=True):
            size = math.prod(shape)
            flat[name] = values[pos : pos + size].reshape(shape)
            pos += size
        if pos != values.size:
            raise ValueError(f"{key} holds {values.size} values, its shapes {pos}")
    return flat


def continuation_of(
    flat: dict[str, np.ndarray], layout: THDLayout, settings: THDSettings
) -> Continuation | None:
    """The continuation of the arrays ``flat`` (None if there are none: a sweep whose
    speeds so far all failed), on the grids of ``layout`` and ``settings``.

    Raises
    ------
    ValueError, KeyError, TypeError
        If the arrays do not form a state on ``layout``'s grids.
    """
    if not flat:
        return None
    state = _state(flat, layout, settings)
    shapes = [(bs.inner.temperature.shape, bs.outer.temperature.shape) for bs in state.bearings]
    if shapes != [(b.inner.grid.shape, b.outer.grid.shape) for b in layout.bearings]:
        raise ValueError("the stored continuation is on other film grids than these settings'")
    previous = flat.get("previous_temperatures")
    return Continuation(
        state=state,
        speed=_value(flat["speed"]),
        previous_speed=_value(flat["previous_speed"]) if "previous_speed" in flat else None,
        previous_temperatures=None if previous is None else np.array(previous),
    )


def _value(a: Any) -> Any:
    """A stored array back as the field's value: a Python scalar for a 0-d array."""
    a = np.asarray(a)
    return a.item() if a.ndim == 0 else np.array(a)


def _fields(flat: dict, prefix: str, obj: Any, skip: tuple[str, ...] = ()) -> None:
    """Every array and number field of the dataclass ``obj`` into ``flat``."""
    for f in fields(obj):
        value = getattr(obj, f.name)
        if f.name in skip or value is None:
            continue
        if not isinstance(value, np.ndarray | bool | int | float | np.number | np.bool_):
            raise TypeError(f"{type(obj).__name__}.{f.name} is not an array or a number")
        flat[f"{prefix}__{f.name}"] = np.asarray(value)


def _built(cls: type, flat: dict, prefix: str, **given: Any) -> Any:
    """The dataclass ``cls`` from its fields in ``flat`` (those absent take their
    default) and the ``given`` ones."""
    kwargs = dict(given)
    for f in fields(cls):
        key = f"{prefix}__{f.name}"
        if f.name not in kwargs and f.init and key in flat:
            kwargs[f.name] = _value(flat[key])
    return cls(**kwargs)


def _has(flat: dict, prefix: str) -> bool:
    return any(k.startswith(prefix + "__") for k in flat)


def _state_arrays(flat: dict, state: THDState) -> None:
    flat["ring_speed_ratio"] = np.asarray(state.ring_speed_ratio)
    _fields(flat, "surfaces", state.surfaces)
    if state.ring is not None:
        _fields(flat, "ring", state.ring, skip=("grid",))
    for k, bs in enumerate(state.bearings):
        for film in ("inner", "outer"):
            fs: FilmState = getattr(bs, film)
            p = f"b{k}__{film}"
            _fields(flat, p, fs, skip=("viscosity", "solution", "energy", "position"))
            if fs.solution is not None:
                _fields(flat, f"{p}__solution", fs.solution, skip=_SOLUTION_GIVEN)
            if fs.position is not None and fs.position is fs.solution:
                flat[f"{p}__position_is_solution"] = np.asarray(True)
            elif fs.position is not None:
                _fields(flat, f"{p}__position", fs.position, skip=_SOLUTION_GIVEN)
        th = bs.thrust
        _fields(flat, f"b{k}__thrust", th, skip=("solution", "energy"))
        if th.solution is not None:
            p = f"b{k}__thrust__solution"
            _fields(flat, p, th.solution, skip=("geometry", "grid", "pad_flows"))
            _fields(flat, f"{p}__pad_flows", th.solution.pad_flows)


def _film(flat: dict, p: str, grid, settings: THDSettings) -> FilmState:
    given = {"grid": grid, "cavitation": settings.cavitation}
    solution = position = None
    if _has(flat, f"{p}__solution"):
        solution = _built(FilmSolution, flat, f"{p}__solution", **given)
    if f"{p}__position_is_solution" in flat:
        position = solution
    elif _has(flat, f"{p}__position"):
        position = _built(FilmSolution, flat, f"{p}__position", **given)
    return _built(FilmState, flat, p, solution=solution, position=position)


def _thrust(flat: dict, p: str, geometry, settings: THDSettings) -> ThrustState:
    solution = None
    if _has(flat, f"{p}__solution"):
        flows = _built(ThrustPadFlows, flat, f"{p}__solution__pad_flows")
        solution = _built(
            ThrustPadSolution,
            flat,
            f"{p}__solution",
            geometry=geometry,
            grid=settings.thrust_grid,
            pad_flows=flows,
        )
    return _built(ThrustState, flat, p, solution=solution)


def _state(flat, layout: THDLayout, settings: THDSettings) -> THDState:
    bearings = []
    for k, b in enumerate(layout.bearings):
        bearings.append(
            BearingState(
                inner=_film(flat, f"b{k}__inner", b.inner.grid, settings),
                outer=_film(flat, f"b{k}__outer", b.outer.grid, settings),
                thrust=_thrust(flat, f"b{k}__thrust", b.thrust, settings),
            )
        )
    ring = None
    if _has(flat, "ring"):
        ring = _built(RingTemperature, flat, "ring", grid=layout.ring_grid)
    return THDState(
        bearings=tuple(bearings),
        surfaces=_built(RingSurfaces, flat, "surfaces"),
        ring=ring,
        ring_speed_ratio=_value(flat["ring_speed_ratio"]),
    )
