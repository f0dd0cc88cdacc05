"""Closed-form plain journal bearing solutions: short (Ocvirk) and long (Sommerfeld).

Used as starting estimates of the equilibrium search and as references of the
tests. ``omega`` is the sum of the surface speeds, ``omega_j + omega_b`` (twice the
Couette angular velocity), so a journal spinning at ``w`` in a still bearing has
``omega = w``, as in the textbook formulas.

References
----------
.. [1] F. W. Ocvirk, "Short-bearing approximation for full journal bearings",
   NACA TN 2808, 1952.
.. [2] M. I. Friswell, J. E. T. Penny, S. D. Garvey, A. W. Lees, *Dynamics of
   Rotating Machines*, Cambridge University Press, 2010, sec. 5.5.
.. [3] B. J. Hamrock, S. R. Schmid, B. O. Jacobson, *Fundamentals of Fluid Film
   Lubrication*, 2nd ed., 2004, ch. 10 (infinitely long bearing).
"""

from __future__ import annotations

import math

import numpy as np

__all__ = [
    "long_bearing_force",
    "short_bearing_attitude",
    "short_bearing_force",
    "short_bearing_load",
]


def short_bearing_load(eps: float | np.ndarray) -> float | np.ndarray:
    r"""Dimensionless short-bearing (half-Sommerfeld) load ``W c^2 / (mu omega R L^3)``.

    .. math::

        \frac{W c^2}{\mu \omega R L^3} =
        \frac{\varepsilon \sqrt{16 \varepsilon^2 + \pi^2 (1 - \varepsilon^2)}}
             {4 (1 - \varepsilon^2)^2}
    """
    eps = np.asarray(eps, dtype=float)
    return eps * np.sqrt(16 * eps**2 + np.pi**2 * (1 - eps**2)) / (4 * (1 - eps**2) ** 2)


def short_bearing_attitude(eps: float | np.ndarray) -> float | np.ndarray:
    """Short-bearing attitude angle ``atan(pi sqrt(1 - eps^2) / (4 eps))``, rad."""
    eps = np.asarray(eps, dtype=float)
    return np.arctan2(np.pi * np.sqrt(1 - eps**2), 4 * eps)


def long_bearing_force(eps: float, *, half: bool) -> tuple[float, float]:
    r"""Long-bearing force per unit length ``(F_r, F_t)`` in units of ``mu omega R^3 / c^2``.

    .. math::

        F_t = \frac{12 \pi \varepsilon}{(2 + \varepsilon^2)\sqrt{1 - \varepsilon^2}}
        \;(\text{full}), \qquad
        F_r = \frac{12 \varepsilon^2}{(2 + \varepsilon^2)(1 - \varepsilon^2)},\;
        F_t = \frac{6 \pi \varepsilon}{(2 + \varepsilon^2)\sqrt{1 - \varepsilon^2}}
        \;(\text{half})

    ``F_r`` acts along the line of centres towards the bearing centre, ``F_t``
    perpendicular to it in the direction of rotation.
    """
    f_t = 12 * math.pi * eps / ((2 + eps**2) * math.sqrt(1 - eps**2))
    if not half:
        return 0.0, f_t
    return 12 * eps**2 / ((2 + eps**2) * (1 - eps**2)), 0.5 * f_t


def short_bearing_force(
    *,
    radius: float,
    length: float,
    clearance: float,
    viscosity: float,
    omega: float,
    eccentricity: tuple[float, float],
    velocity: tuple[float, float] = (0.0, 0.0),
    n_theta: int = 20000,
) -> np.ndarray:
    r"""Half-Sommerfeld short-bearing force on the journal ``(F_x, F_y)``, N, with squeeze.

    The short-bearing pressure with ``h = c - e_x cos theta - e_y sin theta``,

    .. math::

        p = -\frac{6 \mu}{h^3} \left(\frac{\omega}{2} \frac{\partial h}{\partial \theta}
            + \frac{\partial h}{\partial t}\right) z (L - z),

    is kept where positive (Gumbel) and integrated,
    ``F = -int p (cos theta, sin theta) R dtheta dz``; the axial integral is exact
    (``int z (L - z) dz = L^3 / 6``), the circumferential one a midpoint rule on
    ``n_theta`` points (error of order ``n_theta^-2`` for the smooth integrand; the
    clipped edge adds order ``n_theta^-2`` as the integrand vanishes there).
    """
    theta = (np.arange(n_theta) + 0.5) * (2 * np.pi / n_theta)
    cos, sin = np.cos(theta), np.sin(theta)
    ex, ey = eccentricity
    vx, vy = velocity
    h = clearance - ex * cos - ey * sin
    source = 0.5 * omega * (ex * sin - ey * cos) - (vx * cos + vy * sin)
    line = -6 * viscosity * source / h**3 * length**3 / 6
    line = np.maximum(line, 0.0)
    weight = radius * 2 * np.pi / n_theta
    return -np.array([np.sum(line * cos), np.sum(line * sin)]) * weight
