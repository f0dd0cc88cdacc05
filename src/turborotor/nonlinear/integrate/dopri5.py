"""Explicit adaptive Runge-Kutta: Dormand-Prince 5(4) with FSAL.

Seven stages (six new derivatives per step: the last is the next step's first),
fifth-order solution, fourth-order embedded estimate; the step is controlled on
the difference (local extrapolation) [1]_ [2]_. Fit for non-stiff motion; a stiff
film (small mass on a strong damper) limits its step by stability, not accuracy.

References
----------
.. [1] J. R. Dormand, P. J. Prince, "A family of embedded Runge-Kutta formulae",
   J. Comput. Appl. Math. 6 (1980) 19-26.
.. [2] E. Hairer, S. P. Norsett, G. Wanner, *Solving Ordinary Differential
   Equations I*, 2nd ed., Springer, 1993, II.5 (table 5.2).
"""

from __future__ import annotations

import numba as nb
import numpy as np

from turborotor.nonlinear.equations import derivative
from turborotor.nonlinear.integrate.base import (
    FILM_FAILURE,
    I_NF,
    I_REJECTED,
    I_STATUS,
    I_TEND,
    MAX_STEPS,
    SUCCESS,
    accept,
    error_norm,
    film_failure_step,
    initial_step,
    next_step,
    reject_step,
    start_stats,
)

__all__ = ["B_HAT", "ERROR_ORDER", "N_STAGES", "A", "B", "C", "init", "solve", "step"]

N_STAGES = 7
#: one more than the order of the embedded solution (step control exponent)
ERROR_ORDER = 5

C = np.array([0.0, 1 / 5, 3 / 10, 4 / 5, 8 / 9, 1.0, 1.0])
A = np.array(
    [
        [0, 0, 0, 0, 0, 0, 0],
        [1 / 5, 0, 0, 0, 0, 0, 0],
        [3 / 40, 9 / 40, 0, 0, 0, 0, 0],
        [44 / 45, -56 / 15, 32 / 9, 0, 0, 0, 0],
        [19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729, 0, 0, 0],
        [9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656, 0, 0],
        [35 / 384, 0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84, 0],
    ]
)
B = A[6].copy()
B_HAT = np.array([5179 / 57600, 0, 7571 / 16695, 393 / 640, -92097 / 339200, 187 / 2100, 1 / 40])
_E = B - B_HAT


@nb.njit(cache=True, nogil=True)
def init(s, t0, w):
    """Committed derivative at ``(t0, w.y)``; returns the film status."""
    return derivative(t0, w.y, s, w.f0)


@nb.njit(cache=True, nogil=True)
def step(s, t, h, w):
    """One trial step of size ``h`` from ``(t, w.y)`` into ``w.y1``, ``w.err``, ``w.f1``.

    Returns the film status of the first failing stage (0: all valid).
    """
    k = w.stages
    n_state = w.y.shape[0]
    k[0, :] = w.f0
    for i in range(1, N_STAGES):
        for q in range(n_state):
            acc = 0.0
            for j in range(i):
                acc += A[i, j] * k[j, q]
            w.ytmp[q] = w.y[q] + h * acc
        if i == N_STAGES - 1:
            w.y1[:] = w.ytmp
        st = derivative(t + C[i] * h, w.ytmp, s, k[i])
        if st != 0:
            return st
    w.f1[:] = k[N_STAGES - 1]
    for q in range(n_state):
        acc = 0.0
        for j in range(N_STAGES):
            acc += _E[j] * k[j, q]
        w.err[q] = h * acc
    return 0


@nb.njit(cache=True, nogil=True)
def solve(s, t0, t1, dt, rtol, atol, h0, h_max, max_steps, jacobian_age, w, samples, stats):
    """The compiled step loop from the committed ``w.y`` at ``t0`` to ``t1``.

    ``jacobian_age`` is the implicit methods' (unused: no Jacobian here).

    Writes the samples ``t0 + j dt`` into ``samples`` (shape (n_out, N)) and the
    record :data:`~.base.STAT_NAMES` into ``stats``; returns the run status.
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
    while t < t1:
        if n_try >= max_steps:
            status = MAX_STEPS
            break
        n_try += 1
        h = min(h, h_max, t1 - t)
        st = step(s, t, h, w)
        stats[I_NF] += N_STAGES - 1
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
            h = next_step(h, e, e_prev, ERROR_ORDER, after_reject)
            e_prev = max(e, 1e-4)
            after_reject = False
        else:
            stats[I_REJECTED] += 1
            h = reject_step(h, e, ERROR_ORDER)
            after_reject = True
    stats[I_STATUS] = status
    stats[I_TEND] = t
    return status
