"""Compiled first-order equations of motion of a :class:`~.system.TransientSystem`.

``y = [q, q', omega_k]`` (length ``N = 2 n + r``) and ``y' = f(t, y)`` as written in
:mod:`turborotor.nonlinear.system`. :func:`derivative` evaluates every film once
(one call of the tier dispatcher per film); :func:`jacobian` gives the dense
``df/dy`` with the films' analytic Jacobians. Both take the system as its
:class:`~.system.SystemArrays` and write into caller-owned arrays, so a step
loop that calls them allocates nothing per step.

The first ``n`` rows of ``df/dy`` are always ``[0, I, 0]``; :func:`jacobian`
writes only the other ``m = n + r`` rows (shape (m, N)), which the implicit
integrator's linear solve uses as they are.
"""

from __future__ import annotations

import math

import numba as nb

from turborotor.nonlinear.films import film_loads

__all__ = ["derivative", "jacobian"]


@nb.njit(cache=True, nogil=True)
def _film_kinematics(s, f, y):
    """Relative position and velocity of film ``f`` and its surface speeds."""
    n = s.n
    ex = s.film_offset[f, 0]
    ey = s.film_offset[f, 1]
    vx = 0.0
    vy = 0.0
    for i in range(n):
        dx = s.film_map[f, 0, i]
        dy = s.film_map[f, 1, i]
        ex += dx * y[i]
        ey += dy * y[i]
        vx += dx * y[n + i]
        vy += dy * y[n + i]
    wj = s.film_ratio[f, 0] * s.speed
    wb = s.film_ratio[f, 1] * s.speed
    if s.film_spin[f, 0] >= 0:
        wj += y[2 * n + s.film_spin[f, 0]]
    if s.film_spin[f, 1] >= 0:
        wb += y[2 * n + s.film_spin[f, 1]]
    return ex, ey, vx, vy, wj, wb


@nb.njit(cache=True, nogil=True)
def _evaluate_films(s, y, want_jac):
    """All films at ``y`` into ``s.film_out`` (and ``s.film_jac``); first failure code."""
    status = 0
    for f in range(s.film_tier.shape[0]):
        ex, ey, vx, vy, wj, wb = _film_kinematics(s, f, y)
        st = film_loads(
            s.film_tier[f], s.film_params[f], ex, ey, vx, vy, wj, wb,
            s.film_out[f], s.film_jac[f], want_jac,
        )  # fmt: skip
        if st != 0 and status == 0:
            status = st
    return status


@nb.njit(cache=True, nogil=True)
def derivative(t, y, s, out):
    """``out = f(t, y)``; returns the films' status (0: valid).

    Parameters
    ----------
    t : float
        Time, s (the imbalance angle is ``Omega t``).
    y : ndarray, shape (N,)
    s : SystemArrays
    out : ndarray, shape (N,)
    """
    n = s.n
    status = _evaluate_films(s, y, False)
    if status != 0:
        return status
    ct = math.cos(s.speed * t)
    st = math.sin(s.speed * t)
    for i in range(n):
        out[i] = y[n + i]
        acc = s.b_static[i] + s.b_cos[i] * ct + s.b_sin[i] * st
        for j in range(n):
            acc -= s.a_k[i, j] * y[j] + s.a_c[i, j] * y[n + j]
        out[n + i] = acc
    for k in range(s.n_spin):
        out[2 * n + k] = 0.0
        if not s.g_active[k]:
            continue
        wk = y[2 * n + k]
        for i in range(n):
            acc = 0.0
            for j in range(n):
                acc += s.a_g[k, i, j] * y[n + j]
            out[n + i] -= wk * acc
    for f in range(s.film_tier.shape[0]):
        fx = s.film_out[f, 0]
        fy = s.film_out[f, 1]
        for i in range(n):
            out[n + i] += s.film_gain[f, i, 0] * fx + s.film_gain[f, i, 1] * fy
        for side in range(2):
            k = s.film_spin[f, side]
            if k >= 0:
                out[2 * n + k] += s.film_out[f, 2 + side] / s.spin_inertia[k]
    return 0


@nb.njit(cache=True, nogil=True)
def jacobian(t, y, s, jz):
    """Rows ``n..N-1`` of ``df/dy`` into ``jz`` (shape (n + r, N)); returns the status."""
    n = s.n
    status = _evaluate_films(s, y, True)
    if status != 0:
        return status
    jz[:, :] = 0.0
    for i in range(n):
        for j in range(n):
            jz[i, j] = -s.a_k[i, j]
            jz[i, n + j] = -s.a_c[i, j]
    for k in range(s.n_spin):
        if not s.g_active[k]:
            continue
        wk = y[2 * n + k]
        for i in range(n):
            acc = 0.0
            for j in range(n):
                jz[i, n + j] -= wk * s.a_g[k, i, j]
                acc += s.a_g[k, i, j] * y[n + j]
            jz[i, 2 * n + k] -= acc
    for f in range(s.film_tier.shape[0]):
        _film_rows(s, f, jz)
    return 0


@nb.njit(cache=True, nogil=True)
def _film_rows(s, f, jz):
    """Add film ``f``'s chain-rule terms to ``jz`` (force rows and torque rows)."""
    n = s.n
    jac = s.film_jac[f]
    spin_j = s.film_spin[f, 0]
    spin_b = s.film_spin[f, 1]
    # d(force, torques)/dq and /dq' through e = D q + d, v = D q'
    for c in range(n):
        dx = s.film_map[f, 0, c]
        dy = s.film_map[f, 1, c]
        if dx == 0.0 and dy == 0.0:
            continue
        for r in range(4):
            de = jac[r, 0] * dx + jac[r, 1] * dy
            dv = jac[r, 2] * dx + jac[r, 3] * dy
            if r < 2:
                for i in range(n):
                    g = s.film_gain[f, i, r]
                    jz[i, c] += g * de
                    jz[i, n + c] += g * dv
            else:
                k = spin_j if r == 2 else spin_b
                if k >= 0:
                    jz[n + k, c] += de / s.spin_inertia[k]
                    jz[n + k, n + c] += dv / s.spin_inertia[k]
    # d/d(omega_k) through the surface speeds
    for side in range(2):
        k = s.film_spin[f, side]
        if k < 0:
            continue
        for r in range(4):
            dw = jac[r, 4 + side]
            if r < 2:
                for i in range(n):
                    jz[i, 2 * n + k] += s.film_gain[f, i, r] * dw
            else:
                kk = spin_j if r == 2 else spin_b
                if kk >= 0:
                    jz[n + kk, 2 * n + k] += dw / s.spin_inertia[kk]
