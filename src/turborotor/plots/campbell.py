"""The Campbell diagram with the damping ratios beneath."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from turborotor.plots._common import new_figure, speed_hz, speed_krpm

if TYPE_CHECKING:
    import xarray as xr
    from matplotlib.figure import Figure

__all__ = ["plot_campbell"]

_STYLE = {
    1: {"marker": "^", "color": "tab:blue", "label": "forward whirl"},
    -1: {"marker": "v", "color": "tab:green", "label": "backward whirl"},
    0: {"marker": "s", "color": "0.4", "label": "planar"},
}


def _scatter_by_whirl(ax, x: np.ndarray, y: np.ndarray, whirl: np.ndarray, unstable) -> None:
    for sense, style in _STYLE.items():
        pick = (whirl == sense) & np.isfinite(y)
        if np.any(pick):
            ax.scatter(
                x[pick],
                y[pick],
                s=14,
                marker=style["marker"],
                color=style["color"],
                label=style["label"],
                zorder=3,
            )
    if np.any(unstable):
        ax.scatter(
            x[unstable],
            y[unstable],
            s=60,
            facecolors="none",
            edgecolors="tab:red",
            linewidths=1.3,
            label="unstable (ζ < 0)",
            zorder=4,
        )


def plot_campbell(ds: xr.Dataset, *, max_frequency: float | None = None) -> Figure:
    """Damped natural frequencies versus speed (with the 1X line), damping ratio beneath.

    Forward and backward whirling modes have their own markers; unstable modes
    (``stable`` false) are ringed in red. Points of one mode index are joined by a
    faint line (modes are sorted by frequency at each speed, so a line may jump
    where two modes cross).

    Parameters
    ----------
    ds : xarray.Dataset
        From :func:`turborotor.linear.damped_modes`: ``natural_frequency`` (speed,
        mode; Hz), ``damping_ratio``, ``whirl``, ``stable``; coordinate
        ``speed`` (rpm) or ``speed_rad_s``.
    max_frequency : float, optional
        Upper limit of the frequency axis, Hz.

    Returns
    -------
    matplotlib.figure.Figure
    """
    krpm = speed_krpm(ds)
    freq = np.asarray(ds["natural_frequency"].values, dtype=float)
    zeta = np.asarray(ds["damping_ratio"].values, dtype=float)
    whirl = np.asarray(ds["whirl"].values).astype(int)
    found = np.isfinite(freq)
    unstable = found & ~np.asarray(ds["stable"].values, dtype=bool)
    x = np.broadcast_to(krpm[:, None], freq.shape)

    fig = new_figure(7.5, 7.0)
    top, bottom = fig.subplots(2, 1, sharex=True, height_ratios=[2.0, 1.0])
    for mode in range(freq.shape[1]):
        top.plot(krpm, freq[:, mode], color="0.8", lw=0.8, zorder=1)
        bottom.plot(krpm, zeta[:, mode], color="0.8", lw=0.8, zorder=1)
    _scatter_by_whirl(top, x, freq, whirl, unstable)
    _scatter_by_whirl(bottom, x, zeta, whirl, unstable)
    top.plot(krpm, speed_hz(ds), "k--", lw=1.0, label="1X (shaft speed)")
    top.set_ylabel("damped natural frequency, Hz")
    if max_frequency is None:
        max_frequency = 1.05 * float(np.nanmax(freq)) if np.any(found) else 1.0
    top.set_ylim(0.0, max_frequency)
    top.legend(fontsize=8, loc="best", framealpha=0.9)
    n_unstable = int(np.count_nonzero(unstable))
    top.set_title(
        f"Campbell diagram ({n_unstable} unstable of {int(found.sum())} points)", fontsize=10
    )
    bottom.axhline(0.0, color="tab:red", lw=0.8)
    bottom.set_ylabel("damping ratio ζ")
    bottom.set_xlabel("shaft speed, krpm")
    if np.any(found):
        low, high = np.nanmin(zeta), np.nanmax(zeta)
        pad = 0.05 * (high - low) + 1e-3
        bottom.set_ylim(min(low, 0.0) - pad, high + pad)
    return fig
