r"""The coupled THD solution of the (semi) floating ring bearing system at one speed.

Each iterate (spec page 02, "Coupled solution"):

1. clearance fields of every film from the thermal growth of shaft, ring and
   casing at their temperatures (:func:`~turborotor.bearing.thermal.growth.operating_clearances`);
   viscosity fields from the film temperatures (relaxed) and the last shear rates
   (Cross law);
2. Reynolds equilibrium of every film under its static load (and, for a floating
   ring, the ring speed from the torque balance; for a pinned ring, the ring
   position from its support), :mod:`.films`;
3. energy transport of every film with the shaft, ring and casing as walls;
4. thrust land film for the load and thrust film energy on both faces;
5. ring conduction with the heat the films deliver (transmission conditions,
   :mod:`.ring`).

The iteration stops when, between two iterates, no temperature changes by more
than ``temperature_tol``, no eccentricity, clearance or ring speed ratio by more
than ``position_tol`` (relative), and the films and the ring agree on the heat
they exchange to ``heat_tol`` of the total energy flow. At the converged state
the force coefficients of every film are computed by perturbation.
"""

from __future__ import annotations

import time

import numpy as np
import xarray as xr

from turborotor.bearing.film import FilmConvergenceError
from turborotor.bearing.thd.acceleration import Anderson
from turborotor.bearing.thd.films import RingSpeedError, with_coefficients
from turborotor.bearing.thd.heat_flows import account, undefined_account
from turborotor.bearing.thd.iterate import Changes, Problem, StepError, iterate, problem
from turborotor.bearing.thd.predictor import half_grid_settings, refined_state
from turborotor.bearing.thd.results import build_dataset
from turborotor.bearing.thd.state import THDState, pack_temperatures, unpack_temperatures
from turborotor.bearing.thd.thrust_faces import ThrustSolveError
from turborotor.bearing.thermal.ring_grid import RingGrid
from turborotor.model.bearing import BearingSystem, OperatingConditions
from turborotor.model.lubricant import Lubricant
from turborotor.model.thd_settings import THDSettings

__all__ = ["THDError", "solve_operating_point", "solve_thd"]


def _start(p: Problem, initial) -> THDState:
    if initial is None:
        state = THDState.initial(p.layout, p.conditions)
        if not p.thermal:
            # isothermal: every film, thrust film and the ring at the supply temperature
            x = pack_temperatures(state)
            state = unpack_temperatures(state, np.full(x.shape, p.conditions.supply_temperature))
        return state
    if isinstance(initial, xr.Dataset):
        return THDState.from_dataset(initial, p.layout)
    if not isinstance(initial, THDState):
        raise ValueError(
            f"initial must be a THDState, an xarray.Dataset or None, got {type(initial).__name__}"
        )
    shapes = [(bs.inner.temperature.shape, bs.outer.temperature.shape) for bs in initial.bearings]
    wanted = [(b.inner.grid.shape, b.outer.grid.shape) for b in p.layout.bearings]
    if shapes != wanted or initial.surfaces.bore.shape != (
        p.layout.ring_grid.n_theta,
        p.layout.ring_grid.n_z,
    ):
        raise ValueError("initial state was computed on other grids than these settings'")
    return initial


class THDError(RuntimeError):
    """The coupled solution could not complete a single iterate."""


def _converge(p: Problem, state: THDState) -> tuple[THDState, object, list[Changes], bool, str]:
    """Iterate to convergence: (state, last iterate, changes per iterate, converged, status)."""
    settings = p.settings
    history: list[Changes] = []
    anderson = Anderson(settings.anderson_memory)
    last = None
    for k in range(1, settings.max_iterations + 1):
        try:
            state_new, step, changes = iterate(p, state)
        except (FilmConvergenceError, RingSpeedError, ThrustSolveError, StepError) as exc:
            if last is None:
                raise THDError(f"the first THD iterate failed: {exc}") from exc
            return (
                state,
                last,
                history,
                False,
                (f"stopped at iteration {k}: {exc}; the last complete iterate is reported"),
            )
        history.append(changes)
        last = step
        if changes.within(settings, p.thermal):
            return state_new, last, history, True, f"converged in {k} iterations"
        x_next = anderson.step(pack_temperatures(state), pack_temperatures(state_new))
        state = unpack_temperatures(state_new, x_next)
    ch = history[-1]
    return (
        state,
        last,
        history,
        False,
        (
            f"not converged within {settings.max_iterations} iterations: last changes "
            f"{ch.temperature:.3g} K (tol {settings.temperature_tol:g}), position "
            f"{ch.position:.3g} (tol {settings.position_tol:g}), heat mismatch {ch.heat:.3g} "
            f"(tol {settings.heat_tol:g})"
        ),
    )


def _same_ring(a: RingGrid, b: RingGrid) -> bool:
    return (a.n_r, a.n_theta, a.wall_clustering, a.inner_radius, a.outer_radius) == (
        b.n_r,
        b.n_theta,
        b.wall_clustering,
        b.inner_radius,
        b.outer_radius,
    ) and np.array_equal(a.z_edges, b.z_edges)


def _half_grid_start(p: Problem, cold: THDState) -> tuple[THDState, int]:
    """A cold start through the half-grid stage (:mod:`.predictor`): the start on the
    settings' grids and the iterations taken on the half grids (``cold`` and 0 where
    the stage does not apply; ``cold`` and its iterations where it fails)."""
    settings = half_grid_settings(p.settings)
    if settings is None:
        return cold, 0
    half = problem(p.system, p.oil, p.conditions, p.speed, settings)
    if not _same_ring(half.layout.ring_grid, p.layout.ring_grid):
        return cold, 0
    try:
        state, _, history, converged, _ = _converge(half, _start(half, None))
    except THDError:
        return cold, 0
    if not converged:
        return cold, len(history)
    return refined_state(state, p.layout), len(history)


def solve_operating_point(
    system: BearingSystem,
    oil: Lubricant,
    conditions: OperatingConditions,
    speed: float,
    *,
    settings: THDSettings | None = None,
    initial: THDState | xr.Dataset | None = None,
) -> tuple[xr.Dataset, THDState]:
    """:func:`solve_thd`, also returning the final state (to warm-start the next speed)."""
    settings = THDSettings() if settings is None else settings
    start = time.perf_counter()
    p = problem(system, oil, conditions, speed, settings)
    state, half_grid = _start(p, initial), 0
    if initial is None:
        state, half_grid = _half_grid_start(p, state)
    state, last, history, converged, message = _converge(p, state)
    if half_grid:
        message += f" (after {half_grid} on the half film grids)"
    omega_r = last.ratio * p.speed if p.floating else 0.0
    coefficients = [
        with_coefficients(
            pair,
            inner_geometry=x.inner_geometry,
            outer_geometry=x.outer_geometry,
            inner_viscosity=x.inner_viscosity,
            outer_viscosity=x.outer_viscosity,
            omega_s=p.speed,
            omega_r=omega_r,
            settings=settings,
        )
        for pair, x in zip(last.pairs, last.inputs, strict=True)
    ]
    heat_flows = undefined_account(len(p.layout.bearings))
    if p.thermal:
        heat_flows = account(
            p.layout,
            last.inner_energy,
            last.outer_energy,
            tuple(t.energy for t in last.thrust),
            last.ring,
        )
    ds = build_dataset(
        p,
        last,
        coefficients,
        heat_flows,
        converged=converged,
        message=message,
        history=history,
        wall_time=time.perf_counter() - start,
        half_grid_iterations=half_grid,
    )
    return ds, state


def solve_thd(
    system: BearingSystem,
    oil: Lubricant,
    conditions: OperatingConditions,
    speed: float,
    *,
    settings: THDSettings | None = None,
    initial: THDState | xr.Dataset | None = None,
) -> xr.Dataset:
    """Coupled THD solution of the bearing system at one shaft speed (module notes).

    Parameters
    ----------
    system : BearingSystem
        Ring, bearings, thrust pads, materials; ``ring_kind`` and ``ring_support``
        choose how the ring's speed and static position are found.
    oil : Lubricant
    conditions : OperatingConditions
    speed : float
        Shaft speed, rad/s (> 0).
    settings : THDSettings, optional
    initial : THDState or xarray.Dataset, optional
        A start: the state of a previous solve (see :func:`solve_operating_point`)
        or a saved result (its temperatures, land films and ring speed ratio).

    Returns
    -------
    xarray.Dataset
        The results contract of ``docs/design/thd.md`` with a ``speed`` dimension of
        length 1; ``attrs["converged"]`` (bool) and ``attrs["status"]`` say whether
        the iteration converged and, if not, why it stopped (the last complete
        iterate is then reported, marked).

    Raises
    ------
    ValueError
        For invalid input; :class:`~turborotor.bearing.thermal.growth.ClearanceClosedError`
        (a ValueError) if thermal growth closes a clearance.
    THDError
        If not even the first iterate could be completed.
    """
    return solve_operating_point(
        system, oil, conditions, speed, settings=settings, initial=initial
    )[0]
