"""Campbell diagram and stability: the zoomable diagram, critical speeds, least damping."""

from __future__ import annotations

import numpy as np
import xarray as xr

from turborotor.report.critical import critical_speeds
from turborotor.report.html import Section, interactive_figure, note, table
from turborotor.report.interactive import campbell_figure
from turborotor.report.results import Results
from turborotor.report.sections._figure import NOT_RUN, static_figure
from turborotor.units import rad_s_to_rpm

__all__ = ["campbell_section"]

_WHIRL = {1: "forward", -1: "backward", 0: "planar"}


def _critical_table(critical: xr.Dataset) -> str:
    rows = [
        (
            float(rad_s_to_rpm(c["speed_rad_s"])) / 1e3,
            float(c["frequency"]),
            int(c["mode"]),
            _WHIRL.get(int(c["whirl"]), "?"),
            float(c["damping_ratio"]),
            float(c["amplification"]),
            float(c["separation_margin"]) if "separation_margin" in c else float("nan"),
        )
        for c in (critical.isel(crossing=k) for k in range(critical.sizes["crossing"]))
    ]
    if not rows:
        return note("no mode meets the 1X line in the computed speed range: no critical speed")
    return table(
        [
            "critical speed, krpm",
            "frequency, Hz",
            "mode",
            "whirl",
            "damping ratio",
            "amplification 1/(2ζ)",
            "separation margin, %",
        ],
        rows,
        digits=[2, 1, 0, 0, 4, 2, 1],
        name="critical_speeds",
        caption="Critical speeds: modes crossing the 1X line (backward modes are hardly "
        "excited by imbalance); separation margin as in API 684 against the computed "
        "speed range (negative inside it)",
    )


def _stability_table(ds: xr.Dataset) -> str:
    krpm = rad_s_to_rpm(np.asarray(ds["speed_rad_s"].values, dtype=float)) / 1e3
    zeta = np.asarray(ds["damping_ratio"].values, dtype=float)
    stable = np.asarray(ds["stable"].values, dtype=bool)
    finite = np.isfinite(zeta)
    rows = []
    for s, speed in enumerate(krpm):
        if not np.any(finite[s]):
            continue
        m = int(np.nanargmin(zeta[s]))
        rows.append(
            (
                float(speed),
                m + 1,
                float(ds["natural_frequency"][s, m]),
                float(zeta[s, m]),
                _WHIRL.get(int(ds["whirl"][s, m]), "?"),
                str(ds["shape"].values[s, m]),
                int(np.count_nonzero(~stable[s] & finite[s])),
            )
        )
    return table(
        [
            "speed, krpm",
            "least damped mode",
            "frequency, Hz",
            "damping ratio",
            "whirl",
            "shape",
            "unstable modes",
        ],
        rows,
        digits=[1, 0, 1, 4, 0, 0, 0],
        name="stability",
        caption="Stability: the least damped mode at each speed",
    )


def _verdict(ds: xr.Dataset) -> str:
    stable = np.asarray(ds["stable"].values, dtype=bool)
    found = np.isfinite(np.asarray(ds["natural_frequency"].values, dtype=float))
    bad = np.any(~stable & found, axis=1)
    source = ds.attrs.get("coefficient_source", "?")
    films = (
        "the bearing THD's film coefficients"
        if source == "thd"
        else ("the model file's film coefficient tables")
    )
    if not np.any(bad):
        return f"Every mode is stable at every computed speed (on {films})."
    krpm = rad_s_to_rpm(np.asarray(ds["speed_rad_s"].values, dtype=float)) / 1e3
    return (
        f"{int(np.count_nonzero(~stable & found))} (speed, mode) points are unstable, at "
        f"{int(bad.sum())} of {bad.size} speeds, from {krpm[bad][0]:.1f} krpm (on {films}); "
        "a linear analysis cannot say how large the resulting sub-synchronous whirl is: "
        "the nonlinear run-up does."
    )


def campbell_section(results: Results) -> Section:
    """Zoomable Campbell diagram with critical speeds; critical-speed and stability tables."""
    ds = results.get("campbell")
    title = "Campbell diagram and stability"
    if ds is None:
        return Section(
            key="campbell",
            title=title,
            present=False,
            body=note(NOT_RUN.format(file="campbell.nc")),
        )
    from turborotor.plots import plot_mode_shapes

    critical = critical_speeds(ds)
    model = results.model
    settings = None if model is None else model.analysis.campbell
    shape_speed = None if settings is None else settings.shape_speed
    parts = [
        note(_verdict(ds)),
        interactive_figure(
            campbell_figure(ds, critical),
            "campbell",
            "Campbell diagram (zoom: drag; reset: double-click); damping "
            "ratios beneath, critical speeds marked x",
        ),
        _critical_table(critical),
        _stability_table(ds),
        static_figure(
            results,
            "mode_shapes",
            "campbell",
            "Damped mode shapes",
            lambda: plot_mode_shapes(ds, shape_speed),
        ),
    ]
    return Section(key="campbell", title=title, body="".join(parts))
