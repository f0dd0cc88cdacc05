r"""What every integrator of the transient shares: work arrays, error norm, step control,
fixed-rate output, statistics, and a small dense LU.

The interface (in the style of diffrax, with the state explicit and in arrays so
that nothing is allocated per step): each method file has

- ``init(s, t0, w)``: fill the committed solver state of the work arrays ``w``
  (the derivative at ``(t0, y0)``);
- ``step(s, t, h, w)``: one trial step from the committed ``w.y``; writes only the
  trial buffers ``w.y1`` (solution), ``w.err`` (local error estimate) and ``w.f1``
  (derivative at the new point), returns a status;
- ``commit(w)`` (here): copy the trial buffers to the committed state. Only an
  accepted step is committed, so a rejected step leaves no trace in the solver
  state; a film model with memory follows the same rule (see
  :mod:`turborotor.nonlinear.films`);
- ``solve(...)``: the compiled step loop (PI step control, output, statistics).

Step control: the weighted RMS norm of the error estimate

.. math::

    \|e\| = \sqrt{\frac{1}{N} \sum_i \left(\frac{e_i}{a_i + r \max(|y_i|, |y_{1,i}|)}\right)^2}

with a step accepted when ``||e|| <= 1``; the next step from the PI controller of
Gustafsson [1]_ as given by Hairer and Wanner [2]_ (IV.2),
``h_new = h * clip(0.9 ||e_n||^(-0.7/k) ||e_{n-1}||^(0.4/k), 0.2, 5)`` with ``k``
one more than the order of the embedded (lower-order) solution; after a rejection
``h_new = h * max(0.2, 0.9 ||e||^(-1/k))`` and the step may not grow at once.

Output: the solution at the fixed sample times ``t0 + j dt`` by cubic Hermite
interpolation of each accepted step from ``(y, f)`` at both ends (local error
``O(h^4)``, below the tolerance for steps of a fraction of the sample interval's
scale of motion).

References
----------
.. [1] K. Gustafsson, "Control-theoretic techniques for stepsize selection in
   implicit Runge-Kutta methods", ACM TOMS 20 (1994) 496-517.
.. [2] E. Hairer, G. Wanner, *Solving Ordinary Differential Equations II*, 2nd ed.,
   Springer, 1996.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numba as nb
import numpy as np

from turborotor.nonlinear.films import commit_films

__all__ = [
    "FILM_FAILURE",
    "MAX_STEPS",
    "STAT_NAMES",
    "SUCCESS",
    "Work",
    "make_work",
]

#: status of a run
SUCCESS, MAX_STEPS, FILM_FAILURE = 0, 1, 2

#: entries of the statistics record written by every ``solve``
STAT_NAMES = (
    "steps",
    "rejected",
    "film_failures",
    "derivative_evaluations",
    "jacobian_evaluations",
    "factorisations",
    "max_error",
    "sum_error",
    "min_step",
    "max_step",
    "status",
    "t_end",
)
(
    I_STEPS,
    I_REJECTED,
    I_FAILED,
    I_NF,
    I_NJ,
    I_NLU,
    I_MAXERR,
    I_SUMERR,
    I_HMIN,
    I_HMAX,
    I_STATUS,
    I_TEND,
) = range(len(STAT_NAMES))


class Work(NamedTuple):
    """Work arrays of a run: committed state, trial buffers, stages, linear algebra."""

    y: np.ndarray  # (N,) committed solution
    f0: np.ndarray  # (N,) committed derivative at y
    y1: np.ndarray  # (N,) trial solution
    f1: np.ndarray  # (N,) trial derivative at y1
    err: np.ndarray  # (N,) trial error estimate
    ytmp: np.ndarray  # (N,) stage argument
    stages: np.ndarray  # (n_stages, N)
    jz: np.ndarray  # (m, N) rows n.. of the Jacobian
    lu: np.ndarray  # (m, m)
    piv: np.ndarray  # (m,) int64
    rhs: np.ndarray  # (m,)
    lut: np.ndarray  # (m, m) the factors transposed (column-oriented solves)
    jqt: np.ndarray  # (n, m) scaled J_zq transposed (implicit methods)


def make_work(n: int, n_state: int, n_stages: int) -> Work:
    """Work arrays for ``n`` coordinates, state length ``n_state``."""
    m = n_state - n
    z = np.zeros
    return Work(
        y=z(n_state),
        f0=z(n_state),
        y1=z(n_state),
        f1=z(n_state),
        err=z(n_state),
        ytmp=z(n_state),
        stages=z((n_stages, n_state)),
        jz=z((m, n_state)),
        lu=z((m, m)),
        piv=np.zeros(m, dtype=np.int64),
        rhs=z(m),
        lut=z((m, m)),
        jqt=z((n, m)),
    )


@nb.njit(cache=True, nogil=True)
def error_norm(y, y1, err, rtol, atol):
    """Weighted RMS norm of ``err`` (see the module notes)."""
    acc = 0.0
    for i in range(y.shape[0]):
        scale = atol[i] + rtol * max(abs(y[i]), abs(y1[i]))
        r = err[i] / scale
        acc += r * r
    return math.sqrt(acc / y.shape[0])


@nb.njit(cache=True, nogil=True)
def next_step(h, e, e_prev, k, after_reject):
    """PI step-size update after an accepted step of error norm ``e``."""
    e = max(e, 1e-10)
    fac = 0.9 * e ** (-0.7 / k) * e_prev ** (0.4 / k)
    fac = min(5.0, max(0.2, fac))
    if after_reject:
        fac = min(fac, 1.0)
    return h * fac


@nb.njit(cache=True, nogil=True)
def reject_step(h, e, k):
    """Step-size after a rejected step of error norm ``e > 1``."""
    return h * max(0.2, 0.9 * e ** (-1.0 / k))


@nb.njit(cache=True, nogil=True)
def commit(w):
    """Accept the trial step: the trial buffers become the committed state."""
    w.y[:] = w.y1
    w.f0[:] = w.f1


@nb.njit(cache=True, nogil=True)
def hermite_samples(t, h, w, t0, dt, j_next, samples):
    """Write the samples ``t0 + j dt`` in ``(t, t + h]`` from the trial step; next ``j``."""
    n_out = samples.shape[0]
    t_end = t + h
    j = j_next
    while j < n_out:
        ts = t0 + j * dt
        if ts > t_end * (1.0 + 1e-15) + 1e-300:
            break
        th = (ts - t) / h
        th2 = th * th
        th3 = th2 * th
        h00 = 2.0 * th3 - 3.0 * th2 + 1.0
        h10 = th3 - 2.0 * th2 + th
        h01 = -2.0 * th3 + 3.0 * th2
        h11 = th3 - th2
        for i in range(samples.shape[1]):
            samples[j, i] = h00 * w.y[i] + h10 * h * w.f0[i] + h01 * w.y1[i] + h11 * h * w.f1[i]
        j += 1
    return j


@nb.njit(cache=True, nogil=True)
def initial_step(w, rtol, atol, dt):
    """A first step from the size of ``y`` and ``f`` (Hairer-Norsett-Wanner I, II.4)."""
    d0 = 0.0
    d1 = 0.0
    for i in range(w.y.shape[0]):
        scale = atol[i] + rtol * abs(w.y[i])
        d0 += (w.y[i] / scale) ** 2
        d1 += (w.f0[i] / scale) ** 2
    d0 = math.sqrt(d0 / w.y.shape[0])
    d1 = math.sqrt(d1 / w.y.shape[0])
    h = 1e-6 if (d0 < 1e-5 or d1 < 1e-5) else 0.01 * d0 / d1
    return min(h, dt)


@nb.njit(cache=True, nogil=True)
def record_accept(stats, e, h):
    """Statistics of an accepted step."""
    stats[I_STEPS] += 1
    stats[I_SUMERR] += e
    stats[I_MAXERR] = max(stats[I_MAXERR], e)
    stats[I_HMIN] = min(stats[I_HMIN], h)
    stats[I_HMAX] = max(stats[I_HMAX], h)


@nb.njit(cache=True, nogil=True)
def accept(s, w, stats, t, h, e, t0, dt, j_next, samples):
    """Take an accepted trial step: its output samples, the committed state (the
    films' states included, :func:`~turborotor.nonlinear.films.commit_films`) and the
    statistics; returns the index of the next sample."""
    j_next = hermite_samples(t, h, w, t0, dt, j_next, samples)
    commit(w)
    commit_films(s.film_data)
    record_accept(stats, e, h)
    return j_next


@nb.njit(cache=True, nogil=True)
def film_failure_step(stats, h, t, dt):
    """The step after one whose film evaluation failed: a quarter of it, or 0.0 where
    that falls below the round-off of ``t`` (the run then stops, ``FILM_FAILURE``)."""
    stats[I_FAILED] += 1
    h *= 0.25
    return h if h >= 1e-14 * max(abs(t), dt) else 0.0


@nb.njit(cache=True, nogil=True)
def start_stats(stats):
    """Reset the statistics record."""
    stats[:] = 0.0
    stats[I_HMIN] = np.inf


@nb.njit(cache=True, nogil=True)
def lu_factor(a, piv):
    """In-place LU factorisation with partial pivoting of the square ``a``."""
    m = a.shape[0]
    for k in range(m):
        p = k
        big = abs(a[k, k])
        for i in range(k + 1, m):
            if abs(a[i, k]) > big:
                big = abs(a[i, k])
                p = i
        piv[k] = p
        if p != k:
            for j in range(m):
                tmp = a[k, j]
                a[k, j] = a[p, j]
                a[p, j] = tmp
        inv = 1.0 / a[k, k]
        for i in range(k + 1, m):
            a[i, k] *= inv
            lik = a[i, k]
            if lik != 0.0:
                for j in range(k + 1, m):
                    a[i, j] -= lik * a[k, j]


@nb.njit(cache=True, nogil=True)
def lu_solve(a, piv, b):
    """Solve ``A x = b`` in place in ``b`` from :func:`lu_factor`'s output."""
    m = a.shape[0]
    for k in range(m):
        p = piv[k]
        if p != k:
            tmp = b[k]
            b[k] = b[p]
            b[p] = tmp
    for i in range(m):
        acc = b[i]
        for j in range(i):
            acc -= a[i, j] * b[j]
        b[i] = acc
    for i in range(m - 1, -1, -1):
        acc = b[i]
        for j in range(i + 1, m):
            acc -= a[i, j] * b[j]
        b[i] = acc / a[i, i]


@nb.njit(cache=True, nogil=True)
def transpose_into(a, at):
    """``at = a^T`` of a square matrix (for the column-oriented :func:`lu_solve_t`)."""
    m = a.shape[0]
    for i in range(m):
        for j in range(m):
            at[j, i] = a[i, j]


@nb.njit(cache=True, nogil=True)
def lu_solve_t(at, piv, b):
    """:func:`lu_solve` from the transposed factors ``at`` (:func:`transpose_into`).

    Same result, with both substitutions column by column: each update is a
    contiguous ``axpy`` that the compiler vectorises (the row form is a chain of
    dot products, which it may not reorder).
    """
    m = at.shape[0]
    for k in range(m):
        p = piv[k]
        if p != k:
            tmp = b[k]
            b[k] = b[p]
            b[p] = tmp
    for j in range(m):
        bj = b[j]
        for i in range(j + 1, m):
            b[i] -= at[j, i] * bj
    for j in range(m - 1, -1, -1):
        b[j] /= at[j, j]
        bj = b[j]
        for i in range(j):
            b[i] -= at[j, i] * bj
