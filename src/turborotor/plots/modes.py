"""Mode shapes: free-free modes of the rotor, damped modes at a chosen speed."""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING

import numpy as np

from turborotor.plots._common import BODY_COLOURS, fixed_axes, label_ends, new_figure, snapshot
from turborotor.units import rad_s_to_rpm

if TYPE_CHECKING:
    import xarray as xr
    from matplotlib.figure import Figure

__all__ = ["plot_free_free_modes", "plot_mode_shapes"]

_MM = 1e3
_WHIRL = {1: "forward", -1: "backward", 0: "planar"}


def plot_free_free_modes(ds: xr.Dataset) -> Figure:
    """Free-free mode shapes of a body, one curve per mode, scaled to a peak of 1.

    Parameters
    ----------
    ds : xarray.Dataset
        ``freefree_frequency`` (mode; Hz) and ``mode_shape`` (mode, station) with
        the station coordinate ``z`` (m).

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig = new_figure(7.0, 4.0, layout=None)
    ax = fixed_axes(fig, left=0.7, right=0.12, top=0.62, bottom=0.5)[0][0, 0]
    z = np.asarray(ds["z"].values) * _MM
    for mode in range(ds.sizes["mode"]):
        shape = np.real(np.asarray(ds["mode_shape"].isel(mode=mode).values))
        peak = np.max(np.abs(shape))
        shape = shape / peak if peak > 0 else shape
        if shape[np.argmax(np.abs(shape))] < 0:
            shape = -shape  # show every mode with its peak upwards
        frequency = float(ds["freefree_frequency"].isel(mode=mode))
        number = int(ds["mode"][mode])
        ax.plot(z, shape, marker="o", ms=2.5, label=f"mode {number}: {frequency:,.0f} Hz")
    ax.axhline(0.0, color="0.6", lw=0.8)
    ax.set_xlabel("axial position z, mm")
    ax.set_ylabel("deflection (peak = 1)")
    body = ds.attrs.get("body", "rotor")
    ax.set_title(f"Free-free modes of the {body}", fontsize=10)
    ax.legend(fontsize=8, loc="upper center", ncols=2)
    ax.set_ylim(-1.25, 1.6)
    label_ends(ax)
    return fig


def nearest_speed_index(ds: xr.Dataset, speed_rad_s: float | None) -> int:
    """Index of the speed of ``ds`` nearest ``speed_rad_s`` (the middle one if None)."""
    speeds = np.asarray(ds["speed_rad_s"].values)
    if speed_rad_s is None:
        return speeds.size // 2
    return int(np.argmin(np.abs(speeds - speed_rad_s)))


def _mode_title(ds: xr.Dataset, s: int, mode: int) -> str:
    frequency = float(ds["natural_frequency"].isel(speed=s, mode=mode))
    zeta = float(ds["damping_ratio"].isel(speed=s, mode=mode))
    whirl = _WHIRL.get(int(ds["whirl"].isel(speed=s, mode=mode)), "")
    label = str(ds["shape"].isel(speed=s, mode=mode).values) if "shape" in ds else ""
    unstable = "" if bool(ds["stable"].isel(speed=s, mode=mode)) else ", UNSTABLE"
    number = int(ds["mode"][mode])
    return f"mode {number}: {frequency:,.0f} Hz, ζ = {zeta:.3f}\n{whirl} {label}{unstable}"


def _orbit_nodes(ds: xr.Dataset, bearings: Mapping[str, float]) -> list[int]:
    """Nodes whose orbits are drawn: the rotor's two ends and, at each bearing, the
    rotor node and the ring node nearest it."""
    body = np.asarray(ds["body"].values)
    z = np.asarray(ds["z"].values)
    rotor = np.flatnonzero(body == body[0])
    nodes = [int(rotor[0]), int(rotor[-1])]
    for zb in bearings.values():
        for b in dict.fromkeys(body.tolist()):
            on = np.flatnonzero(body == b)
            near = on[np.argmin(np.abs(z[on] - zb))]
            if abs(z[near] - zb) < 1e-3:
                nodes.append(int(near))
    return list(dict.fromkeys(nodes))


def _draw_orbits(ax, ds: xr.Dataset, s: int, mode: int, nodes: list[int], scale: float) -> None:
    """Each node's orbit ``Re((u, v) e^{i t})`` about its axial position, equal axes (mm).

    The open circle is the position at t = 0 and the arrow the direction of travel;
    with x to the right and y up the view is from the turbine end (+z towards the
    reader): a forward orbit turns counter-clockwise, with the shaft.
    """
    shape = ds["mode_shape"].isel(speed=s, mode=mode)
    u = np.asarray(shape.sel(direction="x").values)
    v = np.asarray(shape.sel(direction="y").values)
    body = np.asarray(ds["body"].values)
    bodies = list(dict.fromkeys(body.tolist()))
    peak = float(np.nanmax(np.sqrt(np.abs(u[nodes]) ** 2 + np.abs(v[nodes]) ** 2)))
    if not np.isfinite(peak) or peak == 0:
        return
    t = np.linspace(0.0, 2.0 * np.pi, 73)
    z = np.asarray(ds["z"].values) * _MM
    for n in nodes:
        x = np.real(u[n] * np.exp(1j * t)) / peak * scale
        y = np.real(v[n] * np.exp(1j * t)) / peak * scale
        colour = BODY_COLOURS.get(bodies.index(body[n]), "k")
        ax.plot(z[n] + x, y, color=colour, lw=1.0)
        ax.plot(z[n] + x[0], y[0], "o", mfc="white", mec=colour, ms=3)
        ax.annotate(
            "",
            xy=(z[n] + x[6], y[6]),
            xytext=(z[n] + x[3], y[3]),
            arrowprops={"arrowstyle": "-|>", "color": colour, "lw": 0.8, "mutation_scale": 7},
        )
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_yticks([])
    ax.axhline(0.0, color="0.85", lw=0.6, zorder=0)


def _mark_bearings(ax, bearings: Mapping[str, float], text: bool) -> None:
    for name, zb in bearings.items():
        ax.axvline(zb * _MM, color="0.45", ls=":", lw=1.0, zorder=0)
        if text:
            ax.text(
                zb * _MM, 1.12, name, ha="center", va="top", fontsize=7, color="0.3",
                bbox={"fc": "white", "ec": "none", "pad": 0.5},
            )  # fmt: skip


#: the fixed layout of :func:`plot_mode_shapes`, inches: panel sizes, the margins that
#: hold the tick labels, axis labels, two-line titles, the suptitle and the legend
_PANEL_W, _SHAPE_H, _ORBIT_H = 2.75, 1.95, 1.35
_LEFT, _RIGHT, _GAP_W = 0.66, 0.15, 0.74
_TOP, _BOTTOM, _GAP_IN, _GAP_BLOCK = 1.0, 0.78, 0.12, 0.66


def _shape_grid(nrows: int, ncols: int, n_modes: int):
    """A Figure with a deflection panel above an orbit panel for each mode, x shared.

    The panels are placed at fixed distances (no layout engine: the margins are
    known from the font sizes, and a layout engine would measure every tick label
    of the twelve panels twice before drawing them). Returns the Figure and the
    axes, shape ``(2 nrows, ncols)``; the panels beyond ``n_modes`` are hidden.
    """
    block = _SHAPE_H + _GAP_IN + _ORBIT_H
    width = _LEFT + ncols * _PANEL_W + (ncols - 1) * _GAP_W + _RIGHT
    height = _TOP + nrows * block + (nrows - 1) * _GAP_BLOCK + _BOTTOM
    fig = new_figure(width, height, layout=None)
    axes = np.empty((2 * nrows, ncols), dtype=object)
    first = None
    for r in range(nrows):
        top = height - _TOP - r * (block + _GAP_BLOCK)
        for c in range(ncols):
            x = (_LEFT + c * (_PANEL_W + _GAP_W)) / width
            for j, (y0, h) in enumerate(((top - _SHAPE_H, _SHAPE_H), (top - block, _ORBIT_H))):
                ax = fig.add_axes((x, y0 / height, _PANEL_W / width, h / height), sharex=first)
                first = first or ax
                axes[2 * r + j, c] = ax
    for k in range(nrows * ncols):
        r, c = divmod(k, ncols)
        shown = k < n_modes
        axes[2 * r, c].set_visible(shown)
        axes[2 * r + 1, c].set_visible(shown)
        lowest = k + ncols >= n_modes  # no mode beneath: this panel carries the z ticks
        axes[2 * r, c].tick_params(labelbottom=False)
        axes[2 * r + 1, c].tick_params(labelbottom=shown and lowest)
    return fig, axes


def plot_mode_shapes(
    ds: xr.Dataset,
    speed_rad_s: float | None = None,
    *,
    max_modes: int = 6,
    bearings: Mapping[str, float] | None = None,
) -> Figure:
    """Damped mode shapes at one speed: deflected line and whirl orbits of each mode.

    Each mode has two panels: the real deflected shape of every body at the instant
    of largest motion (see :func:`turborotor.plots._common.snapshot`) against the
    axial position, compressor end on the left, with the bearings marked; beneath
    it the whirl orbits of the rotor's ends and of the rotor and the ring at each
    bearing, drawn about their axial positions to one scale (the largest orbit of
    the mode), start point and direction marked.

    Parameters
    ----------
    ds : xarray.Dataset
        From :func:`turborotor.linear.damped_modes`: ``mode_shape`` (speed, mode,
        node, direction) with node coordinates ``body`` and ``z``.
    speed_rad_s : float, optional
        The speed to show (nearest computed one); the middle speed by default.
    max_modes : int
        Show at most this many modes (the lowest found).
    bearings : mapping of str to float, optional
        Bearing names and axial positions (m), marked on every panel.

    Returns
    -------
    matplotlib.figure.Figure
    """
    bearings = dict(bearings or {})
    s = nearest_speed_index(ds, speed_rad_s)
    freq = np.asarray(ds["natural_frequency"].isel(speed=s).values)
    found = np.flatnonzero(np.isfinite(freq))
    modes = [int(m) for m in found[np.argsort(freq[found])][:max_modes]]
    ncols = min(3, max(1, len(modes)))
    nrows = max(1, int(np.ceil(len(modes) / ncols)))
    fig, axes = _shape_grid(nrows, ncols, len(modes))
    bodies = list(dict.fromkeys(np.asarray(ds["body"].values).tolist()))
    z_all = np.asarray(ds["z"].values) * _MM
    nodes = _orbit_nodes(ds, bearings)
    # the largest orbit's radius: under half the gap between neighbouring orbits
    gaps = np.diff(np.unique(np.round(z_all[nodes], 6)))
    span = z_all.max() - z_all.min()
    orbit_scale = min(0.45 * gaps.min(), 0.12 * span) if gaps.size else 0.12 * span
    for k, mode in enumerate(modes):
        ax, orbit_ax = axes[2 * (k // ncols), k % ncols], axes[2 * (k // ncols) + 1, k % ncols]
        shape = ds["mode_shape"].isel(speed=s, mode=mode)
        deflection = snapshot(
            np.asarray(shape.sel(direction="x").values), np.asarray(shape.sel(direction="y").values)
        )
        for b, body in enumerate(bodies):
            on_body = np.asarray(ds["body"].values) == body
            ax.plot(
                z_all[on_body],
                deflection[on_body],
                marker="o",
                ms=2,
                color=BODY_COLOURS.get(b, f"C{b}"),
                label=body,
            )
        ax.axhline(0.0, color="0.6", lw=0.8)
        _mark_bearings(ax, bearings, text=True)
        _mark_bearings(orbit_ax, bearings, text=False)
        ax.set_title(_mode_title(ds, s, mode), fontsize=8)
        ax.set_ylim(-1.15, 1.15)
        ax.set_ylabel("deflection (peak = 1)", fontsize=7)
        _draw_orbits(orbit_ax, ds, s, mode, nodes, orbit_scale)
        orbit_ax.set_ylabel("orbits", fontsize=7)
        orbit_ax.set_xlabel("z, mm", fontsize=7)
    handles, labels = axes[0, 0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncols=len(bodies), fontsize=8)
    speed_krpm = rad_s_to_rpm(float(ds["speed_rad_s"].isel(speed=s))) / 1e3
    fig.suptitle(
        f"Mode shapes at {speed_krpm:,.0f} krpm (compressor end left); orbits viewed from "
        "the turbine end, ○ start, arrow: direction (forward = counter-clockwise)",
        fontsize=9,
    )
    return fig
