"""The one compiled entry point of a film evaluation: ``film_force``.

``solve_film`` and the time integration of the transient both call
:func:`film_force`: set the kinematics, run the Newton iteration from the given
state, optionally linearise, leave the output state in the work arrays, and return
the force and the friction torques. Keeping a single entry point means a single
compiled call tree (numba compiles and optimises each entry with all it calls).
"""

from __future__ import annotations

import numba as nb

from turborotor.bearing.film.linearise import linearise
from turborotor.bearing.film.reynolds import (
    HALF_SOMMERFELD,
    FilmProblem,
    evaluate,
    newton,
    set_kinematics,
)
from turborotor.bearing.film.surface import film_loads

__all__ = ["NOT_CONVERGED", "OK", "OUTSIDE_CLEARANCE", "film_force", "with_speeds"]

#: status codes of :func:`film_force`
OK, NOT_CONVERGED, OUTSIDE_CLEARANCE = 0, 1, 2


@nb.njit(cache=True, error_model="numpy", nogil=True)
def film_force(
    prob,
    work,
    u,
    ex,
    ey,
    vx,
    vy,
    tol,
    max_iter,
    min_iter,
    out,
    K,
    C,
    jacobian,
    reuse=False,
    patience=-1,
):
    """Film force and torques at a journal state; optionally their Jacobians.

    Parameters
    ----------
    prob, work : FilmProblem, FilmWork
        The film's data and work arrays (``FilmKernel.problem``, ``FilmKernel.work``).
    u : ndarray, shape (n_theta, n_z)
        Film state (universal variable), updated in place: the warm start of the
        next call.
    ex, ey, vx, vy : float
        Journal centre relative to the bearing centre, m, and its velocity, m/s.
    tol : float
        Newton tolerance (largest scaled residual).
    max_iter, min_iter : int
        Newton step limits; ``min_iter = 1`` makes the outputs follow any change of
        the kinematics to round-off (for integrators and equilibrium searches).
    out : ndarray, shape (4,)
        Output ``(F_x, F_y, T_j, T_b)``: film force on the journal, N, and the
        friction torques on journal and bearing, N m (positive with rotation).
    K, C : ndarray, shape (2, 2)
        Output when ``jacobian``: ``K = -dF/de``, ``C = -dF/dv``.
    jacobian : bool
    reuse : bool
        Let Newton start from the factorisation the work arrays hold, even if it is
        stale (chord steps while they contract, :func:`~.reynolds.newton`); the
        Jacobian outputs are then those of a search: ``K`` from the factorisation in
        hand (approximate where it is stale) and ``C`` NaN. Without ``reuse`` they
        are exact.
    patience : int
        Newton steps the line search may shorten before the solve gives up
        (``NOT_CONVERGED``; -1: no limit), see :func:`~.reynolds.newton`.

    Returns
    -------
    status : int
        ``OK`` (0); ``NOT_CONVERGED`` (1, outputs from the last iterate);
        ``OUTSIDE_CLEARANCE`` (2, nothing computed).
    iterations : int
    residual : float
        Largest scaled residual of the state.
    """
    hmin = set_kinematics(prob, work, ex, ey, vx, vy)
    if not hmin > 0.0:
        return OUTSIDE_CLEARANCE, 0, 0.0
    converged, iterations, norm = newton(prob, work, u, tol, max_iter, min_iter, reuse, patience)
    if jacobian:
        linearise(prob, work, u, K, C, not reuse)
    if prob.model == HALF_SOMMERFELD:
        # outputs of the clipped (Gumbel) field
        evaluate(prob, work, u, True)
    fx, fy, tj, tb = film_loads(prob, work)
    out[0] = fx
    out[1] = fy
    out[2] = tj
    out[3] = tb
    return (OK if converged else NOT_CONVERGED), iterations, norm


@nb.njit(cache=True, error_model="numpy", nogil=True)
def with_speeds(prob, omega_journal, omega_bearing):
    """The problem with new surface speeds (a floating ring's spin changes per step).

    The pressure scale is kept: it only sets the units of the residual.
    """
    return FilmProblem(
        prob.radius,
        prob.d_theta,
        prob.dz,
        prob.dz_f,
        prob.cos_c,
        prob.sin_c,
        prob.cos_f,
        prob.sin_f,
        prob.c_cell,
        prob.c_thf,
        prob.c_zf,
        prob.mu_cell,
        prob.mu_thf,
        prob.mu_zf,
        prob.groove,
        prob.u_fixed,
        prob.u_end,
        0.5 * prob.radius * (omega_journal + omega_bearing),
        prob.radius * (omega_journal - omega_bearing),
        prob.model,
        prob.p_scale,
        prob.p_cav,
        prob.r_thf,
        prob.r_zf,
    )
