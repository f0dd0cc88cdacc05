"""Bearing thermohydrodynamics: the per-speed table and the figures of ``thd.nc``."""

from __future__ import annotations

import numpy as np
import xarray as xr

from turborotor.report.html import Section, note, table
from turborotor.report.results import Results
from turborotor.report.sections._figure import NOT_RUN, static_figure
from turborotor.units import rad_s_to_rpm

__all__ = ["thd_section"]

_L_PER_MIN = 6e4  # m^3/s -> l/min
_UM = 1e6

#: (file stem, caption, figure function of turborotor.plots.thd, keyword arguments)
_FIGURES = (
    ("thd_flows", "Oil flows of the films and the thrust bearing", "plot_flows", {}),
    ("thd_drag_powers", "Drag (friction) powers", "plot_drag_powers", {}),
    ("thd_heat_flows", "Heat flows between shaft, films, ring and casing", "plot_heat_flows", {}),
    ("thd_temperatures", "Film and ring temperatures", "plot_temperatures_vs_speed", {}),
    ("thd_exit_temperatures", "Oil exit temperatures", "plot_exit_temperatures", {}),
    ("thd_energy_flow", "Where the friction heat goes", "plot_energy_flow_diagram", {}),
    ("thd_inner_film", "Inner film maps", "plot_film_maps", {"film": "inner"}),
    ("thd_outer_film", "Outer film maps", "plot_film_maps", {"film": "outer"}),
    ("thd_ring_temperature", "Ring temperature maps", "plot_ring_temperature_maps", {}),
    ("thd_thrust_pressure", "Thrust bearing pressure", "plot_thrust_pressure", {}),
    ("thd_thrust_c_min", "Thrust bearing minimum film", "plot_thrust_c_min", {}),
)


def _per_bearing(ds: xr.Dataset, name: str, scale: float = 1.0) -> np.ndarray:
    """``name`` on (speed, bearing), read once (NaN where the result lacks it)."""
    if name not in ds:
        return np.full((ds.sizes["speed"], ds.sizes["bearing"]), np.nan)
    return np.asarray(ds[name].transpose("speed", "bearing").values, dtype=float) * scale


def _min_film(ds: xr.Dataset, film: str) -> np.ndarray:
    """Least film thickness of each (speed, bearing) film map, um."""
    name = f"{film}_film_thickness_map"
    if name not in ds:
        return _per_bearing(ds, name)
    film_map = ds[name]
    cells = [d for d in film_map.dims if d not in ("speed", "bearing")]
    return np.asarray(film_map.min(cells).transpose("speed", "bearing").values) * _UM


_HEADER = [
    "speed, krpm",
    "bearing",
    "ring speed ratio",
    "Q inner, l/min",
    "Q outer, l/min",
    "Q thrust, l/min",
    "P inner, W",
    "P outer, W",
    "P thrust, W",
    "heat to oil, W",
    "h_min inner, um",
    "h_min outer, um",
    "c_min thrust, um",
    "T_max inner, degC",
    "converged",
]
_DIGITS = [1, 0, 4, 4, 4, 4, 2, 2, 2, 2, 3, 3, 3, 1, 0]


#: the table's number columns after the ring speed ratio: (variable, scale)
_COLUMNS = (
    ("flow_inner", _L_PER_MIN),
    ("flow_outer", _L_PER_MIN),
    ("flow_thrust", _L_PER_MIN),
    ("drag_power_inner", 1.0),
    ("drag_power_outer", 1.0),
    ("drag_power_thrust", 1.0),
    ("heat_carried_by_oil", 1.0),
)


def _rows(ds: xr.Dataset) -> list[tuple]:
    krpm = rad_s_to_rpm(np.asarray(ds["speed_rad_s"].values, dtype=float)) / 1e3
    ratio = (
        ds["ring_speed_ratio"].values if "ring_speed_ratio" in ds else np.full(krpm.size, np.nan)
    )
    converged = ds["converged"].values if "converged" in ds else np.ones(krpm.size)
    columns = [_per_bearing(ds, name, scale) for name, scale in _COLUMNS]
    columns += [
        _min_film(ds, "inner"),
        _min_film(ds, "outer"),
        _per_bearing(ds, "thrust_c_min", _UM),
        _per_bearing(ds, "inner_temperature_max"),
    ]
    rows = []
    for s, speed in enumerate(krpm):
        for b, name in enumerate(ds["bearing"].values):
            cells = [float(c[s, b]) for c in columns]
            rows.append((float(speed), str(name), float(ratio[s]), *cells, bool(converged[s])))
    return rows


def thd_section(results: Results) -> Section:
    """Per-speed table (ring speed ratio, flows, drag powers, heat, minimum films), figures."""
    ds = results.get("thd")
    title = "Bearing THD"
    if ds is None:
        return Section(
            key="thd", title=title, body=note(NOT_RUN.format(file="thd.nc")), present=False
        )
    from turborotor.plots import thd as p

    lubricant = ds.attrs.get("lubricant", "?")
    parts = [
        note(
            f"{ds.attrs.get('status', '')}; lubricant {lubricant}, cavitation "
            f"{ds.attrs.get('cavitation', '?')}, ring {ds.attrs.get('ring_kind', '?')}"
        ),
        table(
            _HEADER,
            _rows(ds),
            digits=_DIGITS,
            name="thd",
            caption="Bearing THD per speed (h_min: least film thickness of the film map)",
        ),
    ]
    for stem, caption, function, kwargs in _FIGURES:
        draw = getattr(p, function)
        parts.append(
            static_figure(
                results, stem, "thd", caption, lambda draw=draw, kwargs=kwargs: draw(ds, **kwargs)
            )
        )
    return Section(key="thd", title=title, body="".join(parts))
