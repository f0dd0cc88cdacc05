"""Finite-volume Reynolds operator of a thrust pad in polar coordinates, with cavitation.

Steady, isoviscous-per-node Reynolds equation of a pad under a collar that turns
at ``Omega`` relative to the pad [1]_:

.. math::

    \\frac{1}{r}\\frac{\\partial}{\\partial r}\\left(\\frac{r h^3}{12\\mu}
        \\frac{\\partial p}{\\partial r}\\right)
    + \\frac{1}{r^2}\\frac{\\partial}{\\partial \\theta}\\left(\\frac{h^3}{12\\mu}
        \\frac{\\partial p}{\\partial \\theta}\\right)
    = \\frac{\\Omega}{2}\\frac{\\partial h}{\\partial \\theta}

Multiplied by ``r`` it is the divergence, in ``(r, theta)``, of the volume flux

.. math::

    q_r = -\\frac{h^3}{12\\mu}\\frac{\\partial p}{\\partial r}, \\qquad
    q_\\theta = -\\frac{h^3}{12\\mu r}\\frac{\\partial p}{\\partial \\theta}
        + \\frac{\\Omega r h}{2},

``d(r q_r)/dr + d(q_theta)/dtheta = 0``, which a vertex-centred finite-volume
scheme conserves face by face: every control volume exchanges with each of its
four neighbours a flux ``G (p_P - p_nb)`` plus, across the ``theta`` faces, the
Couette flux ``(Omega/2) h_f int r dr``. Film integrals over a volume are exact
for the piecewise-linear film, so the kink at the end of the taper needs no
special treatment.

Cavitation follows Swift-Stieber (Reynolds) conditions posed as the
complementarity problem [2]_

.. math::

    A p - b \\ge 0, \\quad p - p_{cav} \\ge 0, \\quad (A p - b)(p - p_{cav}) = 0,

solved exactly by a primal-dual active-set iteration (each step one sparse
direct solve); for the M-matrix ``A`` of this scheme the iteration is monotone
and ends in finitely many steps [3]_.

References
----------
.. [1] Spec page 02, Thrust bearings.
.. [2] Cryer, C. W. (1971). The method of Christopherson for solving free boundary
   problems for infinite journal bearings by means of finite differences.
   Mathematics of Computation, 25(115), 435-443.
.. [3] Hintermüller, M., Ito, K., Kunisch, K. (2002). The primal-dual active set
   strategy as a semismooth Newton method. SIAM J. Optim., 13(3), 865-888.
"""

from __future__ import annotations

from dataclasses import dataclass

import numba
import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from turborotor.bearing.thrust.geometry import ThrustGrid, ThrustPadGeometry

__all__ = [
    "ComplementarityResult",
    "PadOperator",
    "assemble_free_system",
    "assemble_free_system_reference",
    "build_operator",
    "flux_residual",
    "flux_residual_reference",
    "solve_complementarity",
]


@dataclass(frozen=True, slots=True)
class PadOperator:
    """Face coefficients of the discrete Reynolds operator of one pad.

    Attributes
    ----------
    theta_conductance : ndarray, shape (n_r, n_theta - 1)
        ``G`` of the face between nodes ``(i, j)`` and ``(i, j+1)``, m^3/(Pa s).
    radial_conductance : ndarray, shape (n_r - 1, n_theta)
        ``G`` of the face between nodes ``(i, j)`` and ``(i+1, j)``, m^3/(Pa s).
    couette_flux : ndarray, shape (n_r, n_theta - 1)
        Couette volume flux across the ``theta`` face, in the direction of
        increasing ``theta``, m^3/s.
    cell_area : ndarray, shape (n_r, n_theta)
        Area of each control volume, m^2.
    """

    theta_conductance: np.ndarray
    radial_conductance: np.ndarray
    couette_flux: np.ndarray
    cell_area: np.ndarray


def control_volume_bounds(
    geometry: ThrustPadGeometry, grid: ThrustGrid
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Radial bounds ``(r_s, r_n)`` (n_r,) and angular bounds ``(th_w, th_e)`` (n_theta,)."""
    r, theta = grid.nodes(geometry)
    dr = r[1] - r[0]
    dth = theta[1] - theta[0]
    r_s = np.maximum(r - 0.5 * dr, geometry.inner_radius)
    r_n = np.minimum(r + 0.5 * dr, geometry.outer_radius)
    th_w = np.maximum(theta - 0.5 * dth, 0.0)
    th_e = np.minimum(theta + 0.5 * dth, geometry.pad_arc)
    return r_s, r_n, th_w, th_e


def build_operator(
    geometry: ThrustPadGeometry,
    grid: ThrustGrid,
    *,
    c_min: float,
    fluidity: np.ndarray,
    omega: float,
) -> PadOperator:
    """Face coefficients for land film ``c_min`` (m), nodal ``1/mu`` (n_r, n_theta), ``omega``.

    The fluidity of a face is the mean of its two nodes (a harmonic mean of
    viscosity, the natural average for a conductance in series).
    """
    r, theta = grid.nodes(geometry)
    dr = r[1] - r[0]
    dth = theta[1] - theta[0]
    r_s, r_n, th_w, th_e = control_volume_bounds(geometry, grid)
    r_int = 0.5 * (r_n**2 - r_s**2)  # int r dr over a volume's radial extent
    h_face = geometry.film(0.5 * (theta[1:] + theta[:-1]), c_min)
    h3_cv = geometry.film_integral(th_w, th_e, c_min, 3)
    phi_t = 0.5 * (fluidity[:, 1:] + fluidity[:, :-1])
    phi_r = 0.5 * (fluidity[1:, :] + fluidity[:-1, :])
    # int dr/r over the face, exact, so a wide-radius pad and a narrow one are equally accurate
    g_t = phi_t * (h_face**3 / 12.0)[None, :] * np.log(r_n / r_s)[:, None] / dth
    r_face = 0.5 * (r[1:] + r[:-1])
    g_r = phi_r * r_face[:, None] * (h3_cv / 12.0)[None, :] / dr
    c_t = 0.5 * omega * h_face[None, :] * r_int[:, None]
    area = r_int[:, None] * (th_e - th_w)[None, :]
    return PadOperator(g_t, g_r, c_t, area)


@numba.njit(cache=True)
def assemble_free_system(g_t, g_r, c_t, fixed, p_fixed):  # pragma: no cover - compiled
    """Sparse system for the free nodes, fixed-node values moved to the right side.

    Parameters
    ----------
    g_t : ndarray (n_r, n_theta - 1)
    g_r : ndarray (n_r - 1, n_theta)
    c_t : ndarray (n_r, n_theta - 1)
    fixed : ndarray of bool (n_r, n_theta)
        Nodes whose pressure is prescribed (edges and cavitated nodes).
    p_fixed : ndarray (n_r, n_theta)
        Their pressures; entries of free nodes are ignored.

    Returns
    -------
    rows, cols : ndarray of int64 (nnz,)
    vals : ndarray (nnz,)
    rhs : ndarray (n_free,)
    index : ndarray of int64 (n_r, n_theta)
        Unknown number of each free node, -1 for fixed nodes.
    """
    n_r, n_t = fixed.shape
    index = -np.ones((n_r, n_t), dtype=np.int64)
    n_free = 0
    for i in range(n_r):
        for j in range(n_t):
            if not fixed[i, j]:
                index[i, j] = n_free
                n_free += 1
    rows = np.empty(5 * n_free, dtype=np.int64)
    cols = np.empty(5 * n_free, dtype=np.int64)
    vals = np.empty(5 * n_free)
    rhs = np.zeros(n_free)
    nnz = 0
    for i in range(n_r):
        for j in range(n_t):
            k = index[i, j]
            if k < 0:
                continue
            diag = 0.0
            for di, dj in ((0, 1), (0, -1), (1, 0), (-1, 0)):
                ii, jj = i + di, j + dj
                if ii < 0 or ii >= n_r or jj < 0 or jj >= n_t:
                    continue
                g = g_t[i, min(j, jj)] if di == 0 else g_r[min(i, ii), j]
                diag += g
                kk = index[ii, jj]
                if kk >= 0:
                    rows[nnz] = k
                    cols[nnz] = kk
                    vals[nnz] = -g
                    nnz += 1
                else:
                    rhs[k] += g * p_fixed[ii, jj]
            rows[nnz] = k
            cols[nnz] = k
            vals[nnz] = diag
            nnz += 1
            if j > 0:
                rhs[k] += c_t[i, j - 1]
            if j < n_t - 1:
                rhs[k] -= c_t[i, j]
    return rows[:nnz], cols[:nnz], vals[:nnz], rhs, index


@numba.njit(cache=True)
def flux_residual(g_t, g_r, c_t, p):  # pragma: no cover - compiled
    """Net volume outflow of each control volume through its interior faces, m^3/s.

    Zero at free nodes of a solved field; the Swift-Stieber multiplier at
    cavitated nodes; minus the flow leaving through the pad edge at edge nodes.
    Shape (n_r, n_theta), like ``p``.
    """
    n_r, n_t = p.shape
    out = np.zeros((n_r, n_t))
    for i in range(n_r):
        for j in range(n_t):
            f = 0.0
            if j < n_t - 1:
                f += g_t[i, j] * (p[i, j] - p[i, j + 1]) + c_t[i, j]
            if j > 0:
                f += g_t[i, j - 1] * (p[i, j] - p[i, j - 1]) - c_t[i, j - 1]
            if i < n_r - 1:
                f += g_r[i, j] * (p[i, j] - p[i + 1, j])
            if i > 0:
                f += g_r[i - 1, j] * (p[i, j] - p[i - 1, j])
            out[i, j] = f
    return out


def flux_residual_reference(
    g_t: np.ndarray, g_r: np.ndarray, c_t: np.ndarray, p: np.ndarray
) -> np.ndarray:
    """Readable NumPy form of :func:`flux_residual` (face fluxes, then their divergence)."""
    flux_t = g_t * (p[:, :-1] - p[:, 1:]) + c_t  # across theta faces, towards +theta
    flux_r = g_r * (p[:-1, :] - p[1:, :])  # across radial faces, towards +r
    out = np.zeros_like(p)
    out[:, :-1] += flux_t
    out[:, 1:] -= flux_t
    out[:-1, :] += flux_r
    out[1:, :] -= flux_r
    return out


def assemble_free_system_reference(
    g_t: np.ndarray, g_r: np.ndarray, c_t: np.ndarray, fixed: np.ndarray, p_fixed: np.ndarray
) -> tuple[sp.csr_matrix, np.ndarray]:
    """Readable form of :func:`assemble_free_system`: the full matrix, then its free block.

    Returns the free-free matrix (CSR) and right-hand side, unknowns numbered
    row by row like the compiled kernel.
    """
    n_r, n_t = fixed.shape
    num = np.arange(n_r * n_t).reshape(n_r, n_t)
    a, b = num[:, :-1].ravel(), num[:, 1:].ravel()
    c, d = num[:-1, :].ravel(), num[1:, :].ravel()
    g = np.concatenate([g_t.ravel(), g_r.ravel()])
    left = np.concatenate([a, c])
    right = np.concatenate([b, d])
    n = n_r * n_t
    off = sp.coo_matrix((-g, (left, right)), shape=(n, n))
    full = (off + off.T).tocsr()
    full = full - sp.diags(np.asarray(full.sum(axis=1)).ravel())
    rhs = np.zeros((n_r, n_t))
    rhs[:, 1:] += c_t
    rhs[:, :-1] -= c_t
    free = ~fixed.ravel()
    p_known = np.where(fixed, p_fixed, 0.0).ravel()
    rhs_free = rhs.ravel()[free] - full[free][:, ~free] @ p_known[~free]
    return full[free][:, free], rhs_free


@dataclass(frozen=True, slots=True)
class ComplementarityResult:
    """Pressure field of a complementarity solve and its status."""

    pressure: np.ndarray
    cavitated: np.ndarray
    iterations: int
    converged: bool


def _solve_fixed(op: PadOperator, fixed: np.ndarray, p_fixed: np.ndarray) -> np.ndarray:
    """Pressures with the ``fixed`` nodes held at ``p_fixed`` and the rest solved exactly."""
    rows, cols, vals, rhs, index = assemble_free_system(
        op.theta_conductance, op.radial_conductance, op.couette_flux, fixed, p_fixed
    )
    p = np.where(fixed, p_fixed, 0.0)
    if rhs.size:
        matrix = sp.csc_matrix((vals, (rows, cols)), shape=(rhs.size, rhs.size))
        p[~fixed] = spla.spsolve(matrix, rhs)[index[~fixed]]
    return p


def solve_complementarity(
    op: PadOperator,
    boundary: np.ndarray,
    p_boundary: np.ndarray,
    *,
    p_cav: float,
    max_iter: int = 200,
) -> ComplementarityResult:
    """Swift-Stieber pressure field: ``p >= p_cav`` with complementary outflow.

    Parameters
    ----------
    op : PadOperator
    boundary : ndarray of bool (n_r, n_theta)
        Nodes with a prescribed (edge) pressure.
    p_boundary : ndarray (n_r, n_theta)
        The prescribed pressures, Pa.
    p_cav : float
        Cavitation pressure, Pa.
    max_iter : int
        Cap on active-set updates; the result says whether the set settled.

    Notes
    -----
    Primal-dual active set: the cavitated set is updated to the nodes where
    ``lambda + c (p_cav - p) > 0`` with ``lambda = A p - b`` on the set and 0
    off it. Round-off margins (relative 1e-12 of the pressure and flux scales)
    keep a node on the boundary of the set from flipping back and forth.
    """
    cavitated = np.zeros_like(boundary)
    p = _solve_fixed(op, boundary, p_boundary)
    p_scale = max(float(np.max(np.abs(p - p_cav))), 1e-300)
    q_scale = max(float(np.max(np.abs(op.couette_flux))), 1e-300)
    for iteration in range(1, max_iter + 1):
        lam = flux_residual(op.theta_conductance, op.radial_conductance, op.couette_flux, p)
        below = p < p_cav - 1e-12 * p_scale
        new = ~boundary & ((~cavitated & below) | (cavitated & (lam > -1e-12 * q_scale)))
        if np.array_equal(new, cavitated):
            return ComplementarityResult(p, cavitated, iteration - 1, True)
        cavitated = new
        fixed = boundary | cavitated
        p = _solve_fixed(op, fixed, np.where(cavitated, p_cav, p_boundary))
    return ComplementarityResult(p, cavitated, max_iter, False)
