"""The results of one operating point as a labelled ``xarray.Dataset`` (``docs/design/thd.md``).

Dimensions: ``speed`` (length 1 here; coordinate in rpm, with ``speed_rad_s``),
``bearing`` (TB, CB), ``theta`` (the films' cell centres, rad),
``z_inner`` / ``z_outer`` (film cells, as a fraction of the film length from the
film's local z = 0; ``z_inner_ring`` / ``z_outer_ring`` give the ring-frame
position per bearing), ``r``, ``theta_ring`` and ``z_ring`` (ring cells; the ring
has theta cells of its own, ``THDSettings.ring_theta_cells``), ``r_pad`` and
``theta_pad`` (thrust pad nodes), ``row`` / ``col`` and ``direction`` (x, y),
``balance`` and ``path``. Every variable carries ``units`` and ``description``.
"""

from __future__ import annotations

import hashlib
import math
from dataclasses import dataclass
from typing import Any

import numpy as np
import xarray as xr

from turborotor.bearing.film.geometry import groove_map
from turborotor.bearing.thd.film_inputs import FilmInputs
from turborotor.bearing.thd.grooves import land_dissipation
from turborotor.bearing.thd.heat_flows import PATHS, HeatAccount
from turborotor.bearing.thd.layout import area_mean
from turborotor.model import records
from turborotor.units import rad_s_to_rpm

__all__ = ["GRID_STUDY_QUANTITIES", "Iterate", "build_dataset", "inputs_fingerprint"]

#: The results of each speed and bearing that a grid study compares (temperatures
#: as rises above the supply temperature, K and C by their largest entry): those of
#: benchmarks/thd.py and of the grid tests.
GRID_STUDY_QUANTITIES = (
    "inner_temperature_mean",
    "inner_temperature_max",
    "outer_temperature_mean",
    "ring_bore_temperature_mean",
    "ring_bore_temperature_max",
    "ring_outer_temperature_mean",
    "thrust_temperature_mean",
    "inner_exit_temperature_thrust_side",
    "drag_power_inner",
    "drag_power_outer",
    "drag_power_thrust",
    "flow_inner",
    "flow_outer",
    "thrust_c_min",
    "heat_inner_to_ring",
    "heat_ring_to_outer",
    "heat_carried_by_oil",
    "K_inner",
    "C_inner",
    "K_outer",
    "C_outer",
)

_XY = ["x", "y"]
_HEAT = {
    "heat_shaft_to_inner": ("shaft_to_inner", "shaft surface into the inner film"),
    "heat_inner_to_ring": ("inner_to_ring", "inner film into the ring bore"),
    "heat_ring_to_outer": ("ring_to_outer", "ring outside into the outer film"),
    "heat_outer_to_casing": ("outer_to_casing", "outer film into the casing bore"),
    "heat_shaft_to_thrust": ("shaft_to_thrust", "thrust collar into the thrust film"),
    "heat_thrust_to_ring": ("thrust_to_ring", "thrust film into the ring face"),
    "heat_ring_to_main_body": (
        "ring_to_main_body",
        "conduction from the section through its plane into the main body",
    ),
    "heat_ring_to_bath": ("ring_to_bath", "section surfaces under no film into the supply oil"),
    "heat_carried_by_oil": ("carried_by_oil", "enthalpy rise of the oil in the section's films"),
}


@dataclass(frozen=True, slots=True, kw_only=True)
class Iterate:
    """What one completed iterate computed (per bearing in layout order)."""

    pairs: tuple
    inner_energy: tuple | None
    outer_energy: tuple | None
    thrust: tuple
    ring: Any
    inputs: tuple[FilmInputs, ...]
    ratio: float


def inputs_fingerprint(system, oil, conditions, settings) -> str:
    """A short hash of the inputs of a THD solution (their frozen ``repr``)."""
    text = repr((system, oil, conditions, settings))
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def _v(dims, values, units: str, description: str) -> xr.Variable:
    return xr.Variable(dims, np.asarray(values), {"units": units, "description": description})


def _effective(mu: np.ndarray, solution, template) -> float:
    """Area mean viscosity over the full-film cells outside grooves."""
    active = ~np.asarray(solution.cavitated) & (groove_map(template, solution.grid) < 0)
    dz = solution.grid.dz(template.length)
    return area_mean(mu, dz, active if np.any(active) else None)


def _mixed(*streams) -> float:
    flow = sum(s.flow for s in streams)
    return (
        sum(s.flow * s.temperature for s in streams if s.flow > 0) / flow if flow > 0 else math.nan
    )


def _surface_stats(values: np.ndarray, dz: np.ndarray) -> tuple[float, float]:
    w = np.broadcast_to(dz, values.shape)
    return float(np.sum(values * w) / np.sum(w)), float(np.max(values))


def _per_bearing(p, it: Iterate, coeffs, supply: float) -> dict[str, list]:
    """Scalars and maps of each bearing, as lists in bearing order."""
    out: dict[str, list] = {}

    def put(name, value):
        out.setdefault(name, []).append(value)

    grid = p.layout.ring_grid
    for k, (b, pair, x, th, cp) in enumerate(
        zip(p.layout.bearings, it.pairs, it.inputs, it.thrust, coeffs, strict=True)
    ):
        put("inner_clearance", area_mean(x.inner_clearance, b.inner.dz()))
        put("outer_clearance", area_mean(x.outer_clearance, b.outer.dz()))
        put("inner_viscosity", _effective(x.inner_viscosity, pair.inner, b.inner.template))
        put("outer_viscosity", _effective(x.outer_viscosity, pair.outer, b.outer.template))
        omega_r = it.ratio * p.speed if p.floating else 0.0
        for film, fl, sol, mu, sliding in (
            (
                "inner",
                b.inner,
                pair.inner,
                x.inner_viscosity,
                b.inner.template.radius * (p.speed - omega_r),
            ),
            ("outer", b.outer, pair.outer, x.outer_viscosity, b.outer.template.radius * omega_r),
        ):
            phi = land_dissipation(sol, fl.template, fl.land, mu, sliding)
            area = fl.template.radius * sol.grid.d_theta * sol.grid.dz(fl.length)
            put(f"drag_power_{film}", float(np.sum(phi * area[None, :])))
        put("flow_inner", float(np.sum(pair.inner.side_flow)))
        put("flow_outer", float(np.sum(pair.outer.side_flow)))
        outboard = 0 if b.inner.outboard_end == "start" else 1
        put("flow_inner_to_thrust", float(pair.inner.side_flow[outboard]))
        position = pair.outer_position
        for name, sol, c, fl in (
            ("journal", pair.inner, x.inner_clearance, b.inner),
            ("ring", position, x.outer_clearance, b.outer),
        ):
            put(f"{name}_eccentricity", np.array(sol.eccentricity))
            ratio = float(np.hypot(*sol.eccentricity)) / area_mean(c, fl.dz())
            put(f"{name}_eccentricity_ratio", ratio)
            put(f"{name}_attitude_angle", sol.attitude_angle)
        put("ring_support_force", -(np.asarray(pair.outer.force) + np.array([0.0, -b.ring_load])))
        for film, sol in (("inner", cp.inner), ("outer", cp.outer)):
            put(f"K_{film}", np.array(sol.K))
            put(f"C_{film}", np.array(sol.C))
        _thermal(put, p, it, k, b, grid, supply)
        _thrust(put, p, b, th)
        for film, sol, mu, c in (
            ("inner", pair.inner, x.inner_viscosity, x.inner_clearance),
            ("outer", pair.outer, x.outer_viscosity, x.outer_clearance),
        ):
            put(f"{film}_pressure_map", np.asarray(sol.pressure))
            put(f"{film}_film_thickness_map", np.asarray(sol.h))
            put(f"{film}_shear_rate_map", np.asarray(sol.shear_rate))
            put(f"{film}_viscosity_map", mu)
            put(f"{film}_clearance_map", c)
            put(f"{film}_cavitated_map", np.asarray(sol.cavitated, dtype=np.int8))
    return out


def _thermal(put, p, it: Iterate, k: int, b, grid, supply: float) -> None:
    """Temperatures of the films and the ring surfaces under them (NaN when isothermal)."""
    shape_i, shape_o = b.inner.grid.shape, b.outer.grid.shape
    if it.inner_energy is None:
        t_i, t_o = np.full(shape_i, supply), np.full(shape_o, supply)
        exits = (supply, supply, supply)
        bore = outer = (supply, supply)
        face = np.full((grid.n_r, grid.n_theta), supply)
    else:
        e_i, e_o = it.inner_energy[k], it.outer_energy[k]
        t_i, t_o = e_i.temperature, e_o.temperature
        thrust_side = e_i.exit_start if b.inner.outboard_end == "start" else e_i.exit_end
        exits = (
            _mixed(e_i.exit_start, e_i.exit_end),
            _mixed(e_o.exit_start, e_o.exit_end),
            thrust_side.temperature,
        )
        ring = it.ring
        bore = _surface_stats(ring.bore_temperature[:, b.inner.cells], grid.dz[b.inner.cells])
        outer = _surface_stats(ring.outer_temperature[:, b.outer.cells], grid.dz[b.outer.cells])
        face = ring.face_min_temperature if b.face == "face_min" else ring.face_max_temperature
    put("inner_temperature_map", np.asarray(t_i))
    put("outer_temperature_map", np.asarray(t_o))
    for film, t, fl in (("inner", t_i, b.inner), ("outer", t_o, b.outer)):
        put(f"{film}_temperature_mean", area_mean(t, fl.dz()))
        put(f"{film}_temperature_max", float(np.max(t)))
    put("inner_exit_temperature", exits[0])
    put("outer_exit_temperature", exits[1])
    put("inner_exit_temperature_thrust_side", exits[2])
    put("ring_bore_temperature_mean", bore[0])
    put("ring_bore_temperature_max", bore[1])
    put("ring_outer_temperature_mean", outer[0])
    put("ring_outer_temperature_max", outer[1])
    put("ring_face_temperature_map", np.asarray(face))


def _thrust(put, p, b, th) -> None:
    sol, energy = th.solution, th.energy
    n_r, n_t = p.settings.thrust_grid.n_r, p.settings.thrust_grid.n_theta
    nan = math.nan
    put("thrust_c_min", nan if sol is None else sol.c_min)
    put("thrust_load", 0.0 if sol is None else sol.load)
    put("thrust_peak_pressure", nan if sol is None else sol.peak_pressure)
    put("thrust_peak_radius", nan if sol is None else sol.peak_radius)
    put("thrust_peak_angle", nan if sol is None else sol.peak_angle)
    put("drag_power_thrust", 0.0 if sol is None else sol.drag_power)
    put(
        "thrust_pressure_map", np.full((n_r, n_t), nan) if sol is None else np.asarray(sol.pressure)
    )
    fresh = 0.0
    if sol is not None:
        flows = sol.pad_flows
        fresh = b.thrust.n_pads * (
            flows.inflow_leading - p.system.thrust.carry_over * flows.outflow_trailing
        )
    put("flow_thrust", fresh)
    put("thrust_temperature_mean", th.mean_temperature if sol is not None else nan)
    put("thrust_exit_temperature", nan if energy is None else energy.exit_temperature)
    put("thrust_inlet_temperature", nan if energy is None else energy.inlet_temperature)
    put("thrust_starved", 0 if energy is None else int(energy.starved))


_INNER, _OUTER = ("theta", "z_inner"), ("theta", "z_outer")
_BEARING_VARIABLES: dict[str, tuple[tuple[str, ...], str, str]] = {
    "inner_clearance": ((), "m", "operating inner clearance, area mean over the film"),
    "outer_clearance": ((), "m", "operating outer clearance, area mean over the film"),
    "inner_viscosity": (
        (),
        "Pa s",
        "effective inner film viscosity: area mean over full-film cells outside grooves",
    ),
    "outer_viscosity": (
        (),
        "Pa s",
        "effective outer film viscosity: area mean over full-film cells outside grooves",
    ),
    "drag_power_inner": ((), "W", "inner film drag power: integrated dissipation function"),
    "drag_power_outer": ((), "W", "outer film drag power: integrated dissipation function"),
    "drag_power_thrust": ((), "W", "thrust pads drag power (all pads of the face)"),
    "flow_inner": ((), "m^3/s", "oil leaving the inner film through both ends"),
    "flow_outer": ((), "m^3/s", "oil leaving the outer film through both ends"),
    "flow_thrust": ((), "m^3/s", "fresh oil drawn by the thrust pads of the face"),
    "flow_inner_to_thrust": ((), "m^3/s", "inner film outflow at the ring face (thrust side)"),
    "journal_eccentricity": (("direction",), "m", "journal centre relative to the ring centre"),
    "journal_eccentricity_ratio": ((), "1", "journal eccentricity over the inner clearance"),
    "journal_attitude_angle": (
        (),
        "rad",
        "angle from the load line to the journal line of centres, with rotation",
    ),
    "ring_eccentricity": (("direction",), "m", "ring centre relative to the casing centre"),
    "ring_eccentricity_ratio": ((), "1", "ring eccentricity over the outer clearance"),
    "ring_attitude_angle": (
        (),
        "rad",
        "angle from the load line to the ring line of centres, with rotation",
    ),
    "ring_support_force": (
        ("direction",),
        "N",
        "force of the ring's support (pin) on the ring at its position",
    ),
    "K_inner": (("row", "col"), "N/m", "inner film stiffness, K_ij = -dF_i/dx_j"),
    "C_inner": (("row", "col"), "N s/m", "inner film damping, C_ij = -dF_i/dv_j"),
    "K_outer": (("row", "col"), "N/m", "outer film stiffness (ring at its operating speed)"),
    "C_outer": (("row", "col"), "N s/m", "outer film damping (ring at its operating speed)"),
    "inner_temperature_mean": ((), "degC", "area mean inner film temperature"),
    "inner_temperature_max": ((), "degC", "maximum inner film temperature"),
    "outer_temperature_mean": ((), "degC", "area mean outer film temperature"),
    "outer_temperature_max": ((), "degC", "maximum outer film temperature"),
    "inner_exit_temperature": ((), "degC", "mixing temperature of the oil leaving the inner film"),
    "outer_exit_temperature": ((), "degC", "mixing temperature of the oil leaving the outer film"),
    "inner_exit_temperature_thrust_side": (
        (),
        "degC",
        "inner film exit temperature at the ring face (fresh thrust oil)",
    ),
    "ring_bore_temperature_mean": ((), "degC", "mean ring bore temperature under the inner film"),
    "ring_bore_temperature_max": ((), "degC", "maximum ring bore temperature under the inner film"),
    "ring_outer_temperature_mean": (
        (),
        "degC",
        "mean ring outside temperature under the outer film",
    ),
    "ring_outer_temperature_max": (
        (),
        "degC",
        "maximum ring outside temperature under the outer film",
    ),
    "thrust_c_min": ((), "m", "thrust land (minimum) film C_MIN"),
    "thrust_load": ((), "N", "thrust load carried by the pads of the face"),
    "thrust_peak_pressure": ((), "Pa", "peak thrust pad pressure"),
    "thrust_peak_radius": ((), "m", "radius of the peak thrust pad pressure"),
    "thrust_peak_angle": ((), "rad", "angle of the peak pad pressure from the leading edge"),
    "thrust_temperature_mean": ((), "degC", "mean thrust film temperature (lumped)"),
    "thrust_exit_temperature": ((), "degC", "thrust film exit temperature"),
    "thrust_inlet_temperature": ((), "degC", "temperature of the fresh oil the pads draw"),
    "thrust_starved": ((), "1", "1 if the inner film offers less fresh oil than the pads draw"),
    "inner_pressure_map": (_INNER, "Pa", "inner film pressure (gauge)"),
    "inner_temperature_map": (_INNER, "degC", "inner film temperature"),
    "inner_film_thickness_map": (_INNER, "m", "inner film thickness"),
    "inner_shear_rate_map": (_INNER, "1/s", "inner film shear rate (dissipation equivalent)"),
    "inner_viscosity_map": (_INNER, "Pa s", "inner film viscosity"),
    "inner_clearance_map": (_INNER, "m", "inner operating clearance"),
    "inner_cavitated_map": (_INNER, "1", "1 where the inner film is cavitated"),
    "outer_pressure_map": (_OUTER, "Pa", "outer film pressure (gauge)"),
    "outer_temperature_map": (_OUTER, "degC", "outer film temperature"),
    "outer_film_thickness_map": (_OUTER, "m", "outer film thickness"),
    "outer_shear_rate_map": (_OUTER, "1/s", "outer film shear rate (dissipation equivalent)"),
    "outer_viscosity_map": (_OUTER, "Pa s", "outer film viscosity"),
    "outer_clearance_map": (_OUTER, "m", "outer operating clearance"),
    "outer_cavitated_map": (_OUTER, "1", "1 where the outer film is cavitated"),
    "ring_face_temperature_map": (
        ("r", "theta_ring"),
        "degC",
        "ring end face temperature (pads side)",
    ),
    "thrust_pressure_map": (("r_pad", "theta_pad"), "Pa", "thrust pad pressure (gauge)"),
}


def _film_axis(layout, film: str) -> tuple:
    """The ``z_inner`` / ``z_outer`` coordinate: the cell centres as fractions of the
    film length, when every bearing's film has the same grid, else the cell index."""
    grids = [getattr(b, film).grid for b in layout.bearings]
    name = f"z_{film}"
    if all(g.z_fractions == grids[0].z_fractions for g in grids):
        fractions = grids[0].z(1.0)
        return (
            name,
            fractions,
            {"units": "1", "description": f"fraction of the {film} film length"},
        )
    return (
        name,
        np.arange(grids[0].n_z),
        {"units": "1", "description": f"{film} film cell (grids differ by bearing: z_{film}_ring)"},
    )


def _coords(p) -> dict[str, Any]:
    layout, grid = p.layout, p.layout.ring_grid
    b0 = layout.bearings[0]
    r_pad, theta_pad = p.settings.thrust_grid.nodes(b0.thrust)
    # rounded (turborotor.units), so that the speeds of a sweep select as they are written
    rpm = rad_s_to_rpm(p.speed)
    return {
        "speed": ("speed", [rpm], {"units": "rpm", "description": "shaft speed"}),
        "speed_rad_s": ("speed", [p.speed], {"units": "rad/s", "description": "shaft speed"}),
        "bearing": ("bearing", [b.name for b in layout.bearings]),
        "theta": (
            "theta",
            b0.inner.grid.theta(),
            {"units": "rad", "description": "film cell centres, from +x with rotation"},
        ),
        "theta_ring": (
            "theta_ring",
            grid.theta,
            {"units": "rad", "description": "ring cell centres, from +x with rotation"},
        ),
        "z_inner": _film_axis(layout, "inner"),
        "z_outer": _film_axis(layout, "outer"),
        "z_inner_ring": (
            ("bearing", "z_inner"),
            [b.inner.z_ring() for b in layout.bearings],
            {"units": "m", "description": "ring-frame z of the inner film cell centres"},
        ),
        "z_outer_ring": (
            ("bearing", "z_outer"),
            [b.outer.z_ring() for b in layout.bearings],
            {"units": "m", "description": "ring-frame z of the outer film cell centres"},
        ),
        "z_inner_ring_edge": (
            ("bearing", "z_inner_edge"),
            [b.inner.z_faces_ring() for b in layout.bearings],
            {"units": "m", "description": "ring-frame z of the inner film cell edges"},
        ),
        "z_outer_ring_edge": (
            ("bearing", "z_outer_edge"),
            [b.outer.z_faces_ring() for b in layout.bearings],
            {"units": "m", "description": "ring-frame z of the outer film cell edges"},
        ),
        "r": ("r", grid.r, {"units": "m", "description": "ring cell radius"}),
        "z_ring": ("z_ring", grid.z, {"units": "m", "description": "ring cell z from the CB face"}),
        "z_ring_edge": ("z_ring_edge", grid.z_edges, {"units": "m"}),
        "r_pad": ("r_pad", r_pad, {"units": "m"}),
        "theta_pad": (
            "theta_pad",
            theta_pad,
            {"units": "rad", "description": "from the pad's leading edge"},
        ),
        "row": ("row", _XY),
        "col": ("col", _XY),
        "direction": ("direction", _XY),
        "path": ("path", list(PATHS)),
    }


def _balance(layout, heat: HeatAccount) -> tuple[list[str], list[float]]:
    labels, values = [], []
    for b, s in zip(layout.bearings, heat.sections, strict=True):
        for part in ("inner", "outer", "thrust", "section"):
            labels.append(f"{b.name} {part}")
            values.append(getattr(s, f"residual_{part}"))
    labels += ["ring", "total"]
    values += [heat.ring_residual, heat.total_residual]
    return labels, values


def _heat_variables(p, heat: HeatAccount) -> dict[str, xr.Variable]:
    sb = ("speed", "bearing")
    data = {
        name: _v(sb, [[getattr(s, attr) for s in heat.sections]], "W", text)
        for name, (attr, text) in _HEAT.items()
    }
    total = [[s.total_energy_flow for s in heat.sections]]
    data["total_energy_flow"] = _v(sb, total, "W", "drag power plus heat from the shaft")
    data["heat_share"] = _v(
        (*sb, "path"),
        [[s.shares() for s in heat.sections]],
        "1",
        "each heat path over the section's total energy flow",
    )
    data["heat_main_body_to_bath"] = _v(
        ("speed",), [heat.main_body_to_bath], "W", "main body surfaces into the supply oil"
    )
    labels, values = _balance(p.layout, heat)
    data["energy_balance_residual"] = _v(
        sb,
        [[s.residual_section for s in heat.sections]],
        "W",
        "residual of the section's energy balance: the heat its films give the ring less "
        "what the section conducts to its outer film, the main body and the bath",
    )
    data["balance_residual"] = xr.Variable(
        ("speed", "balance"),
        [values],
        {"units": "W", "description": "residual of every energy balance (docs/design/thd.md)"},
    )
    return data, labels


def _ring_variables(p, it: Iterate, supply: float) -> dict[str, xr.Variable]:
    grid = p.layout.ring_grid
    ring = it.ring
    if ring is None:
        cells = np.full(grid.shape, supply)
        bore = outer = np.full((grid.n_theta, grid.n_z), supply)
    else:
        cells, bore, outer = ring.temperature, ring.bore_temperature, ring.outer_temperature
    return {
        "ring_temperature": _v(
            ("speed", "r", "theta_ring", "z_ring"), [cells], "degC", "ring cell temperature"
        ),
        "ring_bore_temperature_map": _v(
            ("speed", "theta_ring", "z_ring"), [bore], "degC", "ring bore wall temperature"
        ),
        "ring_outer_temperature_map": _v(
            ("speed", "theta_ring", "z_ring"), [outer], "degC", "ring outside wall temperature"
        ),
        "ring_speed_ratio": _v(
            ("speed",), [it.ratio if p.floating else 0.0], "1", "ring speed over shaft speed"
        ),
    }


def _status_variables(
    converged: bool, history, wall_time: float, half_grid_iterations: int
) -> dict[str, xr.Variable]:
    last = history[-1]
    return {
        "converged": xr.Variable(
            ("speed",),
            np.array([int(converged)], dtype=np.int8),
            {"units": "1", "description": "1 if the iteration converged"},
        ),
        "iterations": _v(("speed",), [len(history)], "1", "coupled iterations"),
        "half_grid_iterations": _v(
            ("speed",),
            [half_grid_iterations],
            "1",
            "coupled iterations of a cold start on the half film grids, before 'iterations'",
        ),
        "residual_temperature": _v(
            ("speed",), [last.temperature], "K", "largest temperature change in the last iteration"
        ),
        "residual_position": _v(
            ("speed",),
            [last.position],
            "1",
            "largest relative position/clearance change in the last iteration",
        ),
        "residual_heat": _v(
            ("speed",), [last.heat], "1", "film-ring heat mismatch over the total energy flow"
        ),
        "wall_time": _v(("speed",), [wall_time], "s", "time of the solve"),
    }


def build_dataset(
    p,
    it: Iterate,
    coefficients,
    heat: HeatAccount,
    *,
    converged: bool,
    message: str,
    history,
    wall_time: float,
    half_grid_iterations: int = 0,
) -> xr.Dataset:
    """The Dataset of one operating point (module docstring for the dimensions)."""
    supply = p.conditions.supply_temperature
    per = _per_bearing(p, it, coefficients, supply)
    data: dict[str, xr.Variable] = {}
    for name, (dims, units, text) in _BEARING_VARIABLES.items():
        data[name] = _v(("speed", "bearing", *dims), [np.stack(per[name])], units, text)
    heat_data, labels = _heat_variables(p, heat)
    data |= heat_data
    data |= _ring_variables(p, it, supply)
    data |= _status_variables(converged, history, wall_time, half_grid_iterations)
    coords = _coords(p)
    coords["balance"] = ("balance", labels)
    ds = xr.Dataset(data, coords=coords)
    last = history[-1]
    ds.attrs.update(
        title="turborotor THD solution of the (semi) floating ring bearing system",
        converged=bool(converged),
        status=message,
        iterations=len(history),
        residual_temperature=last.temperature,
        residual_position=last.position,
        residual_heat=last.heat,
        ring_kind=p.system.ring_kind.value,
        ring_support=p.system.ring_support.value,
        thermal_model=p.settings.thermal_model.value,
        cavitation=p.settings.cavitation.name,
        lubricant=p.oil.name,
        inputs_hash=inputs_fingerprint(p.system, p.oil, p.conditions, p.settings),
        thd_settings=records.dumps(p.settings),
        conventions=(
            "SI units, temperatures in degC; angles from +x in the direction of rotation; "
            "gravity along -y; ring z from the CB end face; heat flows positive in the "
            "direction of their name"
        ),
    )
    return ds
