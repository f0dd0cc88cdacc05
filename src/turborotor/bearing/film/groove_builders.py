"""Builders of the usual film boundaries: axial feed grooves, feed lines, supply planes.

Angles are in rad from +x in the direction of rotation (the film's ``theta``), axial
positions in m from the film's first end (``z = 0``). Each builder returns
:class:`~turborotor.bearing.film.geometry.Groove` regions for
:class:`~turborotor.bearing.film.geometry.FilmGeometry`:

- :func:`axial_grooves`: the axial grooves of a ring bore (or of a two-groove
  bearing), each ``width`` wide about its centre, over the film length or part of it;
- :func:`feed_line`: a zero-width axial line held at a pressure (a top feed of a
  plain bearing, as Raimondi and Boyd's charts assume at the maximum film);
- :func:`cell_feed_line`: the same line through the centre of the grid's first
  cell column, so that the held cells are exactly one column;
- :func:`circumferential_groove`: a full 360 deg groove between two axial positions
  (a central supply plane).
"""

from __future__ import annotations

import math
from collections.abc import Iterable

from turborotor.bearing.film.geometry import Groove
from turborotor.model.grids import FilmGrid

__all__ = ["axial_grooves", "cell_feed_line", "circumferential_groove", "feed_line"]


def axial_grooves(
    centres: Iterable[float],
    width: float,
    length: float,
    pressure: float,
    *,
    z_start: float = 0.0,
    z_end: float | None = None,
) -> tuple[Groove, ...]:
    """Axial grooves ``width`` rad wide about each of ``centres`` (rad), at ``pressure`` (Pa).

    They run from ``z_start`` to ``z_end`` (default: the whole ``length``, m).

    Examples
    --------
    >>> import math
    >>> g = axial_grooves([math.radians(a) for a in (45, 135, 225, 315)], math.radians(20),
    ...                   4.3e-3, 3e5)
    >>> len(g), round(math.degrees(g[0].theta_start), 6), round(math.degrees(g[0].width), 6)
    (4, 35.0, 20.0)
    """
    end = length if z_end is None else z_end
    return tuple(
        Groove(
            theta_start=c - 0.5 * width,
            theta_end=c + 0.5 * width,
            z_start=z_start,
            z_end=end,
            pressure=pressure,
        )
        for c in centres
    )


def feed_line(theta: float, length: float, pressure: float = 0.0) -> Groove:
    """A zero-width axial line at ``theta`` (rad) over the whole ``length`` (m)."""
    return Groove(theta_start=theta, theta_end=theta, z_start=0.0, z_end=length, pressure=pressure)


def cell_feed_line(grid: FilmGrid, length: float, pressure: float = 0.0) -> tuple[Groove, float]:
    """An axial line through the centre of the grid's cell column 0, and its angle (rad).

    A journal displaced towards ``theta + pi`` has its maximum film on this line
    (the feed of Raimondi and Boyd's plain bearing).
    """
    theta = 0.5 * grid.d_theta
    return feed_line(theta, length, pressure), theta


def circumferential_groove(z_start: float, z_end: float, pressure: float) -> Groove:
    """A 360 deg groove from ``z_start`` to ``z_end`` (m) at ``pressure`` (Pa)."""
    return Groove(
        theta_start=0.0, theta_end=2.0 * math.pi, z_start=z_start, z_end=z_end, pressure=pressure
    )
