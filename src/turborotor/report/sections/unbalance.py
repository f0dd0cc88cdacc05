"""Imbalance response: peak amplitudes per station, the allowed amplitude, balance quality."""

from __future__ import annotations

import numpy as np
import xarray as xr

from turborotor.report.html import Section, note, table
from turborotor.report.results import Results
from turborotor.report.sections._figure import NOT_RUN, static_figure
from turborotor.units import rad_s_to_rpm

__all__ = ["unbalance_section"]

_UM = 1e6


def _peaks(ds: xr.Dataset, nodes: list[int]) -> str:
    krpm = rad_s_to_rpm(np.asarray(ds["speed_rad_s"].values, dtype=float)) / 1e3
    rows = []
    for n in nodes:
        amp = np.asarray(ds["amplitude"].isel(node=n).values, dtype=float)  # (speed, direction)
        s = int(np.nanargmax(np.nanmax(amp, axis=1)))
        rows.append(
            (
                f"{ds['body'].values[n]} {int(ds['station'].values[n])}",
                float(np.nanmax(amp[:, 0])) * _UM,
                float(np.nanmax(amp[:, 1])) * _UM,
                float(krpm[s]),
            )
        )
    return table(
        ["station", "max x, um 0-pk", "max y, um 0-pk", "at, krpm"],
        rows,
        digits=[0, 3, 3, 1],
        name="unbalance_peaks",
        caption="Largest synchronous response per station",
    )


def _nodes(ds: xr.Dataset, stations) -> list[int]:
    body, station = ds["body"].values, ds["station"].values
    nodes = [
        int(np.flatnonzero((body == r.body) & (station == r.station))[0])
        for r in stations
        if np.any((body == r.body) & (station == r.station))
    ]
    if nodes:
        return nodes
    rotor = np.flatnonzero(body == body[0])
    return [int(rotor[0]), int(rotor[-1])]


def _allowed(ds: xr.Dataset) -> str:
    if "within_allowed" not in ds.attrs:
        return ""
    verdict = "within" if int(ds.attrs["within_allowed"]) else "EXCEEDS"
    return note(
        f"{ds.attrs['allowed_station']}: largest amplitude "
        f"{float(ds.attrs['max_amplitude_at_allowed_station']) * _UM:.2f} um 0-pk, {verdict} "
        f"the allowed {float(ds.attrs['allowed_amplitude']) * _UM:.1f} um"
    )


def _balance(results: Results) -> str:
    ds = results.get("balance")
    if ds is None:
        return ""
    rows = [
        ("grade", f"G{float(ds.attrs['grade_mm_s']):g}"),
        ("at, krpm", f"{float(rad_s_to_rpm(float(ds.attrs['speed_rad_s']))) / 1e3:g}"),
        ("rotor mass, g", f"{float(ds.attrs['rotor_mass_kg']) * 1e3:.1f}"),
        ("permissible eccentricity e_lim, um", f"{float(ds['e_lim']) * _UM:.3f}"),
        ("permissible imbalance U_lim, g mm", f"{float(ds['U_lim']) * _UM:.4f}"),
        ("adjusted U_lim, g mm", f"{float(ds['U_lim_adjusted']) * _UM:.4f}"),
        ("the model's imbalances, g mm", f"{float(ds['model_imbalance']) * _UM:.4f}"),
    ]
    return table(
        ["balance quality (ISO 1940)", "value"], rows, name="balance", caption="Balance quality"
    )


def unbalance_section(results: Results) -> Section:
    """Response figures, peaks per output station, allowed amplitude, balance quality."""
    ds = results.get("unbalance")
    title = "Imbalance response"
    if ds is None:
        return Section(
            key="unbalance",
            title=title,
            present=False,
            body=note(NOT_RUN.format(file="unbalance.nc")) + _balance(results),
        )
    from turborotor.plots import plot_deflected_shapes, plot_unbalance_response

    model = results.model
    settings = None if model is None else model.analysis.unbalance
    stations = () if settings is None else settings.output_stations
    total = float(ds.attrs.get("imbalance_total", "nan")) * _UM

    def response():
        if settings is None:
            return plot_unbalance_response(ds)
        return plot_unbalance_response(
            ds,
            stations,
            allowed_amplitude=settings.allowed_amplitude,
            allowed_station=settings.allowed_station,
        )

    shapes = () if settings is None else settings.deflected_shape_speeds
    parts = [
        note(f"total imbalance {total:.4g} g mm; films: {ds.attrs.get('coefficient_source', '?')}"),
        _allowed(ds),
        _peaks(ds, _nodes(ds, stations)),
        static_figure(
            results, "unbalance", "unbalance", "Imbalance response versus speed", response
        ),
        static_figure(
            results,
            "deflected_shapes",
            "unbalance",
            "Deflected shapes",
            lambda: plot_deflected_shapes(ds, shapes),
        ),
        _balance(results),
    ]
    return Section(key="unbalance", title=title, body="".join(parts))
