"""The model: what it is made of, its drawing, free-free modes and calibration."""

from __future__ import annotations

import numpy as np

from turborotor.report.html import Section, figure_from_png, note, paragraph, table
from turborotor.report.results import Results
from turborotor.report.sections._figure import NOT_RUN, static_figure

__all__ = ["model_section"]


def _bodies(model) -> str:
    system = model.system
    bodies = [system.rotor] + ([system.ring] if system.ring is not None else [])
    rows = [
        (
            b.name,
            b.mass * 1e3,
            b.length * 1e3,
            len(b.elements),
            b.n_stations,
            ", ".join(d.name or f"station {d.station}" for d in b.disks) or "-",
        )
        for b in bodies
    ]
    return table(
        ["body", "mass, g", "length, mm", "elements", "stations", "disks"],
        rows,
        caption="Bodies",
        digits=[0, 2, 2, 0, 0, 0],
        name="bodies",
    )


def _connections(model) -> str:
    rows = []
    for c in model.system.connections:
        b = "ground" if c.b is None else f"{c.b.body} {c.b.station}"
        rows.append((c.name, c.kind.value, f"{c.a.body} {c.a.station}", b, c.bearing or "-"))
    return table(
        ["connection", "kind", "from", "to", "bearing"],
        rows,
        caption="Films and supports",
        name="connections",
    )


def _imbalances(model) -> str:
    rows = [
        (i.name or "-", i.station, i.amount * 1e6, float(np.degrees(i.phase)))
        for i in model.system.imbalances
    ]
    if not rows:
        return note("no imbalances in the model")
    return table(
        ["imbalance", "rotor station", "amount, g mm", "phase, deg"],
        rows,
        caption="Imbalances",
        digits=[0, 0, 4, 1],
        name="imbalances",
    )


def _bearing(model) -> str:
    if model.bearing is None:
        return note("no [bearing] section: the rotor analyses use the model file's tables")
    s, op = model.bearing.system, model.bearing.conditions
    rows = [
        ("lubricant", model.bearing.lubricant.name),
        ("ring", f"{s.ring_kind.value}, {s.ring_support.value}"),
        ("shaft diameter, mm", f"{s.shaft_diameter * 1e3:.3f}"),
        (
            "ring bore / outer diameter, mm",
            f"{s.ring_bore * 1e3:.4f} / {s.ring_outer_diameter * 1e3:.4f}",
        ),
        ("casing bore, mm", f"{s.casing_bore * 1e3:.4f}"),
        (
            "bearings",
            ", ".join(
                f"{g.name} (inner {g.inner_length * 1e3:g} mm, outer {g.outer_length * 1e3:g} mm)"
                for g in s.bearings
            ),
        ),
        ("oil supply", f"{op.supply_pressure / 1e5:g} bar, {op.supply_temperature:g} degC"),
    ]
    return table(["bearing system", "value"], rows, caption="Bearing system", name="bearing")


def _modes(results: Results) -> str:
    ds = results.get("modes")
    if ds is None:
        return note(NOT_RUN.format(file="modes.nc"))
    from turborotor.plots import plot_free_free_modes

    rows = [(m + 1, float(f)) for m, f in enumerate(ds["freefree_frequency"].values)]
    out = table(
        ["mode", "frequency, Hz"],
        rows,
        digits=[0, 1],
        name="free_free_modes",
        caption=f"Free-free bending modes of {ds.attrs.get('body', 'the rotor')}",
    )
    return out + static_figure(
        results, "modes", "modes", "Free-free mode shapes", lambda: plot_free_free_modes(ds)
    )


def _calibration(results: Results) -> str:
    ds = results.get("calibration")
    if ds is None:
        return ""
    params = [
        (str(p), float(v)) for p, v in zip(ds["parameter"].values, ds["value"].values, strict=True)
    ]
    modes = [
        (
            int(ds["mode"][k]),
            float(ds["target_frequency"][k]),
            float(ds["computed_frequency"][k]),
            100 * float(ds["relative_error"][k]),
        )
        for k in range(ds.sizes["mode"])
    ]
    out = table(
        ["calibrated parameter", "factor"],
        params,
        digits=4,
        name="calibration",
        caption=f"Calibration: {ds.attrs.get('message', '')}",
    )
    out += table(
        ["mode", "measured, Hz", "computed, Hz", "error, %"],
        modes,
        digits=[0, 1, 1, 4],
        name="calibration_modes",
    )
    path = results.png("calibrated_modes", "calibration")
    if path is not None:
        out += figure_from_png(path, "calibrated_modes", "Free-free modes of the tuned rotor")
    return out


def model_section(results: Results) -> Section:
    """Model summary, drawing, free-free modes and (where run) calibration."""
    model = results.model
    parts = []
    if model is None:
        parts.append(note("no result in the folder holds the model file"))
    else:
        if model.description:
            parts.append(paragraph(model.description))
        parts += [_bodies(model), _connections(model), _imbalances(model), _bearing(model)]
        from turborotor.plots import draw_model

        parts.append(
            static_figure(
                results,
                "model",
                "modes",
                "Model: shaft elements, disks, ring, films and stations",
                lambda: draw_model(model),
            )
        )
    parts += [_modes(results), _calibration(results)]
    return Section(key="model", title="Model", body="".join(parts), present=model is not None)
