"""The ``[bearing]`` section of a model file: the ring bearing system for the THD analysis.

Field by field in ``docs/model-file.md``. Everything is read into the frozen SI
inputs of :mod:`turborotor.model.bearing`; the lubricant is a preset of
:mod:`turborotor.model.lubricant` (optionally with fields overridden) or a
custom oil written in full.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any

from turborotor.io._analysis_section import read_speeds
from turborotor.io._limits import MAX_GRID_CELLS
from turborotor.io._reader import Table
from turborotor.model import Material
from turborotor.model.bearing import (
    BearingGeometry,
    BearingModel,
    BearingSystem,
    OperatingConditions,
    RingKind,
    RingSupport,
    ThrustGeometry,
)

__all__ = ["read_bearing"]

_LUBRICANT_QUANTITIES = {
    "density": ("density", "positive"),
    "specific_heat": ("specific_heat", "positive"),
    "conductivity": ("conductivity", "positive"),
    "reference_viscosity": ("viscosity", "positive"),
    "reference_temperature": ("temperature", "finite"),
    "viscosity_coefficient": ("expansion", "nonnegative"),
    "infinite_shear_viscosity": ("viscosity", "positive"),
    "critical_shear_rate": ("shear_rate", "positive"),
    "flash_point": ("temperature", "finite"),
}


def read_bearing(section: Table, materials: dict[str, Material]) -> BearingModel:
    """Read ``[bearing]`` into a :class:`~turborotor.model.bearing.BearingModel`."""
    system = _read_system(section, materials)
    oil = _read_lubricant(section.table("lubricant"))
    conditions = _read_conditions(section.table("operating"))
    speeds = read_speeds(section, "speeds")
    settings = _read_settings(section.table("solver", None))
    section.finish()
    return section.sub_error(
        "speeds",
        lambda: BearingModel(
            system=system, lubricant=oil, conditions=conditions, speeds=speeds, settings=settings
        ),
    )


def _enum(tab: Table, key: str, kind: type, default: Any) -> Any:
    text = tab.string(key, default.value)
    try:
        return kind(text)
    except ValueError:
        allowed = ", ".join(repr(m.value) for m in kind)
        tab.fail(key, f"unknown value {text!r}; expected one of {allowed}")


def _named_material(tab: Table, key: str, materials: dict[str, Material]) -> Material:
    name = tab.string(key)
    if name not in materials:
        tab.fail(key, f"unknown material {name!r} (defined: {', '.join(sorted(materials))})")
    material = materials[name]
    for prop in ("conductivity", "expansion", "specific_heat"):
        if getattr(material, prop) is None:
            tab.fail(key, f"material {name!r} needs a {prop} for the thermal model")
    return material


def _read_system(tab: Table, materials: dict[str, Material]) -> BearingSystem:
    bearings = tuple(_read_radial(b) for b in tab.tables("bearings", required=True))
    thrust_tab = tab.table("thrust", None)
    thrust = ThrustGeometry() if thrust_tab is None else _read_thrust(thrust_tab)
    fields = {
        "shaft_diameter": tab.quantity("shaft_diameter", "length", sign="positive"),
        "ring_bore": tab.quantity("ring_bore", "length", sign="positive"),
        "ring_outer_diameter": tab.quantity("ring_outer_diameter", "length", sign="positive"),
        "casing_bore": tab.quantity("casing_bore", "length", sign="positive"),
        "ring_length": tab.quantity("ring_length", "length", sign="positive"),
        "shaft": _named_material(tab, "shaft_material", materials),
        "ring": _named_material(tab, "ring_material", materials),
        "casing": _named_material(tab, "casing_material", materials),
        "ring_kind": _enum(tab, "ring_kind", RingKind, RingKind.SEMI_FLOATING),
        "ring_support": _enum(tab, "ring_support", RingSupport, RingSupport.EQUIVALENT_SPIN),
        "ring_spin_ratio": tab.number("ring_spin_ratio", 0.01),
        "ring_eccentricity_ratio": tab.number("ring_eccentricity_ratio", 0.0),
        "ring_attitude": tab.quantity("ring_attitude", "angle", -math.pi / 2),
        "main_body_htc": tab.quantity("main_body_htc", "heat_transfer", 2000.0, sign="nonnegative"),
        "reference_temperature": tab.quantity("reference_temperature", "temperature", 20.0),
    }
    return tab.sub_error(None, lambda: BearingSystem(bearings=bearings, thrust=thrust, **fields))


def _read_radial(tab: Table) -> BearingGeometry:
    fields = {
        "name": tab.string("name"),
        "inner_length": tab.quantity("inner_length", "length", sign="positive"),
        "outer_length": tab.quantity("outer_length", "length", sign="positive"),
        "specific_load": tab.quantity("specific_load", "pressure", sign="nonnegative"),
        "inner_grooves": tab.integer("inner_grooves", 4, minimum=0, maximum=360),
        "inner_groove_width": tab.quantity("inner_groove_width", "angle", math.radians(20.0)),
        "inner_groove_offset": tab.quantity("inner_groove_offset", "angle", math.radians(45.0)),
        "outer_groove_extent": tab.quantity("outer_groove_extent", "angle", math.radians(140.0)),
        "outer_groove_center": tab.quantity("outer_groove_center", "angle", math.radians(270.0)),
        "inner_groove_length": tab.number("inner_groove_length", 0.75),
        "outer_groove_length": tab.number("outer_groove_length", 0.5),
        "shaft_temperature": tab.quantity("shaft_temperature", "temperature", None),
        "shaft_theta": tab.number("shaft_theta", 0.0),
    }
    tab.finish()
    return tab.sub_error(None, lambda: BearingGeometry(**fields))


def _read_thrust(tab: Table) -> ThrustGeometry:
    fields = {
        "n_pads": tab.integer("n_pads", 4, minimum=1, maximum=360),
        "pad_arc": tab.quantity("pad_arc", "angle", math.radians(70.0), sign="positive"),
        "taper_fraction": tab.number("taper_fraction", 0.78),
        "taper_height": tab.quantity("taper_height", "length", 40e-6, sign="nonnegative"),
        "carry_over": tab.number("carry_over", 0.8),
    }
    tab.finish()
    return tab.sub_error(None, lambda: ThrustGeometry(**fields))


def _read_lubricant(tab: Table) -> Any:
    from turborotor.model.lubricant import Lubricant, lubricant

    values: dict[str, Any] = {}
    for key, (dimension, sign) in _LUBRICANT_QUANTITIES.items():
        value = tab.quantity(key, dimension, None, sign=sign)
        if value is not None:
            values[key] = value
    preset = tab.string("preset", None)
    name = tab.string("name", preset)
    tab.finish()
    if preset is not None:
        base = tab.sub_error("preset", lambda: lubricant(preset))
        return tab.sub_error(None, lambda: dataclasses.replace(base, name=name, **values))
    if name is None:
        tab.fail(None, "give a 'preset' (e.g. '10W30 THD') or a 'name' and the oil's properties")
    return tab.sub_error(None, lambda: Lubricant(name=name, **values))


def _read_conditions(tab: Table) -> OperatingConditions:
    fields = {
        "supply_pressure": tab.quantity("supply_pressure", "pressure", sign="nonnegative"),
        "supply_temperature": tab.quantity("supply_temperature", "temperature"),
        "casing_temperature": tab.quantity("casing_temperature", "temperature"),
        "turbine_temperature": tab.quantity("turbine_temperature", "temperature", 700.0),
        "thrust_specific_load": tab.quantity(
            "thrust_specific_load", "pressure", 0.0, sign="nonnegative"
        ),
        "thrust_reference_speed": tab.quantity(
            "thrust_reference_speed", "speed", 1.0, sign="positive"
        ),
        "thrust_exponent": tab.number("thrust_exponent", 2.0),
        "ambient_pressure": tab.quantity("ambient_pressure", "pressure", 0.0),
    }
    tab.finish()
    return tab.sub_error(None, lambda: OperatingConditions(**fields))


#: THDSettings fields given as TOML arrays of integers (read as tuples)
_CELL_TUPLES = ("inner_axial_cells", "outer_axial_cells")


def _read_settings(tab: Table | None) -> Any:
    """``[bearing.solver]``: grid sizes and tolerances of the THD solution (numbers,
    switches as booleans, and the films' axial cells per segment as arrays)."""
    if tab is None:
        return None
    from turborotor.model.thd_settings import THDSettings

    values: dict[str, Any] = {}
    for field in dataclasses.fields(THDSettings):
        key = field.name
        raw = tab.raw(key, None)  # every field is asked for, so typos get a hint
        if raw is None:
            continue
        if key in _CELL_TUPLES:
            if not isinstance(raw, list) or not all(
                isinstance(n, int) and not isinstance(n, bool) for n in raw
            ):
                tab.fail(
                    key, f"expected an array of integers (land, groove span, land), got {raw!r}"
                )
            if any(abs(n) > MAX_GRID_CELLS for n in raw):
                tab.fail(key, f"at most {MAX_GRID_CELLS} cells per segment, got {raw!r}")
            values[key] = tuple(raw)
            # the axial cells select the graded grids of those films
            values[key.replace("axial_cells", "grid")] = None
            continue
        if isinstance(field.default, bool):
            if not isinstance(raw, bool):
                tab.fail(key, f"expected true or false, got {raw!r}")
            values[key] = raw
            continue
        if isinstance(raw, bool) or not isinstance(raw, int | float):
            tab.fail(key, f"expected a number, got {raw!r}")
        if isinstance(raw, int) and abs(raw) > MAX_GRID_CELLS:
            # grid sizes, iteration counts, workers: none needs more
            tab.fail(key, f"must be at most {MAX_GRID_CELLS}, got {raw}")
        values[key] = raw
    tab.finish()
    return tab.sub_error(None, lambda: THDSettings(**values))
