r"""Dimensionless film numbers of bearing tables: Sommerfeld number, K c / W, B c omega / W.

Bearing data books (Raimondi and Boyd [1]_, Someya [2]_) tabulate a film by its
eccentricity ratio and

.. math::

    S = \frac{\mu N L D}{W} \left(\frac{R}{c}\right)^2, \qquad
    \bar K_{ij} = \frac{K_{ij}\, c}{W}, \qquad
    \bar B_{ij} = \frac{B_{ij}\, c\, \omega}{W},

with ``N = omega / (2 pi)`` the rotation in rev/s (``omega`` the sum of the surface
speeds, as everywhere in :mod:`turborotor.bearing.film`), ``W`` the magnitude of the
load and ``c`` the radial clearance. The tables give the coefficients in the frame
of the load (x along the load, y perpendicular to it, ahead in the direction of
rotation): :func:`load_frame` turns a film's K and C into it.

References
----------
.. [1] A. A. Raimondi, J. Boyd, "A solution for the finite journal bearing and its
   application to analysis and design", *ASLE Transactions* 1 (1958) 159-209.
.. [2] T. Someya (ed.), *Journal-Bearing Databook*, Springer, 1989.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = [
    "dimensionless_damping",
    "dimensionless_stiffness",
    "load_frame",
    "sommerfeld_number",
]


def _magnitude(load) -> float:
    w = float(np.hypot(*np.asarray(load, dtype=float))) if np.ndim(load) else abs(float(load))
    if not (math.isfinite(w) and w > 0.0):
        raise ValueError(f"the load must be finite and non-zero, got {load!r}")
    return w


def sommerfeld_number(
    *, viscosity: float, omega: float, radius: float, length: float, clearance: float, load
) -> float:
    """``S = mu N L D (R / c)^2 / W`` (N = omega / 2 pi in rev/s).

    Parameters
    ----------
    viscosity : float
        Pa s.
    omega : float
        Sum of the surface speeds, rad/s.
    radius, length, clearance : float
        m.
    load : float or (float, float)
        N; its magnitude is used.

    Examples
    --------
    >>> round(sommerfeld_number(viscosity=0.01, omega=2 * math.pi * 50, radius=0.025,
    ...                         length=0.05, clearance=50e-6, load=1000.0), 6)
    0.3125
    """
    n = abs(omega) / (2.0 * math.pi)
    return viscosity * n * length * 2.0 * radius * (radius / clearance) ** 2 / _magnitude(load)


def dimensionless_stiffness(stiffness: np.ndarray, clearance: float, load) -> np.ndarray:
    """``K c / W``, shape of ``stiffness`` (N/m)."""
    return np.asarray(stiffness, dtype=float) * clearance / _magnitude(load)


def dimensionless_damping(damping: np.ndarray, clearance: float, omega: float, load) -> np.ndarray:
    """``B c omega / W``, shape of ``damping`` (N s/m); ``omega`` in rad/s."""
    return np.asarray(damping, dtype=float) * clearance * abs(omega) / _magnitude(load)


def load_frame(matrix: np.ndarray, load, rotation: float = 1.0) -> np.ndarray:
    r"""A 2 x 2 coefficient matrix in the frame of the load.

    The frame has :math:`\hat x'` along the load and :math:`\hat y'` a quarter turn
    ahead of it in the direction of rotation (``rotation`` > 0: from +x to +y);
    ``M' = Q^T M Q`` with the columns of ``Q`` the new axes.

    Parameters
    ----------
    matrix : ndarray, shape (2, 2)
        K or C in the film's (x, y) frame.
    load : (float, float)
        The load on the journal, N (the film force is ``-load``).
    rotation : float
        The sign of the sum of the surface speeds.
    """
    w = np.asarray(load, dtype=float)
    x = w / _magnitude(w)
    y = np.array([-x[1], x[0]]) * (1.0 if rotation >= 0 else -1.0)
    q = np.column_stack([x, y])
    return q.T @ np.asarray(matrix, dtype=float) @ q
