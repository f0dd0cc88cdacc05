"""Readable NumPy/SciPy forms of the thrust pad's compiled kernels, for the tests.

Each ``*_reference`` function computes what its compiled twin in :mod:`.reynolds` or
:mod:`.complementarity` computes, with array expressions and sparse direct solves.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from turborotor.bearing.thrust.complementarity import ComplementarityResult
from turborotor.bearing.thrust.geometry import ThrustPadGeometry
from turborotor.bearing.thrust.reynolds import (
    PadOperator,
    assemble_free_system,
    control_volume_bounds,
    flux_residual,
)
from turborotor.model.grids import ThrustGrid

__all__ = [
    "assemble_free_system_reference",
    "build_operator_reference",
    "flux_residual_reference",
    "solve_complementarity_reference",
    "solve_fixed_reference",
]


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
