r"""The maps between the film grids and the ring grid, and the pads' cover of the ring.

Maps (:class:`FilmLayout`). With :math:`\ell_{mk}` the axial overlap of ring cell m
(length :math:`\Delta z_m`) and film cell k (length :math:`\Delta z_k`), the
weights :math:`w_{mk} = \ell_{mk} / \Delta z_k` share out each film cell; their
columns sum to 1. Heat flows go by them (:meth:`FilmLayout.spread`: the ring cells
receive :math:`\sum_k w_{mk} Q_k`, which sums back to the film total exactly); film
fields reach a ring cell as their overlap-weighted mean
:math:`\sum_k \ell_{mk} f_k / \Delta z_m` (:meth:`FilmLayout.to_ring`); ring
fields reach a film cell as the length-weighted mean over the cell of the ring field
reconstructed linearly in each ring cell,
:math:`T_m + s_m (\bar z_{mk} - z_m)` with :math:`\bar z_{mk}` the centre of the
overlap and :math:`s_m` the central difference of the neighbouring ring cells under
the film (one-sided at the film's ends), so that a field linear in z reaches the
film exactly (:meth:`FilmLayout.to_film`); the reconstruction keeps each ring cell's
mean. On nested grids (a ring cell in one film cell) the overlap centre is the ring
cell's and the maps reduce to copying and length-weighted averaging.

Theta. The films' theta cells (uniform, periodic, one grid for all films) and the
ring's (``ring_theta_cells``, uniform, periodic, both starting at theta = 0) are
mapped alike: overlap weights :math:`w_{nj} = \ell_{nj} / \Delta\theta_f` of ring
cell n and film cell j (columns sum to 1) for heat, overlap means
:math:`\sum_j \ell_{nj} f_j / \Delta\theta_R` for film fields, and for ring fields
the mean over the film cell of :math:`T_n + s_n (\bar\theta_{nj} - \theta_n)`, the
slope :math:`s_n` the periodic central difference of ring cells n - 1 and n + 1. The
overlaps are exact (integers in units of :math:`2\pi / (n_f n_R)`), so any pair of
cell counts works, not only ring counts that divide the films'. Each map is the
product of its theta and its z map: a film field f (n_theta, n_z) reaches the ring
as :math:`S_\theta f S_z^T`, heat as :math:`W_\theta Q W_z^T`, and a ring field T
reaches the film as :math:`M_\theta^T T M_z`. The last is the film cell mean of the
ring field reconstructed in each ring cell as
:math:`T + s_\theta \delta\theta + s_z \delta z + s_{\theta z} \delta\theta\,\delta z`
(the cross slope the theta difference of the z slopes), which keeps each ring cell's
mean and passes fields linear in theta and in z, and their products, exactly (away
from the periodic seam, where a field linear in theta jumps). With the films' theta
cells (``ring_theta_cells`` None or equal to the films' count) the theta maps are the
identity and are not applied (:attr:`FilmLayout.theta_weights` None): the maps are
the axial ones alone, bit for bit those before the ring had theta cells of its own.

The thrust pads cover a share of each ring theta cell of the end faces
(:attr:`THDLayout.pads`, 1 or 0 where the pad edges lie on cell faces).
"""

from __future__ import annotations

import math

import numpy as np

from turborotor.bearing.thermal.ring_grid import RingGrid
from turborotor.bearing.thrust.geometry import ThrustPadGeometry

__all__ = ["film_weights", "pad_cover", "theta_maps"]


def film_weights(grid: RingGrid, z_start: float, length: float, faces: np.ndarray) -> tuple:
    """Ring cells under a film and the three maps between them (module docstring).

    ``faces`` are the film's z-faces in its own frame (n_z + 1, from 0 to ``length``;
    uniform or graded). Returns ``(cells, weights, means, shares)``, see
    :class:`FilmLayout`.
    """
    cells = grid.axial_cells(z_start, z_start + length)
    lo, hi = grid.z_edges[cells.start : cells.stop], grid.z_edges[cells.start + 1 : cells.stop + 1]
    dz_ring = grid.dz[cells]
    film_lo = z_start + faces[:-1]
    film_hi = z_start + faces[1:]
    dz_film = np.diff(faces)[None, :]
    tol = 1e-9 * (grid.z_edges[-1] - grid.z_edges[0])
    overlap = np.minimum(hi[:, None], film_hi[None, :]) - np.maximum(lo[:, None], film_lo[None, :])
    overlap = np.where(overlap > tol, overlap, 0.0)
    # a ring cell inside one film cell covers its own length of it (exactly)
    inside = (lo[:, None] >= film_lo[None, :] - tol) & (hi[:, None] <= film_hi[None, :] + tol)
    overlap = np.where(inside, dz_ring[:, None], overlap)
    shares = overlap / np.sum(overlap, axis=1, keepdims=True)
    if np.all(np.any(inside, axis=1)):
        # nested grids: film cells hold whole ring cells, the mean needs no reconstruction
        weights = overlap / dz_film
        means = weights
    else:
        weights = overlap / np.sum(overlap, axis=0, keepdims=True)
        centre = 0.5 * (
            np.minimum(hi[:, None], film_hi[None, :]) + np.maximum(lo[:, None], film_lo[None, :])
        )
        offset = np.where(overlap > 0, centre - grid.z[cells][:, None], 0.0)
        offset[inside] = 0.0
        means = weights + _slopes(grid.z[cells]).T @ (weights * offset)
    for a in (weights, means, shares):
        a.setflags(write=False)
    return cells, weights, means, shares


def _slopes(z: np.ndarray) -> np.ndarray:
    """Matrix D with ``D @ T`` the axial gradient of a cell field T at the centres ``z``.

    Central differences (exact for linear fields on any spacing), one-sided at the ends;
    zero for a single cell.
    """
    n = z.size
    d = np.zeros((n, n))
    if n < 2:
        return d
    left = np.r_[0, np.arange(n - 1)]
    right = np.r_[np.arange(1, n), n - 1]
    step = 1.0 / (z[right] - z[left])
    d[np.arange(n), right] += step
    d[np.arange(n), left] -= step
    return d


def _periodic_slopes(n: int) -> np.ndarray:
    """Matrix D with ``D @ T`` the theta gradient (per rad) of a field of n uniform,
    periodic cells: central differences, zero for one or two cells."""
    d = np.zeros((n, n))
    step = 1.0 / (2.0 * (2.0 * math.pi / n))
    rows = np.arange(n)
    d[rows, (rows + 1) % n] += step
    d[rows, (rows - 1) % n] -= step
    return d


def theta_maps(n_film: int, n_ring: int) -> tuple | None:
    r"""Theta weights, means and shares (n_ring, n_film) between uniform periodic grids
    of ``n_film`` film cells and ``n_ring`` ring cells (module docstring); None where
    the grids are one.

    In units of :math:`2\pi / (n_f n_R)` film cell j spans [j n_R, (j + 1) n_R] and ring
    cell n [n n_f, (n + 1) n_f]: the overlaps are integers, exact.
    """
    if n_film == n_ring:
        return None
    ring, film = np.arange(n_ring)[:, None], np.arange(n_film)[None, :]
    lo = np.maximum(ring * n_film, film * n_ring)
    hi = np.minimum((ring + 1) * n_film, (film + 1) * n_ring)
    overlap = np.maximum(hi - lo, 0)
    weights = overlap / n_ring
    shares = overlap / n_film
    unit = 2.0 * math.pi / (n_film * n_ring)
    offset = np.where(overlap > 0, 0.5 * (lo + hi) - (ring + 0.5) * n_film, 0) * unit
    means = weights + _periodic_slopes(n_ring).T @ (weights * offset)
    for a in (weights, means, shares):
        a.setflags(write=False)
    return weights, means, shares


def pad_cover(n_theta: int, pads: ThrustPadGeometry) -> np.ndarray:
    """Share of each of ``n_theta`` uniform theta cells under a pad (pad k from
    k 2 pi / n_pads over ``pad_arc``); shares within 1e-9 of 0 or 1 are taken as such."""
    step = 2.0 * math.pi / n_theta
    lo = np.arange(n_theta) * step
    starts = np.arange(pads.n_pads) * (2.0 * math.pi / pads.n_pads)
    covered = np.minimum(lo[:, None] + step, starts[None, :] + pads.pad_arc) - np.maximum(
        lo[:, None], starts[None, :]
    )
    cover = np.sum(np.maximum(covered, 0.0), axis=1) / step
    cover[cover < 1e-9] = 0.0
    cover[cover > 1.0 - 1e-9] = 1.0
    return cover
