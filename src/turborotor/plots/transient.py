"""Figures of the nonlinear run-up, from its ``spectra`` and ``transient`` Datasets.

=============================  =====================================================
function                       figure
=============================  =====================================================
:func:`plot_waterfall`         spectra over speed at one station and direction, with
                               the 1X, 1/2X and 1/4X lines
:func:`plot_total_motion`      total motion 0-pk versus speed, allowed amplitude
:func:`plot_components`        1X and SSV amplitudes versus speed
:func:`plot_ssv_ratio`         SSV frequency ratio versus speed, forward-mode ratios
:func:`plot_orbits`            orbits of rotor and ring stations at chosen speeds
:func:`plot_spectrogram`       continuous run-up: amplitude over frequency and the
                               windows' mean speed (a waterfall seen from above),
                               with the order lines
:func:`plot_runup_history`     continuous run-up: displacement and ring speed
                               ratio versus shaft speed
=============================  =====================================================
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
import xarray as xr

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = [
    "plot_components",
    "plot_orbits",
    "plot_runup_history",
    "plot_spectrogram",
    "plot_ssv_ratio",
    "plot_ssv_shapes",
    "plot_total_motion",
    "plot_waterfall",
]

_UM = 1e6
_MARKER_NAMES = {"s": "squares", "o": "circles", "^": "triangles", "D": "diamonds"}


def _figure(**kwargs) -> Figure:
    """A Figure detached from pyplot (matplotlib is imported on the first figure)."""
    from matplotlib.figure import Figure

    return Figure(**kwargs)


def _node(ds: xr.Dataset, body: str, station: int) -> int:
    hit = np.flatnonzero((ds["body"].values == body) & (ds["station"].values == station))
    if hit.size == 0:
        raise ValueError(f"no node {body}:{station} in the result")
    return int(hit[0])


def _label(ds: xr.Dataset, node: int) -> str:
    number = f"{ds['body'].values[node]} {int(ds['station'].values[node])}"
    name = str(ds["station_name"].values[node]) if "station_name" in ds.coords else ""
    return f"{name} ({number})" if name and name != number else number


def _krpm(ds: xr.Dataset) -> np.ndarray:
    return np.asarray(ds["speed"].values, dtype=float) / 1e3


def plot_waterfall(spectra: xr.Dataset, *, body: str, station: int, direction: str = "y") -> Figure:
    """Amplitude spectra stacked over speed (a 3-D waterfall) with the order lines."""
    fig = _figure(figsize=(8.0, 6.0), layout="constrained")
    ax = fig.add_subplot(projection="3d")
    node = _node(spectra, body, station)
    A = spectra["amplitude"].isel(node=node).sel(direction=direction).values * _UM
    f = spectra["frequency"].values
    krpm = _krpm(spectra)
    top = float(np.nanmax(spectra["order_frequency"].values)) * 1.3
    band = f <= top
    for s in range(krpm.size):
        ax.plot(f[band], np.full(band.sum(), krpm[s]), A[s, band], color="C0", lw=0.8)
    lines = spectra["order_frequency"]
    for k, order in enumerate(lines["order"].values):
        ax.plot(lines.values[:, k], krpm, np.zeros(krpm.size), "--", lw=0.9,
                color=f"C{k + 1}", label=f"{order} X")  # fmt: skip
    ax.set_xlabel("frequency, Hz")
    ax.set_ylabel("speed, krpm")
    ax.set_zlabel("amplitude 0-pk, um")
    ax.set_title(f"waterfall at {_label(spectra, node)}, {direction}")
    ax.legend(loc="upper left")
    ax.view_init(elev=28, azim=-62)
    return fig


def plot_total_motion(
    spectra: xr.Dataset, *, allowed_amplitude: float | None = None, station=None
) -> Figure:
    """Total motion 0-pk (vertical, per station) versus speed, allowed amplitude dashed."""
    fig = _figure(figsize=(7.0, 4.5), layout="constrained")
    ax = fig.add_subplot()
    krpm = _krpm(spectra)
    top = 0.0
    for node in range(spectra.sizes["node"]):
        tm = spectra["total_motion"].isel(node=node).sel(direction="y").values * _UM
        ax.plot(krpm, tm, "o-", ms=3, label=_label(spectra, node))
        top = max(top, float(np.nanmax(tm, initial=0.0)))
    if allowed_amplitude is not None:
        where = "" if station is None else f" at {station.body} {station.station}"
        ax.axhline(allowed_amplitude * _UM, color="k", ls="--", label=f"allowed{where}")
        if top > 0 and allowed_amplitude * _UM > 5 * top:
            # a linear axis to the limit would squeeze the motions into its bottom tenth
            ax.set_yscale("log")
    ax.set_xlabel("speed, krpm")
    ax.set_ylabel("total motion 0-pk (y), um")
    ax.set_title("total motion versus speed")
    ax.legend(fontsize=8, ncol=2, loc="best")
    ax.grid(alpha=0.3)
    return fig


def plot_components(spectra: xr.Dataset, *, body: str, station: int) -> Figure:
    """1X and largest SSV amplitudes (x and y) versus speed at one station."""
    fig = _figure(figsize=(7.0, 4.5), layout="constrained")
    ax = fig.add_subplot()
    node = _node(spectra, body, station)
    krpm = _krpm(spectra)
    for d, style in (("x", "--"), ("y", "-")):
        one = spectra.isel(node=node).sel(direction=d)
        ax.plot(krpm, one["amp_1x"].values * _UM, "o" + style, ms=3, color="C0",
                label=f"1X, {d}")  # fmt: skip
        ax.plot(krpm, one["amp_ssv"].values * _UM, "s" + style, ms=3, color="C3",
                label=f"SSV, {d}")  # fmt: skip
    ax.set_xlabel("speed, krpm")
    ax.set_ylabel("amplitude 0-pk, um")
    ax.set_title(f"1X and SSV amplitudes at {_label(spectra, node)}")
    ax.legend()
    ax.grid(alpha=0.3)
    return fig


def plot_ssv_ratio(spectra: xr.Dataset, *, body: str, station: int) -> Figure:
    """SSV frequency ratio versus speed, with the linear forward-mode ratios overlaid."""
    fig = _figure(figsize=(7.0, 4.5), layout="constrained")
    ax = fig.add_subplot()
    node = _node(spectra, body, station)
    krpm = _krpm(spectra)
    if "forward_mode_ratio" in spectra:
        ratio = spectra["forward_mode_ratio"].values
        for m in range(ratio.shape[1]):
            if np.any(np.isfinite(ratio[:, m]) & (ratio[:, m] < 1.2)):
                ax.plot(krpm, ratio[:, m], "-", color="0.6", lw=1,
                        label="forward modes (linear)" if m == 0 else None)  # fmt: skip
    for d, marker in (("x", "^"), ("y", "o")):
        wr = spectra["whirl_ratio"].isel(node=node).sel(direction=d).values
        ax.plot(krpm, wr, marker, color="C3", ms=5, label=f"SSV / shaft, {d}")
    ax.axhline(0.5, color="k", ls=":", lw=0.8)
    ax.set_ylim(0.0, 1.1)
    ax.set_xlabel("speed, krpm")
    ax.set_ylabel("frequency / shaft frequency")
    ax.set_title(f"whirl frequency ratio at {_label(spectra, node)}")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    return fig


def plot_ssv_shapes(spectra: xr.Dataset, *, max_speeds: int = 4) -> Figure:
    """Deflected shapes at the SSV frequency along the rotor axis, at up to ``max_speeds``.

    Amplitude (0-pk, y) and phase against the reference station of each retained
    node, per body, at the speeds with SSV (spread over the SSV range).
    """
    fig = _figure(figsize=(8.0, 5.5), layout="constrained")
    ax_a, ax_p = fig.subplots(2, 1, sharex=True)
    amp = spectra["ssv_shape_amplitude"].sel(direction="y").values * _UM
    phase = spectra["ssv_shape_phase"].sel(direction="y").values
    with_ssv = np.flatnonzero(np.isfinite(spectra["ssv_shape_frequency"].values))
    chosen = (
        with_ssv[np.unique(np.linspace(0, with_ssv.size - 1, max_speeds).round().astype(int))]
        if with_ssv.size
        else []
    )
    z = spectra["z"].values * 1e3
    bodies = spectra["body"].values
    markers = dict(zip(sorted(set(bodies)), "so^D", strict=False))
    krpm = _krpm(spectra)
    for k, s in enumerate(chosen):
        f = float(spectra["ssv_shape_frequency"].values[s])
        for b, marker in markers.items():
            on = np.flatnonzero(bodies == b)
            on = on[np.argsort(z[on])]
            label = f"{krpm[s]:g} krpm, {f:.0f} Hz" if b == bodies[0] else None
            ax_a.plot(z[on], amp[s, on], marker + "-", color=f"C{k}", ms=4, label=label)
            ax_p.plot(z[on], phase[s, on], marker, color=f"C{k}", ms=4)
    if not len(chosen):
        ax_a.text(0.5, 0.5, "no SSV at any speed", ha="center", transform=ax_a.transAxes)
    ax_a.set_ylabel("SSV amplitude y, µm 0-pk")
    ax_a.set_title(
        "deflected shape at the SSV frequency\n"
        f"(phase against {spectra.attrs.get('ssv_shape_reference', 'the reference')}; "
        + ", ".join(f"{_MARKER_NAMES[m]}: {b}" for b, m in markers.items())
        + ")"
    )
    ax_p.set_ylabel("phase, deg")
    ax_p.set_ylim(-190, 190)
    ax_p.set_yticks([-180, -90, 0, 90, 180])
    ax_p.set_xlabel("axial position z, mm")
    for ax in (ax_a, ax_p):
        ax.grid(alpha=0.3)
    if len(chosen):
        ax_a.legend(fontsize=8)
    return fig


def plot_orbits(transient: xr.Dataset, speeds_rpm, stations) -> Figure:
    """Orbits (x, y about the mean) of ``stations`` at each of ``speeds_rpm``."""
    speeds_rpm = list(speeds_rpm)
    fig = _figure(figsize=(3.2 * len(speeds_rpm), 3.4), layout="constrained")
    axes = fig.subplots(1, len(speeds_rpm), squeeze=False)[0]
    for ax, rpm in zip(axes, speeds_rpm, strict=True):
        one = transient["displacement"].sel(speed=rpm)
        for k, ref in enumerate(stations):
            node = _node(transient, ref.body, ref.station)
            x = one.isel(node=node).sel(direction="x").values * _UM
            y = one.isel(node=node).sel(direction="y").values * _UM
            ax.plot(x - np.nanmean(x), y - np.nanmean(y), lw=0.7, color=f"C{k}",
                    label=_label(transient, node))  # fmt: skip
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_title(f"{rpm / 1e3:g} krpm")
        ax.set_xlabel("x, um")
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("y, um")
    axes[0].legend(fontsize=7)
    fig.suptitle("orbits about the mean position (retained window)")
    return fig


def plot_spectrogram(
    spectra: xr.Dataset, *, body: str, station: int, direction: str = "y"
) -> Figure:
    """Amplitude (log colour) over frequency and speed, one row per window, order lines."""
    fig = _figure(figsize=(7.5, 5.5), layout="constrained")
    ax = fig.add_subplot()
    node = _node(spectra, body, station)
    A = spectra["amplitude"].isel(node=node).sel(direction=direction).values * _UM
    f = spectra["frequency"].values
    krpm = _krpm(spectra)
    top = float(np.nanmax(spectra["order_frequency"].values)) * 1.3
    band = f <= top
    floor = max(float(np.nanmax(A)) * 1e-4, 1e-12)
    mesh = ax.pcolormesh(f[band], krpm, np.log10(np.maximum(A[:, band], floor)),
                         shading="nearest", cmap="viridis")  # fmt: skip
    fig.colorbar(mesh, ax=ax, label="log10 amplitude 0-pk, um")
    lines = spectra["order_frequency"]
    for k, order in enumerate(lines["order"].values):
        ax.plot(lines.values[:, k], krpm, "--", lw=0.9, color="w", alpha=0.8 - 0.2 * k,
                label=f"{order} X")  # fmt: skip
    ax.set_xlim(0.0, top)
    ax.set_xlabel("frequency, Hz")
    ax.set_ylabel("mean speed of the window, krpm")
    ax.set_title(f"run-up spectrogram at {_label(spectra, node)}, {direction}")
    ax.legend(loc="lower right", fontsize=8)
    return fig


def plot_runup_history(transient: xr.Dataset, *, body: str, station: int) -> Figure:
    """Displacement (x, y) of one station and the ring speed ratio versus shaft speed."""
    fig = _figure(figsize=(7.5, 5.5), layout="constrained")
    ax, ax_ring = fig.subplots(2, 1, sharex=True, height_ratios=(3, 1))
    node = _node(transient, body, station)
    krpm = np.asarray(transient["speed"].values, dtype=float) / 1e3
    one = transient["displacement"].isel(node=node)
    for d in ("x", "y"):
        ax.plot(krpm, one.sel(direction=d).values * _UM, lw=0.4, label=d)
    ax.set_ylabel("displacement, um")
    ax.set_title(f"continuous run-up at {_label(transient, node)}")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    ax_ring.plot(krpm, transient["ring_speed_ratio"].values, lw=0.8, color="C2")
    ax_ring.set_ylabel("ring / shaft")
    ax_ring.set_xlabel("shaft speed, krpm")
    ax_ring.grid(alpha=0.3)
    return fig
