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

solved exactly by a primal-dual active-set iteration (each step one direct
solve, a banded Cholesky factorisation of the free-node system); for the
M-matrix ``A`` of this scheme the iteration is monotone and ends in finitely
many steps [3]_. The kernels are compiled; each keeps a readable NumPy/SciPy
``*_reference`` twin that the tests hold it to.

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

import functools
from dataclasses import dataclass

import numba
import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from turborotor.bearing.thrust.geometry import ThrustPadGeometry
from turborotor.model.grids import ThrustGrid

__all__ = [
    "ComplementarityResult",
    "PadOperator",
    "PadStatics",
    "active_set",
    "assemble_free_system",
    "assemble_free_system_reference",
    "build_operator",
    "build_operator_reference",
    "control_volume_bounds",
    "film_at",
    "film_integral_at",
    "flux_residual",
    "flux_residual_reference",
    "operator_coefficients",
    "pad_statics",
    "solve_complementarity",
    "solve_complementarity_reference",
    "solve_fixed_banded",
    "solve_fixed_reference",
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


@dataclass(frozen=True, slots=True)
class PadStatics:
    """What a pad solve needs of the geometry and grid alone (read-only arrays).

    Attributes
    ----------
    r, theta : ndarray (n_r,), (n_theta,)
        Node radii (m) and angles (rad).
    r_s, r_n, th_w, th_e : ndarray
        Control-volume bounds (:func:`control_volume_bounds`).
    cell_area : ndarray (n_r, n_theta)
        Area of each control volume, m^2.
    column_area : ndarray (n_theta,)
        Area of each column of volumes (``cell_area`` summed over ``r``), m^2.
    """

    r: np.ndarray
    theta: np.ndarray
    r_s: np.ndarray
    r_n: np.ndarray
    th_w: np.ndarray
    th_e: np.ndarray
    cell_area: np.ndarray
    column_area: np.ndarray


@functools.lru_cache(maxsize=64)
def pad_statics(geometry: ThrustPadGeometry, grid: ThrustGrid) -> PadStatics:
    """The :class:`PadStatics` of a pad on a grid, computed once per (frozen) pair."""
    r, theta = grid.nodes(geometry)
    r_s, r_n, th_w, th_e = control_volume_bounds(geometry, grid)
    area = 0.5 * (r_n**2 - r_s**2)[:, None] * (th_e - th_w)[None, :]
    out = PadStatics(r, theta, r_s, r_n, th_w, th_e, area, np.sum(area, axis=0))
    for name in out.__slots__:
        getattr(out, name).setflags(write=False)
    return out


@numba.njit(cache=True, nogil=True, inline="always")
def film_at(theta, c_min, slope, kink):  # pragma: no cover - compiled
    """Film ``h(theta)`` of :meth:`ThrustPadGeometry.film` for one angle, m."""
    return c_min + slope * max(kink - theta, 0.0)


@numba.njit(cache=True, nogil=True)
def film_integral_at(a, b, c_min, slope, kink, power):  # pragma: no cover - compiled
    """:meth:`ThrustPadGeometry.film_integral` from ``a`` to ``b`` for one interval.

    The same closed forms in the same order of operations (``power`` 3 or -1).
    """
    lo_taper, hi_taper = min(a, kink), min(b, kink)
    lo_land, hi_land = max(a, kink), max(b, kink)
    ha = film_at(lo_taper, c_min, slope, kink)
    hb = film_at(hi_taper, c_min, slope, kink)
    length = hi_taper - lo_taper
    if power == 3:
        taper = length * (ha**3 + ha**2 * hb + ha * hb**2 + hb**3) / 4.0
        return taper + (hi_land - lo_land) * c_min**3
    x = (ha - hb) / hb
    ratio = 1.0 - 0.5 * x if abs(x) < 1e-8 else np.log1p(x) / x
    return length * ratio / hb + (hi_land - lo_land) * (1.0 / c_min)


@numba.njit(cache=True, nogil=True)
def operator_coefficients(
    r, theta, r_s, r_n, th_w, th_e, c_min, slope, kink, fluidity, omega
):  # pragma: no cover - compiled
    """Compiled face coefficients ``(g_t, g_r, c_t)`` of :func:`build_operator_reference`."""
    n_r, n_t = r.size, theta.size
    dr = r[1] - r[0]
    dth = theta[1] - theta[0]
    g_t = np.empty((n_r, n_t - 1))
    c_t = np.empty((n_r, n_t - 1))
    g_r = np.empty((n_r - 1, n_t))
    h3_cv = np.empty(n_t)
    for j in range(n_t):
        h3_cv[j] = film_integral_at(th_w[j], th_e[j], c_min, slope, kink, 3) / 12.0
    for j in range(n_t - 1):
        h_face = film_at(0.5 * (theta[j + 1] + theta[j]), c_min, slope, kink)
        k_face = h_face**3 / 12.0
        for i in range(n_r):
            phi = 0.5 * (fluidity[i, j + 1] + fluidity[i, j])
            g_t[i, j] = phi * k_face * np.log(r_n[i] / r_s[i]) / dth
            c_t[i, j] = 0.5 * omega * h_face * (0.5 * (r_n[i] ** 2 - r_s[i] ** 2))
    for i in range(n_r - 1):
        r_face = 0.5 * (r[i + 1] + r[i])
        for j in range(n_t):
            phi = 0.5 * (fluidity[i + 1, j] + fluidity[i, j])
            g_r[i, j] = phi * r_face * h3_cv[j] / dr
    return g_t, g_r, c_t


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
    viscosity, the natural average for a conductance in series). Compiled
    (:func:`operator_coefficients`) on the cached :func:`pad_statics`;
    :func:`build_operator_reference` is the NumPy form.
    """
    st = pad_statics(geometry, grid)
    g_t, g_r, c_t = operator_coefficients(
        st.r,
        st.theta,
        st.r_s,
        st.r_n,
        st.th_w,
        st.th_e,
        float(c_min),
        geometry.slope,
        geometry.taper_arc,
        np.ascontiguousarray(fluidity, dtype=float),
        float(omega),
    )
    return PadOperator(g_t, g_r, c_t, st.cell_area)


def build_operator_reference(
    geometry: ThrustPadGeometry,
    grid: ThrustGrid,
    *,
    c_min: float,
    fluidity: np.ndarray,
    omega: float,
) -> PadOperator:
    """Readable NumPy form of :func:`build_operator` (film integrals of the geometry)."""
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


def solve_fixed_reference(op: PadOperator, fixed: np.ndarray, p_fixed: np.ndarray) -> np.ndarray:
    """Readable form of :func:`solve_fixed_banded`: SciPy's sparse direct solve (SuperLU)."""
    rows, cols, vals, rhs, index = assemble_free_system(
        op.theta_conductance, op.radial_conductance, op.couette_flux, fixed, p_fixed
    )
    p = np.where(fixed, p_fixed, 0.0)
    if rhs.size:
        matrix = sp.csc_matrix((vals, (rows, cols)), shape=(rhs.size, rhs.size))
        p[~fixed] = spla.spsolve(matrix, rhs)[index[~fixed]]
    return p


def solve_complementarity_reference(
    op: PadOperator,
    boundary: np.ndarray,
    p_boundary: np.ndarray,
    *,
    p_cav: float,
    max_iter: int = 200,
) -> ComplementarityResult:
    """Readable form of :func:`solve_complementarity`: NumPy active-set loop, sparse solves.

    The same iteration, margins and stopping rule as the compiled kernel, with
    every linear solve done by :func:`solve_fixed_reference`.
    """
    cavitated = np.zeros_like(boundary)
    p = solve_fixed_reference(op, boundary, p_boundary)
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
        p = solve_fixed_reference(op, fixed, np.where(cavitated, p_cav, p_boundary))
    return ComplementarityResult(p, cavitated, max_iter, False)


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
    p = p_fixed.copy()
    if n == 0:
        return p
    # half bandwidth: the largest number gap between free neighbours
    bw = 0
    for i in range(n_r):
        for j in range(n_t):
            k = index[i, j]
            if k >= 0:
                if i + 1 < n_r and index[i + 1, j] >= 0:
                    bw = max(bw, abs(index[i + 1, j] - k))
                if j + 1 < n_t and index[i, j + 1] >= 0:
                    bw = max(bw, abs(index[i, j + 1] - k))
    # band[m, d] holds A[m + d, m] (column m of the lower band, diagonal at d = 0)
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
    # right-looking Cholesky: scale column m, then update the trailing band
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
    # L y = b (by columns), then L^T x = y (by rows), in place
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
