"""Readable reference of the film equations (NumPy + scipy.sparse), to test the kernels.

The same discretisation as :mod:`.reynolds`, written with whole-array operations
and an assembled sparse Jacobian solved by SuperLU: slow, but short enough to check
by eye against the equations of :mod:`.reynolds` and :mod:`turborotor.model.cavitation`. The tests
hold the compiled residual, Jacobian and solution to it.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from turborotor.bearing.film.reynolds import FilmProblem
from turborotor.model.cavitation import Cavitation

__all__ = ["reference_jacobian", "reference_residual", "reference_solve"]


def _geometry(prob: FilmProblem, e, v):
    ex, ey = e
    cc, sc = prob.cos_c[:, None], prob.sin_c[:, None]
    h_thf = prob.c_thf - ex * prob.cos_f[:, None] - ey * prob.sin_f[:, None]
    h_zf = prob.c_zf - ex * cc - ey * sc
    hdot = -(v[0] * cc + v[1] * sc) * np.ones_like(prob.c_cell)
    g_thf = h_thf**3 / (12 * prob.mu_thf)
    g_zf = h_zf**3 / (12 * prob.mu_zf)
    # distances from cell centre to the neighbour (or end) across each z-face
    dz = np.asarray(prob.dz_f)
    return h_thf, g_thf, g_zf, hdot, dz


def _state(prob: FilmProblem, u):
    """Pressure above cavitation and content, with their derivatives in u."""
    model = Cavitation(prob.model)
    groove = prob.groove >= 0
    u = np.where(groove, prob.u_fixed, u)
    if model in (Cavitation.NONE, Cavitation.HALF_SOMMERFELD):
        full = np.ones_like(u, dtype=bool)
    else:
        full = u >= 0
    p = prob.p_scale * np.where(full, u, 0.0)
    dp = np.where(full & ~groove, prob.p_scale, 0.0)
    jfo = model is Cavitation.JFO
    theta = np.where(full | (not jfo), 1.0, 1.0 + u)
    dth = np.where(~full & jfo & ~groove, 1.0, 0.0)
    return p, dp, theta, dth


def reference_residual(prob: FilmProblem, e, v, u) -> np.ndarray:
    """Cell mass balances (m^3/s; groove rows ``u - u_fixed``), shape (n_theta, n_z)."""
    h_thf, g_thf, g_zf, hdot, dz = _geometry(prob, e, v)
    p, _, theta, _ = _state(prob, u)
    r_dth = prob.radius * prob.d_theta
    upwind = np.roll(theta, 1, axis=0) if prob.u_mean >= 0 else theta
    q_theta = -g_thf * (p - np.roll(p, 1, axis=0)) / r_dth + prob.u_mean * h_thf * upwind
    ends = [np.full((p.shape[0], 1), prob.p_scale * prob.u_end[i]) for i in (0, 1)]
    p_ext = np.concatenate([ends[0], p, ends[1]], axis=1)
    q_z = -g_zf * np.diff(p_ext, axis=1) / dz
    width = prob.dz[None, :]  # axial cell lengths
    res = (np.roll(q_theta, -1, axis=0) - q_theta) * width
    res += (q_z[:, 1:] - q_z[:, :-1]) * r_dth + theta * hdot * r_dth * width
    if Cavitation(prob.model) is Cavitation.SWIFT_STIEBER:
        res += np.where(u < 0, _conductance(g_thf, g_zf, dz, prob) * u, 0.0)
    groove = prob.groove >= 0
    return np.where(groove, u - prob.u_fixed, res)


def _conductance(g_thf, g_zf, dz, prob) -> np.ndarray:
    r_dth = prob.radius * prob.d_theta
    a_th = (g_thf + np.roll(g_thf, -1, axis=0)) * prob.dz[None, :] / r_dth
    a_z = (g_zf[:, :-1] / dz[:-1] + g_zf[:, 1:] / dz[1:]) * r_dth
    return (a_th + a_z) * prob.p_scale


def reference_jacobian(prob: FilmProblem, e, v, u) -> sp.csr_matrix:
    """The generalised Jacobian ``dr/du`` as a sparse (N, N) matrix, index ``j n_z + k``."""
    n, m = prob.c_cell.shape
    h_thf, g_thf, g_zf, hdot, dz = _geometry(prob, e, v)
    _, dp, _, dth = _state(prob, u)
    index = np.arange(n * m).reshape(n, m)
    r_dth = prob.radius * prob.d_theta
    rows, cols, vals = [], [], []

    def add(row_sel, col_index, value):
        rows.append(index[row_sel])
        cols.append(col_index[row_sel])
        vals.append(value[row_sel])

    everywhere = np.ones((n, m), dtype=bool)
    east, west = np.roll(index, -1, axis=0), np.roll(index, 1, axis=0)
    width = prob.dz[None, :]
    ae = np.roll(g_thf, -1, axis=0) * width / r_dth
    aw = g_thf * width / r_dth
    a_s = g_zf[:, :-1] / dz[:-1] * r_dth
    a_n = g_zf[:, 1:] / dz[1:] * r_dth
    add(everywhere, index, (ae + aw + a_s + a_n) * dp)
    add(everywhere, east, -ae * np.roll(dp, -1, axis=0))
    add(everywhere, west, -aw * np.roll(dp, 1, axis=0))
    south, north = np.roll(index, 1, axis=1), np.roll(index, -1, axis=1)
    has_s = np.arange(m)[None, :] > 0
    has_n = np.arange(m)[None, :] < m - 1
    add(has_s & everywhere, south, -a_s * np.roll(dp, 1, axis=1))
    add(has_n & everywhere, north, -a_n * np.roll(dp, -1, axis=1))
    model = Cavitation(prob.model)
    if model is Cavitation.JFO:
        um, area = prob.u_mean, r_dth * width
        h_e = np.roll(h_thf, -1, axis=0)
        if um >= 0:
            add(everywhere, index, um * h_e * width * dth + hdot * area * dth)
            add(everywhere, west, -um * h_thf * width * np.roll(dth, 1, axis=0))
        else:
            add(everywhere, index, -um * h_thf * width * dth + hdot * area * dth)
            add(everywhere, east, um * h_e * width * np.roll(dth, -1, axis=0))
    if model is Cavitation.SWIFT_STIEBER:
        add(dp == 0, index, _conductance(g_thf, g_zf, dz, prob))
    J = sp.csr_matrix(
        (np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(n * m,) * 2
    )
    groove = (prob.groove >= 0).ravel()
    keep = sp.diags((~groove).astype(float))
    return (keep @ J + sp.diags(groove.astype(float))).tocsr()


def reference_solve(prob: FilmProblem, e, v, u0, *, tol=1e-10, max_iter=200):
    """Semismooth Newton with SuperLU; returns ``(u, iterations)``."""
    u = np.where(prob.groove >= 0, prob.u_fixed, u0).astype(float)
    _, g_thf, g_zf, _, dz = _geometry(prob, e, v)
    scale = np.where(prob.groove >= 0, 1.0, _conductance(g_thf, g_zf, dz, prob))

    def merit(x):
        r = reference_residual(prob, e, v, x) / scale
        return r, float(np.sum(r * r))

    r, f = merit(u)
    for it in range(max_iter):
        if np.max(np.abs(r)) <= tol:
            return u, it
        J = reference_jacobian(prob, e, v, u)
        du = spla.spsolve(J.tocsc(), -(r * scale).ravel()).reshape(u.shape)
        alpha = 1.0
        while alpha > 1e-12:
            r_new, f_new = merit(u + alpha * du)
            if f_new <= (1 - 1e-4 * alpha) * f:
                break
            alpha *= 0.5
        u, r, f = u + alpha * du, r_new, f_new
    return u, max_iter
