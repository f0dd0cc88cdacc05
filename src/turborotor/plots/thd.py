"""Figures of the bearing THD results (:func:`turborotor.bearing.thd.thd_sweep`).

Each function takes the results Dataset and returns a Figure; maps are drawn at
one speed (the nearest to ``speed``, rpm; the highest by default).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from turborotor.plots._common import fixed_axes, new_figure, speed_krpm

if TYPE_CHECKING:
    import xarray as xr
    from matplotlib.figure import Figure

__all__ = [
    "plot_drag_powers",
    "plot_energy_flow_diagram",
    "plot_exit_temperatures",
    "plot_film_maps",
    "plot_flows",
    "plot_heat_flows",
    "plot_ring_temperature_maps",
    "plot_temperatures_vs_speed",
    "plot_thrust_c_min",
    "plot_thrust_pressure",
]

_BEARING_STYLE = {"TB": {"color": "tab:red"}, "CB": {"color": "tab:blue"}}
# TB wide and pale beneath, CB thin with open markers on top: equal curves stay visible
_LINE = {
    "TB": {"lw": 2.8, "alpha": 0.55, "zorder": 2, "markersize": 6},
    "CB": {"lw": 1.1, "alpha": 1.0, "zorder": 3, "markersize": 4, "mfc": "white"},
}
#: where the figures say how theta is measured (the results' convention)
THETA_LABEL = "θ from +x (horizontal) in the direction of rotation →, deg"
#: gravity acts along -y: the static load line
LOAD_LINE_DEG = 270.0


def _at(ds: xr.Dataset, speed: float | None) -> tuple[xr.Dataset, str]:
    """The results at the speed nearest ``speed`` (rpm; the highest if None), and a label."""
    rpm = np.asarray(ds["speed"].values, dtype=float)
    k = int(np.argmax(rpm)) if speed is None else int(np.argmin(np.abs(rpm - speed)))
    return ds.isel(speed=k), f"{rpm[k] / 1e3:.0f} krpm"


def _bearings(ds: xr.Dataset) -> list[str]:
    return [str(b) for b in np.asarray(ds["bearing"].values)]


def _colour(name: str) -> str:
    return _BEARING_STYLE.get(name, {"color": "0.3"})["color"]


def _map(fig, ax, cax, x_edges, y_edges, values, label: str, cmap: str = "inferno", limits=None):
    """A cell map with its colour bar in ``cax``; ``limits`` (vmin, vmax) shared by
    compared maps."""
    vmin, vmax = limits if limits is not None else (None, None)
    mesh = ax.pcolormesh(x_edges, y_edges, values, cmap=cmap, shading="flat", vmin=vmin, vmax=vmax)
    fig.colorbar(mesh, cax=cax, label=label)
    return mesh


def _limits(*arrays) -> tuple[float, float]:
    """One colour range over maps drawn side by side."""
    values = np.concatenate([np.ravel(np.asarray(a, dtype=float)) for a in arrays])
    return float(np.nanmin(values)), float(np.nanmax(values))


def _mark_rotation(ax, *, theta_axis: str = "x") -> None:
    """The load line (-y, gravity) dashed on a theta axis (theta grows with rotation)."""
    style = {"color": "white", "lw": 1.0, "ls": "--"}
    if theta_axis == "x":
        ax.axvline(LOAD_LINE_DEG, **style)
        ax.text(LOAD_LINE_DEG, 0.02, " load (−y)", transform=ax.get_xaxis_transform(),
                color="white", fontsize=6.5, va="bottom")  # fmt: skip
    else:
        ax.axhline(LOAD_LINE_DEG, **style)
        ax.text(0.01, LOAD_LINE_DEG, "load (−y) ", transform=ax.get_yaxis_transform(),
                color="white", fontsize=6.5, va="bottom")  # fmt: skip


def _theta_edges_deg(ds: xr.Dataset, name: str = "theta") -> np.ndarray:
    """Cell edges in degrees of the uniform theta cells ``name`` (film or ring cells)."""
    theta = np.asarray(ds[name].values)
    step = 2.0 * np.pi / theta.size  # uniform cells around the circumference
    return np.degrees(np.concatenate([theta - 0.5 * step, [theta[-1] + 0.5 * step]]))


def plot_ring_temperature_maps(ds: xr.Dataset, speed: float | None = None) -> Figure:
    """Ring bore and outside surface temperatures over theta and z (CB face at z = 0),
    on one colour scale; theta from +x with rotation, the load line (-y) dashed."""
    one, label = _at(ds, speed)
    fig = new_figure(8.0, 6.0, layout=None)
    grid, bars = fixed_axes(fig, 2, 1, left=0.62, right=1.06, top=0.62, bottom=0.5,
                            hgap=0.38, colorbar=(0.3, 0.12), sharex=True)  # fmt: skip
    axes, bars = grid[:, 0], bars[:, 0]
    z_edges = np.asarray(one["z_ring_edge"].values) * 1e3
    # the ring's own theta cells (results written before it had them: the films')
    theta = _theta_edges_deg(one, "theta_ring" if "theta_ring" in one.coords else "theta")
    names = ("ring_bore_temperature_map", "ring_outer_temperature_map")
    limits = _limits(*(one[n].values for n in names))
    for ax, cax, name, title in (
        (axes[0], bars[0], names[0], "ring bore"),
        (axes[1], bars[1], names[1], "ring outside"),
    ):
        _map(fig, ax, cax, z_edges, theta, one[name].values, "temperature, °C", limits=limits)
        ax.set_ylabel("θ from +x, with rotation ↑, deg", fontsize=8)
        ax.set_yticks(np.arange(0, 361, 90))
        _mark_rotation(ax, theta_axis="y")
        ax.set_title(f"{title} temperature, {label}")
        for b in _bearings(one):
            z = _film_edges(one, "inner" if "bore" in name else "outer", b)
            ax.axvspan(z[0], z[-1], ymin=0.0, ymax=0.03, color=_colour(b), label=f"{b} film")
    axes[-1].set_xlabel("z from the CB end face, mm")
    axes[0].legend(loc="upper center", fontsize=8, ncol=2)
    return fig


def _film_edges(one: xr.Dataset, film: str, bearing: str) -> np.ndarray:
    """The film's cell edges in the ring frame, mm (graded grids: the true edges)."""
    name = f"z_{film}_ring_edge"
    if name in one:
        return np.asarray(one[name].sel(bearing=bearing).values) * 1e3
    # results written before the edges were stored: uniform cells about the centres
    z = np.asarray(one[f"z_{film}_ring"].sel(bearing=bearing).values) * 1e3
    dz = z[1] - z[0] if z.size > 1 else 1.0
    return np.concatenate([z - 0.5 * dz, [z[-1] + 0.5 * dz]])


def plot_film_maps(ds: xr.Dataset, speed: float | None = None, film: str = "inner") -> Figure:
    """Pressure and temperature maps of the inner (or outer) film of each bearing.

    The bearings share one colour scale per quantity; theta is measured from +x in
    the direction of rotation (arrow), the load line (-y, gravity) dashed.
    """
    if film not in ("inner", "outer"):
        raise ValueError(f"film must be 'inner' or 'outer', got {film!r}")
    one, label = _at(ds, speed)
    names = _bearings(one)
    fig = new_figure(9.0, 3.2 * len(names), layout=None)
    axes, bars = fixed_axes(fig, len(names), 2, left=0.6, right=1.02, top=0.62, bottom=0.47,
                            wgap=1.45, hgap=0.7, colorbar=(0.28, 0.12))  # fmt: skip
    theta = _theta_edges_deg(one)
    p_lim = _limits(*(one[f"{film}_pressure_map"].sel(bearing=b).values / 1e5 for b in names))
    t_lim = _limits(*(one[f"{film}_temperature_map"].sel(bearing=b).values for b in names))
    for row, cbar, b in zip(axes, bars, names, strict=True):
        sel = one.sel(bearing=b)
        z = _film_edges(one, film, b)
        pressure = sel[f"{film}_pressure_map"].values.T / 1e5
        _map(fig, row[0], cbar[0], theta, z, pressure, "pressure, bar", cmap="viridis",
             limits=p_lim)  # fmt: skip
        temperature = sel[f"{film}_temperature_map"].values.T
        _map(fig, row[1], cbar[1], theta, z, temperature, "temperature, °C", limits=t_lim)
        for ax, what in zip(row, ("pressure", "temperature"), strict=True):
            ax.set_title(f"{b} {film} film {what}, {label}", fontsize=10)
            ax.set_xlabel(THETA_LABEL, fontsize=8)
            ax.set_ylabel("z in the ring, mm")
            ax.set_xticks(np.arange(0, 361, 90))
            _mark_rotation(ax)
    return fig


def plot_thrust_pressure(
    ds: xr.Dataset, speed: float | None = None, *, taper_fraction: float | None = None
) -> Figure:
    """Pressure over one thrust pad of each face (polar, leading edge at theta = 0).

    The runner moves from the leading edge (theta = 0) towards the trailing edge
    (arrow); ``taper_fraction`` (beta_T / beta), if given, draws the end of the
    taper, where the flat land begins. The faces share one colour scale.
    """
    one, label = _at(ds, speed)
    names = _bearings(one)
    fig = new_figure(4.4 * len(names), 4.9, layout=None)
    axes, bars = fixed_axes(fig, 1, len(names), left=0.1, right=1.33, top=1.15, bottom=0.7,
                            wgap=1.42, colorbar=(0.5, 0.15), projection="polar")  # fmt: skip
    r = np.asarray(one["r_pad"].values) * 1e3
    theta = np.asarray(one["theta_pad"].values)
    limits = _limits(*(one["thrust_pressure_map"].sel(bearing=b).values / 1e6 for b in names))
    for k, b in enumerate(names):
        ax = axes[0, k]
        p = one["thrust_pressure_map"].sel(bearing=b).values / 1e6
        mesh = ax.pcolormesh(
            theta, r, p, cmap="viridis", shading="gouraud", vmin=limits[0], vmax=limits[1]
        )
        fig.colorbar(mesh, cax=bars[0, k], label="pressure, MPa")
        ax.set_thetalim(0.0, float(theta[-1]))
        ax.set_rorigin(0.0)
        ax.set_rlim(0.0, float(r[-1]))
        ax.set_xlabel("radius r, mm", fontsize=8, labelpad=10)
        if taper_fraction is not None:
            edge = taper_fraction * float(theta[-1])
            ax.plot([edge, edge], [r[0], r[-1]], color="white", ls="--", lw=1.0)
            ax.text(edge, r[-1] * 1.04, "taper | land", fontsize=7, ha="center",
                    rotation=np.degrees(edge) - 90)  # fmt: skip
        arc = np.linspace(0.1, 0.9, 20) * float(theta[-1])
        ax.plot(arc, np.full_like(arc, 1.12 * r[-1]), color="k", lw=0.9, clip_on=False)
        ax.annotate(
            "", xy=(arc[-1], 1.12 * r[-1]), xytext=(arc[-3], 1.12 * r[-1]),
            arrowprops={"arrowstyle": "-|>", "lw": 0.9}, annotation_clip=False,
        )  # fmt: skip
        ax.text(arc[10], 1.2 * r[-1], "runner motion", fontsize=7, ha="center")
        c_min = float(one["thrust_c_min"].sel(bearing=b)) * 1e6
        ax.set_title(
            f"{b} thrust pad, {label}: C_MIN = {c_min:.2f} µm\nθ from the leading edge, deg",
            fontsize=9,
            pad=24,  # above the arrow of the runner's motion
        )
    return fig


def _draw_series(ax, ds: xr.Dataset, series, scale: float = 1.0) -> None:
    x = speed_krpm(ds)
    for name, style, text in series:
        if name not in ds:
            continue
        drawn: dict[str, np.ndarray] = {}
        for b in _bearings(ds):
            y = np.asarray(ds[name].sel(bearing=b).values) * scale
            same = [a for a, v in drawn.items() if np.allclose(v, y, rtol=1e-9, equal_nan=True)]
            note = f" (= {same[0]})" if same else ""
            ax.plot(x, y, style, color=_colour(b), label=f"{b} {text}{note}", **_LINE.get(b, {}))
            drawn[b] = y
    ax.set_xlabel("shaft speed, krpm")
    ax.grid(alpha=0.3)


def _one_axes(width: float, height: float, *, right: float = 0.18):
    """A Figure with one axes, margins for its tick labels, labels and title."""
    fig = new_figure(width, height, layout=None)
    axes, _ = fixed_axes(fig, left=0.72, right=right, top=0.62, bottom=0.5)
    return fig, axes[0, 0]


def _versus_speed(ds: xr.Dataset, series, ylabel: str, title: str, scale: float = 1.0):
    fig, ax = _one_axes(7.5, 4.5)
    _draw_series(ax, ds, series, scale)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.legend(fontsize=8, ncol=2)
    return fig


def plot_temperatures_vs_speed(ds: xr.Dataset) -> Figure:
    """Average (solid) and maximum (dashed) temperatures versus speed: films, then ring."""
    fig = new_figure(11.0, 5.0, layout=None)
    axes = fixed_axes(fig, 1, 2, left=0.7, right=0.18, top=0.62, bottom=0.5, wgap=0.85)[0][0]
    films = [
        ("inner_temperature_mean", "-o", "inner film mean"),
        ("inner_temperature_max", "--o", "inner film max"),
        ("outer_temperature_mean", "-v", "outer film mean"),
        ("outer_temperature_max", "--v", "outer film max"),
        ("thrust_temperature_mean", "-x", "thrust film"),
    ]
    ring = [
        ("ring_bore_temperature_mean", "-s", "bore mean"),
        ("ring_bore_temperature_max", "--s", "bore max"),
        ("ring_outer_temperature_mean", "-^", "outside mean"),
        ("ring_outer_temperature_max", "--^", "outside max"),
    ]
    for ax, series, title in (
        (axes[0], films, "films"),
        (axes[1], ring, "ring surfaces under the films"),
    ):
        _draw_series(ax, ds, series)
        ax.set_ylabel("temperature, °C")
        ax.set_title(f"Temperatures of the {title}", fontsize=10)
        ax.legend(fontsize=7, ncol=2)
    return fig


def plot_exit_temperatures(ds: xr.Dataset) -> Figure:
    """Mixing temperatures of the oil leaving the inner, outer and thrust films."""
    series = [
        ("inner_exit_temperature", "-o", "inner film exit"),
        ("inner_exit_temperature_thrust_side", ":o", "inner film exit, thrust side"),
        ("outer_exit_temperature", "-v", "outer film exit"),
        ("thrust_exit_temperature", "-x", "thrust film exit"),
    ]
    return _versus_speed(ds, series, "temperature, °C", "Exit temperatures")


def plot_flows(ds: xr.Dataset) -> Figure:
    """Oil flows through the inner, outer and thrust films (L/min)."""
    series = [
        ("flow_inner", "-o", "inner film"),
        ("flow_outer", "-v", "outer film"),
        ("flow_thrust", "-x", "thrust pads (fresh oil)"),
    ]
    fig = _versus_speed(ds, series, "flow, L/min", "Oil flows", scale=6e4)
    fig.axes[0].set_yscale("log")
    return fig


def plot_drag_powers(ds: xr.Dataset) -> Figure:
    """Drag power of the inner, outer and thrust films versus speed."""
    series = [
        ("drag_power_inner", "-o", "inner film"),
        ("drag_power_outer", "-v", "outer film"),
        ("drag_power_thrust", "-x", "thrust pads"),
    ]
    return _versus_speed(ds, series, "drag power, W", "Drag power losses")


def plot_heat_flows(ds: xr.Dataset) -> Figure:
    """Every heat path of each bearing section versus speed (one panel per bearing)."""
    names = _bearings(ds)
    fig = new_figure(7.5, 3.6 * len(names), layout=None)
    grid, _ = fixed_axes(fig, len(names), 1, left=0.72, right=0.18, top=0.62, bottom=0.5,
                         hgap=0.38, sharex=True)  # fmt: skip
    axes = grid[:, 0]
    x = speed_krpm(ds)
    paths = [str(p) for p in np.asarray(ds["path"].values)]
    from matplotlib import colormaps

    cmap = colormaps["tab20"]
    for ax, b in zip(axes, names, strict=True):
        share = ds["heat_share"].sel(bearing=b)
        total = ds["total_energy_flow"].sel(bearing=b)
        for k, path in enumerate(paths):
            ax.plot(
                x,
                share.sel(path=path).values * total.values,
                "-o",
                markersize=3,
                color=cmap(k),
                label=path.replace("_", " "),
            )
        ax.set_ylabel("heat flow, W")
        ax.set_title(f"{b} section heat flows", fontsize=10)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7, ncol=3)
    axes[-1].set_xlabel("shaft speed, krpm")
    return fig


def plot_thrust_c_min(ds: xr.Dataset) -> Figure:
    """Thrust land film C_MIN (left axis) and thrust load (right axis) versus speed."""
    fig, ax = _one_axes(7.5, 4.5, right=0.62)
    twin = ax.twinx()
    x = speed_krpm(ds)
    loads: dict[str, np.ndarray] = {}
    for b in _bearings(ds):
        style = _LINE.get(b, {})
        load = np.asarray(ds["thrust_load"].sel(bearing=b).values)
        same = [a for a, v in loads.items() if np.allclose(v, load, rtol=1e-9)]
        loads[b] = load
        ax.plot(
            x,
            ds["thrust_c_min"].sel(bearing=b).values * 1e6,
            "-o",
            color=_colour(b),
            label=f"{b} C_MIN",
            **style,
        )
        twin.plot(
            x,
            load,
            "--s",
            color=_colour(b),
            label=f"{b} load" + (f" (= {same[0]})" if same else ""),
            **style,
        )
    ax.set_xlabel("shaft speed, krpm")
    ax.set_ylabel("C_MIN, µm")
    twin.set_ylabel("thrust load, N")
    ax.set_title("Thrust minimum film and load")
    ax.grid(alpha=0.3)
    lines = ax.get_legend_handles_labels()
    more = twin.get_legend_handles_labels()
    ax.legend(lines[0] + more[0], lines[1] + more[1], fontsize=8, loc="upper center")
    return fig


# node positions of the energy-flow diagram, axes coordinates
_NODES = {
    "shaft": (0.12, 0.88),
    "inner film": (0.36, 0.66),
    "thrust film": (0.76, 0.88),
    "ring": (0.56, 0.44),
    "outer film": (0.36, 0.22),
    "casing": (0.12, 0.05),
    "main body": (0.90, 0.44),
    "bath": (0.90, 0.26),
    "oil out": (0.86, 0.05),
}
# heat paths between nodes
_EDGES = (
    ("shaft_to_inner", "shaft", "inner film"),
    ("shaft_to_thrust", "shaft", "thrust film"),
    ("inner_to_ring", "inner film", "ring"),
    ("thrust_to_ring", "thrust film", "ring"),
    ("ring_to_outer", "ring", "outer film"),
    ("outer_to_casing", "outer film", "casing"),
    ("ring_to_main_body", "ring", "main body"),
    ("ring_to_bath", "ring", "bath"),
)
# the drag power of each film, drawn from a source box beside it
_DRAG = {"drag_inner": "inner film", "drag_outer": "outer film", "drag_thrust": "thrust film"}
_DRAG_FROM = {"inner film": (0.10, 0.55), "outer film": (0.10, 0.34), "thrust film": (0.52, 0.97)}
# the oil leaves the three films and mixes: collected at this point, then out
_OIL_JOIN = (0.62, 0.13)
_BOX = {"boxstyle": "round", "fc": "0.93", "ec": "0.5"}


def _arrow(ax, start, end, share: float, text: str, colour: str) -> None:
    from matplotlib.patches import FancyArrowPatch

    width = 0.6 + 7.0 * abs(share)
    ax.add_patch(
        FancyArrowPatch(
            start,
            end,
            arrowstyle="-|>,head_length=0.45,head_width=0.25",
            mutation_scale=9 + 1.6 * width,
            lw=width,
            color=colour,
            alpha=0.75,
            shrinkA=12,
            shrinkB=14,
            zorder=2,
        )
    )
    mid = (0.5 * (start[0] + end[0]), 0.5 * (start[1] + end[1]))
    ax.text(
        *mid,
        text,
        fontsize=6.5,
        ha="center",
        va="center",
        color="0.1",
        zorder=4,
        bbox={"boxstyle": "round,pad=0.1", "fc": "white", "ec": "none", "alpha": 0.8},
    )


def _watts(share: float, total: float) -> str:
    return f"{abs(share) * total:.1f} W ({100 * abs(share):.0f} %)"


def _diagram(ax, shares: dict[str, float], total: float, title: str) -> None:
    ax.set_axis_off()
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1)
    ax.set_title(title, fontsize=10)
    for name, (x, y) in _NODES.items():
        ax.text(x, y, name, ha="center", va="center", fontsize=8, bbox=_BOX, zorder=3)
    for path, a, b in _EDGES:
        share = shares[path]
        if np.isfinite(share) and abs(share) >= 5e-4:
            start, end = (_NODES[a], _NODES[b]) if share > 0 else (_NODES[b], _NODES[a])
            _arrow(ax, start, end, share, _watts(share, total), "tab:orange")
    for path, film in _DRAG.items():
        share = shares[path]
        if np.isfinite(share) and share >= 5e-4:
            source = _DRAG_FROM[film]
            ax.text(*source, "drag", ha="center", va="center", fontsize=7, color="tab:red",
                    bbox={**_BOX, "ec": "tab:red"}, zorder=3)  # fmt: skip
            _arrow(ax, source, _NODES[film], share, _watts(share, total), "tab:red")
    share = shares["carried_by_oil"]
    if np.isfinite(share):
        # every film's exit oil joins one stream: thin lines into the joint, one arrow out
        for film in ("inner film", "outer film", "thrust film"):
            x, y = _NODES[film]
            ax.plot([x, _OIL_JOIN[0]], [y, _OIL_JOIN[1]], color="tab:blue", lw=0.7,
                    ls=":", zorder=1)  # fmt: skip
        ax.plot(*_OIL_JOIN, "o", color="tab:blue", ms=4, zorder=3)
        _arrow(ax, _OIL_JOIN, _NODES["oil out"], share, _watts(share, total), "tab:blue")


def plot_energy_flow_diagram(ds: xr.Dataset, speeds: tuple[float, float] | None = None) -> Figure:
    """Each heat path of the energy flow in watts and in percent, at a low and a high speed.

    Arrow widths are proportional to the share (drag power plus heat from the
    shaft is 100 %), per bearing section; the drag power of each film enters from
    a "drag" box, and the oil leaving the three films joins one stream ("oil
    out"). ``speeds`` in rpm (default: the lowest and the highest of the sweep).
    """
    rpm = np.asarray(ds["speed"].values, dtype=float)
    chosen = (rpm.min(), rpm.max()) if speeds is None else speeds
    names = _bearings(ds)
    fig = new_figure(10.0, 4.6 * len(names), layout=None)
    axes, _ = fixed_axes(fig, len(names), 2, left=0.05, right=0.05, top=0.62, bottom=0.05,
                         wgap=0.1, hgap=0.3)  # fmt: skip
    paths = [str(p) for p in np.asarray(ds["path"].values)]
    for col, target in enumerate(chosen):
        one, label = _at(ds, target)
        for row, b in enumerate(names):
            values = np.asarray(one["heat_share"].sel(bearing=b).values)
            total = float(one["total_energy_flow"].sel(bearing=b))
            shares = dict(zip(paths, values, strict=True))
            _diagram(axes[row, col], shares, total, f"{b}, {label}: total {total:.1f} W = 100 %")
    return fig
