r"""Grooves on the film grids: edges on cell centres, and the land in their edge cells.

The film solver holds the pressure of every cell whose centre lies in a groove and
joins it to its film neighbours by the centre-to-centre conductance, so the
pressure falls from the groove value starting at the centre of the groove's
outermost cell: that centre is, numerically, the groove's edge. A groove whose
edges lie on cell faces is therefore half a cell narrower (on each edge) than
drawn, and land lengths, flows and coefficients converge at first order. This
module places each groove so that its edges lie on cell centres (:func:`snap`):
the extent is rounded to whole cells and the edges moved to the nearest centres,
at most half a cell; the layout reports where each groove ended up.

The edge cells are then half groove and half land (corner cells a quarter
groove). The solver gives groove cells no shear and no dissipation, so the land
half of an edge cell is added back here (:func:`land_dissipation`,
:func:`land_torques`): Couette and pressure-driven shear of the land fraction of
each groove cell, the pressure gradient being the one-sided difference towards its
film neighbours. With both, the film quantities converge at second order on grids
whose groove edges fall on cell centres (``docs/design/thd.md``, grid study).
"""

from __future__ import annotations

import math

import numpy as np

from turborotor.bearing.film import FilmGeometry, FilmGrid, FilmSolution
from turborotor.bearing.film.geometry import groove_map

__all__ = ["land_dissipation", "land_fraction", "land_torques", "snap"]


def snap(
    start: float, end: float, step: float, *, low: float = -math.inf, high: float = math.inf
) -> tuple[float, float]:
    """Move ``[start, end]`` to the nearest cell centres ``(k + 1/2) step``, keeping its width.

    The width is rounded to whole cells; ``low`` and ``high`` bound the result (for
    an axial extent inside a film). An edge half-way between two centres goes to the
    upper one.
    """
    cells = max(round((end - start) / step), 0)
    k0 = math.floor(start / step + 1e-9)
    first = (k0 + 0.5) * step
    lo_bound, hi_bound = low + 0.5 * step, high - 0.5 * step
    first = min(max(first, lo_bound), hi_bound - cells * step)
    return first, first + cells * step


def _overlap(lo_cells: np.ndarray, step: float, start: float, end: float, period: float | None):
    """Share of each cell [lo, lo + step] inside [start, end] (periodic if ``period``)."""
    shares = np.zeros(lo_cells.size)
    shifts = (0.0,) if period is None else (-period, 0.0, period)
    for shift in shifts:
        a = np.maximum(lo_cells, start + shift)
        b = np.minimum(lo_cells + step, end + shift)
        shares += np.clip(b - a, 0.0, None) / step
    return np.minimum(shares, 1.0)


def land_fraction(geometry: FilmGeometry, grid: FilmGrid) -> np.ndarray:
    """Share of each cell's area that is land (1 outside grooves), shape (n_theta, n_z)."""
    land = np.ones(grid.shape)
    dz = grid.d_z(geometry.length)
    theta_lo, z_lo = grid.theta_faces(), grid.z_faces(geometry.length)[:-1]
    owner = groove_map(geometry, grid)
    for i, g in enumerate(geometry.grooves):
        end = g.theta_start + g.width
        in_theta = _overlap(theta_lo, grid.d_theta, g.theta_start, end, 2.0 * math.pi)
        in_z = _overlap(z_lo, dz, g.z_start, g.z_end, None)
        held = owner == i
        land[held] = (1.0 - np.outer(in_theta, in_z))[held]
    return land


def _one_sided(p: np.ndarray, film: np.ndarray, axis: int, step: float, periodic: bool):
    """Mean of the one-sided differences (nb - p) / step towards film neighbours, signed +axis."""
    total = np.zeros(p.shape)
    count = np.zeros(p.shape)
    for sign in (1, -1):
        nb_p = np.roll(p, -sign, axis=axis)
        nb_film = np.roll(film, -sign, axis=axis)
        if not periodic:
            edge = [slice(None)] * p.ndim
            edge[axis] = -1 if sign == 1 else 0
            nb_film = nb_film.copy()
            nb_film[tuple(edge)] = False
        total += np.where(nb_film, sign * (nb_p - p) / step, 0.0)
        count += nb_film
    return np.divide(total, count, out=np.zeros(p.shape), where=count > 0)


def _land_shear(solution: FilmSolution, geometry: FilmGeometry, land: np.ndarray):
    """Pressure gradients (theta, z) in the land part of groove cells, Pa/m."""
    grid = solution.grid
    film = land >= 1.0
    p = np.asarray(solution.pressure)
    g_theta = _one_sided(p, film, 0, geometry.radius * grid.d_theta, True)
    g_z = _one_sided(p, film, 1, grid.d_z(geometry.length), False)
    return g_theta, g_z


def land_dissipation(
    solution: FilmSolution,
    geometry: FilmGeometry,
    land: np.ndarray,
    viscosity: np.ndarray,
    sliding: float,
) -> np.ndarray:
    r"""Dissipation per unit area with the land of groove cells added, W/m^2.

    .. math::

        \Phi_g = \lambda \left[\frac{h^3}{12\mu} |\nabla p|^2 + \frac{\mu U^2}{h}\right]

    in a groove cell with land fraction :math:`\lambda` and sliding speed U; film
    cells keep the solver's :math:`\Phi`.
    """
    phi = np.array(solution.dissipation, dtype=float)
    partial = (land > 0) & (land < 1)
    if not np.any(partial):
        return phi
    g_theta, g_z = _land_shear(solution, geometry, land)
    h = np.asarray(solution.h)
    poiseuille = h**3 / (12.0 * viscosity) * (g_theta**2 + g_z**2)
    couette = viscosity * sliding**2 / h
    phi[partial] += (land * (poiseuille + couette))[partial]
    return phi


def land_torques(
    solution: FilmSolution,
    geometry: FilmGeometry,
    land: np.ndarray,
    viscosity: np.ndarray,
    sliding: float,
) -> tuple[float, float]:
    """Friction torques on journal and bearing (N m, positive with rotation), land added."""
    t_j, t_b = solution.friction_torque_journal, solution.friction_torque_bearing
    partial = (land > 0) & (land < 1)
    if not np.any(partial):
        return t_j, t_b
    g_theta, _ = _land_shear(solution, geometry, land)
    h = np.asarray(solution.h)
    grid = solution.grid
    area = geometry.radius * grid.d_theta * grid.d_z(geometry.length)
    poiseuille = -0.5 * h * g_theta
    couette = viscosity * sliding / h
    weight = np.where(partial, land, 0.0) * area * geometry.radius
    return (
        t_j + float(np.sum(weight * (poiseuille - couette))),
        t_b + float(np.sum(weight * (poiseuille + couette))),
    )
