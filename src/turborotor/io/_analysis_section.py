"""The ``[analysis]`` section of a model file: which analyses, over which speeds."""

from __future__ import annotations

from typing import Any

import numpy as np

from turborotor.io._limits import MAX_SPEEDS
from turborotor.io._reader import MISSING, Table, check_speeds
from turborotor.io._stations import BodyIndex, station_ref
from turborotor.model import (
    AnalysisSettings,
    BalanceSettings,
    CalibrationSettings,
    CampbellSettings,
    FreeFreeSettings,
    RotorSystem,
    UnbalanceSettings,
)
from turborotor.units import parse_quantity

__all__ = ["read_analysis", "read_speeds"]


def read_speeds(tab: Table, key: str, default: Any = MISSING) -> np.ndarray:
    """Speeds (rad/s) written as a list, as ``{values, unit}`` or as ``{start, stop, count}``."""
    value = tab.raw(key, default)
    if key not in tab.data:
        return value
    written = None
    if isinstance(value, list):
        if not value:
            tab.fail(key, "must hold at least one speed")
        speeds = np.array([tab.convert((key, i), v, "speed") for i, v in enumerate(value)])
        written = value
    elif isinstance(value, dict):
        sub = tab.table(key)
        if sub.has("values"):
            unit = sub.string("unit")
            scale = sub.convert("unit", f"1 {unit}", "speed", sign="positive")
            numbers = sub.array("values")
            for i, item in enumerate(numbers):
                if isinstance(item, bool) or not isinstance(item, int | float):
                    sub.fail(("values", i), f"entry {i} is {item!r}, expected a number")
                if isinstance(item, int) and abs(item) > 1e300:
                    sub.fail(("values", i), f"entry {i} is too large a number")
            speeds = np.asarray(numbers, dtype=float) * scale
            written = [f"{n:g} {unit}" for n in numbers]
        else:
            start = sub.quantity("start", "speed", sign="nonnegative")
            stop = sub.quantity("stop", "speed", sign="nonnegative")
            count = sub.integer("count", minimum=1, maximum=MAX_SPEEDS)
            if count > 1 and stop <= start:
                sub.fail("stop", "must exceed start")
            speeds = np.linspace(start, stop, count)
        sub.finish()
    else:
        tab.fail(key, f"expected a list of speeds or a table, got {value!r}")
    if speeds.size == 0:
        tab.fail(key, "must hold at least one speed")
    check_speeds(tab, key, speeds, written)
    return speeds


def _grade_in_m_per_s(tab: Table) -> float:
    """The balance grade in m/s, whatever SI unit ``units`` uses for velocity."""
    one_m_per_s = parse_quantity("1 m/s", "velocity")
    return tab.quantity("grade", "velocity", sign="positive") / one_m_per_s


def _sweep_speeds(tab: Table, default_speeds) -> np.ndarray:
    if not tab.has("speeds") and default_speeds is MISSING:
        tab.fail(None, "missing required field 'speeds' (or give analysis.speeds for every sweep)")
    return read_speeds(tab, "speeds", default_speeds)


def _campbell(tab: Table, default_speeds) -> CampbellSettings:
    settings = CampbellSettings(
        speeds=_sweep_speeds(tab, default_speeds),
        n_modes=tab.integer("n_modes", 12, minimum=1, maximum=1000),
        mode_shape_speed=tab.quantity("mode_shape_speed", "speed", None, sign="nonnegative"),
    )
    tab.finish()
    return settings


def _unbalance(tab: Table, default_speeds, bodies: dict[str, BodyIndex]) -> UnbalanceSettings:
    stations = tab.array("output_stations", [])
    refs = tuple(
        station_ref(tab, ("output_stations", i), v, bodies, ground=False)
        for i, v in enumerate(stations)
    )
    allowed_station = tab.raw("allowed_station", None)
    if allowed_station is not None:
        allowed_station = station_ref(tab, "allowed_station", allowed_station, bodies, ground=False)
    elif refs:
        allowed_station = refs[0]
    shapes = tab.array("deflected_shape_speeds", [])
    settings = UnbalanceSettings(
        speeds=_sweep_speeds(tab, default_speeds),
        output_stations=refs,
        allowed_amplitude=tab.quantity("allowed_amplitude", "length", None, sign="positive"),
        allowed_station=allowed_station,
        deflected_shape_speeds=tuple(
            tab.convert(("deflected_shape_speeds", i), v, "speed", sign="nonnegative")
            for i, v in enumerate(shapes)
        ),
    )
    tab.finish()
    return settings


def _balance(tab: Table) -> BalanceSettings:
    settings = BalanceSettings(
        grade=_grade_in_m_per_s(tab),
        speed=tab.quantity("speed", "speed", sign="positive"),
        bearing_span=tab.quantity("bearing_span", "length", sign="positive"),
        wheel_span=tab.quantity("wheel_span", "length", sign="positive"),
        rotor_mass=tab.quantity("rotor_mass", "mass", None, sign="positive"),
    )
    tab.finish()
    return settings


def _calibration(tab: Table, system: RotorSystem) -> CalibrationSettings:
    try:
        from turborotor.model.analysis import CalibrationParameter, CalibrationQuantity
    except ImportError:
        tab.fail(None, "calibration is not available in this installation of turborotor")
    targets = tab.array("targets")
    if not targets:
        tab.fail("targets", "must hold at least one measured frequency")
    hz = tuple(
        tab.convert(("targets", i), v, "frequency", sign="positive") for i, v in enumerate(targets)
    )
    groups = sorted({e.group for e in system.rotor.elements if e.group})
    quantities = {q.name.lower(): q for q in CalibrationQuantity}
    parameters = []
    for par in tab.tables("parameters", required=True):
        group = par.string("group")
        if group not in groups:
            par.fail("group", f"no rotor segment has group {group!r} (groups: {', '.join(groups)})")
        quantity = par.string("quantity")
        if quantity not in quantities:
            par.fail("quantity", f"must be one of {', '.join(quantities)}, got {quantity!r}")
        lower = par.number("lower", positive=True)
        upper = par.number("upper", positive=True)
        if upper <= lower:
            par.fail("upper", f"must exceed lower ({lower:g}), got {upper:g}")
        par.finish()
        parameters.append(
            CalibrationParameter(
                group=group, quantity=quantities[quantity], lower=lower, upper=upper
            )
        )
    tab.finish()
    return CalibrationSettings(targets=hz, parameters=tuple(parameters))


def read_analysis(
    tab: Table | None, system: RotorSystem, bodies: dict[str, BodyIndex]
) -> AnalysisSettings:
    """The analysis settings; an absent section asks for no analysis."""
    if tab is None:
        return AnalysisSettings()
    default_speeds = read_speeds(tab, "speeds", None)
    if default_speeds is None:
        default_speeds = MISSING
    sections: dict[str, Any] = {}
    free = tab.table("free_free", None)
    if free is not None:
        body = free.string("body", system.rotor.name)
        if body not in system.bodies:
            free.fail("body", f"unknown body {body!r} (bodies: {', '.join(system.bodies)})")
        sections["free_free"] = FreeFreeSettings(
            n_modes=free.integer("n_modes", 4, minimum=1, maximum=1000), body=body
        )
        free.finish()
    if (sub := tab.table("campbell", None)) is not None:
        sections["campbell"] = _campbell(sub, default_speeds)
    if (sub := tab.table("unbalance", None)) is not None:
        sections["unbalance"] = _unbalance(sub, default_speeds, bodies)
    if (sub := tab.table("balance", None)) is not None:
        sections["balance"] = _balance(sub)
    if (sub := tab.table("calibration", None)) is not None:
        sections["calibration"] = _calibration(sub, system)
    if (sub := tab.table("transient", None)) is not None:
        from turborotor.io._transient_section import read_transient

        speeds = read_speeds(sub, "speeds", None)
        sections["transient"] = read_transient(sub, speeds, bodies, sections.get("unbalance"))
    tab.finish()
    return AnalysisSettings(**sections)
