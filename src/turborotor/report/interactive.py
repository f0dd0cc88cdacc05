"""Zoomable figures of the page (plotly): the Campbell diagram and the run-up waterfall.

Each function takes a result Dataset and returns a ``plotly.graph_objects.Figure``;
:func:`turborotor.report.html.interactive_figure` puts it in the page. Only 2-D
traces are used (SVG and canvas; no WebGL, which a browser without a GPU may lack).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from turborotor.units import rad_s_to_hz, rad_s_to_rpm

if TYPE_CHECKING:
    import xarray as xr

__all__ = ["campbell_figure", "waterfall_figure"]

_WHIRL = {
    1: ("forward whirl", "triangle-up", "#1f77b4"),
    -1: ("backward whirl", "triangle-down", "#2ca02c"),
    0: ("planar", "square", "#666666"),
}
_UM = 1e6


def _krpm(ds: xr.Dataset) -> np.ndarray:
    if "speed_rad_s" in ds.coords:
        return rad_s_to_rpm(np.asarray(ds["speed_rad_s"].values, dtype=float)) / 1e3
    return np.asarray(ds["speed"].values, dtype=float) / 1e3


def campbell_figure(campbell: xr.Dataset, critical: xr.Dataset | None = None):
    """Damped natural frequencies (top) and damping ratios (bottom) versus speed.

    Parameters
    ----------
    campbell : xarray.Dataset
        The ``campbell`` result: ``natural_frequency`` (speed, mode; Hz),
        ``damping_ratio``, ``whirl``, ``stable``, ``shape``.
    critical : xarray.Dataset, optional
        From :func:`turborotor.report.critical.critical_speeds`: marked on the 1X line.
    """
    import plotly.graph_objects as go
    from plotly.subplots import make_subplots

    krpm = _krpm(campbell)
    f = np.asarray(campbell["natural_frequency"].values, dtype=float)
    zeta = np.asarray(campbell["damping_ratio"].values, dtype=float)
    whirl = np.asarray(campbell["whirl"].values).astype(int)
    stable = np.asarray(campbell["stable"].values, dtype=bool)
    shape = np.asarray(campbell["shape"].values).astype(str)
    x = np.broadcast_to(krpm[:, None], f.shape)
    modes = np.broadcast_to(np.arange(1, f.shape[1] + 1)[None, :], f.shape)
    fig = make_subplots(
        rows=2, cols=1, shared_xaxes=True, row_heights=[0.68, 0.32], vertical_spacing=0.04
    )
    for sense, (label, symbol, colour) in _WHIRL.items():
        pick = (whirl == sense) & np.isfinite(f)
        if not np.any(pick):
            continue
        text = [f"mode {m}: {s}" for m, s in zip(modes[pick], shape[pick], strict=True)]
        custom = np.stack([zeta[pick], f[pick]], axis=-1)
        hover = "%{x:.1f} krpm<br>%{customdata[1]:.1f} Hz, ζ = %{customdata[0]:.4f}<br>%{text}"
        for row, y in ((1, f[pick]), (2, zeta[pick])):
            fig.add_trace(
                go.Scatter(
                    x=x[pick],
                    y=y,
                    mode="markers",
                    name=label,
                    legendgroup=label,
                    showlegend=row == 1,
                    text=text,
                    customdata=custom,
                    hovertemplate=hover + "<extra></extra>",
                    marker={"symbol": symbol, "color": colour, "size": 7},
                ),
                row=row,
                col=1,
            )
    if np.any(~stable & np.isfinite(f)):
        bad = ~stable & np.isfinite(f)
        fig.add_trace(
            go.Scatter(
                x=x[bad],
                y=f[bad],
                mode="markers",
                name="unstable (ζ < 0)",
                marker={"symbol": "circle-open", "color": "red", "size": 13},
            ),
            row=1,
            col=1,
        )
    one_x = rad_s_to_hz(np.asarray(campbell["speed_rad_s"].values, dtype=float))
    fig.add_trace(
        go.Scatter(
            x=krpm,
            y=one_x,
            mode="lines",
            name="1X (shaft speed)",
            line={"dash": "dash", "color": "black", "width": 1},
        ),
        row=1,
        col=1,
    )
    if critical is not None and critical.sizes.get("crossing", 0):
        crit_krpm = rad_s_to_rpm(critical["speed_rad_s"].values) / 1e3
        fig.add_trace(
            go.Scatter(
                x=crit_krpm,
                y=critical["frequency"].values,
                mode="markers",
                name="critical speed",
                marker={"symbol": "x", "size": 10, "color": "#d62728"},
            ),
            row=1,
            col=1,
        )
    fig.add_hline(y=0.0, line={"color": "red", "width": 1}, row=2, col=1)
    fig.update_yaxes(
        title_text="damped natural frequency, Hz",
        row=1,
        col=1,
        range=[0.0, 1.05 * float(np.nanmax(f, initial=1.0))],
    )
    fig.update_yaxes(title_text="damping ratio ζ", row=2, col=1)
    fig.update_xaxes(title_text="shaft speed, krpm", row=2, col=1)
    fig.update_layout(
        height=640,
        margin={"l": 60, "r": 20, "t": 30, "b": 50},
        template="plotly_white",
        hovermode="closest",
    )
    return fig


def waterfall_figure(spectra: xr.Dataset, node: int = 0, direction: str = "y"):
    """The run-up's amplitude spectra as a map over speed and frequency, order lines over it.

    Parameters
    ----------
    spectra : xarray.Dataset
        The ``spectra`` result: ``amplitude`` (speed, node, direction, frequency; m
        0-pk), ``order_frequency`` (speed, order; Hz), optional
        ``forward_mode_frequency`` (speed, mode; Hz).
    node, direction
        Where the spectra are shown.
    """
    import plotly.graph_objects as go

    krpm = np.asarray(spectra["speed"].values, dtype=float) / 1e3
    freq = np.asarray(spectra["frequency"].values, dtype=float)
    amp = spectra["amplitude"].isel(node=node).sel(direction=direction).values * _UM
    top = 1.3 * float(np.nanmax(spectra["order_frequency"].values))
    band = freq <= top
    floor = max(float(np.nanmax(amp, initial=0.0)) * 1e-4, 1e-6)
    label = f"{spectra['body'].values[node]} {int(spectra['station'].values[node])}"
    fig = go.Figure(
        go.Heatmap(
            x=freq[band],
            y=krpm,
            z=np.log10(np.maximum(amp[:, band], floor)),
            customdata=amp[:, band],
            colorscale="Viridis",
            colorbar={"title": "log10 amplitude, um"},
            hovertemplate="%{y:.0f} krpm, %{x:.0f} Hz: %{customdata:.3g} um 0-pk<extra></extra>",
        )
    )
    lines = spectra["order_frequency"]
    for k, order in enumerate(lines["order"].values):
        fig.add_trace(
            go.Scatter(
                x=lines.values[:, k],
                y=krpm,
                mode="lines",
                name=f"{order} X",
                line={"dash": "dash", "width": 1.2},
            )
        )
    if "forward_mode_frequency" in spectra:
        modes = spectra["forward_mode_frequency"].values
        for m in range(modes.shape[1]):
            if np.any(np.isfinite(modes[:, m]) & (modes[:, m] <= top)):
                fig.add_trace(
                    go.Scatter(
                        x=modes[:, m],
                        y=krpm,
                        mode="lines",
                        name=f"forward mode {m + 1} (linear)",
                        line={"color": "white", "width": 1, "dash": "dot"},
                    )
                )
    fig.update_layout(
        height=520,
        template="plotly_white",
        margin={"l": 60, "r": 20, "t": 40},
        title=f"waterfall at {label}, {direction} (amplitude 0-pk)",
        xaxis={"title": "frequency, Hz", "range": [0.0, top]},
        yaxis={"title": "speed, krpm"},
        legend={"orientation": "h", "y": -0.15},
    )
    return fig
