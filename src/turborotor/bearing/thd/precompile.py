"""Compile THD kernels ahead of the THD that need no journal film solved first.

With an empty numba cache the THD compiles its kernels as its first speed reaches
them: the journal films' Reynolds solve (about 40 s of Case B's 70 s), then the
films' energy transport (about 14 s), then the thrust pads' land film (about 9 s).
Neither of the last two needs a solved journal film to be compiled:
:func:`precompile_thd` solves the thrust pads of each face at the first speed from
the THD's cold start state, and the energy transport of each journal film on a
centred film in plain Couette flow (uniform thickness, the wall speeds, no
pressure flow, no cavitation) with the film's grid, grooves and land; this compiles
(or loads) those kernels with the argument types the THD gives them, and the results
are thrown away. Run in a process of its own at the start of a command
(``turborotor run``, ``turborotor thd``), it fills the cache on a second core while
the THD compiles its film solve, and the THD then loads the rest.

:func:`thd_kernels_cached` tells whether the cache holds them already.
"""

from __future__ import annotations

import contextlib

import numpy as np

from turborotor import _kernel_cached
from turborotor.bearing.energy import FilmFlow, FilmThermalConditions, solve_film_energy
from turborotor.bearing.film.geometry import groove_map
from turborotor.bearing.thd.films import energy_exchange
from turborotor.bearing.thd.iterate import problem, thrust_faces
from turborotor.bearing.thd.state import THDState
from turborotor.bearing.thrust import ThrustSolveError
from turborotor.model.bearing import BearingSystem, OperatingConditions
from turborotor.model.lubricant import Lubricant
from turborotor.model.thd_settings import THDSettings

__all__ = ["precompile_thd", "thd_kernels_cached"]


def thd_kernels_cached() -> bool:
    """Whether numba's cache holds the thrust pads' complementarity solve and the
    energy transport's assembly."""
    from turborotor.bearing.energy import network
    from turborotor.bearing.thrust import complementarity

    return _kernel_cached(complementarity.active_set) and _kernel_cached(network._assemble)


def precompile_thd(
    system: BearingSystem,
    oil: Lubricant,
    conditions: OperatingConditions,
    speed: float,
    settings: THDSettings,
) -> None:
    """Solve the thrust pads and each journal film's energy once at ``speed`` (rad/s)."""
    p = problem(system, oil, conditions, speed, settings)
    state = THDState.initial(p.layout, p.conditions)
    if p.thermal:
        for b in p.layout.bearings:
            for film in (b.inner, b.outer):
                _couette_energy(film, p, state)
    if p.thrust_load > 0:
        # a start far from the solution may carry no load: compiled all the same
        with contextlib.suppress(ThrustSolveError):
            thrust_faces(p, state, None, state.ring_speed_ratio)


def _couette_energy(film, p, state: THDState) -> None:
    """The energy transport of ``film`` (a :class:`~.layout.FilmLayout`) centred, in
    Couette flow at the shaft's surface speed, between walls at the supply temperature."""
    geometry, grid = film.template, film.grid
    shape = grid.shape
    h = np.full(shape, geometry.clearance)
    speed = geometry.radius * p.speed
    flow = FilmFlow(
        radius=geometry.radius,
        length=geometry.length,
        thickness=h,
        flux_theta=0.5 * speed * h,
        flux_z=np.zeros((shape[0], shape[1] + 1)),
        viscosity=np.full(shape, p.oil.reference_viscosity),
        speed_1=speed,
        speed_2=0.0,
        fraction=np.ones(shape),
        cavitated=np.zeros(shape, dtype=bool),
        grooves=groove_map(geometry, grid),
        land=film.land,
        dz=None if grid.uniform else grid.dz(geometry.length),
    )
    t = p.conditions.supply_temperature
    solve_film_energy(
        flow,
        FilmThermalConditions(wall_temperature_1=t, wall_temperature_2=t, supply_temperature=t),
        p.oil,
        convection=p.settings.convection,
        cavitation=energy_exchange(p.settings),
        dissipation=np.zeros(shape),
    )
