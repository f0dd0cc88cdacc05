r"""The Swift-Stieber complementarity solve of a thrust pad's Reynolds operator.

.. math::

    A p - b \ge 0, \quad p - p_{cav} \ge 0, \quad (A p - b)(p - p_{cav}) = 0,

with ``A`` and ``b`` the free-node system of :mod:`.reynolds`, solved by a
primal-dual active-set iteration [1]_ whose every step is one banded Cholesky
solve (:func:`solve_fixed_banded`). :mod:`.numpy_reference` holds the readable
NumPy/SciPy twins.

References
----------
.. [1] Hintermüller, M., Ito, K., Kunisch, K. (2002). The primal-dual active set
   strategy as a semismooth Newton method. SIAM J. Optim., 13(3), 865-888.
"""

from __future__ import annotations

from dataclasses import dataclass

import numba
import numpy as np

from turborotor.bearing.thrust.reynolds import PadOperator, flux_residual

__all__ = ["ComplementarityResult", "active_set", "solve_complementarity", "solve_fixed_banded"]


@dataclass(frozen=True, slots=True)
class ComplementarityResult:
    """Pressure field of a complementarity solve and its status."""

    pressure: np.ndarray
    cavitated: np.ndarray
    iterations: int
    converged: bool


@numba.njit(cache=True, nogil=True)
def _numbering(fixed):  # pragma: no cover - compiled
    """Numbers of the free nodes, along the shorter grid direction first (-1 for fixed
    nodes), and their count."""
    n_r, n_t = fixed.shape
    radial_first = n_r <= n_t
    outer, inner = (n_t, n_r) if radial_first else (n_r, n_t)
    index = -np.ones((n_r, n_t), dtype=np.int64)
    n = 0
    for a in range(outer):
        for c in range(inner):
            i, j = (c, a) if radial_first else (a, c)
            if not fixed[i, j]:
                index[i, j] = n
                n += 1
    return index, n


@numba.njit(cache=True, nogil=True)
def _half_bandwidth(index):  # pragma: no cover - compiled
    """The largest number gap between free neighbours."""
    n_r, n_t = index.shape
    bw = 0
    for i in range(n_r):
        for j in range(n_t):
            k = index[i, j]
            if k >= 0:
                if i + 1 < n_r and index[i + 1, j] >= 0:
                    bw = max(bw, abs(index[i + 1, j] - k))
                if j + 1 < n_t and index[i, j + 1] >= 0:
                    bw = max(bw, abs(index[i, j + 1] - k))
    return bw


@numba.njit(cache=True, nogil=True)
def _band_system(g_t, g_r, c_t, index, p_fixed, n, bw):  # pragma: no cover - compiled
    """The free-node system as a lower band: ``band[m, d]`` holds A[m + d, m] (column m,
    diagonal at d = 0), with its right-hand side."""
    n_r, n_t = index.shape
    band = np.zeros((n, bw + 1))
    x = np.zeros(n)
    for i in range(n_r):
        for j in range(n_t):
            k = index[i, j]
            if k < 0:
                continue
            diag = 0.0
            f = 0.0
            if j > 0:
                f += c_t[i, j - 1]
            if j < n_t - 1:
                f -= c_t[i, j]
            for di, dj in ((0, 1), (0, -1), (1, 0), (-1, 0)):
                ii, jj = i + di, j + dj
                if ii < 0 or ii >= n_r or jj < 0 or jj >= n_t:
                    continue
                g = g_t[i, min(j, jj)] if di == 0 else g_r[min(i, ii), j]
                diag += g
                kk = index[ii, jj]
                if kk < 0:
                    f += g * p_fixed[ii, jj]
                elif kk > k:
                    band[k, kk - k] = -g
            band[k, 0] = diag
            x[k] = f
    return band, x


@numba.njit(cache=True, nogil=True)
def _cholesky_solve(band, x, bw):  # pragma: no cover - compiled
    """Factor the band in place (right-looking Cholesky: scale column m, then update
    the trailing band) and overwrite ``x`` with the solution: L y = b by columns, then
    L^T x = y by rows."""
    n = x.size
    for m in range(n):
        d = np.sqrt(band[m, 0])
        band[m, 0] = d
        top = min(bw, n - 1 - m)
        for e in range(1, top + 1):
            band[m, e] /= d
        for e in range(1, top + 1):
            l_em = band[m, e]
            col = m + e
            for q in range(e, top + 1):
                band[col, q - e] -= band[m, q] * l_em
    for m in range(n):
        x[m] /= band[m, 0]
        y_m = x[m]
        for e in range(1, min(bw, n - 1 - m) + 1):
            x[m + e] -= band[m, e] * y_m
    for m in range(n - 1, -1, -1):
        s = x[m]
        for e in range(1, min(bw, n - 1 - m) + 1):
            s -= band[m, e] * x[m + e]
        x[m] = s / band[m, 0]


@numba.njit(cache=True, nogil=True)
def solve_fixed_banded(g_t, g_r, c_t, fixed, p_fixed):  # pragma: no cover - compiled
    """Pressures with the ``fixed`` nodes held at ``p_fixed`` and the rest solved exactly.

    The free nodes are numbered along the shorter grid direction first, so
    that the symmetric positive definite system of :func:`assemble_free_system`
    has a half bandwidth ``b`` of at most ``min(n_r, n_theta)`` (``n_r - 2`` on
    a pad with both radial edges fixed). The band is factored in place by
    Cholesky, ``A = L L^T`` (no pivoting is needed for a symmetric positive
    definite matrix [1]_), column by column with the trailing updates
    innermost and contiguous, then solved by forward and back substitution:
    ``n b^2 / 2`` multiply-adds for ``n`` free nodes, and no matrix objects to
    build (:func:`solve_fixed_reference` is the sparse-LU form).

    Parameters
    ----------
    g_t, g_r, c_t : ndarray
        Face conductances and Couette fluxes (:class:`PadOperator`).
    fixed : ndarray of bool (n_r, n_theta)
        Nodes whose pressure is prescribed. Every connected set of free nodes
        must touch a fixed node (the system is singular otherwise).
    p_fixed : ndarray (n_r, n_theta)
        Their pressures; entries of free nodes are ignored.

    Returns
    -------
    ndarray (n_r, n_theta)
        The pressure field, ``p_fixed`` at the fixed nodes.

    References
    ----------
    .. [1] Golub, G. H., Van Loan, C. F. (2013). Matrix Computations, 4th ed.,
       sections 4.2-4.3 (positive definite and banded systems). Johns Hopkins
       University Press.
    """
    n_r, n_t = fixed.shape
    index, n = _numbering(fixed)
    p = p_fixed.copy()
    if n == 0:
        return p
    bw = _half_bandwidth(index)
    band, x = _band_system(g_t, g_r, c_t, index, p_fixed, n, bw)
    _cholesky_solve(band, x, bw)
    for i in range(n_r):
        for j in range(n_t):
            k = index[i, j]
            if k >= 0:
                p[i, j] = x[k]
    return p


@numba.njit(cache=True, nogil=True)
def active_set(g_t, g_r, c_t, boundary, p_boundary, p_cav, max_iter):  # pragma: no cover
    """Compiled primal-dual active-set loop of :func:`solve_complementarity`.

    Returns ``(pressure, cavitated, iterations, converged)``; every linear
    solve is :func:`solve_fixed_banded`.
    """
    n_r, n_t = boundary.shape
    cavitated = np.zeros((n_r, n_t), dtype=np.bool_)
    p = solve_fixed_banded(g_t, g_r, c_t, boundary, p_boundary)
    p_scale = max(np.max(np.abs(p - p_cav)), 1e-300)
    q_scale = max(np.max(np.abs(c_t)), 1e-300)
    fixed = boundary.copy()
    p_fixed = p_boundary.copy()
    for iteration in range(1, max_iter + 1):
        lam = flux_residual(g_t, g_r, c_t, p)
        changed = False
        for i in range(n_r):
            for j in range(n_t):
                if boundary[i, j]:
                    continue
                if cavitated[i, j]:
                    new = lam[i, j] > -1e-12 * q_scale
                else:
                    new = p[i, j] < p_cav - 1e-12 * p_scale
                if new != cavitated[i, j]:
                    changed = True
                    cavitated[i, j] = new
                    fixed[i, j] = new
                    p_fixed[i, j] = p_cav if new else p_boundary[i, j]
        if not changed:
            return p, cavitated, iteration - 1, True
        p = solve_fixed_banded(g_t, g_r, c_t, fixed, p_fixed)
    return p, cavitated, max_iter, False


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
    keep a node on the boundary of the set from flipping back and forth. The
    loop and its linear solves (banded Cholesky, :func:`solve_fixed_banded`)
    are compiled; :func:`solve_complementarity_reference` is the same iteration
    in NumPy with sparse solves.
    """
    p, cavitated, iterations, converged = active_set(
        op.theta_conductance,
        op.radial_conductance,
        op.couette_flux,
        np.ascontiguousarray(boundary, dtype=np.bool_),
        np.ascontiguousarray(p_boundary, dtype=float),
        float(p_cav),
        int(max_iter),
    )
    return ComplementarityResult(p, cavitated, int(iterations), bool(converged))
