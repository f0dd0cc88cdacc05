"""Draw the convention figures of the documentation (coordinate frame, bearing geometry).

Run from the repository root: ``python docs/figures/draw_conventions.py``; it writes
``docs/figures/coordinate_frame.png`` and ``docs/figures/bearing_geometry.png``. The
geometry drawn is that of the shipped example ``examples/tc_sfrb.toml`` (Case B, on
the bearing of Case A), with the films' clearances exaggerated so that they show.
"""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.patches import Arc, Circle, FancyArrowPatch, Rectangle, Wedge

HERE = Path(__file__).parent
BLUE, RED, GREY, OIL = "#1f4e9c", "#b2182b", "0.35", "#f2c14e"


def _arrow(ax, start, end, color="k", lw=1.4, style="-|>", **kw):
    ax.add_patch(FancyArrowPatch(start, end, arrowstyle=style, mutation_scale=12,
                                 color=color, lw=lw, **kw))  # fmt: skip


def _rotation_arrow(ax, centre, radius, start_deg, end_deg, color, label=None, lw=1.6):
    """An arc from start to end (anticlockwise) with an arrow head at its end."""
    ax.add_patch(Arc(centre, 2 * radius, 2 * radius, theta1=start_deg, theta2=end_deg,
                     color=color, lw=lw))  # fmt: skip
    a = math.radians(end_deg)
    tip = (centre[0] + radius * math.cos(a), centre[1] + radius * math.sin(a))
    back = math.radians(end_deg - 8)
    tail = (centre[0] + radius * math.cos(back), centre[1] + radius * math.sin(back))
    _arrow(ax, tail, tip, color=color, lw=lw)
    if label:
        m = math.radians(0.5 * (start_deg + end_deg))
        ax.text(centre[0] + 1.18 * radius * math.cos(m), centre[1] + 1.18 * radius * math.sin(m),
                label, color=color, ha="center", va="center", fontsize=11)  # fmt: skip


def _side_view(ax):
    """The rotor from the side: z from the compressor end, stations, bearings, gravity."""
    ax.set_title("(a) side view: the machine frame", fontsize=10, loc="left")
    # shaft and wheels (Case B proportions, mm)
    ax.add_patch(Rectangle((0, -3.5), 105.7, 7, color="0.8", ec="0.4"))
    ax.add_patch(Rectangle((14, -16), 14, 32, color="0.65", ec="0.3"))  # compressor wheel
    ax.add_patch(Rectangle((80, -18), 20, 36, color="0.55", ec="0.3"))  # turbine wheel
    ax.text(21, 17, "compressor\nwheel", ha="center", va="bottom", fontsize=8)
    ax.text(90, 19, "turbine\nwheel", ha="center", va="bottom", fontsize=8)
    ax.add_patch(Rectangle((43.3, -5.5), 27.5, 11, color=OIL, ec="0.3", alpha=0.8))  # ring
    for name, z in (("CB", 45.8), ("TB", 67.3)):
        ax.plot([z, z], [-9, 9], color=BLUE, lw=1, ls="--")
        ax.text(z, -10, name, color=BLUE, ha="center", va="top", fontsize=9)
    ax.text(57, 6.5, "ring", ha="center", va="bottom", fontsize=8)
    for station, z in ((0, 0.0), (10, 24.0), (25, 45.8), (37, 67.3), (60, 105.7)):
        ax.plot(z, 0, "o", color="k", ms=3)
        ax.text(z, -23, f"station {station}", ha="center", va="top", fontsize=7, rotation=90)
    # axes
    o = (-30, -30)
    _arrow(ax, o, (o[0] + 18, o[1]))
    ax.text(o[0] + 19, o[1], "z", va="center", fontsize=11)
    _arrow(ax, o, (o[0], o[1] + 18))
    ax.text(o[0], o[1] + 19, "y", ha="center", va="bottom", fontsize=11)
    ax.add_patch(Circle(o, 1.8, fill=False, lw=1.2))
    ax.plot([o[0] - 1.2, o[0] + 1.2], [o[1] - 1.2, o[1] + 1.2], "k", lw=1)
    ax.plot([o[0] - 1.2, o[0] + 1.2], [o[1] + 1.2, o[1] - 1.2], "k", lw=1)
    ax.text(o[0], o[1] - 3.5, "x (away\nfrom you)", ha="center", va="top", fontsize=8)
    _arrow(ax, (112, 12), (112, -8), color=RED, lw=2)
    ax.text(114, 2, "g", color=RED, fontsize=12, va="center")
    ax.annotate("", xy=(120, 0), xytext=(108, 0),
                arrowprops={"arrowstyle": "-|>", "color": GREY})  # fmt: skip
    ax.text(121, 0, "spin axis +z", va="center", fontsize=8, color=GREY)
    ax.text(0, -42, "z = 0 at the rotor's compressor end (station 0); z grows towards the "
            "turbine", fontsize=8, ha="left")  # fmt: skip
    ax.set_xlim(-42, 142)
    ax.set_ylim(-50, 34)
    ax.set_aspect("equal")
    ax.axis("off")


def _end_view(ax):
    """Seen from the turbine end (+z towards the viewer): x, y, rotation, angles."""
    ax.set_title("(b) seen from the turbine end (+z towards you)", fontsize=10, loc="left")
    ax.add_patch(Circle((0, 0), 1.0, color="0.85", ec="0.4"))
    _arrow(ax, (0, 0), (1.6, 0))
    ax.text(1.65, 0, "x", va="center", fontsize=12)
    _arrow(ax, (0, 0), (0, 1.6))
    ax.text(0, 1.65, "y", ha="center", va="bottom", fontsize=12)
    ax.add_patch(Circle((0, 0), 0.07, fill=False, lw=1.2))
    ax.plot(0, 0, "k.", ms=3)
    ax.text(-0.12, -0.15, "z", ha="right", va="top", fontsize=12)
    _rotation_arrow(ax, (0, 0), 1.25, 100, 170, BLUE, r"$\Omega$")
    theta = 50.0
    t = math.radians(theta)
    ax.plot([0, 1.0 * math.cos(t)], [0, 1.0 * math.sin(t)], color="k", lw=1)
    ax.plot(math.cos(t), math.sin(t), "o", color=RED, ms=6)
    ax.text(1.08 * math.cos(t), 1.08 * math.sin(t) + 0.05, "imbalance,\ngroove edge, ...",
            fontsize=8, ha="left", va="bottom")  # fmt: skip
    _rotation_arrow(ax, (0, 0), 0.55, 0, theta, "k", r"$\theta$", lw=1.1)
    _arrow(ax, (1.55, -0.5), (1.55, -1.35), color=RED, lw=2)
    ax.text(1.62, -0.92, "g along -y", color=RED, fontsize=9, va="center")
    ax.text(-1.75, -1.45,
            "the shaft turns positively about +z (from +x to +y);\n"
            "every angle (film theta, grooves, imbalance phase,\n"
            "ring attitude) is measured from +x in that direction",
            fontsize=8, ha="left", va="top")  # fmt: skip
    ax.set_xlim(-1.8, 2.4)
    ax.set_ylim(-2.2, 2.0)
    ax.set_aspect("equal")
    ax.axis("off")


def coordinate_frame(path: Path) -> None:
    fig = plt.figure(figsize=(10.5, 4.2), dpi=150)
    _side_view(fig.add_axes((0.0, 0.02, 0.62, 0.9)))
    _end_view(fig.add_axes((0.62, 0.02, 0.38, 0.9)))
    fig.savefig(path)
    plt.close(fig)


def _cross_section(ax):
    """Section through one bearing: casing, outer film, ring, inner film, journal."""
    ax.set_title("(a) section through a bearing, seen from the turbine end", fontsize=10,
                 loc="left")  # fmt: skip
    r_j, r_rb, r_ro, r_cb, r_case = 1.0, 1.12, 1.62, 1.80, 2.3  # exaggerated films
    ax.add_patch(Wedge((0, 0), r_case, 0, 360, width=r_case - r_cb, color="0.7", ec="0.3"))
    ax.add_patch(Wedge((0, 0), r_cb, 0, 360, width=r_cb - r_ro, color=OIL, alpha=0.6))
    # half-moon casing groove, 140 deg about 270 deg
    ax.add_patch(Wedge((0, 0), r_cb + 0.16, 200, 340, width=0.17, color=OIL, ec="0.3"))
    ax.add_patch(Wedge((0, 0), r_ro, 0, 360, width=r_ro - r_rb, color="#d9a441", ec="0.3"))
    ax.add_patch(Wedge((0, 0), r_rb, 0, 360, width=r_rb - r_j, color=OIL, alpha=0.6))
    for centre in (45, 135, 225, 315):  # four bore grooves, 20 deg wide
        ax.add_patch(Wedge((0, 0), r_rb + 0.1, centre - 10, centre + 10, width=0.11,
                           color=OIL, ec="0.3"))  # fmt: skip
    ax.add_patch(Circle((0, 0), r_j, color="0.85", ec="0.3"))
    # labels
    ax.text(0.45, -0.35, "journal\n(shaft)", ha="center", va="center", fontsize=8)
    ax.annotate("inner film\n(c_i)", xy=(0.0, -1.06), xytext=(-0.25, -0.55), fontsize=8,
                ha="center", arrowprops={"arrowstyle": "-", "lw": 0.6})  # fmt: skip
    ax.text(0, -1.37, "ring", ha="center", va="center", fontsize=8)
    ax.annotate("outer film (c_o)", xy=(-1.2, 1.2), xytext=(-2.9, 2.45), fontsize=8,
                arrowprops={"arrowstyle": "-", "lw": 0.6})  # fmt: skip
    ax.annotate("casing", xy=(-1.5, 1.55), xytext=(-2.9, 2.05), fontsize=8,
                arrowprops={"arrowstyle": "-", "lw": 0.6})  # fmt: skip
    ax.annotate("bore grooves: 4 x 20 deg,\nfirst centred at 45 deg", xy=(0.8, 0.8),
                xytext=(1.7, 2.35), fontsize=8,
                arrowprops={"arrowstyle": "-", "lw": 0.6})  # fmt: skip
    ax.annotate("half-moon casing groove:\n140 deg centred at 270 deg", xy=(0.6, -1.85),
                xytext=(1.4, -2.75), fontsize=8,
                arrowprops={"arrowstyle": "-", "lw": 0.6})  # fmt: skip
    _arrow(ax, (0, 0), (2.75, 0), color=GREY, lw=1)
    ax.text(2.8, 0, "x, theta = 0", va="center", fontsize=9)
    _arrow(ax, (0, 0), (0, 2.7), color=GREY, lw=1)
    ax.text(0, 2.75, "y", ha="center", va="bottom", fontsize=9)
    _rotation_arrow(ax, (0, 0), 0.62, 100, 160, BLUE, r"$\Omega$")
    _rotation_arrow(ax, (0, 0), 0.45, 0, 45, "k", "", lw=0.9)
    ax.text(0.5, 0.2, r"$\theta$", fontsize=10)
    ax.plot([0, 1.1 * math.cos(math.pi / 4)], [0, 1.1 * math.sin(math.pi / 4)], "k", lw=0.6)
    _arrow(ax, (-2.6, -0.6), (-2.6, -1.6), color=RED, lw=2)
    ax.text(-2.5, -1.1, "load, g", color=RED, fontsize=9, va="center")
    ax.set_xlim(-3.1, 3.9)
    ax.set_ylim(-3.1, 3.1)
    ax.set_aspect("equal")
    ax.axis("off")


def _axial_section(ax):
    """Upper half of the ring bearing along z: lands, films, main body, thrust faces."""
    ax.set_title("(b) along the axis (upper half, Case A lengths in mm)", fontsize=10,
                 loc="left")  # fmt: skip
    L, l_ci, l_co, l_ti, l_to = 27.48, 4.4, 5.0, 4.3, 7.0
    r_s, r_b, r_o, r_mbi, r_mbo, r_case = 3.0, 3.2, 5.46, 3.8, 5.0, 5.9  # exaggerated gaps
    ax.add_patch(Rectangle((-4, 0), L + 8, r_s, color="0.85", ec="0.4"))  # shaft
    ax.text(-3.5, 1.2, "shaft", fontsize=8)
    # ring: lands at full section, main body relieved
    ax.add_patch(Rectangle((0, r_b), l_co, r_o - r_b, color="#d9a441", ec="0.3"))
    ax.add_patch(Rectangle((L - l_to, r_b), l_to, r_o - r_b, color="#d9a441", ec="0.3"))
    ax.add_patch(Rectangle((l_co, r_mbi), L - l_co - l_to, r_mbo - r_mbi, color="#d9a441",
                           ec="0.3"))  # fmt: skip
    ax.add_patch(Rectangle((-4, r_case), L + 8, 0.9, color="0.7", ec="0.3"))  # casing
    ax.text(L + 4.3, r_case + 0.45, "casing", fontsize=8, va="center")
    # films
    ax.add_patch(Rectangle((0, r_s), l_ci, r_b - r_s, color=OIL))
    ax.add_patch(Rectangle((L - l_ti, r_s), l_ti, r_b - r_s, color=OIL))
    ax.add_patch(Rectangle((0, r_o), l_co, r_case - r_o, color=OIL))
    ax.add_patch(Rectangle((L - l_to, r_o), l_to, r_case - r_o, color=OIL))
    # grooves centred on their films: bore grooves 0.75 of the inner film length (cut
    # into the ring bore), the casing groove 0.5 of the outer film length
    for x0, length in ((0, l_ci), (L - l_ti, l_ti)):
        g = 0.75 * length
        ax.add_patch(Rectangle((x0 + 0.5 * (length - g), r_b), g, 0.35, color=OIL, ec="0.3"))
    for x0, length in ((0, l_co), (L - l_to, l_to)):
        g = 0.5 * length
        ax.add_patch(Rectangle((x0 + 0.5 * (length - g), r_case), g, 0.4, color=OIL, ec="0.3"))
    ax.annotate("bore groove\n(0.75 of L_i)", xy=(L - 2.2, r_b + 0.2), xytext=(L - 13, 1.0),
                fontsize=7, arrowprops={"arrowstyle": "-", "lw": 0.6})  # fmt: skip
    ax.annotate("casing groove (0.5 of L_o)", xy=(L - 3.5, r_case + 0.3),
                xytext=(L - 18, 8.3), fontsize=7,
                arrowprops={"arrowstyle": "-", "lw": 0.6})  # fmt: skip
    ax.text(0.5 * L, 0.5 * (r_mbi + r_mbo), "main body", ha="center", va="center", fontsize=8)
    for x0, length, y, text in (
        (0, l_ci, 1.8, "CB inner 4.4"),
        (L - l_ti, l_ti, 1.8, "TB inner 4.3"),
        (0, l_co, 7.5, "CB outer 5.0"),
        (L - l_to, l_to, 7.5, "TB outer 7.0"),
    ):
        _arrow(ax, (x0, y), (x0 + length, y), style="<|-|>", lw=0.8)
        ax.text(x0 + 0.5 * length, y + (0.25 if y > 5 else -0.25), text, ha="center",
                va="bottom" if y > 5 else "top", fontsize=7)  # fmt: skip
    ax.text(-0.3, 4.3, "thrust\nface", ha="right", va="center", fontsize=7)
    ax.text(L + 0.3, 4.3, "thrust\nface", ha="left", va="center", fontsize=7)
    _arrow(ax, (0, -1.2), (8, -1.2), color=GREY, lw=1)
    ax.text(8.3, -1.2, "ring z from the CB end face", va="center", fontsize=8)
    ax.text(0, -2.4, "CB (compressor side)", fontsize=8, ha="left", color=BLUE)
    ax.text(L, -2.4, "TB (turbine side)", fontsize=8, ha="right", color=BLUE)
    ax.set_xlim(-6, L + 9)
    ax.set_ylim(-3.2, 9.0)
    ax.set_aspect(2.0)
    ax.axis("off")


def bearing_geometry(path: Path) -> None:
    fig = plt.figure(figsize=(11.0, 4.6), dpi=150)
    _cross_section(fig.add_axes((0.0, 0.02, 0.45, 0.9)))
    _axial_section(fig.add_axes((0.46, 0.02, 0.54, 0.9)))
    fig.savefig(path)
    plt.close(fig)


if __name__ == "__main__":
    coordinate_frame(HERE / "coordinate_frame.png")
    bearing_geometry(HERE / "bearing_geometry.png")
