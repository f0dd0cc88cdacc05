"""Rigid disks and point masses lumped at a station.

A rigid disk of mass m, transverse moment of inertia I_t and polar moment I_p,
spinning at Omega about +z, adds to its station's DOFs ``[x, y, theta_x,
theta_y]`` (sign convention in :mod:`turborotor.rotor.timoshenko`)

.. math::

    M_d = \\mathrm{diag}(m, m, I_t, I_t), \\qquad
    G_d = \\begin{bmatrix} 0 & 0 & 0 & 0 \\\\ 0 & 0 & 0 & 0 \\\\
          0 & 0 & 0 & I_p \\\\ 0 & 0 & -I_p & 0 \\end{bmatrix},

so that ``I_t theta_x'' + Omega I_p theta_y' = M_x`` and
``I_t theta_y'' - Omega I_p theta_x' = M_y`` ([1]_, eq. 5.3). A point mass is a
disk with ``I_t = I_p = 0``.

References
----------
.. [1] M. I. Friswell, J. E. T. Penny, S. D. Garvey, A. W. Lees, Dynamics of
   Rotating Machines, Cambridge University Press (2010), Section 5.3.
"""

from __future__ import annotations

import numpy as np

from turborotor.model import Disk

__all__ = ["disk_from_geometry", "disk_matrices"]


def disk_matrices(disk: Disk) -> tuple[np.ndarray, np.ndarray]:
    """Mass and gyroscopic matrices of a rigid disk.

    Parameters
    ----------
    disk : Disk

    Returns
    -------
    M, G : ndarray, shape (4, 4)
        In the station DOFs ``[x, y, theta_x, theta_y]``; G multiplies Omega.
    """
    M = np.diag([disk.mass, disk.mass, disk.transverse_inertia, disk.transverse_inertia])
    G = np.zeros((4, 4))
    G[2, 3] = disk.polar_inertia
    G[3, 2] = -disk.polar_inertia
    return M, G


def disk_from_geometry(
    *,
    station: int,
    density: float,
    width: float,
    outer_diameter: float,
    inner_diameter: float = 0.0,
    name: str = "",
) -> Disk:
    """A rigid disk from the geometry of a uniform annulus.

    .. math::

        m = \\rho \\frac{\\pi}{4} (D^2 - d^2)\\, w, \\qquad
        I_p = \\frac{m}{8} (D^2 + d^2), \\qquad
        I_t = \\frac{I_p}{2} + \\frac{m w^2}{12}

    (a thick annular disk about its centre of mass).

    Parameters
    ----------
    station : int
    density : float
        kg/m^3.
    width : float
        Axial thickness w, m.
    outer_diameter, inner_diameter : float
        D and d, m.
    name : str

    Returns
    -------
    Disk
    """
    if not 0.0 <= inner_diameter < outer_diameter:
        raise ValueError(
            f"disk {name!r}: inner_diameter ({inner_diameter:g} m) must lie in "
            f"[0, outer_diameter = {outer_diameter:g} m)"
        )
    if width <= 0.0 or density <= 0.0:
        raise ValueError(f"disk {name!r}: width and density must be positive")
    D2, d2 = outer_diameter**2, inner_diameter**2
    mass = density * np.pi / 4.0 * (D2 - d2) * width
    polar = mass * (D2 + d2) / 8.0
    transverse = 0.5 * polar + mass * width**2 / 12.0
    return Disk(
        station=station,
        mass=float(mass),
        polar_inertia=float(polar),
        transverse_inertia=float(transverse),
        name=name,
    )
