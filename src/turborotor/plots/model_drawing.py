"""A schematic drawing of the rotor model: elements, disks, ring and connections."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from turborotor.model import Body, ConnectionKind, RotorSystem, Turbocharger
from turborotor.plots._common import new_figure

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = ["draw_model"]

_MM = 1e3
_FILM_COLOURS = {
    ConnectionKind.INNER_FILM: "tab:red",
    ConnectionKind.OUTER_FILM: "tab:green",
    ConnectionKind.SPRING: "0.3",
}


def _spring(ax, z: float, y_top: float, y_bottom: float, colour: str) -> None:
    """A zigzag spring from ``y_top`` down to ``y_bottom`` at axial position ``z`` (mm)."""
    n = 6
    y = np.linspace(y_top, y_bottom, 2 * n + 3)
    width = 0.012 * np.diff(ax.get_xlim())[0]
    offsets = np.zeros_like(y)
    offsets[2:-2] = width * np.where(np.arange(2 * n - 1) % 2 == 0, 1.0, -1.0)
    ax.plot(z + offsets, y, color=colour, lw=1.0, zorder=4)


def _draw_body(ax, body: Body, y0: float, colour: str, labels_at: float) -> None:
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
        if z[station] - last < min_gap:
            continue
        last = z[station]
        ax.text(
            z[station], labels_at, str(station), ha="center", va="center", fontsize=6.5, bbox=box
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


def draw_model(model: Turbocharger | RotorSystem) -> Figure:
    """Draw the rotor, the ring (below it, as a second body) and the connections.

    Elements are rectangles of their outer and inner diameters (low-density hub
    elements pale), disks dark bars (shorter for point masses), inner films red
    springs from rotor to ring, outer films green springs from ring to ground,
    plain springs grey. Station numbers are written along each body. The
    compressor end is on the left.

    Parameters
    ----------
    model : Turbocharger or RotorSystem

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

    fig = new_figure(8.0, 4.0)
    ax = fig.add_subplot()
    z_all = [b.positions * _MM for b in system.bodies.values()]
    z_min, z_max = min(z[0] for z in z_all), max(z[-1] for z in z_all)
    margin = 0.04 * (z_max - z_min)
    ax.set_xlim(z_min - margin, z_max + margin)
    _draw_body(ax, rotor, 0.0, "tab:blue", labels_at=1.5 * r_rotor)
    if ring is not None:
        # ring station numbers sit in the drawn bore, clear of the springs
        _draw_body(ax, ring, offsets[ring.name], "tab:orange", labels_at=offsets[ring.name])
    for z, y_top, y_bottom, colour in _connection_ends(system, offsets, ground):
        _spring(ax, z, y_top, y_bottom, colour)
    if any(c.b is None for c in system.connections):
        ax.axhline(ground, color="k", lw=1.2)
        ax.fill_between(ax.get_xlim(), ground, ground - 0.3 * r_rotor, color="0.85", lw=0)
    ax.set_ylim(bottom - 0.6 * r_rotor, 3.4 * r_rotor)
    ax.set_xlabel("axial position z, mm (compressor end left, turbine end right)")
    ax.set_ylabel("radius, mm (bodies offset)")
    ax.set_title(f"{title}: station numbers on each body", fontsize=10)
    _legend(fig, system)
    return fig


def _legend(fig, system: RotorSystem) -> None:
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    handles = [Patch(facecolor="tab:blue", alpha=0.8, label=system.rotor.name)]
    if system.ring is not None:
        handles.append(Patch(facecolor="tab:orange", alpha=0.8, label=system.ring.name))
    names = {
        ConnectionKind.INNER_FILM: "inner film",
        ConnectionKind.OUTER_FILM: "outer film",
        ConnectionKind.SPRING: "spring",
    }
    for kind in dict.fromkeys(c.kind for c in system.connections):
        handles.append(Line2D([], [], color=_FILM_COLOURS[kind], label=names[kind]))
    fig.legend(handles=handles, loc="outside lower center", fontsize=7, ncols=len(handles))
