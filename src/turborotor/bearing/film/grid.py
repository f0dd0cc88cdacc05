"""The finite-volume grid of a fluid film."""

from __future__ import annotations

import math
import operator
from dataclasses import dataclass

import numpy as np

__all__ = ["FilmGrid"]


@dataclass(frozen=True, slots=True)
class FilmGrid:
    r"""Uniform cell-centred grid over the unwrapped film, periodic in theta.

    Cell ``[j, k]`` spans ``j dtheta <= theta <= (j + 1) dtheta`` and
    ``k dz <= z <= (k + 1) dz`` with ``dtheta = 2 pi / n_theta`` and ``dz = L / n_z``;
    its centre is

    .. math::

        \theta_j = (j + 1/2) \frac{2\pi}{n_\theta}, \qquad
        z_k = (k + 1/2) \frac{L}{n_z},

    theta measured from +x in the direction of rotation. Every field of the film is
    an array of shape ``(n_theta, n_z)`` indexed ``[j, k]``. Theta-face ``j`` of the
    grid is the face ``j - 1/2`` on the trailing side of cell ``j`` (at
    ``theta = j dtheta``); z-face ``k`` (``0 <= k <= n_z``) lies at ``z = k dz``.

    The two sizes may be given by position, ``FilmGrid(72, 16)``, as the grid has no
    other parameter.

    Parameters
    ----------
    n_theta : int
        Number of cells around the circumference, >= 3.
    n_z : int
        Number of cells along the axis, >= 1.
    """

    n_theta: int = 72
    n_z: int = 16

    def __post_init__(self) -> None:
        for name, low in (("n_theta", 3), ("n_z", 1)):
            value = getattr(self, name)
            try:
                value = operator.index(value)
            except TypeError:
                raise ValueError(f"FilmGrid.{name} must be an integer, got {value!r}") from None
            if value < low:
                raise ValueError(f"FilmGrid.{name} must be >= {low}, got {value}")
            object.__setattr__(self, name, value)

    @property
    def shape(self) -> tuple[int, int]:
        """``(n_theta, n_z)``."""
        return (self.n_theta, self.n_z)

    @property
    def d_theta(self) -> float:
        """Angular width of a cell, rad."""
        return 2.0 * math.pi / self.n_theta

    def theta(self) -> np.ndarray:
        """Cell-centre angles, shape (n_theta,), rad."""
        return (np.arange(self.n_theta) + 0.5) * self.d_theta

    def theta_faces(self) -> np.ndarray:
        """Angles of the trailing faces ``j - 1/2`` of the cells, shape (n_theta,), rad."""
        return np.arange(self.n_theta) * self.d_theta

    def d_z(self, length: float) -> float:
        """Axial length of a cell, m."""
        return length / self.n_z

    def z(self, length: float) -> np.ndarray:
        """Cell-centre axial positions over ``[0, length]``, shape (n_z,), m."""
        return (np.arange(self.n_z) + 0.5) * self.d_z(length)

    def z_faces(self, length: float) -> np.ndarray:
        """Axial positions of the z-faces, shape (n_z + 1,), m."""
        return np.arange(self.n_z + 1) * self.d_z(length)
