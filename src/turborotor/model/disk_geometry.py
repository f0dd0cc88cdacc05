r"""Rigid disks from their geometry: mass and inertias of a (hollow) cylinder.

A wheel drawn as a cylinder of width ``w`` (axial), outer diameter ``D_o``, bore
``D_i`` and density ``rho`` has, about its own centre [1]_ [2]_,

.. math::

    m = \rho \frac{\pi}{4} (D_o^2 - D_i^2)\, w, \qquad
    I_p = \frac{m}{8} (D_o^2 + D_i^2), \qquad
    I_t = \frac{m}{16} (D_o^2 + D_i^2) + \frac{m w^2}{12},

the polar moment ``I_p`` about the axis and the transverse one ``I_t`` about a
diameter through the centre of mass (a solid cylinder: ``D_i = 0``; a thin disk
``w -> 0`` gives ``I_t = I_p / 2``). A real compressor or turbine wheel is not a
cylinder: use its mass and inertias from CAD where they are known; the cylinder
is the first estimate from a drawing (``docs/your-own-turbocharger.md``).

References
----------
.. [1] J. L. Meriam, L. G. Kraige, *Engineering Mechanics: Dynamics*, 7th ed.,
   Wiley, 2012, Appendix D, Table D/4 (circular cylinder, thin ring).
.. [2] M. I. Friswell, J. E. T. Penny, S. D. Garvey, A. W. Lees, *Dynamics of
   Rotating Machines*, Cambridge University Press, 2010, sec. 5.3 (rigid disks:
   ``I_d = m (3 (r_o^2 + r_i^2) + h^2) / 12``).
"""

from __future__ import annotations

import math

from turborotor.model._validate import require_nonnegative, require_positive
from turborotor.model.rotor import Disk

__all__ = ["cylinder_disk", "cylinder_properties"]


def cylinder_properties(
    *, width: float, outer_diameter: float, inner_diameter: float = 0.0, density: float
) -> tuple[float, float, float]:
    """Mass (kg), polar and transverse inertia (kg m^2) of a hollow cylinder.

    Parameters
    ----------
    width : float
        Axial length, m (> 0).
    outer_diameter, inner_diameter : float
        m; ``0 <= inner_diameter < outer_diameter``.
    density : float
        kg/m^3 (>= 0).

    Returns
    -------
    tuple of float
        ``(m, I_p, I_t)``, the inertias about the cylinder's centre of mass.

    Examples
    --------
    >>> m, ip, it = cylinder_properties(width=0.01, outer_diameter=0.04, density=7850.0)
    >>> round(m, 6), round(ip / (m * 0.02**2 / 2), 12)
    (0.098646, 1.0)
    """
    require_positive("disk width", width)
    require_positive("disk outer_diameter", outer_diameter)
    require_nonnegative("disk inner_diameter", inner_diameter)
    require_nonnegative("disk density", density)
    if inner_diameter >= outer_diameter:
        raise ValueError(
            f"disk inner_diameter ({inner_diameter:g} m) must be smaller than "
            f"outer_diameter ({outer_diameter:g} m)"
        )
    squares = outer_diameter**2 + inner_diameter**2
    mass = density * math.pi / 4.0 * (outer_diameter**2 - inner_diameter**2) * width
    polar = mass * squares / 8.0
    transverse = mass * squares / 16.0 + mass * width**2 / 12.0
    return mass, polar, transverse


def cylinder_disk(
    *,
    station: int,
    width: float,
    outer_diameter: float,
    inner_diameter: float = 0.0,
    density: float,
    name: str = "",
) -> Disk:
    """A :class:`Disk` at ``station`` with the mass and inertias of a hollow cylinder
    (:func:`cylinder_properties`)."""
    mass, polar, transverse = cylinder_properties(
        width=width,
        outer_diameter=outer_diameter,
        inner_diameter=inner_diameter,
        density=density,
    )
    return Disk(
        station=station,
        mass=mass,
        polar_inertia=polar,
        transverse_inertia=transverse,
        name=name,
    )
