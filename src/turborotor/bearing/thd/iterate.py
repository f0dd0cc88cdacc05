"""One iterate of the coupled THD solution (the steps of :mod:`.operating_point`).

:class:`Problem` holds the fixed inputs of an operating point, :func:`iterate`
maps a :class:`~.state.THDState` to the next one and reports the changes that
decide convergence (:class:`Changes`).
"""

from __future__ import annotations

import math
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, replace

import numpy as np

from turborotor.bearing.thd.film_inputs import FilmInputs
from turborotor.bearing.thd.films import (
    FilmPair,
    exchange_share,
    film_energy,
    film_viscosity,
    floating_ring_speed,
    petroff_ratio,
    solve_films,
)
from turborotor.bearing.thd.heat_flows import account
from turborotor.bearing.thd.layout import THDLayout, build_layout
from turborotor.bearing.thd.results import Iterate
from turborotor.bearing.thd.ring import FilmGaps, RingHeat, build_coupling, solve_ring, suits
from turborotor.bearing.thd.state import BearingState, FilmState, RingSurfaces, THDState
from turborotor.bearing.thd.thrust_faces import face_mean, thrust_face
from turborotor.bearing.thermal.growth import ClearanceClosedError, operating_clearances
from turborotor.bearing.thrust import thrust_load
from turborotor.model.bearing import BearingSystem, OperatingConditions, RingKind
from turborotor.model.lubricant import Lubricant
from turborotor.model.thd_settings import RingGrowth, THDSettings, ThermalModel, ThrustInlet
from turborotor.units import rad_s_to_rpm

__all__ = ["Changes", "Problem", "StepError", "iterate", "problem"]


@dataclass(frozen=True, slots=True, kw_only=True)
class Problem:
    """The fixed inputs of one operating point."""

    system: BearingSystem
    oil: Lubricant
    conditions: OperatingConditions
    settings: THDSettings
    speed: float
    layout: THDLayout
    thrust_load: float

    @property
    def thermal(self) -> bool:
        return self.settings.thermal_model is ThermalModel.THD

    @property
    def floating(self) -> bool:
        return self.system.ring_kind is RingKind.FLOATING


@dataclass(frozen=True, slots=True, kw_only=True)
class Changes:
    """Largest changes between two iterates (the convergence measures)."""

    temperature: float
    position: float
    heat: float

    def within(self, settings: THDSettings, thermal: bool) -> bool:
        ok = self.temperature <= settings.temperature_tol and self.position <= settings.position_tol
        return ok and (not thermal or self.heat <= settings.heat_tol)


def _check(system, oil, conditions, speed, settings) -> float:
    for value, kind, name in (
        (system, BearingSystem, "system"),
        (oil, Lubricant, "oil"),
        (conditions, OperatingConditions, "conditions"),
        (settings, THDSettings, "settings"),
    ):
        if not isinstance(value, kind):
            raise ValueError(f"{name} must be a {kind.__name__}, got {type(value).__name__}")
    if not (isinstance(speed, int | float | np.floating) and math.isfinite(speed) and speed > 0):
        raise ValueError(f"speed must be a positive shaft speed in rad/s, got {speed!r}")
    return float(speed)


def problem(system, oil, conditions, speed, settings) -> Problem:
    speed = _check(system, oil, conditions, speed, settings)
    layout = build_layout(system, conditions, settings)
    load = 0.0
    if conditions.thrust_specific_load > 0:
        pads = layout.bearings[0].thrust
        load = thrust_load(
            speed,
            reference_speed=conditions.thrust_reference_speed,
            reference_specific_load=conditions.thrust_specific_load,
            pad_area=pads.pad_area,
            n_pads=pads.n_pads,
            exponent=conditions.thrust_exponent,
        )
    return Problem(
        system=system,
        oil=oil,
        conditions=conditions,
        settings=settings,
        speed=speed,
        layout=layout,
        thrust_load=load,
    )


def _section_mean(ring, b) -> float:
    """Area (r dr dz) mean ring temperature of a bearing section, degC."""
    grid = ring.grid
    w = (grid.r[:, None] * np.diff(grid.r_edges)[:, None]) * grid.dz[None, b.section]
    t = ring.temperature[:, :, b.section]
    return float(np.sum(t * w[:, None, :]) / (np.sum(w) * grid.n_theta))


def _clearances(p: Problem, state: THDState, b, index: int) -> tuple[np.ndarray, np.ndarray]:
    """Operating clearance fields of the inner and outer film of bearing ``b``."""
    s = state.surfaces
    shape_i, shape_o = b.inner.grid.shape, b.outer.grid.shape
    if not p.thermal:
        return (
            np.full(shape_i, b.inner.template.clearance),
            np.full(shape_o, b.outer.template.clearance),
        )
    bore, outside = b.inner.to_film(s.bore), b.outer.to_film(s.outer)
    if p.settings.ring_growth is RingGrowth.MEAN and state.ring is not None:
        mean = _section_mean(state.ring, b)
        bore, outside = np.full(shape_i, mean), np.full(shape_o, mean)
    try:
        grown = operating_clearances(
            p.system,
            shaft_temperature=b.shaft_temperature,
            ring_bore_temperature=bore,
            ring_outer_temperature=outside,
            casing_temperature=p.conditions.casing_temperature,
        )
    except ClearanceClosedError as exc:
        raise ClearanceClosedError(
            f"bearing {b.name} at {rad_s_to_rpm(p.speed):.0f} rpm: {exc}"
        ) from exc
    return np.asarray(grown.inner, dtype=float), np.asarray(grown.outer, dtype=float)


def _film_inputs(p: Problem, state: THDState, ratio: float) -> list[FilmInputs]:
    """Geometries and viscosities of every film for this iterate."""
    out = []
    omega_r = ratio * p.speed if p.floating else 0.0
    for i, (b, bs) in enumerate(zip(p.layout.bearings, state.bearings, strict=True)):
        c_i, c_o = _clearances(p, state, b, i)
        mu_i = film_viscosity(
            p.oil,
            bs.inner.temperature,
            bs.inner.shear_rate,
            b.inner.template.radius * (p.speed - omega_r),
            c_i,
        )
        mu_o = film_viscosity(
            p.oil, bs.outer.temperature, bs.outer.shear_rate, b.outer.template.radius * omega_r, c_o
        )
        out.append(
            FilmInputs(
                inner_geometry=b.inner.geometry(c_i),
                outer_geometry=b.outer.geometry(c_o),
                inner_viscosity=mu_i,
                outer_viscosity=mu_o,
                inner_clearance=c_i,
                outer_clearance=c_o,
            )
        )
    return out


def side_by_side(workers: int, fn, jobs: list) -> list:
    """``[fn(job) for job in jobs]``, in up to ``workers`` threads (order kept, errors raised).

    The film kernels release the GIL, so the bearings' films solve side by side.
    """
    if workers <= 1 or len(jobs) <= 1:
        return [fn(job) for job in jobs]
    with ThreadPoolExecutor(max_workers=min(workers, len(jobs))) as pool:
        return list(pool.map(fn, jobs))


def solve_all_films(
    p: Problem, state: THDState, inputs, previous, *, find_ratio=True, coefficients=False
):
    """Solve all films; for a floating ring find the ring speed first (unless told not to)."""

    def one(b, x: FilmInputs, prev, s: float) -> FilmPair:
        return solve_films(
            b,
            p.system,
            inner_geometry=x.inner_geometry,
            outer_geometry=x.outer_geometry,
            inner_viscosity=x.inner_viscosity,
            outer_viscosity=x.outer_viscosity,
            omega_s=p.speed,
            ratio=s,
            initial=prev,
            settings=p.settings,
            coefficients=coefficients,
        )

    def at(s: float) -> list[FilmPair]:
        jobs = list(zip(p.layout.bearings, inputs, previous, strict=True))
        return side_by_side(p.settings.workers, lambda job: one(*job, s), jobs)

    ratio = state.ring_speed_ratio
    if not p.floating or not find_ratio:
        return ratio, at(ratio)
    thrust_torque = sum(
        bs.thrust.solution.friction_torque
        for bs in state.bearings
        if bs.thrust.solution is not None
    )
    if ratio <= 0:
        ratio = petroff_ratio(
            p.layout.bearings,
            *(
                [float(np.mean(getattr(x, name))) for x in inputs]
                for name in (
                    "inner_viscosity",
                    "outer_viscosity",
                    "inner_clearance",
                    "outer_clearance",
                )
            ),
        )
    return floating_ring_speed(
        at, ratio, thrust_torque, state.ring_speed_ratio, 0.01 * p.settings.position_tol
    )


def _energies(p: Problem, state: THDState, pairs, inputs, ratio: float):
    """Energy transport of every film (inner, outer per bearing)."""
    omega_r = ratio * p.speed if p.floating else 0.0
    t_sup, t_c = p.conditions.supply_temperature, p.conditions.casing_temperature
    inner, outer = [], []
    for b, pair, x in zip(p.layout.bearings, pairs, inputs, strict=True):
        r_s, r_o = b.inner.template.radius, b.outer.template.radius
        common = {"supply_temperature": t_sup, "oil": p.oil, "settings": p.settings}
        inner.append(
            film_energy(
                b.inner,
                pair.inner,
                x.inner_viscosity,
                speed_1=r_s * p.speed,
                speed_2=r_s * omega_r,
                wall_1=b.shaft_temperature,
                wall_2=b.inner.to_film(state.surfaces.bore),
                **common,
            )
        )
        outer.append(
            film_energy(
                b.outer,
                pair.outer,
                x.outer_viscosity,
                speed_1=r_o * omega_r,
                speed_2=0.0,
                wall_1=b.outer.to_film(state.surfaces.outer),
                wall_2=t_c,
                **common,
            )
        )
    for e, b in zip(inner + outer, p.layout.bearings * 2, strict=True):
        if e.status.value != "solved":
            raise StepError(f"film energy of bearing {b.name}: {e.message}")
    return tuple(inner), tuple(outer)


def thrust_faces(p: Problem, state: THDState, inner, ratio: float):
    """Thrust faces: land film for the load, film energy (THD)."""
    if p.thrust_load <= 0:
        return tuple(bs.thrust for bs in state.bearings)
    omega = p.speed * (1.0 - ratio) if p.floating else p.speed
    make_up = None
    if p.settings.thrust_inlet is ThrustInlet.MAKE_UP:
        make_up = p.conditions.supply_temperature
    out = []
    for k, (b, bs) in enumerate(zip(p.layout.bearings, state.bearings, strict=True)):
        t_inlet, q_inlet = p.conditions.supply_temperature, 0.0
        if inner is not None:
            stream = inner[k].exit_start if b.inner.outboard_end == "start" else inner[k].exit_end
            if stream.flow > 0:
                t_inlet, q_inlet = stream.temperature, stream.flow
        t_face = p.conditions.supply_temperature
        if p.thermal:
            areas = p.layout.ring_grid.face_area[:, None] * np.ones((1, p.layout.pads.size))
            t_face = face_mean(state.surfaces.face(b.face), areas, p.layout.pads)
        out.append(
            thrust_face(
                b.thrust,
                bs.thrust,
                load=p.thrust_load,
                omega=omega,
                inlet_temperature=t_inlet,
                inlet_flow=q_inlet,
                collar_temperature=b.shaft_temperature,
                ring_temperature=t_face,
                carry_over=p.system.thrust.carry_over,
                oil=p.oil,
                settings=p.settings,
                energy=p.thermal,
                make_up_temperature=make_up,
            )
        )
    return tuple(out)


class StepError(RuntimeError):
    """An iterate that cannot be completed (reported, not raised to the caller)."""


def _ring_heat(inner, outer, thrusts) -> RingHeat:
    return RingHeat(
        inner=tuple(-e.heat_wall_2 for e in inner),
        outer=tuple(-e.heat_wall_1 for e in outer),
        thrust=tuple(0.0 if t.energy is None else t.energy.heat_to_ring for t in thrusts),
    )


def _heat_mismatch(p: Problem, heat: RingHeat, ring, total: float) -> float:
    """Sum over film patches of |ring-side - film-side| heat, over the total energy flow."""
    miss = 0.0
    for b, q_i, q_o, q_t in zip(
        p.layout.bearings, heat.inner, heat.outer, heat.thrust, strict=True
    ):
        miss += abs(float(np.sum(ring.bore_heat[:, b.inner.cells])) - float(np.sum(q_i)))
        miss += abs(float(np.sum(ring.outer_heat[:, b.outer.cells])) - float(np.sum(q_o)))
        if p.thrust_load > 0:
            face = ring.face_min_heat_total if b.face == "face_min" else ring.face_max_heat_total
            miss += abs(face - q_t)
    return miss / abs(total) if total != 0 else math.inf


def _previous(bs: BearingState) -> FilmPair | None:
    if bs.inner.solution is None or bs.outer.solution is None:
        return None
    position = bs.outer.position if bs.outer.position is not None else bs.outer.solution
    return FilmPair(inner=bs.inner.solution, outer=bs.outer.solution, outer_position=position)


def _relaxed(old: np.ndarray, new: np.ndarray, omega: float) -> np.ndarray:
    return old + omega * (new - old)


def _film_change(old: FilmState, solution, clearance: np.ndarray) -> float:
    """Relative change of the position and the clearance of a film."""
    if old.solution is None or old.clearance is None:
        return math.inf
    c = float(np.mean(clearance))
    de = float(np.hypot(*(solution.eccentricity - old.solution.eccentricity))) / c
    return max(de, float(np.max(np.abs(clearance - old.clearance))) / c)


def _surface_change(old: RingSurfaces, new: RingSurfaces) -> float:
    return max(
        float(np.max(np.abs(getattr(new, f) - getattr(old, f))))
        for f in ("bore", "outer", "face_min", "face_max")
    )


def _next_state(p: Problem, state, pairs, inner, outer, thrusts, inputs, ring, ratio):
    """The new state and the largest temperature and position changes."""
    omega = p.settings.relaxation
    d_temp = _surface_change(state.surfaces, RingSurfaces.of(ring)) if ring is not None else 0.0
    d_pos = abs(ratio - state.ring_speed_ratio)
    bearings = []
    for k, (bs, pair, x, th) in enumerate(zip(state.bearings, pairs, inputs, thrusts, strict=True)):
        films = []
        for old, sol, energy, mu, c, located in (
            (
                bs.inner,
                pair.inner,
                inner[k] if inner else None,
                x.inner_viscosity,
                x.inner_clearance,
                None,
            ),
            (
                bs.outer,
                pair.outer,
                outer[k] if outer else None,
                x.outer_viscosity,
                x.outer_clearance,
                pair.outer_position,
            ),
        ):
            t_new = old.temperature if energy is None else energy.temperature
            d_temp = max(d_temp, float(np.max(np.abs(t_new - old.temperature))))
            d_pos = max(d_pos, _film_change(old, sol, c))
            if located is not None and old.position is not None:
                de = located.eccentricity - old.position.eccentricity
                d_pos = max(d_pos, float(np.hypot(*de)) / float(np.mean(c)))
            films.append(
                FilmState(
                    temperature=_relaxed(old.temperature, t_new, omega),
                    shear_rate=np.asarray(sol.shear_rate),
                    viscosity=mu,
                    clearance=c,
                    solution=sol,
                    energy=energy,
                    position=located,
                )
            )
        d_temp = max(d_temp, abs(th.mean_temperature - bs.thrust.mean_temperature))
        bearings.append(BearingState(inner=films[0], outer=films[1], thrust=th))
    surfaces = RingSurfaces.of(ring) if ring is not None else state.surfaces
    new = THDState(
        bearings=tuple(bearings),
        surfaces=surfaces,
        ring=ring if ring is not None else state.ring,
        ring_speed_ratio=ratio,
    )
    return new, d_temp, d_pos


def iterate(p: Problem, state: THDState) -> tuple[THDState, Iterate, Changes]:
    """One coupled iterate (module notes)."""
    inputs = _film_inputs(p, state, state.ring_speed_ratio)
    previous = [_previous(bs) for bs in state.bearings]
    ratio, pairs = solve_all_films(p, state, inputs, previous)
    inner = outer = ring = None
    heat_miss = 0.0
    if p.thermal:
        inner, outer = _energies(p, state, pairs, inputs, ratio)
    thrusts = thrust_faces(p, state, inner, ratio)
    coupling = state.coupling
    if p.thermal:
        coupling = _coupling(p, state, pairs, thrusts)
        heat = _ring_heat(inner, outer, thrusts)
        ring = solve_ring(coupling, p.layout, state.surfaces, heat, p.conditions.supply_temperature)
        heat_flows = account(p.layout, inner, outer, tuple(t.energy for t in thrusts), ring)
        heat_miss = _heat_mismatch(p, heat, ring, heat_flows.total_energy_flow)
    new, d_temp, d_pos = _next_state(p, state, pairs, inner, outer, thrusts, inputs, ring, ratio)
    new = replace(new, coupling=coupling)
    iterate = Iterate(
        pairs=tuple(pairs),
        inner_energy=inner,
        outer_energy=outer,
        thrust=thrusts,
        ring=ring,
        inputs=tuple(inputs),
        ratio=ratio,
    )
    return new, iterate, Changes(temperature=d_temp, position=d_pos, heat=heat_miss)


def _coupling(p: Problem, state: THDState, pairs, thrusts):
    """The ring operator of the last iterate if it suits these films, else a new one."""
    pad = p.system.inner_clearance + 0.5 * p.system.thrust.taper_height
    gaps = FilmGaps(
        inner=tuple(np.asarray(x.inner.h) for x in pairs),
        outer=tuple(np.asarray(x.outer.h) for x in pairs),
        thrust=tuple(pad if t.solution is None else t.solution.mean_film for t in thrusts),
        inner_share=tuple(exchange_share(x.inner, p.settings) for x in pairs),
        outer_share=tuple(exchange_share(x.outer, p.settings) for x in pairs),
    )
    thrust = p.thrust_load > 0
    if state.coupling is not None and suits(
        state.coupling, p.oil, p.settings, p.layout, gaps, thrust=thrust
    ):
        return state.coupling
    return build_coupling(p.system, p.oil, p.settings, p.layout, gaps, thrust=thrust)
