"""The Campbell diagram: tracked modes, order lines, critical speeds, damping beneath."""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

from turborotor.plots._common import (
    fixed_axes,
    legend_below,
    legend_height,
    new_figure,
    speed_hz,
    speed_krpm,
)
from turborotor.units import rad_s_to_rpm

if TYPE_CHECKING:
    import xarray as xr
    from matplotlib.figure import Figure

__all__ = ["DEFAULT_HEADROOM", "frequency_limit", "order_label", "plot_campbell"]

#: the frequency axis ends this factor above the highest order line at the top speed
DEFAULT_HEADROOM = 1.3

_WHIRL = {
    1: {"marker": "^", "color": "tab:blue", "label": "forward whirl"},
    -1: {"marker": "v", "color": "tab:green", "label": "backward whirl"},
    0: {"marker": "s", "color": "0.45", "label": "planar"},
}


def order_label(order: float) -> str:
    """``1X``, ``0.5X``, ``2X``: an order line's name."""
    return f"{order:g}X"


def frequency_limit(ds: xr.Dataset, orders: Sequence[float] = (1.0,)) -> float:
    """Default top of the frequency axis, Hz: :data:`DEFAULT_HEADROOM` x the top speed's
    highest order line (1X at least); 1.1 x the highest mode at standstill."""
    top = float(np.max(speed_hz(ds)))
    if top > 0:
        return DEFAULT_HEADROOM * max(1.0, *orders) * top
    # a diagram at standstill only: room above the highest mode instead
    freq = np.asarray(ds["natural_frequency"].values, dtype=float)
    return 1.1 * float(np.nanmax(freq)) if np.any(np.isfinite(freq)) else 1.0


def _tracked(ds: xr.Dataset) -> xr.Dataset:
    """``ds`` with modes tracked along speed (done here if the Dataset was not)."""
    if "tracking_mac" in ds or "mode_shape" not in ds or ds.sizes["speed"] < 2:
        return ds
    from turborotor.linear import track_modes

    return track_modes(ds)


def _draw_modes(top, bottom, ds: xr.Dataset, f_max: float) -> list[int]:
    """Tracked modes as lines (coloured by whirl), markers by whirl, unstable ringed.

    Returns the modes drawn (those with a point below ``f_max``).
    """
    krpm = speed_krpm(ds)
    freq = np.asarray(ds["natural_frequency"].values, dtype=float)
    zeta = np.asarray(ds["damping_ratio"].values, dtype=float)
    whirl = np.asarray(ds["whirl"].values).astype(int)
    unstable = np.isfinite(freq) & ~np.asarray(ds["stable"].values, dtype=bool)
    shown = [k for k in range(freq.shape[1]) if np.nanmin(freq[:, k], initial=np.inf) < f_max]
    number = np.asarray(ds["mode"].values)
    for k in shown:
        sense = int(np.sign(np.nansum(whirl[:, k])))
        colour = _WHIRL[sense]["color"]
        top.plot(
            krpm, freq[:, k], color=colour, lw=1.0, alpha=0.6, zorder=2, label=f"_mode {number[k]}"
        )
        bottom.plot(krpm, zeta[:, k], color=colour, lw=1.0, alpha=0.6, zorder=2)
        inside = np.flatnonzero(np.isfinite(freq[:, k]) & (freq[:, k] < f_max))
        if inside.size:
            s = inside[-1]
            top.annotate(
                f"{number[k]}",
                (krpm[s], freq[s, k]),
                xytext=(3, 0),
                textcoords="offset points",
                fontsize=7,
                color=colour,
                va="center",
            )
    # the points of every mode shown, one marker per whirl direction
    x = np.broadcast_to(krpm[:, None], freq.shape)[:, shown]
    for w, style in _WHIRL.items():
        pick = (whirl[:, shown] == w) & np.isfinite(freq[:, shown])
        if not np.any(pick):
            continue
        kw = {"s": 10, "marker": style["marker"], "color": style["color"], "zorder": 3}
        top.scatter(x[pick], freq[:, shown][pick], label=style["label"], **kw)
        bottom.scatter(x[pick], zeta[:, shown][pick], **kw)
    for ax, y in ((top, freq), (bottom, zeta)):
        picked = unstable[:, shown]
        if np.any(picked):
            ax.scatter(
                x[picked],
                y[:, shown][picked],
                s=45,
                facecolors="none",
                edgecolors="tab:red",
                linewidths=1.2,
                label="unstable (ζ < 0)" if ax is top else None,
                zorder=4,
            )
    return shown


def _draw_orders(top, ds: xr.Dataset, orders: Sequence[float], critical: xr.Dataset) -> None:
    """Order lines labelled at their right end, and their crossings numbered."""
    krpm = speed_krpm(ds)
    hz = speed_hz(ds)
    for j, order in enumerate(orders):
        style = "-" if order == 1 else (0, (4, 2 + j))
        top.plot(krpm, order * hz, color="k", ls=style, lw=1.1, label=f"{order_label(order)}")
        top.annotate(
            order_label(order),
            (krpm[-1], order * hz[-1]),
            xytext=(2, 2),
            textcoords="offset points",
            fontsize=8,
        )
    if critical.sizes.get("critical", 0):
        x = rad_s_to_rpm(critical["critical_speed"].values) / 1e3
        y = critical["critical_frequency"].values
        top.scatter(
            x,
            y,
            s=55,
            marker="D",
            facecolors="gold",
            edgecolors="k",
            zorder=5,
            label="critical speed (table no.)",
        )
        for n, (xi, yi) in enumerate(zip(x, y, strict=True), start=1):
            top.annotate(f"C{n}", (xi, yi), xytext=(4, -9), textcoords="offset points", fontsize=7)


def plot_campbell(
    ds: xr.Dataset,
    *,
    max_frequency: float | None = None,
    orders: Sequence[float] = (1.0,),
    operating_range: tuple[float, float] | None = None,
) -> Figure:
    """Tracked damped natural frequencies versus speed with order lines, critical
    speeds marked, and the damping ratios (stability threshold zeta = 0) beneath.

    Each tracked mode (:func:`turborotor.linear.track_modes`) is one line, coloured
    by its whirl and numbered at its right end (1 = lowest mean frequency); markers
    give the whirl at each speed; unstable points are ringed in red. Each crossing
    of a mode with an order line is a gold diamond ``C1, C2, ...``, numbered as in
    the critical-speed table (:func:`turborotor.linear.critical_speeds`).

    Parameters
    ----------
    ds : xarray.Dataset
        From :func:`turborotor.linear.damped_modes` (tracked here if it is not):
        ``natural_frequency`` (speed, mode; Hz), ``damping_ratio``, ``whirl``,
        ``stable``; coordinates ``speed`` (rpm) and ``speed_rad_s``.
    max_frequency : float, optional
        Top of the frequency axis, Hz (default :func:`frequency_limit`).
    orders : sequence of float
        Order lines (multiples of the shaft speed) to draw and mark crossings of.
    operating_range : (float, float), optional
        For the separation margins of the crossings, rad/s (default: the speeds).

    Returns
    -------
    matplotlib.figure.Figure
    """
    from turborotor.linear import critical_speeds

    ds = _tracked(ds)
    orders = tuple(float(o) for o in orders) or (1.0,)
    f_max = frequency_limit(ds, orders) if max_frequency is None else float(max_frequency)
    critical = critical_speeds(ds, orders, operating_range)
    critical = critical.isel(critical=np.flatnonzero(critical["critical_frequency"].values < f_max))

    fig = new_figure(7.5, 7.5, layout=None)
    # the legend's entries: whirl markers, unstable rings, order lines, crossings
    entries = (len(set(np.asarray(ds["whirl"].values).astype(int).ravel().tolist()))
               + 1 + len(orders) + 1)  # fmt: skip
    axes, _ = fixed_axes(fig, 2, 1, left=0.72, right=0.1, top=0.62,
                         bottom=0.5 + legend_height(-(-entries // 4)), hgap=0.2, sharex=True,
                         height_ratios=(2.2, 1.0))  # fmt: skip
    top, bottom = axes[:, 0]
    shown = _draw_modes(top, bottom, ds, f_max)
    _draw_orders(top, ds, orders, critical)
    top.set_ylim(0.0, f_max)
    if np.max(speed_krpm(ds)) > 0:
        top.set_xlim(0.0, float(np.max(speed_krpm(ds))) * 1.04)
    top.set_ylabel("damped natural frequency, Hz")
    top.grid(alpha=0.25)
    legend_below(fig, *top.get_legend_handles_labels(), ncols=4)
    unstable = np.isfinite(ds["natural_frequency"].values) & ~ds["stable"].values.astype(bool)
    n_unstable = int(np.count_nonzero(unstable[:, shown])) if shown else 0
    top.set_title(
        f"Campbell diagram: {len(shown)} modes below {f_max:,.0f} Hz, "
        f"{n_unstable} unstable (speed, mode) points",
        fontsize=10,
    )
    bottom.axhline(0.0, color="tab:red", lw=1.0, label="stability threshold ζ = 0")
    bottom.axhspan(-10.0, 0.0, color="tab:red", alpha=0.06, lw=0)
    bottom.set_ylabel("damping ratio ζ")
    bottom.set_xlabel("shaft speed, krpm")
    bottom.grid(alpha=0.25)
    zeta = np.asarray(ds["damping_ratio"].values, dtype=float)[:, shown]
    if np.any(np.isfinite(zeta)):
        low, high = float(np.nanmin(zeta)), float(np.nanmax(zeta))
        pad = 0.05 * (high - low) + 1e-3
        bottom.set_ylim(min(low, 0.0) - pad, max(high, 0.0) + pad)
    bottom.legend(fontsize=7, loc="upper right")
    return fig
