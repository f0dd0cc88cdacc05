"""Fields between film grids: interpolation, and the coarser grids of a nested start.

A cold :func:`~turborotor.bearing.film.solve.solve_film` starts on a hierarchy of
grids of about half the cells each (:func:`coarser_grid`, down to
:data:`COARSEST` cells around) and carries each level's solution up by linear
interpolation (:func:`regrid`, periodic in theta).
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from turborotor.model.grids import FilmGrid

__all__ = ["COARSEST", "coarser_grid", "regrid"]


# the coarsest level of the nested start has at least this many cells around
COARSEST = 24


@lru_cache(maxsize=64)
def _interpolation(n_from: int, n_to: int, periodic: bool) -> np.ndarray:
    """Linear interpolation matrix between cell-centred uniform grids, (n_to, n_from)."""
    s = (np.arange(n_to) + 0.5) * n_from / n_to - 0.5
    out = np.zeros((n_to, n_from))
    if n_from == 1:
        out[:, 0] = 1.0
        return out
    if not periodic:
        s = np.clip(s, 0.0, n_from - 1.0)
    i0 = np.minimum(np.floor(s).astype(int), n_from - 1 if periodic else n_from - 2)
    w = s - i0
    rows = np.arange(n_to)
    np.add.at(out, (rows, i0 % n_from), 1.0 - w)
    np.add.at(out, (rows, (i0 + 1) % n_from), w)
    return out


@lru_cache(maxsize=64)
def _z_interpolation(source: FilmGrid, target: FilmGrid) -> np.ndarray:
    """Linear interpolation in z between the cell centres of two grids, (n_to, n_from).

    Uniform grids keep :func:`_interpolation` (the same matrix, bit for bit); a graded
    one interpolates in position, held constant beyond the outermost centres.
    """
    if source.uniform and target.uniform:
        return _interpolation(source.n_z, target.n_z, False)
    z_from, z_to = source.z(1.0), target.z(1.0)
    if source.n_z == 1:
        return np.ones((target.n_z, 1))
    return np.stack([np.interp(z_to, z_from, col) for col in np.eye(source.n_z)], axis=1)


def regrid(field: np.ndarray, source: FilmGrid, target: FilmGrid) -> np.ndarray:
    """Interpolate a cell field from grid ``source`` onto ``target`` (periodic in theta)."""
    i_theta = _interpolation(source.n_theta, target.n_theta, True)
    return i_theta @ field @ _z_interpolation(source, target).T


def coarser_grid(grid: FilmGrid) -> FilmGrid:
    """A grid of about half the cells in each direction (every other z-face kept)."""
    n_theta, n_z = (grid.n_theta + 1) // 2, max(1, (grid.n_z + 1) // 2)
    if grid.uniform:
        return FilmGrid(n_theta, n_z)
    faces = grid.z_fractions[::2] + ((1.0,) if grid.n_z % 2 else ())
    return FilmGrid(n_theta, len(faces) - 1, faces)
