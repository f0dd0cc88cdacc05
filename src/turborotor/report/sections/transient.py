"""The nonlinear run-up: zoomable waterfall, 1X and SSV per speed, films, integration."""

from __future__ import annotations

import numpy as np
import xarray as xr

from turborotor.report.html import Section, figure_from_png, interactive_figure, note, table
from turborotor.report.interactive import waterfall_figure
from turborotor.report.results import Results
from turborotor.report.sections._figure import NOT_RUN, static_figure
from turborotor.units import rad_s_to_rpm

__all__ = ["transient_section"]

_UM = 1e6


def _krpm(ds: xr.Dataset) -> np.ndarray:
    if "speed_rad_s" in ds.coords:
        return rad_s_to_rpm(np.asarray(ds["speed_rad_s"].values, dtype=float)) / 1e3
    return np.asarray(ds["speed"].values, dtype=float) / 1e3


def _components(spectra: xr.Dataset, node: int) -> str:
    one = spectra.isel(node=node).sel(direction="y")
    names = ("total_motion", "amp_1x", "amp_ssv", "freq_ssv", "whirl_ratio")
    scales = (_UM, _UM, _UM, 1.0, 1.0)
    columns = [
        np.asarray(one[n].values, dtype=float) * k for n, k in zip(names, scales, strict=True)
    ]
    n = spectra.sizes["speed"]
    if "min_film" in spectra:
        film = spectra["min_film"]
        h_min = np.asarray(film.min([d for d in film.dims if d != "speed"]).values) * _UM
    else:
        h_min = np.full(n, np.nan)
    rub = (
        spectra["rub"].any([d for d in spectra["rub"].dims if d != "speed"]).values
        if "rub" in spectra
        else np.zeros(n, dtype=bool)
    )
    rows = [
        (float(krpm), *(float(c[s]) for c in columns), float(h_min[s]), bool(rub[s]))
        for s, krpm in enumerate(_krpm(spectra))
    ]
    label = f"{spectra['body'].values[node]} {int(spectra['station'].values[node])}"
    return table(
        [
            "speed, krpm",
            "total motion, um 0-pk",
            "1X, um 0-pk",
            "SSV, um 0-pk",
            "f_SSV, Hz",
            "f_SSV / f_shaft",
            "h_min (all films), um",
            "rub",
        ],
        rows,
        digits=[1, 3, 3, 3, 1, 3, 3, 0],
        name="runup",
        caption=f"Run-up at {label}, y (SSV '-': no sub-synchronous component)",
    )


def _integration(transient: xr.Dataset) -> str:
    rows = [
        (
            float(k),
            int(transient["steps"][s]),
            int(transient["rejected"][s]),
            bool(transient["integrator_ok"][s]),
            float(transient["wall_time"][s]),
        )
        for s, k in enumerate(_krpm(transient))
    ]
    a = transient.attrs
    return table(
        ["speed, krpm", "steps", "rejected", "integrated", "wall time, s"],
        rows,
        digits=[1, 0, 0, 0, 2],
        name="integration",
        caption=f"Integration ({a.get('method', '?')}, rtol {a.get('rtol', '?')}, "
        f"{a.get('forces', '?')} films, {a.get('duration_s', '?')} s each)",
    )


def _allowed(spectra: xr.Dataset) -> str:
    if "within_allowed" not in spectra.attrs:
        return ""
    verdict = "within" if int(spectra.attrs["within_allowed"]) else "EXCEEDS"
    return note(
        f"{spectra.attrs['allowed_station']}: largest total motion "
        f"{float(spectra.attrs['max_total_motion_at_allowed_station']) * _UM:.2f} um, {verdict} "
        f"the allowed {float(spectra.attrs['allowed_amplitude']) * _UM:.1f} um"
    )


def _figures(results: Results, spectra: xr.Dataset) -> list[str]:
    from turborotor.plots import transient as p

    body, station = str(spectra["body"].values[0]), int(spectra["station"].values[0])
    model = results.model
    settings = None if model is None else model.analysis.transient
    allowed = None if settings is None else settings.allowed_amplitude
    where = None if settings is None else settings.allowed_station
    out = [
        static_figure(
            results,
            "transient_total_motion",
            "spectra",
            "Total motion versus speed",
            lambda: p.plot_total_motion(spectra, allowed_amplitude=allowed, station=where),
        ),
        static_figure(
            results,
            "transient_components",
            "spectra",
            "1X and SSV amplitudes",
            lambda: p.plot_components(spectra, body=body, station=station),
        ),
        static_figure(
            results,
            "transient_ssv_ratio",
            "spectra",
            "Whirl frequency ratio and forward modes",
            lambda: p.plot_ssv_ratio(spectra, body=body, station=station),
        ),
        static_figure(
            results,
            "transient_waterfall",
            "spectra",
            "Waterfall (3-D view)",
            lambda: p.plot_waterfall(spectra, body=body, station=station),
        ),
    ]
    orbits = results.png("transient_orbits", "transient")
    if orbits is not None:
        out.append(figure_from_png(orbits, "transient_orbits", "Orbits about the mean"))
    return out


def transient_section(results: Results) -> Section:
    """Waterfall, SSV, total motion and films of ``spectra.nc`` and ``transient.nc``."""
    spectra = results.get("spectra")
    transient = results.get("transient")
    title = "Nonlinear run-up: waterfall and SSV"
    if spectra is None:
        body = note(NOT_RUN.format(file="spectra.nc"))
        if transient is not None:
            body += _integration(transient)
        return Section(key="transient", title=title, body=body, present=False)
    parts = [
        _allowed(spectra),
        interactive_figure(
            waterfall_figure(spectra, node=0),
            "waterfall",
            "Waterfall map (zoom: drag; reset: double-click): amplitude of "
            "each frequency at each speed, 1X and sub-synchronous order lines, "
            "linear forward modes dotted",
        ),
        _components(spectra, 0),
    ]
    if transient is not None:
        parts.append(_integration(transient))
    parts += _figures(results, spectra)
    return Section(key="transient", title=title, body="".join(parts))
