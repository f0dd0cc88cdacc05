"""Figures of a study (``study.nc``): the variants side by side.

Each function takes the combined Dataset of :func:`turborotor.study.assemble` and
returns a Figure (or None where the study lacks the stage it draws);
:func:`study_figures` gives them all by file stem.

==========================  ==============================================================
function                    figure
==========================  ==============================================================
``plot_bearing_comparison``  side flow, drag power, heat carried by the oil vs speed
``plot_mode_comparison``     first forward mode: frequency and damping ratio vs speed
``plot_response_comparison`` imbalance response at the allowed station, with its limit
``plot_transient_comparison`` total motion (with the limit), 1X and SSV amplitudes, SSV
                             frequency with the forward-mode frequencies, vs speed
``plot_waterfalls``          the waterfall of every variant, side by side
``plot_summary_changes``     the summary table's changes against the base, in percent
``plot_monte_carlo``         distributions of the metrics, rank-correlation sensitivities
==========================  ==============================================================
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from turborotor.plots._common import new_figure
from turborotor.units import rad_s_to_hz, rpm_to_rad_s

if TYPE_CHECKING:
    import xarray as xr
    from matplotlib.figure import Figure

__all__ = [
    "plot_bearing_comparison",
    "plot_mode_comparison",
    "plot_monte_carlo",
    "plot_response_comparison",
    "plot_summary_changes",
    "plot_transient_comparison",
    "plot_waterfalls",
    "study_figures",
]

#: above this many variants (a Monte Carlo set) the line figures draw them thin and grey
_MANY = 20


def _variants(ds: xr.Dataset, skip_group: str | None = None) -> list[str]:
    names = [str(v) for v in ds["variant"].values]
    if skip_group:
        groups = [str(g) for g in ds["group"].values]
        names = [n for n, g in zip(names, groups, strict=True) if g != skip_group or n == "base"]
    return names


def _style(name: str, k: int, n: int) -> dict:
    if name == "base":
        return {"color": "black", "lw": 2.0, "zorder": 5, "label": name}
    if n > _MANY:
        return {"color": "0.6", "lw": 0.7, "label": None}
    from matplotlib import colormaps

    return {"color": colormaps["tab20"](k % 20), "lw": 1.2, "label": name}


def _lines(ax, ds: xr.Dataset, var: str, dim: str, scale: float = 1.0, names=None) -> None:
    names = names or _variants(ds)
    x = ds[dim].values / 1e3
    for k, name in enumerate(names):
        y = np.asarray(ds[var].sel(variant=name).values, dtype=float) * scale
        if np.isfinite(y).any():
            ax.plot(x, y, marker=".", **_style(name, k, len(names)))
    ax.set_xlabel("shaft speed (krpm)")
    ax.grid(alpha=0.3)


def _bars(ax, ds: xr.Dataset, var: str, scale: float = 1.0) -> None:
    """One bar per variant (a quantity at a single speed), the base's in black."""
    names = _variants(ds)
    values = [float(np.squeeze(ds[var].sel(variant=n).values)) * scale for n in names]
    colours = ["black" if n == "base" else f"C{k % 10}" for k, n in enumerate(names)]
    ax.bar(range(len(names)), values, color=colours)
    ax.set_xticks(range(len(names)), names, rotation=60, ha="right", fontsize="small")
    ax.grid(alpha=0.3, axis="y")


def _legend(fig, ax) -> None:
    handles, labels = ax.get_legend_handles_labels()
    if handles:
        fig.legend(handles, labels, loc="outside right upper", fontsize="small")


def plot_bearing_comparison(ds: xr.Dataset) -> Figure | None:
    """Side flow, drag power and heat carried by the oil (both bearings) per variant."""
    if "thd_flow_inner" not in ds:
        return None
    fig = new_figure(11, 3.8)
    axes = fig.subplots(1, 3)
    flow = ds["thd_flow_inner"].sum("bearing", min_count=1)
    if "thd_flow_outer" in ds:
        flow = flow + ds["thd_flow_outer"].sum("bearing", min_count=1)
    drag = sum(
        ds[v].sum("bearing", min_count=1)
        for v in ("thd_drag_power_inner", "thd_drag_power_outer", "thd_drag_power_thrust")
        if v in ds
    )
    parts = {"flow": flow, "drag": drag}
    if "thd_heat_carried_by_oil" in ds:
        parts["heat"] = ds["thd_heat_carried_by_oil"].sum("bearing", min_count=1)
    view = ds.assign({f"_{k}": v for k, v in parts.items()})
    labels = {"flow": ("oil flow (L/min)", 6e4), "drag": ("drag power (W)", 1.0),
              "heat": ("heat carried by the oil (W)", 1.0)}  # fmt: skip
    one_speed = ds.sizes["thd_speed"] == 1
    for ax, key in zip(axes, ("flow", "drag", "heat"), strict=True):
        if key not in parts:
            ax.set_visible(False)
            continue
        if one_speed:
            _bars(ax, view, f"_{key}", labels[key][1])
        else:
            _lines(ax, view, f"_{key}", "thd_speed", labels[key][1])
        ax.set_ylabel(labels[key][0])
    at = f" at {float(ds['thd_speed'][0]) / 1e3:g} krpm" if one_speed else ""
    fig.suptitle(f"Bearing consequences per variant{at} (both bearings; drag: films and thrust)")
    if not one_speed:
        _legend(fig, axes[0])
    return fig


def plot_mode_comparison(ds: xr.Dataset) -> Figure | None:
    """Frequency and damping ratio of the first forward mode versus speed, per variant."""
    if "forward_frequency" not in ds:
        return None
    fig = new_figure(9, 3.8)
    ax_f, ax_d = fig.subplots(1, 2)
    view = ds.assign(
        _f=ds["forward_frequency"].isel(forward_mode=0),
        _d=ds["forward_damping_ratio"].isel(forward_mode=0),
    )
    _lines(ax_f, view, "_f", "campbell_speed")
    ax_f.set_ylabel("first forward mode (Hz)")
    _lines(ax_d, view, "_d", "campbell_speed")
    ax_d.set_ylabel("its damping ratio")
    ax_d.axhline(0.0, color="red", lw=0.8)
    _legend(fig, ax_f)
    return fig


def plot_response_comparison(ds: xr.Dataset) -> Figure | None:
    """Imbalance response at the allowed station versus speed, with the allowed limit."""
    if "unbalance_amplitude" not in ds:
        return None
    fig = new_figure(8, 4.2)
    ax = fig.subplots()
    _lines(ax, ds, "unbalance_amplitude", "unbalance_speed", 1e6)
    limit = ds["unbalance_amplitude"].attrs.get("allowed_amplitude", np.nan)
    if np.isfinite(limit):
        ax.axhline(limit * 1e6, color="red", ls="--", label="allowed")
    ax.set_yscale("log")
    ax.set_ylabel(f"0-pk amplitude (um), {ds['unbalance_amplitude'].attrs.get('station', '')}")
    _legend(fig, ax)
    return fig


def plot_transient_comparison(ds: xr.Dataset) -> Figure | None:
    """Total motion, 1X and SSV amplitudes and the SSV frequency versus speed, per variant."""
    if "transient_total_motion" not in ds:
        return None
    fig = new_figure(11, 7)
    axes = fig.subplots(2, 2).ravel()
    panels = (
        ("transient_total_motion", "total motion (um)"),
        ("transient_amp_1x", "1X amplitude (um)"),
        ("transient_amp_ssv", "SSV amplitude (um)"),
    )
    for ax, (var, label) in zip(axes[:3], panels, strict=True):
        if var in ds:
            _lines(ax, ds, var, "transient_speed", 1e6)
        ax.set_ylabel(label)
    limit = ds["transient_total_motion"].attrs.get("allowed_amplitude", np.nan)
    if np.isfinite(limit):
        axes[0].axhline(limit * 1e6, color="red", ls="--", label="allowed")
        axes[0].set_yscale("log")
    _lines(axes[3], ds, "transient_freq_ssv", "transient_speed")
    krpm = ds["transient_speed"].values / 1e3
    shaft = rad_s_to_hz(rpm_to_rad_s(ds["transient_speed"].values))
    axes[3].plot(krpm, shaft, color="0.3", ls="--", lw=0.8, label="1X")
    if "transient_forward_mode_frequency" in ds:
        base = ds["transient_forward_mode_frequency"].sel(variant="base")
        for m in range(base.sizes.get("mode", 0)):
            axes[3].plot(krpm, base.isel(mode=m), color="0.5", ls=":")
    axes[3].set_ylim(0.0, 1.1 * float(np.max(shaft)))
    axes[3].set_ylabel("SSV frequency (Hz); 1X dashed, base forward modes dotted")
    _legend(fig, axes[0])
    return fig


def plot_waterfalls(ds: xr.Dataset, max_variants: int = 9) -> Figure | None:
    """The waterfall (amplitude over frequency and speed) of each variant, side by side."""
    if "waterfall" not in ds:
        return None
    names = _variants(ds)[:max_variants]
    cols = min(3, len(names))
    rows = int(np.ceil(len(names) / cols))
    fig = new_figure(4 * cols, 3.2 * rows)
    axes = np.atleast_1d(fig.subplots(rows, cols, sharex=True, sharey=True)).ravel()
    f = ds["frequency"].values
    top = float(np.nanmax(ds["waterfall"].values)) or 1.0
    for ax, name in zip(axes, names, strict=False):
        w = ds["waterfall"].sel(variant=name).values
        speed = ds["transient_speed"].values / 1e3
        mesh = ax.pcolormesh(
            f, speed, w * 1e6, shading="auto", vmin=0.0, vmax=top * 1e6, cmap="viridis"
        )
        ax.set_title(name, fontsize="small")
    for ax in axes[len(names) :]:
        ax.set_visible(False)
    shaft = rad_s_to_hz(rpm_to_rad_s(float(np.max(ds["transient_speed"].values))))
    axes[0].set_xlim(0.0, min(1.5 * shaft, float(f[-1])))
    fig.supxlabel("frequency (Hz)")
    fig.supylabel("shaft speed (krpm)")
    fig.colorbar(mesh, ax=axes.tolist(), label="0-pk amplitude (um)")
    return fig


def plot_summary_changes(ds: xr.Dataset, max_variants: int = 40) -> Figure | None:
    """The summary table's changes against the base (percent), variants by metrics."""
    if "summary_change" not in ds:
        return None
    names = _variants(ds)[:max_variants]
    change = ds["summary_change"].sel(variant=names).values
    metrics = [str(m) for m in ds["metric"].values]
    fig = new_figure(1.1 * len(metrics) + 3, 0.32 * len(names) + 2)
    ax = fig.subplots()
    lim = float(np.nanmax(np.abs(change))) if np.isfinite(change).any() else 1.0
    image = ax.imshow(change, cmap="coolwarm", vmin=-lim, vmax=lim, aspect="auto")
    for (i, j), value in np.ndenumerate(change):
        if np.isfinite(value):
            ax.text(j, i, f"{value:+.1f}", ha="center", va="center", fontsize="x-small")
    ax.set_xticks(range(len(metrics)), metrics, rotation=40, ha="right", fontsize="small")
    ax.set_yticks(range(len(names)), names, fontsize="small")
    fig.colorbar(image, ax=ax, label="change against base (%)")
    return fig


def plot_monte_carlo(ds: xr.Dataset) -> Figure | None:
    """Histograms of the metrics over the Monte Carlo cases, and their sensitivities."""
    if "sensitivity" not in ds:
        return None
    group = ds.attrs.get("monte_carlo_group", "")
    pick = ds["group"].values == group
    metrics = [str(m) for m in ds["metric"].values]
    fig = new_figure(3.2 * len(metrics), 6)
    axes = fig.subplots(2, len(metrics), squeeze=False)
    inputs = [str(i).removeprefix("field__") for i in ds["input"].values]
    for j, metric in enumerate(metrics):
        values = ds["summary_value"].values[pick, j]
        axes[0, j].hist(values[np.isfinite(values)], bins="auto", color="C0")
        base = float(ds["summary_value"].sel(variant="base", metric=metric))
        axes[0, j].axvline(base, color="black", lw=1.5)
        axes[0, j].set_title(f"{metric} ({ds['metric_units'].values[j]})", fontsize="small")
        rho = ds["sensitivity"].values[j]
        low, high = ds["sensitivity_low"].values[j], ds["sensitivity_high"].values[j]
        y = np.arange(len(inputs))
        axes[1, j].errorbar(rho, y, xerr=[rho - low, high - rho], fmt="o", capsize=3)
        axes[1, j].axvline(0.0, color="0.5", lw=0.8)
        axes[1, j].set_xlim(-1.05, 1.05)
        axes[1, j].set_yticks(y, inputs if j == 0 else [""] * len(inputs), fontsize="x-small")
    axes[1, 0].set_xlabel("Spearman rank correlation, 95 % interval")
    fig.suptitle(f"Monte Carlo '{group}': {int(pick.sum())} samples (base: black line)")
    return fig


def study_figures(ds: xr.Dataset) -> dict[str, Figure]:
    """Every figure the study's results allow, by file stem (``study_*``)."""
    drawn = {
        "study_bearings": plot_bearing_comparison(ds),
        "study_modes": plot_mode_comparison(ds),
        "study_unbalance": plot_response_comparison(ds),
        "study_transient": plot_transient_comparison(ds),
        "study_waterfalls": plot_waterfalls(ds),
        "study_changes": plot_summary_changes(ds),
        "study_monte_carlo": plot_monte_carlo(ds),
    }
    return {k: v for k, v in drawn.items() if v is not None}
