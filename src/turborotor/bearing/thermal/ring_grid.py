"""The cell-centred finite-volume grid of the bearing ring (annulus, periodic in theta)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from turborotor.model._validate import require_increasing, require_positive

__all__ = ["SURFACES", "RingGrid", "frozen_array"]


#: The four boundary surfaces, in the order used throughout.
SURFACES = ("bore", "outer", "face_min", "face_max")


def frozen_array(values, dtype=float) -> np.ndarray:
    arr = np.array(values, dtype=dtype)
    arr.setflags(write=False)
    return arr


@dataclass(frozen=True, slots=True, kw_only=True)
class RingGrid:
    r"""Finite-volume grid of the ring annulus.

    Parameters
    ----------
    inner_radius, outer_radius : float
        Bore radius R_i and outside radius R_o, m.
    n_r : int
        Number of radial cells.
    n_theta : int
        Number of circumferential cells; centres at
        :math:`\theta_j = (j + 1/2)\,2\pi/n_\theta`, the film solver's grid.
    z_edges : array_like, shape (n_z + 1,)
        Axial cell edges, m, strictly increasing. Put edges at the ends of the
        film regions, the main body and the thrust faces so that the heat flows of
        each section are sums over whole cells.
    wall_clustering : float
        Radial grading beta in [0, 1): edges at
        :math:`r(\xi) = R_i + (R_o - R_i)(\xi - \beta \sin(2\pi\xi)/(2\pi))`,
        :math:`\xi = 0, 1/n_r, \dots, 1`. The wall cells are
        :math:`(1 - \beta)/(1 + \beta)` times the middle ones; the map is smooth,
        so refinement keeps second order. 0 is uniform.

    Attributes
    ----------
    r_edges : ndarray, shape (n_r + 1,)
        Radial cell edges, m (derived).
    """

    inner_radius: float
    outer_radius: float
    n_r: int
    n_theta: int
    z_edges: np.ndarray
    wall_clustering: float = 0.0
    r_edges: np.ndarray = field(init=False, repr=False)

    def __post_init__(self) -> None:
        require_positive("ring grid: inner_radius", self.inner_radius)
        require_positive("ring grid: outer_radius", self.outer_radius)
        if self.outer_radius <= self.inner_radius:
            raise ValueError(
                f"ring grid: outer_radius ({self.outer_radius:g} m) must exceed "
                f"inner_radius ({self.inner_radius:g} m)"
            )
        for name in ("n_r", "n_theta"):
            value = getattr(self, name)
            if not isinstance(value, int | np.integer) or value < 1:
                raise ValueError(f"ring grid: {name} must be a positive integer, got {value!r}")
        if not 0.0 <= self.wall_clustering < 1.0:
            raise ValueError(
                f"ring grid: wall_clustering must lie in [0, 1), got {self.wall_clustering!r}"
            )
        z_edges = np.asarray(self.z_edges, dtype=float)
        require_increasing("ring grid: z_edges", z_edges)
        if z_edges.size < 2 or not np.all(np.isfinite(z_edges)):
            raise ValueError("ring grid: z_edges needs at least two finite edges (one cell)")
        xi = np.linspace(0.0, 1.0, self.n_r + 1)
        beta = self.wall_clustering
        r_edges = self.inner_radius + (self.outer_radius - self.inner_radius) * (
            xi - beta * np.sin(2.0 * np.pi * xi) / (2.0 * np.pi)
        )
        r_edges[0], r_edges[-1] = self.inner_radius, self.outer_radius
        object.__setattr__(self, "z_edges", frozen_array(z_edges))
        object.__setattr__(self, "r_edges", frozen_array(r_edges))

    @property
    def n_z(self) -> int:
        """Number of axial cells."""
        return self.z_edges.size - 1

    @property
    def shape(self) -> tuple[int, int, int]:
        """``(n_r, n_theta, n_z)``, the shape of the cell temperature field."""
        return (self.n_r, self.n_theta, self.n_z)

    @property
    def r(self) -> np.ndarray:
        """Radial cell centres (midpoints of the edges), m, shape (n_r,)."""
        return 0.5 * (self.r_edges[1:] + self.r_edges[:-1])

    @property
    def dtheta(self) -> float:
        """Circumferential cell width, rad."""
        return 2.0 * math.pi / self.n_theta

    @property
    def theta(self) -> np.ndarray:
        """Circumferential cell centres, rad, shape (n_theta,)."""
        return (np.arange(self.n_theta) + 0.5) * self.dtheta

    @property
    def z(self) -> np.ndarray:
        """Axial cell centres, m, shape (n_z,)."""
        return 0.5 * (self.z_edges[1:] + self.z_edges[:-1])

    @property
    def dz(self) -> np.ndarray:
        """Axial cell widths, m, shape (n_z,)."""
        return np.diff(self.z_edges)

    @property
    def face_area(self) -> np.ndarray:
        r"""Area of an end-face cell, :math:`\Delta\theta (r_{+}^2 - r_{-}^2)/2`, m^2, (n_r,)."""
        return 0.5 * self.dtheta * np.diff(self.r_edges**2)

    def edge_index(self, z: float) -> int:
        """Index of the axial edge at ``z`` (to a relative 1e-9 of the ring length)."""
        k = int(np.argmin(np.abs(self.z_edges - z)))
        tol = 1e-9 * (self.z_edges[-1] - self.z_edges[0])
        if abs(self.z_edges[k] - z) > tol:
            raise ValueError(
                f"z = {z:g} m is not a cell edge of the ring grid; the nearest edge is "
                f"{self.z_edges[k]:g} m (put an edge there when building z_edges)"
            )
        return k

    def axial_cells(self, z_lo: float, z_hi: float) -> slice:
        """The cells between the edges at ``z_lo`` and ``z_hi``, as a slice along z."""
        lo, hi = self.edge_index(z_lo), self.edge_index(z_hi)
        if hi <= lo:
            raise ValueError(f"axial range [{z_lo:g}, {z_hi:g}] m holds no cells")
        return slice(lo, hi)
