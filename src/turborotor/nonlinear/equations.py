"""Compiled first-order equations of motion of a :class:`~.system.TransientSystem`.

``y = [q, q', omega_k]`` (length ``N = 2 n + r``) and ``y' = f(t, y)`` as written in
:mod:`turborotor.nonlinear.system`. :func:`derivative` evaluates every film once
(a short-bearing film by a direct call of its closed form, the others through the
tier dispatcher, whose arguments include all the tiers' data: on the floating-ring
Jeffcott rotor four short-bearing films cost 0.29 us called directly and 2.0 us
through the dispatcher, and the whole run-up 19 % less CPU time with the direct
call, 6.06 s against 7.44 s); :func:`jacobian` gives the dense
``df/dy`` with the films' analytic Jacobians. Both take the system as its
:class:`~.system.SystemArrays` and write into caller-owned arrays, so a step
loop that calls them allocates nothing per step.

The first ``n`` rows of ``df/dy`` are always ``[0, I, 0]``; :func:`jacobian`
writes only the other ``m = n + r`` rows (shape (m, N)), which the implicit
integrator's linear solve uses as they are.

Cost: every dense product is written column by column (``acc += A[:, j] y_j``
over the contiguous transposed matrices of :class:`~.system.SystemArrays`), an
``axpy`` the compiler vectorises without changing the order of any sum (no
``fastmath``: the films' status tests rely on NaN comparisons); the films use
the sparse columns of their maps. A derivative is then about ``2 n^2``
multiply-adds of the linear part, ``2 n`` per film and the films themselves.
"""

from __future__ import annotations

import math

import numba as nb

from turborotor.bearing.film.short_bearing import short_bearing_loads
from turborotor.nonlinear.films import FilmTier, film_loads

_SHORT = FilmTier.SHORT_BEARING.value

__all__ = ["derivative", "jacobian"]


@nb.njit(cache=True, nogil=True, inline="always")
def _evaluate_films(s, shaft, y, want_jac):
    """All films at ``y`` into ``s.film_out`` (and ``s.film_jac``); first failure code.

    Each film's relative position and velocity ``e = D_f q + d_f``, ``v = D_f q'``
    from the sparse columns of ``D_f``, and its surface speeds at the shaft speed
    ``shaft`` (rad/s). (The arrays are
    taken out of ``s`` once: attribute access inside the loop costs reference
    counting per film.)
    """
    n = s.n
    status = 0
    offset, nnz, cols, rows = s.film_offset, s.film_nnz, s.film_cols, s.film_rows
    ratio, spin, params, tier = s.film_ratio, s.film_spin, s.film_params, s.film_tier
    loads, jac, data = s.film_out, s.film_jac, s.film_data
    for f in range(tier.shape[0]):
        ex = offset[f, 0]
        ey = offset[f, 1]
        vx = 0.0
        vy = 0.0
        for k in range(nnz[f]):
            i = cols[f, k]
            dx = rows[f, 0, k]
            dy = rows[f, 1, k]
            ex += dx * y[i]
            ey += dy * y[i]
            vx += dx * y[n + i]
            vy += dy * y[n + i]
        wj = ratio[f, 0] * shaft
        wb = ratio[f, 1] * shaft
        if spin[f, 0] >= 0:
            wj += y[2 * n + spin[f, 0]]
        if spin[f, 1] >= 0:
            wb += y[2 * n + spin[f, 1]]
        if tier[f] == _SHORT:
            st = short_bearing_loads(
                ex, ey, vx, vy, wj, wb, params[f, 0], params[f, 1], params[f, 2],
                params[f, 3], loads[f], jac[f], want_jac,
            )  # fmt: skip
        else:
            st = film_loads(
                tier[f], params[f], data, f, ex, ey, vx, vy, wj, wb, loads[f], jac[f], want_jac
            )
        if st != 0:
            data.failures[f, st] += 1
            data.last_failure[0] = f
            data.last_failure[1] = st
            if status == 0:
                status = st
    return status


@nb.njit(cache=True, nogil=True)
def derivative(t, y, s, out):
    """``out = f(t, y)``; returns the films' status (0: valid).

    Parameters
    ----------
    t : float
        Time, s (the imbalance angle is ``Omega t``, or ``Omega_0 t + alpha t^2 / 2``
        under acceleration).
    y : ndarray, shape (N,)
    s : SystemArrays
    out : ndarray, shape (N,)
        Must not share memory with ``y``.
    """
    n = s.n
    alpha = s.acceleration
    status = _evaluate_films(s, s.speed + alpha * t, y, False)
    if status != 0:
        return status
    if alpha == 0.0:
        ct = math.cos(s.speed * t)
        st = math.sin(s.speed * t)
        b0, b1, b2 = s.b_static, s.b_cos, s.b_sin
        for i in range(n):
            out[i] = y[n + i]
            out[n + i] = b0[i] + b1[i] * ct + b2[i] * st
    else:
        _ramp_forcing(s, t, y, out)
    lin = s.lin_t
    for j in range(2 * n):
        yj = y[j]
        for i in range(n):
            out[n + i] += lin[j, i] * yj
    gyro = s.gyro_t
    for k in range(s.n_spin):
        out[2 * n + k] = 0.0
        if not s.g_active[k]:
            continue
        wk = y[2 * n + k]
        for j in range(n):
            vj = -wk * y[n + j]
            for i in range(n):
                out[n + i] += gyro[k, j, i] * vj
    gain, loads, spin, inertia = s.film_gain_t, s.film_out, s.film_spin, s.spin_inertia
    for f in range(loads.shape[0]):
        fx = loads[f, 0]
        fy = loads[f, 1]
        for i in range(n):
            out[n + i] += gain[f, 0, i] * fx + gain[f, 1, i] * fy
        for side in range(2):
            k = spin[f, side]
            if k >= 0:
                out[2 * n + k] += loads[f, 2 + side] / inertia[k]
    return 0


@nb.njit(cache=True, nogil=True, inline="always")
def _ramp_forcing(s, t, y, out):
    """Rows of ``out`` under acceleration: velocities, static load, imbalance, ``alpha t G``.

    ``Re(u (Omega^2 - i alpha) e^{i phi})`` with ``phi = Omega_0 t + alpha t^2 / 2``
    (:mod:`.system`); ``lin_t`` holds ``Omega_0 G``, the rest of ``Omega(t) G`` is added
    here.
    """
    n = s.n
    alpha = s.acceleration
    w = s.speed + alpha * t
    phi = (s.speed + 0.5 * alpha * t) * t
    ct = math.cos(phi)
    st = math.sin(phi)
    w2 = w * w
    uc, us, b0 = s.u_cos, s.u_sin, s.b_static
    for i in range(n):
        out[i] = y[n + i]
        out[n + i] = b0[i] + (w2 * uc[i] - alpha * us[i]) * ct + (w2 * us[i] + alpha * uc[i]) * st
    g = s.gyro_shaft_t
    dw = alpha * t
    for j in range(g.shape[0]):
        vj = -dw * y[n + j]
        for i in range(n):
            out[n + i] += g[j, i] * vj


@nb.njit(cache=True, nogil=True)
def jacobian(t, y, s, jz):
    """Rows ``n..N-1`` of ``df/dy`` into ``jz`` (shape (n + r, N)); returns the status."""
    n = s.n
    status = _evaluate_films(s, s.speed + s.acceleration * t, y, True)
    if status != 0:
        return status
    jz[:, :] = s.jz_lin
    if s.acceleration != 0.0:
        dw = s.acceleration * t
        g = s.gyro_shaft_t
        for j in range(g.shape[0]):
            for i in range(n):
                jz[i, n + j] -= dw * g[j, i]
    gyro = s.gyro_t
    for k in range(s.n_spin):
        if not s.g_active[k]:
            continue
        wk = y[2 * n + k]
        for j in range(n):
            vj = y[n + j]
            for i in range(n):
                jz[i, n + j] -= wk * gyro[k, j, i]
                jz[i, 2 * n + k] -= gyro[k, j, i] * vj
    for f in range(s.film_tier.shape[0]):
        _film_rows(s, f, jz)
    return 0


@nb.njit(cache=True, nogil=True, inline="always")
def _film_rows(s, f, jz):
    """Add film ``f``'s chain-rule terms to ``jz`` (force rows and torque rows)."""
    n = s.n
    jac = s.film_jac[f]
    spin = s.film_spin[f]
    gain = s.film_gain_t
    # d(force, torques)/dq and /dq' through e = D q + d, v = D q'
    for kc in range(s.film_nnz[f]):
        c = s.film_cols[f, kc]
        dx = s.film_rows[f, 0, kc]
        dy = s.film_rows[f, 1, kc]
        for r in range(4):
            de = jac[r, 0] * dx + jac[r, 1] * dy
            dv = jac[r, 2] * dx + jac[r, 3] * dy
            if r < 2:
                for i in range(n):
                    jz[i, c] += gain[f, r, i] * de
                    jz[i, n + c] += gain[f, r, i] * dv
            else:
                k = spin[r - 2]
                if k >= 0:
                    jz[n + k, c] += de / s.spin_inertia[k]
                    jz[n + k, n + c] += dv / s.spin_inertia[k]
    # d/d(omega_k) through the surface speeds
    for side in range(2):
        k = spin[side]
        if k < 0:
            continue
        for r in range(4):
            dw = jac[r, 4 + side]
            if r < 2:
                for i in range(n):
                    jz[i, 2 * n + k] += gain[f, r, i] * dw
            else:
                kk = spin[r - 2]
                if kk >= 0:
                    jz[n + kk, 2 * n + k] += dw / s.spin_inertia[kk]
