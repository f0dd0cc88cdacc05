"""The film geometry templates of a bearing: radius, length, cold clearance and grooves.

The inner film is fed through the ring bore's axial grooves, the outer film through
the casing's half-moon groove (:class:`~turborotor.model.bearing.BearingGeometry`),
each groove held at the supply pressure and centred axially on its film.
"""

from __future__ import annotations

import math

from turborotor.bearing.film.geometry import FilmGeometry, Groove
from turborotor.model.bearing import BearingGeometry, BearingSystem, OperatingConditions

__all__ = ["inner_template", "outer_template"]


def _groove(theta: tuple[float, float], z: tuple[float, float], pressure: float) -> Groove:
    """A groove where the bearing geometry draws it, its edges anywhere between cells.

    The film solver puts the held pressure at the true edges
    (:func:`~turborotor.bearing.film.problem.groove_edge_ratios`).
    """
    return Groove(
        theta_start=theta[0], theta_end=theta[1], z_start=z[0], z_end=z[1], pressure=pressure
    )


def inner_template(
    system: BearingSystem,
    b: BearingGeometry,
    conditions: OperatingConditions,
    p_cav: float,
) -> FilmGeometry:
    length = b.inner_length
    supply = conditions.ambient_pressure + conditions.supply_pressure
    z = _centred(b.inner_groove_length, length)
    half = 0.5 * b.inner_groove_width
    grooves = tuple(
        _groove((centre - half, centre + half), z, supply)
        for centre in (
            b.inner_groove_offset + k * 2 * math.pi / b.inner_grooves
            for k in range(b.inner_grooves)
        )
    )
    return FilmGeometry(
        radius=0.5 * system.shaft_diameter,
        length=length,
        clearance=system.inner_clearance,
        grooves=grooves,
        ambient_pressure=conditions.ambient_pressure,
        cavitation_pressure=p_cav,
    )


def _centred(fraction: float, length: float) -> tuple[float, float]:
    """Axial extent of a groove covering ``fraction`` of a film, centred on it, m."""
    return 0.5 * (1.0 - fraction) * length, 0.5 * (1.0 + fraction) * length


def outer_template(
    system: BearingSystem,
    b: BearingGeometry,
    conditions: OperatingConditions,
    p_cav: float,
) -> FilmGeometry:
    length = b.outer_length
    grooves = ()
    if b.outer_groove_extent > 0:
        half = 0.5 * b.outer_groove_extent
        z = _centred(b.outer_groove_length, length)
        supply = conditions.ambient_pressure + conditions.supply_pressure
        theta = (b.outer_groove_center - half, b.outer_groove_center + half)
        grooves = (_groove(theta, z, supply),)
    return FilmGeometry(
        radius=0.5 * system.ring_outer_diameter,
        length=length,
        clearance=system.outer_clearance,
        grooves=grooves,
        ambient_pressure=conditions.ambient_pressure,
        cavitation_pressure=p_cav,
    )
