r"""Direct solver for periodic block-tridiagonal systems (the film Jacobian).

The finite-volume film equations couple each cell to its four neighbours. With the
unknowns ordered column by column (all ``n_z`` cells of one theta column form a
block), the matrix is block tridiagonal with a periodic wrap in theta:

.. math::

    A_j x_{j-1} + B_j x_j + C_j x_{j+1} = d_j, \qquad j = 0 \dots n-1,
    \qquad x_{-1} \equiv x_{n-1},\; x_n \equiv x_0,

where ``B_j`` is tridiagonal (the axial coupling) and ``A_j``, ``C_j`` are diagonal
(the circumferential coupling of a five-point stencil). Block Gaussian elimination
keeps the last block ``x_{n-1}`` as a border: the forward sweep produces

.. math::

    x_j = y_j - E_j x_{j+1} - F_j x_{n-1},\qquad E_j = M_j^{-1} C_j,

with the Schur blocks ``M_j = B_j - A_j E_{j-1}``; a backward sweep turns this into
``x_j = g_j - G_j x_{n-1}`` and the last block row gives a dense ``n_z x n_z``
system for ``x_{n-1}``. The cost is ``O(n n_z^3)`` to factor and ``O(n n_z^2)`` per
right-hand side, so a factorisation serves the Newton step and the four
perturbation solves of the force coefficients alike. No pivoting across blocks is
done: the film Jacobian is an M-matrix in the full film and close to one elsewhere
(the dense block inverses use partial pivoting). The dense block inverses and
products of blocks wider than :data:`SMALL_BLOCK` are LAPACK/BLAS calls
(``getrf``/``getri``, ``gemm``): at ``n_z`` = 28 they factor a 180-column film in 0.7
times the time of plain compiled loops, at 16 in 0.7 times too. Narrower blocks use
compiled loops (Gauss-Jordan with partial pivoting, plain products), which the
call overheads of the library routines outweigh: 0.64 times their time at 72 x 8
(the axial half of a 72 x 16 film, :mod:`.symmetry`).

References
----------
.. [1] G. H. Golub and C. F. Van Loan, *Matrix Computations*, 4th ed., Johns
   Hopkins, 2013, sec. 4.5 (block tridiagonal systems).
"""

from __future__ import annotations

import numba as nb
import numpy as np

__all__ = ["SMALL_BLOCK", "factor_cyclic", "solve_cyclic"]

#: widest block (``n_z``) factored with compiled loops rather than LAPACK/BLAS calls
SMALL_BLOCK = 8


@nb.njit(cache=True, error_model="numpy", nogil=True)
def factor_cyclic(A, Bd, Bl, Bu, C, Minv, G, Sinv):
    """Factor a periodic block-tridiagonal matrix in place.

    Parameters
    ----------
    A, C : ndarray, shape (n, m)
        Diagonals of the blocks coupling column ``j`` to ``j - 1`` and ``j + 1``.
    Bd, Bl, Bu : ndarray, shape (n, m)
        Diagonal, sub-diagonal (coupling ``k`` to ``k - 1``) and super-diagonal
        (``k`` to ``k + 1``) of the tridiagonal blocks ``B_j``; ``Bl[:, 0]`` and
        ``Bu[:, m - 1]`` are ignored.
    Minv, G : ndarray, shape (n, m, m)
        Output: inverses of the Schur blocks and the border coupling blocks.
    Sinv : ndarray, shape (m, m)
        Output: inverse of the final border system.

    Notes
    -----
    Needs ``n >= 3``.
    """
    n, m = A.shape
    M = np.empty((m, m))
    rhs = np.empty((m, m))
    small = m <= SMALL_BLOCK
    for j in range(n - 1):
        _tridiag_block(Bd[j], Bl[j], Bu[j], M)
        if j > 0:
            # M_j = B_j - A_j E_{j-1} with E_{j-1} = Minv_{j-1} diag(C_{j-1})
            for r in range(m):
                for s in range(m):
                    M[r, s] -= A[j, r] * Minv[j - 1, r, s] * C[j - 1, s]
        if small:
            _invert(M, Minv[j])
        else:
            Minv[j] = np.linalg.inv(M)
        # right side of the border coupling F_j (stored in G[j] until the backward sweep)
        if j == 0:
            rhs[:] = 0.0
            for r in range(m):
                rhs[r, r] = A[0, r]
        else:
            for r in range(m):
                for s in range(m):
                    rhs[r, s] = -A[j, r] * G[j - 1, r, s]
        if j == n - 2:
            for r in range(m):
                rhs[r, r] += C[j, r]
        if small:
            _product(Minv[j], rhs, G[j], False)
        else:
            G[j] = Minv[j] @ rhs
    # backward sweep: G_j = F_j - E_j G_{j+1}
    for j in range(n - 3, -1, -1):
        for r in range(m):
            for s in range(m):
                rhs[r, s] = C[j, r] * G[j + 1, r, s]
        if small:
            _product(Minv[j], rhs, G[j], True)
        else:
            G[j] -= Minv[j] @ rhs
    # border: S = B_{n-1} - A_{n-1} G_{n-2} - C_{n-1} G_0
    _tridiag_block(Bd[n - 1], Bl[n - 1], Bu[n - 1], M)
    for r in range(m):
        for s in range(m):
            M[r, s] -= A[n - 1, r] * G[n - 2, r, s] + C[n - 1, r] * G[0, r, s]
    if small:
        _invert(M, Sinv)
    else:
        Sinv[:] = np.linalg.inv(M)


@nb.njit(cache=True, error_model="numpy", nogil=True)
def solve_cyclic(A, C, Minv, G, Sinv, d, x):
    """Solve with a factorisation from :func:`factor_cyclic`.

    Parameters
    ----------
    A, C : ndarray, shape (n, m)
        The coupling diagonals that were factored.
    Minv, G, Sinv : ndarray
        The factorisation.
    d : ndarray, shape (n, m)
        Right-hand side.
    x : ndarray, shape (n, m)
        Output (may not alias ``d``).
    """
    n, m = d.shape
    work = np.empty(m)
    # forward: y_j = Minv_j (d_j - A_j y_{j-1}), kept in x
    for j in range(n - 1):
        for r in range(m):
            work[r] = d[j, r] - (A[j, r] * x[j - 1, r] if j > 0 else 0.0)
        _matvec(Minv[j], work, x[j], False)
    # backward: g_j = y_j - Minv_j (C_j g_{j+1})
    for j in range(n - 3, -1, -1):
        for r in range(m):
            work[r] = C[j, r] * x[j + 1, r]
        _matvec(Minv[j], work, x[j], True)
    for r in range(m):
        work[r] = d[n - 1, r] - A[n - 1, r] * x[n - 2, r] - C[n - 1, r] * x[0, r]
    _matvec(Sinv, work, x[n - 1], False)
    for j in range(n - 1):
        _matvec(G[j], x[n - 1], x[j], True)


@nb.njit(cache=True, error_model="numpy", nogil=True)
def _invert(M, out):
    """``out = M^-1`` by Gauss-Jordan elimination with partial pivoting (``M`` is
    overwritten)."""
    m = M.shape[0]
    for r in range(m):
        for s in range(m):
            out[r, s] = 0.0
        out[r, r] = 1.0
    for c in range(m):
        p = c
        for r in range(c + 1, m):
            if abs(M[r, c]) > abs(M[p, c]):
                p = r
        if p != c:
            for s in range(m):
                M[c, s], M[p, s] = M[p, s], M[c, s]
                out[c, s], out[p, s] = out[p, s], out[c, s]
        d = 1.0 / M[c, c]
        for s in range(m):
            M[c, s] *= d
            out[c, s] *= d
        for r in range(m):
            f = M[r, c]
            if r == c or f == 0.0:
                continue
            for s in range(m):
                M[r, s] -= f * M[c, s]
                out[r, s] -= f * out[c, s]


@nb.njit(cache=True, error_model="numpy", nogil=True)
def _product(a, b, out, subtract):
    """``out = a b`` or ``out -= a b`` (square blocks)."""
    m = a.shape[0]
    for r in range(m):
        for s in range(m):
            acc = 0.0
            for q in range(m):
                acc += a[r, q] * b[q, s]
            out[r, s] = out[r, s] - acc if subtract else acc


@nb.njit(cache=True, error_model="numpy", nogil=True)
def _tridiag_block(d, lo, up, out):
    m = d.shape[0]
    for r in range(m):
        for s in range(m):
            out[r, s] = 0.0
        out[r, r] = d[r]
        if r > 0:
            out[r, r - 1] = lo[r]
        if r < m - 1:
            out[r, r + 1] = up[r]


@nb.njit(cache=True, error_model="numpy", nogil=True)
def _matvec(a, x, out, subtract):
    """``out = a x`` or ``out -= a x``."""
    m = a.shape[0]
    for r in range(m):
        acc = 0.0
        for q in range(m):
            acc += a[r, q] * x[q]
        out[r] = out[r] - acc if subtract else acc
