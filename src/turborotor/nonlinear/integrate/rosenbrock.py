r"""Linearly implicit Rosenbrock-W method ROS34PW2 for stiff film forces.

Four stages, order 3 with an embedded order-2 estimate, L-stable (``R(inf) = 0``),
stiffly accurate; a W-method: its order holds for any matrix in place of the
exact Jacobian [1]_. So the explicit time dependence of the imbalance forcing
needs no ``df/dt`` term (the autonomised system with a zero time column is just
another admissible ``W``), and a Jacobian may be kept over several steps.

Stages in the transformed form of Hairer and Wanner [2]_ (IV.7), with
``Gamma = (gamma_ij)``, ``a = alpha Gamma^-1``, ``c = diag(1/gamma) - Gamma^-1``,
``m = b Gamma^-1``:

.. math::

    \left(\frac{I}{h\gamma} - J\right) u_i
    = f\Big(t + \alpha_i h,\; y + \sum_{j<i} a_{ij} u_j\Big)
    + \sum_{j<i} \frac{c_{ij}}{h} u_j, \qquad
    y_1 = y + \sum_i m_i u_i, \quad \hat e = \sum_i (m_i - \hat m_i) u_i .

The linear solve uses the structure of ``J`` (its first ``n`` rows are
``[0, I, 0]``): with ``g = 1/(h gamma)`` and ``J = [[0, E], [J_zq, J_zz]]``,
``u_q = (r_q + E u_z) / g`` and
``(g I - J_zz - J_zq E / g) u_z = r_z + J_zq r_q / g``, an LU factorisation of size
``n + r`` instead of ``2 n + r`` (an eighth of the work).

Jacobian and factorisation are held over up to ``jacobian_age`` accepted steps
(the W-method property; 1: fresh at every step). While they are held the step
size is held too, unless the controller asks for a smaller step or for more than
``HOLD_GROWTH`` times the present one: then the Jacobian is evaluated afresh and
the matrix factorised for the new step. On a dense reduced model the
factorisation (``m^3 / 3`` multiply-adds) costs several derivatives, so holding it
cuts the cost of a step by about half.

References
----------
.. [1] J. Rang, L. Angermann, "New Rosenbrock W-methods of order 3 for partial
   differential algebraic equations of index 1", BIT 45 (2005) 761-787.
.. [2] E. Hairer, G. Wanner, *Solving Ordinary Differential Equations II*, 2nd ed.,
   Springer, 1996.
"""

from __future__ import annotations

import numba as nb
import numpy as np

from turborotor.nonlinear.equations import derivative, jacobian
from turborotor.nonlinear.integrate.base import (
    FILM_FAILURE,
    I_NF,
    I_NJ,
    I_NLU,
    I_REJECTED,
    I_STATUS,
    I_TEND,
    MAX_STEPS,
    SUCCESS,
    accept,
    error_norm,
    film_failure_step,
    initial_step,
    lu_factor,
    lu_solve_t,
    next_step,
    reject_step,
    start_stats,
    transpose_into,
)

__all__ = [
    "ALPHA",
    "B_HAT",
    "ERROR_ORDER",
    "GAMMA",
    "HOLD_GROWTH",
    "N_STAGES",
    "B",
    "factor",
    "init",
    "solve",
    "step",
]

#: largest step growth for which a held factorisation keeps the present step
HOLD_GROWTH = 1.3

N_STAGES = 4
ERROR_ORDER = 3
_G = 4.3586652150845900e-01
ALPHA = np.array(
    [
        [0.0, 0.0, 0.0, 0.0],
        [8.7173304301691801e-01, 0.0, 0.0, 0.0],
        [8.4457060015369423e-01, -1.1299064236484185e-01, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
    ]
)
GAMMA = np.array(
    [
        [_G, 0.0, 0.0, 0.0],
        [-8.7173304301691801e-01, _G, 0.0, 0.0],
        [-9.0338057013044082e-01, 5.4180672388095326e-02, _G, 0.0],
        [2.4212380706095346e-01, -1.2232505839045147e00, 5.4526025533510214e-01, _G],
    ]
)
B = np.array([2.4212380706095346e-01, -1.2232505839045147e00, 1.5452602553351020e00, _G])
B_HAT = np.array([3.7810903145819369e-01, -9.6042292212423178e-02, 0.5, 2.1793326075422950e-01])

# transformed coefficients (see the module notes)
_GINV = np.linalg.inv(GAMMA)
_A = ALPHA @ _GINV
_C = np.diag(1.0 / np.diag(GAMMA)) - _GINV
_M = B @ _GINV
_ME = (B - B_HAT) @ _GINV
_ALPHA_SUM = ALPHA.sum(axis=1)


@nb.njit(cache=True, nogil=True)
def init(s, t0, w):
    """Committed derivative at ``(t0, w.y)``; returns the film status."""
    return derivative(t0, w.y, s, w.f0)


@nb.njit(cache=True, nogil=True)
def factor(s, h, w):
    """Factorise the reduced matrix ``g I - J_zz - J_zq E / g`` of ``w.jz`` into ``w.lu``."""
    n = s.n
    m = w.lu.shape[0]
    g = 1.0 / (h * _G)
    hg = h * _G
    jz = w.jz
    lu = w.lu
    for i in range(m):
        for j in range(n):
            lu[i, j] = -jz[i, n + j] - hg * jz[i, j]
        for j in range(n, m):
            lu[i, j] = -jz[i, n + j]
        lu[i, i] += g
    lu_factor(lu, w.piv)
    transpose_into(lu, w.lut)
    for i in range(m):
        for j in range(n):
            w.jqt[j, i] = hg * jz[i, j]


@nb.njit(cache=True, nogil=True)
def _solve_stage(s, h, w, r, u):
    """``u = (I / (h gamma) - J)^-1 r`` with the reduced factorisation (of this ``h``)."""
    n = s.n
    m = w.lu.shape[0]
    hg = h * _G
    jqt = w.jqt
    rhs = w.rhs
    for i in range(m):
        rhs[i] = r[n + i]
    for j in range(n):
        rj = r[j]
        for i in range(m):
            rhs[i] += jqt[j, i] * rj
    lu_solve_t(w.lut, w.piv, rhs)
    for i in range(m):
        u[n + i] = rhs[i]
    for i in range(n):
        u[i] = hg * (r[i] + rhs[i])


@nb.njit(cache=True, nogil=True)
def step(s, t, h, w):
    """One trial step of size ``h`` from ``(t, w.y)`` into ``w.y1``, ``w.err``, ``w.f1``.

    ``w.lu`` must hold :func:`factor` at this ``h`` of a Jacobian ``w.jz`` (at
    ``(t, w.y)`` or, a W-method, at an earlier state). Returns the film status.
    """
    u = w.stages
    n_state = w.y.shape[0]
    for i in range(N_STAGES):
        if i == 0:
            w.ytmp[:] = w.f0
        else:
            for q in range(n_state):
                acc = 0.0
                for j in range(i):
                    acc += _A[i, j] * u[j, q]
                w.y1[q] = w.y[q] + acc
            st = derivative(t + _ALPHA_SUM[i] * h, w.y1, s, w.ytmp)
            if st != 0:
                return st
            for q in range(n_state):
                acc = 0.0
                for j in range(i):
                    acc += _C[i, j] * u[j, q]
                w.ytmp[q] += acc / h
        _solve_stage(s, h, w, w.ytmp, u[i])
    for q in range(n_state):
        acc = 0.0
        acc_e = 0.0
        for j in range(N_STAGES):
            acc += _M[j] * u[j, q]
            acc_e += _ME[j] * u[j, q]
        w.y1[q] = w.y[q] + acc
        w.err[q] = acc_e
    return derivative(t + h, w.y1, s, w.f1)


@nb.njit(cache=True, nogil=True)
def solve(s, t0, t1, dt, rtol, atol, h0, h_max, max_steps, jacobian_age, w, samples, stats):
    """The compiled step loop; the arguments and outputs of :func:`.dopri5.solve`.

    ``jacobian_age``: accepted steps a Jacobian and its factorisation may serve.
    """
    start_stats(stats)
    samples[0, :] = w.y
    if init(s, t0, w) != 0:
        stats[I_STATUS] = FILM_FAILURE
        return FILM_FAILURE
    stats[I_NF] += 1
    h = h0 if h0 > 0.0 else initial_step(w, rtol, atol, dt)
    t = t0
    j_next = 1
    e_prev = 1.0
    after_reject = False
    status = SUCCESS
    n_try = 0
    age = -1  # accepted steps since the Jacobian in w.jz (-1: none)
    h_lu = -1.0  # step of the factorisation in w.lu
    while t < t1:
        if n_try >= max_steps:
            status = MAX_STEPS
            break
        n_try += 1
        h = min(h, h_max, t1 - t)
        if h != h_lu:
            if age != 0:
                jacobian(t, w.y, s, w.jz)
                stats[I_NJ] += 1
                age = 0
            factor(s, h, w)
            stats[I_NLU] += 1
            h_lu = h
        st = step(s, t, h, w)
        stats[I_NF] += N_STAGES
        if st != 0:
            h = film_failure_step(stats, h, t, dt)
            after_reject = True
            if h == 0.0:
                status = FILM_FAILURE
                break
            continue
        e = error_norm(w.y, w.y1, w.err, rtol, atol)
        if e <= 1.0:
            j_next = accept(s, w, stats, t, h, e, t0, dt, j_next, samples)
            t += h
            age += 1
            h_new = next_step(h, e, e_prev, ERROR_ORDER, after_reject)
            if age >= jacobian_age:
                h_lu = -1.0  # the Jacobian has served its steps
            elif h <= h_new <= HOLD_GROWTH * h:
                h_new = h  # keep the factorisation
            h = h_new
            e_prev = max(e, 1e-4)
            after_reject = False
        else:
            stats[I_REJECTED] += 1
            h = reject_step(h, e, ERROR_ORDER)
            after_reject = True
    stats[I_STATUS] = status
    stats[I_TEND] = t
    return status
