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
    "short_bearing_coefficients",
    "short_bearing_force",
    "short_bearing_load",
    "short_bearing_sommerfeld",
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


def short_bearing_sommerfeld(eps: float | np.ndarray, l_over_d: float) -> float | np.ndarray:
    r"""Sommerfeld number ``S = mu N L D (R / c)^2 / W`` of the short bearing, N in rev/s.

    .. math::

        S = \frac{(D / L)^2}{4 \pi\, \bar W(\varepsilon)}, \qquad
        \bar W = \frac{W c^2}{\mu \omega R L^3} \text{ of } :func:`short_bearing_load`.
    """
    return (1.0 / l_over_d) ** 2 / (4.0 * np.pi * short_bearing_load(eps))


def short_bearing_coefficients(eps: float) -> tuple[np.ndarray, np.ndarray]:
    r"""Dimensionless short-bearing stiffness ``k c / W`` and damping ``b c omega / W``.

    In the frame of the load along ``-y`` (x horizontal, y up, rotation from +x to
    +y: the machine frame under gravity), for the half-Sommerfeld (pi) film [2]_,
    with :math:`a_0 = 4 / (\pi^2 + (16 - \pi^2)\varepsilon^2)^{3/2}`,
    :math:`s = \sqrt{1 - \varepsilon^2}`:

    .. math::

        k_{xx} &= a_0 \,[2\pi^2 + (16 - \pi^2)\varepsilon^2] \\
        k_{xy} &= a_0 \pi \,[\pi^2 - 2\pi^2\varepsilon^2 - (16 - \pi^2)\varepsilon^4]
                  / (4 \varepsilon s) \\
        k_{yx} &= -a_0 \pi \,[\pi^2 + (32 + \pi^2)\varepsilon^2 + (32 - 2\pi^2)\varepsilon^4]
                  / (4 \varepsilon s) \\
        k_{yy} &= a_0 \,[\pi^2 + (32 + \pi^2)\varepsilon^2 + (32 - 2\pi^2)\varepsilon^4] / s^2 \\
        b_{xx} &= a_0 \pi s \,[\pi^2 + 2(\pi^2 - 8)\varepsilon^2] / (2 \varepsilon) \\
        b_{xy} = b_{yx} &= -2 a_0 \,[\pi^2 + 2(\pi^2 - 8)\varepsilon^2] \\
        b_{yy} &= a_0 \pi \,[\pi^2 + 2(24 - \pi^2)\varepsilon^2 + \pi^2\varepsilon^4]
                  / (2 \varepsilon s)

    Returns
    -------
    k, b : ndarray, shape (2, 2)
        ``K c / W`` and ``C c omega / W``; ``K[i, j]`` is the force in direction i
        per displacement in direction j.
    """
    e = float(eps)
    if not 0.0 < e < 1.0:
        raise ValueError(f"eccentricity ratio must lie in (0, 1), got {eps!r}")
    pi2, e2 = math.pi**2, e * e
    a0 = 4.0 / (pi2 + (16.0 - pi2) * e2) ** 1.5
    s = math.sqrt(1.0 - e2)
    tangential = pi2 + (32.0 + pi2) * e2 + (32.0 - 2.0 * pi2) * e2 * e2
    k = a0 * np.array(
        [
            [2 * pi2 + (16 - pi2) * e2, math.pi * (pi2 - 2 * pi2 * e2 - (16 - pi2) * e2 * e2)
             / (4 * e * s)],
            [-math.pi * tangential / (4 * e * s), tangential / s**2],
        ]
    )  # fmt: skip
    cross = -2.0 * (pi2 + 2.0 * (pi2 - 8.0) * e2)
    b = a0 * np.array(
        [
            [math.pi * s * (pi2 + 2 * (pi2 - 8) * e2) / (2 * e), cross],
            [cross, math.pi * (pi2 + 2 * (24 - pi2) * e2 + pi2 * e2 * e2) / (2 * e * s)],
        ]
    )
    return k, b
