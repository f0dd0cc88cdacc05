"""Static equilibrium of a transient system and its linearisation about a state.

:func:`static_equilibrium` solves ``K q - f_0 - sum_f D_f^T F_f(D_f q + d_f, 0) = 0``
(imbalance off, velocities zero) by Newton's method with the analytic Jacobian of
the compiled equations, each step halved until every film stays inside its
clearance and the residual's 2-norm falls (Armijo's rule): from the short-bearing
estimate, the finite-length films' residual is hundreds of times the static load,
and full steps there run away (measured on Case B at 60 krpm, Reynolds films: the
residual grew from 570 to 1e5 times the load in 30 plain steps; with the rule it
converges in 32); the
linearised free motion about a state is ``y' = A (y - y*)`` with
:func:`state_matrix`, whose eigenvalues are the damped eigenvalues of the linear
analysis with the films' stiffness and damping at that state.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from turborotor.nonlinear.equations import derivative, jacobian
from turborotor.nonlinear.films import commit_films
from turborotor.nonlinear.system import TransientSystem

__all__ = ["EquilibriumError", "state_matrix", "static_equilibrium"]

#: shortest share of a Newton step the search tries before it gives up
_SMALLEST_STEP = 2.0**-60


class EquilibriumError(RuntimeError):
    """The static equilibrium search did not converge."""


def state_matrix(system: TransientSystem, y: np.ndarray, t: float = 0.0) -> np.ndarray:
    """Dense ``df/dy`` at ``(t, y)``, shape (N, N)."""
    s = system.arrays()
    system.start_films(s, y)
    n, N = system.n, system.n_state
    A = np.zeros((N, N))
    A[np.arange(n), n + np.arange(n)] = 1.0
    status = jacobian(t, np.asarray(y, dtype=float), s, A[n:])
    if status != 0:
        raise ValueError(f"a film is outside its clearance at this state (status {status})")
    return A


def static_equilibrium(
    system: TransientSystem,
    q0: np.ndarray | None = None,
    *,
    omega: np.ndarray | None = None,
    tol: float = 1e-12,
    max_iter: int = 100,
) -> np.ndarray:
    """Coordinates ``q`` of the static equilibrium under ``f_0`` (imbalance ignored).

    Parameters
    ----------
    system : TransientSystem
    q0 : ndarray, shape (n,), optional
        Starting guess (default: ``q = 0``, every film centred).
    omega : ndarray, shape (r,), optional
        Ring spin speeds held fixed during the search (default 0).
    tol : float
        Convergence on the largest acceleration, relative to that of ``f_0``.
    max_iter : int

    Returns
    -------
    ndarray, shape (n,)
    """
    static = dataclasses.replace(system, imbalance=None)
    s = static.arrays()
    n, N = static.n, static.n_state
    y = np.zeros(N)
    if q0 is not None:
        y[:n] = q0
    if omega is not None:
        y[2 * n :] = omega
    static.start_films(s, y)
    f = np.empty(N)
    jz = np.empty((N - n, N))
    scale = max(np.abs(s.b_static).max(), 1e-300)
    for _ in range(max_iter):
        if derivative(0.0, y, s, f) != 0:
            raise EquilibriumError("a film left its clearance during the search")
        residual = f[n : 2 * n]
        if np.abs(residual).max() <= tol * scale:
            return y[:n].copy()
        jacobian(0.0, y, s, jz)
        dq = np.linalg.solve(jz[:n, :n], -residual)
        norm = np.linalg.norm(residual)
        y_try = y.copy()
        share = 1.0
        while True:
            y_try[:n] = y[:n] + share * dq
            inside = derivative(0.0, y_try, s, f) == 0
            if inside and np.linalg.norm(f[n : 2 * n]) <= (1.0 - 1e-4 * share) * norm:
                commit_films(s.film_data)  # the next Reynolds solves start here
                break
            share *= 0.5
            if share < _SMALLEST_STEP:
                raise EquilibriumError(
                    f"the search stalls at a residual of {norm / scale:.3g} times the static "
                    "load: no shortened Newton step lowers it"
                )
        y = y_try
    raise EquilibriumError(f"no static equilibrium within {max_iter} Newton steps")
