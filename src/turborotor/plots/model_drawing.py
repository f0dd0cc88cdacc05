"""A schematic drawing of the rotor model: elements, disks, ring and connections."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from turborotor.model import Body, ConnectionKind, RotorSystem, Turbocharger
from turborotor.plots._common import fixed_axes, legend_below, legend_height, new_figure

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = ["draw_model"]

_MM = 1e3
_FILM_COLOURS = {
    ConnectionKind.INNER_FILM: "tab:red",
    ConnectionKind.OUTER_FILM: "tab:green",
    ConnectionKind.SPRING: "0.3",
}
_NAMES = {
    ConnectionKind.INNER_FILM: "inner film",
    ConnectionKind.OUTER_FILM: "outer film",
    ConnectionKind.SPRING: "spring",
}


def _spring(ax, z: float, y_top: float, y_bottom: float, colour: str) -> None:
    """A zigzag spring from ``y_top`` down to ``y_bottom`` at axial position ``z`` (mm)."""
    n = 6
    y = np.linspace(y_top, y_bottom, 2 * n + 3)
    width = 0.012 * np.diff(ax.get_xlim())[0]
    offsets = np.zeros_like(y)
    offsets[2:-2] = width * np.where(np.arange(2 * n - 1) % 2 == 0, 1.0, -1.0)
    ax.plot(z + offsets, y, color=colour, lw=1.0, zorder=4)


def _draw_body(
    ax, body: Body, y0: float, colour: str, labels_at: float, names: dict[int, str]
) -> None:
    """Elements as rectangles of their diameters (centred on ``y0``), disks, stations."""
    from matplotlib.patches import Rectangle

    z = body.positions * _MM
    for k, element in enumerate(body.elements):
        r_out, r_in = element.outer_diameter / 2 * _MM, element.inner_diameter / 2 * _MM
        light = element.density is not None and element.density < 0.5 * element.material.density
        style = {"facecolor": colour, "edgecolor": "k", "lw": 0.6, "alpha": 0.35 if light else 0.8}
        for sign in (1, -1):
            lower = y0 + r_in if sign > 0 else y0 - r_out
            ax.add_patch(Rectangle((z[k], lower), z[k + 1] - z[k], r_out - r_in, **style))
    if any(e.inner_diameter > 0 for e in body.elements):
        # a hollow body: its bore pale and one outline round it, so it reads as one part
        for k, element in enumerate(body.elements):
            r_in = element.inner_diameter / 2 * _MM
            ax.add_patch(
                Rectangle(
                    (z[k], y0 - r_in), z[k + 1] - z[k], 2 * r_in, facecolor=colour, alpha=0.12,
                    lw=0,
                )
            )  # fmt: skip
        outline = np.array([e.outer_diameter for e in body.elements]) / 2 * _MM
        zz = np.repeat(z, 2)[1:-1]
        rr = np.repeat(outline, 2)
        ax.plot(np.r_[zz, zz[::-1], zz[0]], y0 + np.r_[rr, -rr[::-1], rr[0]], color="k", lw=1.0)
    r_max = max(e.outer_diameter for e in body.elements) / 2 * _MM
    for disk in body.disks:
        half = 2.2 * r_max if disk.polar_inertia > 0 else 1.4 * r_max
        width = 0.012 * (z[-1] - z[0])
        ax.add_patch(
            Rectangle(
                (z[disk.station] - width / 2, y0 - half),
                width,
                2 * half,
                facecolor="0.25",
                edgecolor="k",
                zorder=3,
            )
        )
        if disk.name:
            ax.text(
                z[disk.station], y0 + half * 1.05, disk.name, ha="center", va="bottom", fontsize=7
            )
    # labels at least 3 % of the axis apart, so that short elements stay readable
    min_gap = 0.03 * np.diff(ax.get_xlim())[0]
    box = {"facecolor": "white", "edgecolor": "none", "pad": 0.4, "alpha": 0.85}
    last = -np.inf
    for station in range(body.n_stations):
        if z[station] - last < min_gap and station not in names:
            continue
        last = z[station]
        named = station in names
        ax.text(
            z[station],
            labels_at,
            str(station),
            ha="center",
            va="center",
            fontsize=6.5,
            bbox=box,
            fontweight="bold" if named else "normal",
        )


def _connection_ends(system: RotorSystem, offsets: dict[str, float], ground: float):
    """(z, y_top, y_bottom, colour) of each connection, in mm."""
    out = []
    for conn in system.connections:
        body_a = system.bodies[conn.a.body]
        z = body_a.positions[conn.a.station] * _MM
        radius_a = body_a.elements[min(conn.a.station, len(body_a.elements) - 1)].outer_diameter
        y_top = offsets[conn.a.body] - radius_a / 2 * _MM
        if conn.b is None:
            y_bottom = ground
        else:
            body_b = system.bodies[conn.b.body]
            k = min(conn.b.station, len(body_b.elements) - 1)
            y_bottom = offsets[conn.b.body] + body_b.elements[k].outer_diameter / 2 * _MM
            if y_bottom > y_top:  # b drawn above a: spring from b's underside to a's top
                y_top, y_bottom = y_bottom, y_top
        out.append((z, y_top, y_bottom, _FILM_COLOURS[conn.kind]))
    return out


def _names_of(station_names, body: Body) -> dict[int, str]:
    return {st: label for (b, st), label in (station_names or {}).items() if b == body.name}


def _draw_station_names(ax, body: Body, names: dict[int, str], y: float) -> None:
    """The model's station names above the body, slanted, each with a tick to its station."""
    z = body.positions * _MM
    for station, label in sorted(names.items()):
        ax.plot([z[station], z[station]], [y - 0.9, y - 0.2], color="0.5", lw=0.6)
        ax.text(z[station], y, label, rotation=50, ha="left", va="bottom", fontsize=6.5)


def _draw_imbalances(ax, system: RotorSystem, r_rotor: float) -> None:
    """Each imbalance as a red arrow out of the rotor at its station, with amount and phase."""
    z = system.rotor.positions * _MM
    on_disks = {d.station for d in system.rotor.disks}
    shift = 0.025 * (z[-1] - z[0])  # beside a disk drawn at the same station
    for imb in system.imbalances:
        x = z[imb.station] + (shift if imb.station in on_disks else 0.0)
        ax.annotate(
            "",
            xy=(x, -2.3 * r_rotor),
            xytext=(x, -0.3 * r_rotor),
            arrowprops={"arrowstyle": "-|>", "color": "tab:red", "lw": 1.4},
            zorder=5,
        )
        ax.text(
            x,
            -2.45 * r_rotor,
            f"{imb.amount * 1e6:.3g} g·mm\n∠{np.degrees(imb.phase):.0f}°",
            color="tab:red",
            fontsize=6.5,
            ha="center",
            va="top",
        )


def _label_bearings(ax, system: RotorSystem, ends, ground: float) -> None:
    """Bearing names (TB, CB) under the ground at each bearing, film kinds by the springs."""
    written = set()
    for conn, (z, y_top, y_bottom, colour) in zip(system.connections, ends, strict=True):
        name = conn.bearing or conn.name
        kind = _NAMES[conn.kind]
        ax.text(z + 1.6, 0.5 * (y_top + y_bottom), kind, fontsize=6, color=colour, va="center")
        if conn.b is None and name not in written:
            written.add(name)
            ax.text(z, ground - 0.5, name, ha="center", va="top", fontsize=9, fontweight="bold")


def draw_model(
    model: Turbocharger | RotorSystem,
    station_names: dict[tuple[str, int], str] | None = None,
) -> Figure:
    """Draw the rotor, the ring (below it, as a second body) and the connections.

    Elements are rectangles of their outer and inner diameters (low-density hub
    elements pale), a hollow body (the ring) outlined as one part with its bore
    pale, disks dark bars (shorter for point masses) with their names, imbalances
    red arrows with amount and phase, inner films red springs from rotor to ring,
    outer films green springs from ring to ground, plain springs grey, each
    bearing named (TB, CB) under the ground. Station numbers are written along
    each body (bold where the model names the station) and the model's station
    names above the rotor. The compressor end is on the left.

    Parameters
    ----------
    model : Turbocharger or RotorSystem
    station_names : mapping of (body, station) to str, optional
        The model file's station names.

    Returns
    -------
    matplotlib.figure.Figure
    """
    system = model.system if isinstance(model, Turbocharger) else model
    title = model.name if isinstance(model, Turbocharger) else "rotor model"
    rotor, ring = system.rotor, system.ring
    r_rotor = max(e.outer_diameter for e in rotor.elements) / 2 * _MM
    offsets = {rotor.name: 0.0}
    bottom = -3.2 * r_rotor
    if ring is not None:
        r_ring = max(e.outer_diameter for e in ring.elements) / 2 * _MM
        offsets[ring.name] = -(3.6 * r_rotor + r_ring)
        bottom = offsets[ring.name] - 2.6 * r_ring
    ground = bottom + 0.4 * r_rotor

    fig = new_figure(9.0, 5.2, layout=None)
    # the legend is one row (as many columns as entries)
    ax = fixed_axes(fig, left=0.66, right=0.22, top=0.32, bottom=0.5 + legend_height(1))[0][0, 0]
    z_all = [b.positions * _MM for b in system.bodies.values()]
    z_min, z_max = min(z[0] for z in z_all), max(z[-1] for z in z_all)
    margin = 0.04 * (z_max - z_min)
    ax.set_xlim(z_min - margin, z_max + margin)
    _draw_body(ax, rotor, 0.0, "tab:blue", 1.5 * r_rotor, _names_of(station_names, rotor))
    _draw_station_names(ax, rotor, _names_of(station_names, rotor), 2.6 * r_rotor)
    if ring is not None:
        # ring station numbers sit in the drawn bore, clear of the springs
        ring_names = _names_of(station_names, ring)
        _draw_body(ax, ring, offsets[ring.name], "tab:orange", offsets[ring.name], ring_names)
    ends = _connection_ends(system, offsets, ground)
    for z, y_top, y_bottom, colour in ends:
        _spring(ax, z, y_top, y_bottom, colour)
    _draw_imbalances(ax, system, r_rotor)
    if any(c.b is None for c in system.connections):
        ax.axhline(ground, color="k", lw=1.2)
        ax.fill_between(ax.get_xlim(), ground, ground - 0.3 * r_rotor, color="0.85", lw=0)
        _label_bearings(ax, system, ends, ground)
    ax.set_ylim(bottom - 1.2 * r_rotor, 5.2 * r_rotor)
    ax.set_xlabel("axial position z, mm (compressor end left, turbine end right)")
    ax.set_ylabel("radius, mm (bodies offset)")
    ax.set_title(f"{title}: station numbers on each body (bold: named)", fontsize=10)
    _legend(fig, system)
    return fig


def _legend(fig, system: RotorSystem) -> None:
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    handles = [Patch(facecolor="tab:blue", alpha=0.8, label=system.rotor.name)]
    if system.ring is not None:
        handles.append(Patch(facecolor="tab:orange", alpha=0.8, label=system.ring.name))
    for kind in dict.fromkeys(c.kind for c in system.connections):
        handles.append(Line2D([], [], color=_FILM_COLOURS[kind], label=_NAMES[kind]))
    if system.imbalances:
        handles.append(Line2D([], [], color="tab:red", marker=">", label="imbalance"))
    legend_below(fig, handles, [h.get_label() for h in handles], ncols=len(handles))
