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
from dataclasses import dataclass, replace

import numpy as np
import scipy.optimize as so

from turborotor.bearing.energy.flow import FilmFlow, FilmThermalConditions
from turborotor.bearing.energy.solution import FilmEnergySolution
from turborotor.bearing.energy.solve import solve_film_energy
from turborotor.bearing.film import FilmConvergenceError, FilmSolution, solve_film
from turborotor.bearing.thd.equilibrium import WARM_PULL, DiskMap, find_equilibrium
from turborotor.bearing.thd.grooves import land_dissipation, land_torques
from turborotor.bearing.thd.layout import BearingLayout, FilmLayout, area_mean
from turborotor.model.bearing import BearingSystem, RingKind, RingSupport
from turborotor.model.cavitation import Cavitation, CavitationExchange
from turborotor.model.grids import FilmGrid
from turborotor.model.lubricant import Lubricant
from turborotor.model.thd_settings import THDSettings

__all__ = [
    "FilmConvergenceError",
    "FilmPair",
    "RingSpeedError",
    "energy_exchange",
    "exchange_share",
    "film_energy",
    "film_viscosity",
    "floating_ring_speed",
    "petroff_ratio",
    "solve_films",
    "with_coefficients",
]


class RingSpeedError(RuntimeError):
    """No floating ring speed ratio in (0, 1) balances the torques on the ring."""


@dataclass(frozen=True, slots=True, kw_only=True)
class FilmPair:
    """The solved films of one bearing.

    ``inner`` and ``outer`` are the films' solutions as used for flows, energy and
    coefficients (for a pinned ring, ``outer`` is at rest); ``outer_position`` is the
    solve that located the ring (the equivalent-spin device), or ``outer`` itself.
    ``ring_torque`` is the torque of both films on the ring about its axis, positive
    with rotation, N m (the inner film's drives, the outer film's brakes), with the
    land of the groove edge cells (:func:`~.grooves.land_torques`).
    """

    inner: FilmSolution
    outer: FilmSolution
    outer_position: FilmSolution
    ring_torque: float = 0.0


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
    if kwargs.get("load") is not None and initial is not None and initial.grid != kwargs["grid"]:
        # a solution on other grids (the half-grid start's): where it sits starts this one
        initial = _start_at(geometry, mu, settings, initial.eccentricity, initial, **kwargs)
    if kwargs.get("load") is not None and initial is None:
        initial = _coarse_start(geometry, mu, settings, **kwargs)
    if kwargs.get("load") is not None and initial is None:
        initial = _pushed_start(geometry, mu, settings, **kwargs)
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


#: a cold load search runs on a grid of half the cells each way first while the
#: finer grid has at least this many theta cells (and even cell counts)
COARSE_START_CELLS = 72


def _halved(field: np.ndarray) -> np.ndarray:
    """Means of 2 x 2 cell blocks of a (n_theta, n_z) field with even counts."""
    n, m = field.shape
    return field.reshape(n // 2, 2, m // 2, 2).mean(axis=(1, 3))


def _coarse_start(geometry, mu, settings: THDSettings, *, grid, **kwargs) -> FilmSolution | None:
    """A cold load search's start: its equilibrium on the grid of half the cells, or None.

    The film is the same (groove edges, clearance and viscosity as 2 x 2 cell means)
    on a grid about 16 times cheaper to solve; the fine film solved at that position
    (pulled inside its own positive region) starts the fine search a few per cent of
    the clearance from its end, where a cold search from the centre takes several
    times the steps (each on the fine grid). None for graded grids, odd cell counts
    or fewer than :data:`COARSE_START_CELLS` theta cells, and when the coarse search
    or the fine solve fails (the cold search then runs as without it).
    """
    n, m = grid.shape
    if not grid.uniform or n < COARSE_START_CELLS or n % 2 or m % 2:
        return None
    coarse = FilmGrid(n // 2, m // 2)
    field = geometry.clearance_field
    g_coarse = geometry if field is None else replace(geometry, clearance_field=_halved(field))
    mu_field = np.broadcast_to(np.asarray(mu, dtype=float), grid.shape)
    try:
        found = _solve(g_coarse, _halved(mu_field), settings, None, grid=coarse, **kwargs)
    except FilmConvergenceError:
        return None
    return _start_at(geometry, mu, settings, found.eccentricity, found, grid=grid, **kwargs)


def _start_at(
    geometry, mu, settings: THDSettings, e, found: FilmSolution, *, grid, **kwargs
) -> FilmSolution | None:
    """The film solved at ``e`` pulled inside its positive region, warm from the
    solution ``found`` there on other grids (the start of a load search found on
    those), or None if it does not converge."""
    disk = DiskMap(geometry, grid)
    e = disk.position(disk.parameter(np.asarray(e, dtype=float), WARM_PULL))[0]
    speeds = {k: v for k, v in kwargs.items() if k not in ("load", "coefficients")}
    start = solve_film(
        geometry,
        viscosity=mu,
        cavitation=settings.cavitation,
        tol=settings.film_tol,
        grid=grid,
        eccentricity=e,
        initial=found,
        **speeds,
    )
    return start if start.converged else None


def _pushed_start(
    geometry, mu, settings: THDSettings, *, load, grid, coefficients=False, **speeds
) -> FilmSolution | None:
    """A cold start for a journal pushed hard by its supply groove, or None.

    Grooves at supply pressure push on the centred journal (the hydrostatic force
    F(0)); when the net force F(0) + W on it exceeds twice the load, the journal
    ends near the wall in that direction (a ring under its half-moon groove), far
    from the closed-form estimate solve_film starts from: the search starts at 0.8
    of the way to the wall in the direction of the net force instead.
    """
    w = np.asarray(load, dtype=float)
    common = {
        "viscosity": mu,
        "cavitation": settings.cavitation,
        "grid": grid,
        "tol": settings.film_tol,
        **speeds,
    }
    centred = solve_film(geometry, eccentricity=(0.0, 0.0), **common)
    push = np.asarray(centred.force) + w
    if float(np.hypot(*push)) <= 2.0 * float(np.hypot(*w)):
        return None
    phi = math.atan2(push[1], push[0])
    reach = DiskMap(geometry, grid).reach(phi)
    e = 0.8 * reach * np.array([math.cos(phi), math.sin(phi)])
    return solve_film(geometry, eccentricity=e, initial=centred, coefficients=True, **common)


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
        # the imposed ratio is relative to the (area) mean operating clearance, as reported
        c_mean = area_mean(geometry.clearance_cells(grid), grid.dz(geometry.length))
        e = system.ring_eccentricity_ratio * c_mean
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
    drive = land_torques(
        inner,
        inner_geometry,
        b.inner.land,
        inner_viscosity,
        b.inner.template.radius * (omega_s - omega_r),
    )[1]
    brake = land_torques(
        outer, outer_geometry, b.outer.land, outer_viscosity, b.outer.template.radius * omega_r
    )[0]
    return FilmPair(inner=inner, outer=outer, outer_position=located, ring_torque=drive + brake)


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
        films = sum(p.ring_torque for p in pairs)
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


def exchange_share(solution: FilmSolution, settings: THDSettings) -> np.ndarray:
    """Share of each cell that exchanges heat with the walls, (n_theta, n_z).

    1 in the full film. A cavitated cell: its content (``SCALED``); 0
    (``INSULATED`` without a film content); with the JFO content, 0 below
    ``1 - insulation_ramp`` and linear to 1 at content 1 (see :func:`film_energy`).
    """
    cavitated = np.asarray(solution.cavitated)
    content = np.asarray(solution.fraction)
    if settings.cavitation_exchange is CavitationExchange.SCALED:
        share = content
    elif settings.cavitation is Cavitation.JFO:
        width = settings.insulation_ramp
        share = np.clip((content - (1.0 - width)) / width, 0.0, 1.0)
    else:
        share = np.zeros(content.shape)
    return np.where(cavitated, share, 1.0)


def energy_exchange(settings: THDSettings) -> CavitationExchange:
    """The cavitation exchange the film energy is solved with: a JFO film's
    ``INSULATED`` runs as ``SCALED``, with the ramped share of :func:`exchange_share`
    as the content (:func:`film_energy`)."""
    exchange = settings.cavitation_exchange
    if exchange is CavitationExchange.INSULATED and settings.cavitation is Cavitation.JFO:
        return CavitationExchange.SCALED
    return exchange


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
    """Temperature field and heat flows of a solved film.

    The dissipation is the film solver's with the land of the groove edge cells
    added (:func:`~.grooves.land_dissipation`). With ``CavitationExchange.INSULATED``
    and a film content (JFO), a cavitated cell is insulated once its content falls
    below ``1 - settings.insulation_ramp`` and exchanges in proportion in between:
    the insulation switches on continuously at the rupture boundary, where cells
    with a content within a few 1e-4 of 1 otherwise flip between insulated and
    exchanging from one iterate to the next and keep the iteration from settling.
    """
    # radius, length and grooves are those of the template; h comes from the solution
    flow = FilmFlow.from_solution(
        solution,
        layout.template,
        viscosity=viscosity,
        speed_1=speed_1,
        speed_2=speed_2,
        land=layout.land,
    )
    exchange = energy_exchange(settings)
    if exchange is not settings.cavitation_exchange:
        # the ramped share passed as the content, with the exchange scaled by it
        flow = replace(flow, fraction=exchange_share(solution, settings))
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
        cavitation=exchange,
        dissipation=land_dissipation(
            solution, layout.template, layout.land, viscosity, speed_1 - speed_2
        ),
    )


def with_coefficients(
    pair: FilmPair,
    *,
    inner_geometry,
    outer_geometry,
    inner_viscosity: np.ndarray,
    outer_viscosity: np.ndarray,
    omega_s: float,
    omega_r: float,
    settings: THDSettings,
) -> FilmPair:
    """The films of ``pair`` solved again at their positions, with K and C.

    The inner film turns at ``omega_s`` inside a ring at ``omega_r``; the outer film
    has the ring at ``omega_r`` (0 for a pinned ring, whatever located it).
    """
    common = {"cavitation": settings.cavitation, "tol": settings.film_tol, "coefficients": True}
    inner = solve_film(
        inner_geometry,
        viscosity=inner_viscosity,
        omega_journal=omega_s,
        omega_bearing=omega_r,
        eccentricity=pair.inner.eccentricity,
        initial=pair.inner,
        grid=pair.inner.grid,
        **common,
    )
    outer = solve_film(
        outer_geometry,
        viscosity=outer_viscosity,
        omega_journal=omega_r,
        eccentricity=pair.outer.eccentricity,
        initial=pair.outer,
        grid=pair.outer.grid,
        **common,
    )
    return FilmPair(
        inner=inner,
        outer=outer,
        outer_position=pair.outer_position,
        ring_torque=pair.ring_torque,
    )
