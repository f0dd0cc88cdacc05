"""Shared helpers of the figures: a new Figure without pyplot, units, shape snapshots.

Figures are built with :class:`matplotlib.figure.Figure` directly, so no GUI
backend is ever selected and no global pyplot state is kept: a figure renders
with the Agg canvas when it is saved.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from turborotor.units import rad_s_to_hz, rad_s_to_rpm, rpm_to_rad_s

if TYPE_CHECKING:
    import xarray as xr
    from matplotlib.figure import Figure

__all__ = [
    "COMPRESSOR_END",
    "fixed_axes",
    "label_ends",
    "legend_below",
    "legend_height",
    "new_figure",
    "orbit_semi_major",
    "snapshot",
    "speed_hz",
    "speed_krpm",
]

COMPRESSOR_END = "compressor end"
BODY_COLOURS = {0: "tab:blue", 1: "tab:orange"}


def new_figure(
    width: float = 7.5, height: float = 4.5, *, layout: str | None = "constrained"
) -> Figure:
    """A Figure (inches) with constrained layout (or ``layout``), detached from pyplot."""
    from matplotlib.figure import Figure

    return Figure(figsize=(width, height), layout=layout, dpi=120)


def fixed_axes(
    fig: Figure,
    nrows: int = 1,
    ncols: int = 1,
    *,
    left: float,
    right: float,
    top: float,
    bottom: float,
    wgap: float = 0.0,
    hgap: float = 0.0,
    colorbar: tuple[float, float] | None = None,
    sharex: bool = False,
    projection: str | None = None,
    height_ratios: tuple[float, ...] | None = None,
) -> tuple[np.ndarray, np.ndarray | None]:
    """A grid of axes at fixed margins and gaps, in inches, for a Figure without a
    layout engine.

    A layout engine measures every text of the figure in an extra draw before the
    one that renders it, which is about half the time a figure takes to save;
    figures whose labels are known place their axes here instead. ``left``,
    ``right``, ``top`` and ``bottom`` are the distances of the grid's axes from the
    figure's edges, ``wgap`` and ``hgap`` those between neighbouring axes (room for
    the tick labels, axis labels and titles). ``colorbar = (pad, width)`` adds a
    colour-bar axes beside each axes, ``pad`` to its right, inside the gap;
    ``height_ratios`` shares the rows' height (equal by default).

    Returns
    -------
    axes : numpy.ndarray of Axes, shape (nrows, ncols)
    colorbars : numpy.ndarray of Axes, shape (nrows, ncols), or None
    """
    width, height = fig.get_size_inches()
    cell_w = (width - left - right - (ncols - 1) * wgap) / ncols
    ratios = np.ones(nrows) if height_ratios is None else np.asarray(height_ratios, float)
    heights = (height - top - bottom - (nrows - 1) * hgap) * ratios / ratios.sum()
    axes = np.empty((nrows, ncols), dtype=object)
    bars = np.empty((nrows, ncols), dtype=object) if colorbar is not None else None
    for r in range(nrows):
        cell_h = heights[r]
        y0 = height - top - heights[: r + 1].sum() - r * hgap
        for c in range(ncols):
            x0 = left + c * (cell_w + wgap)
            share = axes[0, 0] if sharex and (r or c) else None
            box = (x0 / width, y0 / height, cell_w / width, cell_h / height)
            axes[r, c] = fig.add_axes(box, sharex=share, projection=projection)
            if bars is not None:
                pad, bar_w = colorbar
                bar = ((x0 + cell_w + pad) / width, y0 / height, bar_w / width, cell_h / height)
                bars[r, c] = fig.add_axes(bar)
    if sharex:  # tick labels on the bottom row only, as subplots(sharex=True) has them
        for ax in axes[:-1].ravel():
            ax.tick_params(labelbottom=False)
    return axes, bars


def legend_below(fig: Figure, handles, labels, *, ncols: int, fontsize: float = 7) -> None:
    """A figure legend centred at the bottom edge (room for it: :func:`legend_height`)."""
    fig.legend(
        handles, labels, loc="lower center", bbox_to_anchor=(0.5, 0.005), ncols=ncols,
        fontsize=fontsize,
    )  # fmt: skip


def legend_height(rows: int) -> float:
    """Height, inches, of a legend of ``rows`` rows of entries (fontsize 7)."""
    return 0.08 + 0.2 * max(1, rows)


def speed_krpm(ds: xr.Dataset) -> np.ndarray:
    """The ``speed`` coordinate in krpm (it is stored in rpm, or in rad/s as ``speed_rad_s``)."""
    if "speed_rad_s" in ds.coords:
        return rad_s_to_rpm(np.asarray(ds["speed_rad_s"].values, dtype=float)) / 1e3
    return np.asarray(ds["speed"].values, dtype=float) / 1e3


def speed_hz(ds: xr.Dataset) -> np.ndarray:
    """The shaft speed in Hz (revolutions per second) along ``speed``: the 1X line."""
    if "speed_rad_s" in ds.coords:
        return rad_s_to_hz(np.asarray(ds["speed_rad_s"].values, dtype=float))
    return rad_s_to_hz(rpm_to_rad_s(np.asarray(ds["speed"].values, dtype=float)))


def orbit_semi_major(u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Major semi-axis of the elliptic orbits ``Re((u, v) e^{i w t})``.

    .. math::

        a = \\sqrt{\\tfrac12 \\left(|u|^2 + |v|^2\\right) + \\tfrac12 \\left|u^2 + v^2\\right|}

    which is the largest 0-peak excursion of a station whose x and y motions
    have the complex amplitudes u and v.
    """
    u = np.asarray(u)
    v = np.asarray(v)
    power = np.abs(u) ** 2 + np.abs(v) ** 2
    return np.sqrt(0.5 * power + 0.5 * np.abs(u**2 + v**2))


def snapshot(u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """A signed, real deflected shape of the complex shape ``(u, v)`` along a body.

    The shape is taken at the instant when the station of largest motion is
    furthest from the axis, and each station's deflection is projected on that
    station's direction, so that nodes show as sign changes. The result is scaled
    so that its largest magnitude is 1.
    """
    u = np.asarray(u, dtype=complex)
    v = np.asarray(v, dtype=complex)
    if not np.any(np.isfinite(u)) or np.nanmax(np.abs(u) ** 2 + np.abs(v) ** 2) == 0:
        return np.zeros(u.shape)
    ref = int(np.nanargmax(np.abs(u) ** 2 + np.abs(v) ** 2))
    # the phase at which the reference station's excursion is largest
    theta = -0.5 * np.angle(u[ref] ** 2 + v[ref] ** 2)
    rotation = np.exp(1j * theta)
    x, y = np.real(u * rotation), np.real(v * rotation)
    direction = np.array([x[ref], y[ref]])
    norm = np.hypot(*direction)
    if norm == 0:
        return np.zeros(u.shape)
    shape = (x * direction[0] + y * direction[1]) / norm
    return shape / np.nanmax(np.abs(shape))


def label_ends(ax, *, left: str = COMPRESSOR_END, right: str = "turbine end") -> None:
    """Write which end is which in the lower corners of ``ax``."""
    style = {"transform": ax.transAxes, "fontsize": 8, "color": "0.35", "va": "bottom"}
    ax.text(0.01, 0.01, left, ha="left", **style)
    ax.text(0.99, 0.01, right, ha="right", **style)
