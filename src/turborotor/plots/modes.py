"""Mode shapes: free-free modes of the rotor, damped modes at a chosen speed."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from turborotor.plots._common import BODY_COLOURS, label_ends, new_figure, snapshot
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
    fig = new_figure(7.0, 4.0)
    ax = fig.add_subplot()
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
    return f"{number}: {frequency:,.0f} Hz, ζ = {zeta:.3f}\n{whirl} {label}{unstable}"


def plot_mode_shapes(
    ds: xr.Dataset, speed_rad_s: float | None = None, *, max_modes: int = 6
) -> Figure:
    """Damped mode shapes at one speed, rotor and ring drawn together.

    Each panel shows the real deflected shape at the instant of largest motion
    (see :func:`turborotor.plots._common.snapshot`) of every body against the
    axial position, compressor end on the left.

    Parameters
    ----------
    ds : xarray.Dataset
        From :func:`turborotor.linear.damped_modes`: ``mode_shape`` (speed, mode,
        node, direction) with node coordinates ``body`` and ``z``.
    speed_rad_s : float, optional
        The speed to show (nearest computed one); the middle speed by default.
    max_modes : int
        Show at most this many modes (the lowest found).

    Returns
    -------
    matplotlib.figure.Figure
    """
    s = nearest_speed_index(ds, speed_rad_s)
    found = np.isfinite(np.asarray(ds["natural_frequency"].isel(speed=s).values))
    modes = [int(m) for m in np.flatnonzero(found)[:max_modes]]
    ncols = min(3, max(1, len(modes)))
    nrows = max(1, int(np.ceil(len(modes) / ncols)))
    fig = new_figure(3.2 * ncols + 0.6, 2.6 * nrows + 0.6)
    axes = np.atleast_1d(fig.subplots(nrows, ncols, sharex=True, sharey=True, squeeze=False))
    bodies = list(dict.fromkeys(np.asarray(ds["body"].values).tolist()))
    z_all = np.asarray(ds["z"].values) * _MM
    for ax, mode in zip(axes.flat, modes, strict=False):
        shape = ds["mode_shape"].isel(speed=s, mode=mode)
        u = np.asarray(shape.sel(direction="x").values)
        v = np.asarray(shape.sel(direction="y").values)
        deflection = snapshot(u, v)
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
        ax.set_title(_mode_title(ds, s, mode), fontsize=8)
        ax.set_ylim(-1.15, 1.15)
    for ax in axes.flat[len(modes) :]:
        ax.set_visible(False)
    for ax in axes[-1]:
        ax.set_xlabel("z, mm")
    for ax in axes[:, 0]:
        ax.set_ylabel("deflection (peak = 1)")
    handles, labels = axes.flat[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="outside lower center", ncols=len(bodies), fontsize=8)
    speed_krpm = rad_s_to_rpm(float(ds["speed_rad_s"].isel(speed=s))) / 1e3
    fig.suptitle(
        f"Mode shapes at {speed_krpm:,.0f} krpm (compressor end left, turbine end right)",
        fontsize=10,
    )
    return fig
