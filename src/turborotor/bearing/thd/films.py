r"""The film steps of the THD iteration: viscosity, Reynolds equilibrium, ring speed, energy.

Inner film: the journal (shaft, :math:`\Omega_S`) inside the ring bore
(:math:`\Omega_R`), carrying the static load ``(0, -W_i)`` (gravity along -y).
Outer film: the ring (journal of this film) inside the casing bore, carrying the
inner film's reaction plus the ring's weight share, ``(0, -W_o)``.

Where the pinned ring sits is a choice of ``BearingSystem.ring_support`` (spec
page 02): ``EQUIVALENT_SPIN`` finds the ring position at which the outer film,
spun at ``ring_spin_ratio`` x :math:`\Omega_S` (the pin's restraint), carries the
load; ``ECCENTRICITY`` imposes the position (the support carries what the film
does not). The pinned ring does not spin, so at that position the outer film is
solved again with the ring at rest: its pressure, flows, dissipation, energy and
coefficients are those of the squeeze-film damper it is, not of the device.

A floating ring turns at the speed ratio s where the film and thrust torques on
it balance,

.. math::

    \sum_{b} \left[T^{i}_{b}(s) + T^{o}_{b}(s)\right] + T^{th}(s) = 0,

:math:`T^{i}` the inner film's torque on the ring (driving),
:math:`T^{o}` the outer film's (braking) and :math:`T^{th}` the thrust collars'
(driving, scaled from the last thrust solve as :math:`(1 - s)`, the Couette
part that dominates it); solved by Brent's method for s in (0, 1).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.optimize as so

from turborotor.bearing.film import FilmConvergenceError, FilmSolution, solve_film
from turborotor.bearing.film_energy import (
    FilmEnergySolution,
    FilmFlow,
    FilmThermalConditions,
    solve_film_energy,
)
from turborotor.bearing.lubricant import Lubricant
from turborotor.bearing.thd.equilibrium import find_equilibrium
from turborotor.bearing.thd.layout import BearingLayout, FilmLayout
from turborotor.bearing.thd.settings import THDSettings
from turborotor.model.bearing import BearingSystem, RingKind, RingSupport

__all__ = [
    "FilmConvergenceError",
    "FilmPair",
    "RingSpeedError",
    "film_energy",
    "film_viscosity",
    "floating_ring_speed",
    "petroff_ratio",
    "solve_films",
]


class RingSpeedError(RuntimeError):
    """No floating ring speed ratio in (0, 1) balances the torques on the ring."""


@dataclass(frozen=True, slots=True, kw_only=True)
class FilmPair:
    """The solved films of one bearing.

    ``inner`` and ``outer`` are the films' solutions as used for flows, energy and
    coefficients (for a pinned ring, ``outer`` is at rest); ``outer_position`` is the
    solve that located the ring (the equivalent-spin device), or ``outer`` itself.
    """

    inner: FilmSolution
    outer: FilmSolution
    outer_position: FilmSolution


def film_viscosity(
    oil: Lubricant,
    temperature: np.ndarray,
    shear_rate: np.ndarray,
    sliding: float,
    thickness: np.ndarray,
) -> np.ndarray:
    """Cross viscosity per cell, Pa s.

    The shear rate is the film solver's dissipation-equivalent rate of the last
    solve; in groove cells (no shear there) and before any solve the Couette rate
    ``|U_rel| / h`` is used.
    """
    gamma = np.where(shear_rate > 0, shear_rate, abs(sliding) / thickness)
    return np.asarray(oil.viscosity(temperature, gamma), dtype=float)


def _solve(geometry, mu, settings: THDSettings, initial, **kwargs) -> FilmSolution:
    """solve_film with the settings' model and tolerances, warm from ``initial``.

    A load equilibrium whose previous position lies outside the circle of the
    smallest clearance (where solve_film's steps cannot reach), or that solve_film
    does not find, is searched by :func:`~.equilibrium.find_equilibrium` instead.
    """
    if kwargs.get("load") is not None and initial is not None:
        c_min = geometry.min_clearance(kwargs["grid"])
        if float(np.hypot(*initial.eccentricity)) >= 0.98 * c_min:
            return find_equilibrium(
                geometry, viscosity=mu, settings=settings, start=initial, **kwargs
            )
    try:
        return solve_film(
            geometry,
            viscosity=mu,
            cavitation=settings.cavitation,
            initial=initial,
            tol=settings.film_tol,
            load_tol=settings.load_tol,
            **kwargs,
        )
    except FilmConvergenceError as exc:
        if exc.solution is None:
            raise
        return find_equilibrium(
            geometry,
            viscosity=mu,
            settings=settings,
            start=exc.solution,
            failure=exc,
            **kwargs,
        )


def _inner(b: BearingLayout, geometry, mu, omega_s, omega_r, settings, initial, coefficients):
    return _solve(
        geometry,
        mu,
        settings,
        initial,
        grid=b.inner.grid,
        omega_journal=omega_s,
        omega_bearing=omega_r,
        load=(0.0, -b.journal_load),
        coefficients=coefficients,
    )


def _outer(
    b: BearingLayout,
    system: BearingSystem,
    geometry,
    mu,
    omega_s,
    ratio,
    settings,
    initial: FilmPair | None,
    coefficients,
) -> tuple[FilmSolution, FilmSolution]:
    """(film at the ring's operating speed, film that located the ring)."""
    grid = b.outer.grid
    if system.ring_kind is RingKind.FLOATING:
        sol = _solve(
            geometry,
            mu,
            settings,
            initial.outer if initial else None,
            grid=grid,
            omega_journal=ratio * omega_s,
            load=(0.0, -b.ring_load),
            coefficients=coefficients,
        )
        return sol, sol
    if system.ring_support is RingSupport.ECCENTRICITY:
        e = system.ring_eccentricity_ratio * geometry.clearance
        position = e * np.array([math.cos(system.ring_attitude), math.sin(system.ring_attitude)])
        located = None
    else:
        located = _solve(
            geometry,
            mu,
            settings,
            initial.outer_position if initial else None,
            grid=grid,
            omega_journal=system.ring_spin_ratio * omega_s,
            load=(0.0, -b.ring_load),
        )
        position = located.eccentricity
    at_rest = _solve(
        geometry,
        mu,
        settings,
        initial.outer if initial else None,
        grid=grid,
        omega_journal=0.0,
        eccentricity=position,
        coefficients=coefficients,
    )
    return at_rest, at_rest if located is None else located


def solve_films(
    b: BearingLayout,
    system: BearingSystem,
    *,
    inner_geometry,
    outer_geometry,
    inner_viscosity: np.ndarray,
    outer_viscosity: np.ndarray,
    omega_s: float,
    ratio: float,
    initial: FilmPair | None,
    settings: THDSettings,
    coefficients: bool = False,
) -> FilmPair:
    """Both films of bearing ``b`` at ring speed ratio ``ratio`` (0 for a pinned ring).

    Raises
    ------
    FilmConvergenceError
        If a load equilibrium is not found.
    """
    omega_r = ratio * omega_s if system.ring_kind is RingKind.FLOATING else 0.0
    inner = _inner(
        b,
        inner_geometry,
        inner_viscosity,
        omega_s,
        omega_r,
        settings,
        initial.inner if initial else None,
        coefficients,
    )
    outer, located = _outer(
        b,
        system,
        outer_geometry,
        outer_viscosity,
        omega_s,
        ratio,
        settings,
        initial,
        coefficients,
    )
    return FilmPair(inner=inner, outer=outer, outer_position=located)


def petroff_ratio(layouts, inner_mu, outer_mu, inner_c, outer_c) -> float:
    """Concentric (Petroff) estimate of the floating ring speed ratio (see the tests)."""
    drive = sum(
        m * b.inner.template.radius**3 * b.inner.length / c
        for b, m, c in zip(layouts, inner_mu, inner_c, strict=True)
    )
    brake = sum(
        m * b.outer.template.radius**3 * b.outer.length / c
        for b, m, c in zip(layouts, outer_mu, outer_c, strict=True)
    )
    return drive / (drive + brake)


def floating_ring_speed(
    solve_at, ratio_guess: float, thrust_torque: float, ratio_thrust: float, xtol: float
) -> tuple[float, list]:
    """Ring speed ratio where the torques on a floating ring balance (module notes).

    ``solve_at(s)`` returns the FilmPairs of all bearings at ratio s; the thrust
    collars' torque ``thrust_torque`` was found at ``ratio_thrust``. Returns the
    ratio and the film pairs there.
    """
    cache: dict[float, list] = {}

    def imbalance(s: float) -> float:
        pairs = solve_at(s)
        cache[s] = pairs
        films = sum(
            p.inner.friction_torque_bearing + p.outer.friction_torque_journal for p in pairs
        )
        scale = max(1.0 - ratio_thrust, 1e-12)
        return films + thrust_torque * (1.0 - s) / scale

    lo, hi = 0.7 * ratio_guess, min(1.3 * ratio_guess, 0.999)
    f_lo, f_hi = imbalance(lo), imbalance(hi)
    for _ in range(20):
        if f_lo > 0 > f_hi:
            break
        if f_lo <= 0:
            lo, f_lo = 0.5 * lo, imbalance(0.5 * lo)
        if f_hi >= 0:
            hi = 0.5 * (hi + 1.0)
            f_hi = imbalance(hi)
    else:
        raise RingSpeedError(
            f"no floating ring speed ratio in [{lo:.3g}, {hi:.3g}] balances the torques on "
            f"the ring (imbalances {f_lo:.3g} and {f_hi:.3g} N m)"
        )
    ratio = so.brentq(imbalance, lo, hi, xtol=xtol, rtol=1e-12)
    if ratio not in cache:
        imbalance(ratio)
    return ratio, cache[ratio]


def film_energy(
    layout: FilmLayout,
    solution: FilmSolution,
    viscosity: np.ndarray,
    *,
    speed_1: float,
    speed_2: float,
    wall_1,
    wall_2,
    supply_temperature: float,
    oil: Lubricant,
    settings: THDSettings,
) -> FilmEnergySolution:
    """Temperature field and heat flows of a solved film (dissipation from the film solver)."""
    # radius, length and grooves are those of the template; h comes from the solution
    flow = FilmFlow.from_solution(
        solution, layout.template, viscosity=viscosity, speed_1=speed_1, speed_2=speed_2
    )
    conditions = FilmThermalConditions(
        wall_temperature_1=wall_1,
        wall_temperature_2=wall_2,
        supply_temperature=supply_temperature,
    )
    return solve_film_energy(
        flow,
        conditions,
        oil,
        convection=settings.convection,
        cavitation=settings.cavitation_exchange,
        dissipation=solution.dissipation,
    )
