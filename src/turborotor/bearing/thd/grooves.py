r"""Grooves on the film grids: the land in the cells that a groove edge crosses.

The film solver holds the pressure of every cell whose centre lies in a groove and
puts that pressure at the groove's true edge, wherever it lies between the centre
of the outermost groove cell and the centre of its land neighbour
(:func:`~turborotor.bearing.film.problem.groove_edge_ratios`): land lengths, flows
and coefficients converge at second order on any grid, and the layout places the
grooves where the bearing geometry draws them.

The cells an edge crosses are part groove, part land: a groove cell whose centre
lies inside the groove but whose face lies outside it, or a land cell whose centre
lies outside but whose face lies inside (corner cells are a product of the two
shares). :func:`land_fraction` gives each cell's land share. Grooves are deep:
neither shear nor dissipation in them, so :func:`land_dissipation` and
:func:`land_torques` give each such cell the shear and dissipation of its land
share only:

- a groove cell (none from the solver) gets the Couette and pressure-driven shear
  of its land share, the pressure gradient being the one-sided difference towards
  its land neighbours, taken over the distance from the neighbour's centre to the
  groove edge;
- a land cell beside a groove edge gets its shear and dissipation recomputed with
  the face gradient across that edge taken over the same distance (the solver's
  centred difference assumes the held pressure at the groove cell's centre), and
  scaled by its land share.

With both, the film quantities converge at second order wherever the groove edges
lie (``docs/design/thd.md``, grid study).
"""

from __future__ import annotations

import math
from functools import cached_property

import numba as nb
import numpy as np

from turborotor.bearing.film import FilmGeometry, FilmSolution
from turborotor.bearing.film.geometry import groove_map
from turborotor.bearing.film.problem import groove_edge_ratios
from turborotor.model.grids import FilmGrid

__all__ = ["land_dissipation", "land_fraction", "land_torques"]


def _overlap(
    lo_cells: np.ndarray, step: float | np.ndarray, start: float, end: float, period: float | None
):
    """Share of each cell [lo, lo + step] inside [start, end] (periodic if ``period``);
    ``step`` is the cells' common width or one per cell."""
    shares = np.zeros(lo_cells.size)
    shifts = (0.0,) if period is None else (-period, 0.0, period)
    for shift in shifts:
        a = np.maximum(lo_cells, start + shift)
        b = np.minimum(lo_cells + step, end + shift)
        shares += np.clip(b - a, 0.0, None) / step
    return np.minimum(shares, 1.0)


def land_fraction(geometry: FilmGeometry, grid: FilmGrid) -> np.ndarray:
    """Share of each cell's area that is land (1 outside grooves), shape (n_theta, n_z).

    Every cell that a groove overlaps loses the overlapped share, whether the
    solver holds it (centre inside the groove) or not (centre outside, face inside).
    """
    land = np.ones(grid.shape)
    dz = grid.dz(geometry.length)  # per cell: uniform or graded grids
    theta_lo, z_lo = grid.theta_faces(), grid.z_faces(geometry.length)[:-1]
    for g in geometry.grooves:
        end = g.theta_start + g.width
        in_theta = _overlap(theta_lo, grid.d_theta, g.theta_start, end, 2.0 * math.pi)
        in_z = _overlap(z_lo, dz, g.z_start, g.z_end, None)
        land -= np.outer(in_theta, in_z)
    return np.clip(land, 0.0, 1.0)


@nb.njit(cache=True, nogil=True, error_model="numpy")
def _cell_gradients(p, r_theta, r_z, held, step_theta, step_z, p0, p1):
    """Cell pressure gradients (theta, z), Pa/m, from the face gradients of :class:`_Edges`."""
    n, m = p.shape
    f_theta = np.empty((n, m))
    f_z = np.empty((n, m + 1))
    for j in range(n):
        jb = j - 1 if j > 0 else n - 1
        for k in range(m):
            f_theta[j, k] = (p[j, k] - p[jb, k]) / (step_theta * r_theta[j, k])
        f_z[j, 0] = (p[j, 0] - p0) / step_z[0]
        f_z[j, m] = (p1 - p[j, m - 1]) / step_z[m]
        for k in range(1, m):
            f_z[j, k] = (p[j, k] - p[j, k - 1]) / (step_z[k] * r_z[j, k])
    g_theta = np.empty((n, m))
    g_z = np.empty((n, m))
    for j in range(n):
        jb = j - 1 if j > 0 else n - 1
        jn = j + 1 if j + 1 < n else 0
        for k in range(m):
            west, east = f_theta[j, k], f_theta[jn, k]
            south, north = f_z[j, k], f_z[j, k + 1]
            if not held[j, k]:
                g_theta[j, k] = 0.5 * (west + east)
                g_z[j, k] = 0.5 * (south + north)
                continue
            # a groove cell: the mean over its faces towards land cells (not the ends)
            a, b = not held[jb, k], not held[jn, k]
            count = (1.0 if a else 0.0) + (1.0 if b else 0.0)
            total = (west if a else 0.0) + (east if b else 0.0)
            g_theta[j, k] = total / count if count > 0 else 0.0
            a = k > 0 and not held[j, k - 1]
            b = k < m - 1 and not held[j, k + 1]
            count = (1.0 if a else 0.0) + (1.0 if b else 0.0)
            total = (south if a else 0.0) + (north if b else 0.0)
            g_z[j, k] = total / count if count > 0 else 0.0
    return g_theta, g_z


@nb.njit(cache=True, nogil=True, error_model="numpy")
def _edge_cells(r_theta, r_z, held, land):
    """Groove cells with land, and land cells beside a groove edge or with less land."""
    n, m = land.shape
    cells = np.empty((n, m), np.bool_)
    for j in range(n):
        jn = j + 1 if j + 1 < n else 0
        for k in range(m):
            if held[j, k]:
                cells[j, k] = 0.0 < land[j, k] < 1.0
            else:
                near = r_theta[j, k] < 1.0 or r_theta[jn, k] < 1.0
                near = near or r_z[j, k] < 1.0 or r_z[j, k + 1] < 1.0
                cells[j, k] = near or land[j, k] < 1.0
    return cells


@nb.njit(cache=True, nogil=True, error_model="numpy")
def _land_phi(phi, cells, land, h, mu, content, g_theta, g_z, sliding):
    """``phi`` of the ``cells`` replaced by the land's (:func:`land_dissipation`), in place."""
    n, m = phi.shape
    for j in range(n):
        for k in range(m):
            if cells[j, k]:
                hh, mm = h[j, k], mu[j, k]
                poiseuille = hh**3 / (12.0 * mm) * (g_theta[j, k] ** 2 + g_z[j, k] ** 2)
                couette = content[j, k] * mm * sliding**2 / hh
                phi[j, k] = land[j, k] * (poiseuille + couette)


class _Edges:
    """Pressure gradients of the cells beside groove edges, the edge at its true place.

    Face gradients (theta-face ``j - 1/2``, z-face ``k - 1/2``, Pa/m) are taken over
    the distance ``s`` between a land centre and the groove edge on faces between a
    groove cell and a land cell (:func:`~turborotor.bearing.film.problem.groove_edge_ratios`),
    over the centre distance ``d`` elsewhere (``(dz_{k-1} + dz_k) / 2`` across a z-face)
    and over the half cell to the end pressures. A land cell's
    gradient is the mean of its two face gradients (the solver's centred difference
    where both faces have ``s = d``); a groove cell's is the mean of its face
    gradients towards land cells.
    """

    def __init__(self, solution: FilmSolution, geometry: FilmGeometry, land: np.ndarray):
        grid = solution.grid
        self.owner = groove_map(geometry, grid)
        r_theta, r_z = groove_edge_ratios(geometry, grid, self.owner)
        held = self.owner >= 0
        self.held = held
        self.p = np.ascontiguousarray(solution.pressure, dtype=float)
        self.geometry = geometry
        self.step_theta = geometry.radius * grid.d_theta
        self.step_z = grid.z_face_distances(geometry.length)  # (n_z + 1,)
        #: cells whose shear and dissipation are recomputed here
        self.cells = _edge_cells(
            np.ascontiguousarray(r_theta, dtype=float),
            np.ascontiguousarray(r_z, dtype=float),
            held,
            np.ascontiguousarray(land, dtype=float),
        )
        self.theta, self.z = self._gradients(r_theta, r_z)

    def _gradients(self, r_theta: np.ndarray, r_z: np.ndarray):
        p0, p1 = self.geometry.end_pressures
        return _cell_gradients(
            self.p,
            np.ascontiguousarray(r_theta, dtype=float),
            np.ascontiguousarray(r_z, dtype=float),
            self.held,
            float(self.step_theta),
            np.ascontiguousarray(self.step_z, dtype=float),
            float(p0),
            float(p1),
        )

    @cached_property
    def solver(self) -> tuple[np.ndarray, np.ndarray]:
        """The solver's centred gradients (theta, z) (all faces at distance d)."""
        n, m = self.p.shape
        return self._gradients(np.ones((n, m)), np.ones((n, m + 1)))


def land_dissipation(
    solution: FilmSolution,
    geometry: FilmGeometry,
    land: np.ndarray,
    viscosity: np.ndarray,
    sliding: float,
) -> np.ndarray:
    r"""Dissipation per unit area of the land of every cell, W/m^2.

    .. math::

        \Phi = \lambda \left[\frac{h^3}{12\mu} |\nabla p|^2
               + \vartheta \frac{\mu U^2}{h}\right]

    in a cell with land share :math:`\lambda` (:func:`land_fraction`), film content
    :math:`\vartheta` and sliding speed U, with the gradients of the cells beside a
    groove edge taken to the edge's true place (module docstring); the other cells
    keep the solver's :math:`\Phi`.
    """
    phi = np.array(solution.dissipation, dtype=float)
    edges = _Edges(solution, geometry, land)
    h = np.ascontiguousarray(solution.h, dtype=float)

    def field(value):
        return np.ascontiguousarray(np.broadcast_to(np.asarray(value, dtype=float), h.shape))

    _land_phi(
        phi,
        edges.cells,
        field(land),
        h,
        field(viscosity),
        field(solution.fraction),
        edges.theta,
        edges.z,
        float(sliding),
    )
    return phi


def land_torques(
    solution: FilmSolution,
    geometry: FilmGeometry,
    land: np.ndarray,
    viscosity: np.ndarray,
    sliding: float,
) -> tuple[float, float]:
    r"""Friction torques on journal and bearing (N m, positive with rotation) of the land.

    The shear stresses :math:`\tau_{j,b} = -\frac{h}{2} \frac{\partial p}{R\,\partial\theta}
    \mp \vartheta \frac{\mu U}{h}` of each cell beside or on a groove edge are
    recomputed as in :func:`land_dissipation` and weighted by the land share; they
    replace the solver's (none in groove cells).
    """
    t_j, t_b = solution.friction_torque_journal, solution.friction_torque_bearing
    edges = _Edges(solution, geometry, land)
    cells = edges.cells
    if not np.any(cells):
        return t_j, t_b
    h = np.asarray(solution.h)
    mu = np.broadcast_to(viscosity, h.shape)
    couette = np.asarray(solution.fraction) * mu * sliding / h
    grid = solution.grid
    arm = geometry.radius * geometry.radius * grid.d_theta * grid.dz(geometry.length)[None, :]
    new = np.where(cells, land, 0.0) * arm
    old = np.where(cells & ~edges.held, arm, 0.0)
    p_new, p_old = -0.5 * h * edges.theta, -0.5 * h * edges.solver[0]
    return (
        t_j + float(np.sum(new * (p_new - couette) - old * (p_old - couette))),
        t_b + float(np.sum(new * (p_new + couette) - old * (p_old + couette))),
    )
