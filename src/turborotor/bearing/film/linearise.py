r"""Linearised force coefficients from the perturbation of the discrete film equations.

At a converged state ``u*(q)`` of the film equations ``r(u, q) = 0``, with
``q = (e_x, e_y, de_x/dt, de_y/dt)``, implicit differentiation gives the
perturbation equations

.. math::

    J \frac{\partial u}{\partial q_a} = -\frac{\partial r}{\partial q_a},
    \qquad J = \frac{\partial r}{\partial u},

solved with the factorisation of the Newton Jacobian (four extra back-substitutions),
and then

.. math::

    K_{ia} = -\frac{\partial F_i}{\partial e_a}, \qquad
    C_{ia} = -\frac{\partial F_i}{\partial \dot e_a}, \qquad i, a \in \{x = 0, y = 1\}.

``dr/dq`` is the exact derivative of the discrete mass balance of
:mod:`.reynolds`: the thickness enters the face conductances ``h^3 / (12 mu)``
and the Couette flows ``U_m h vartheta``; the velocities enter the squeeze term
``vartheta hdot A``. The coefficients are therefore the derivatives of the
discrete nonlinear force with the cavitation active set held (in the JFO model
the content ``vartheta`` of the cavitated cells responds; the Swift-Stieber and
Gumbel boundaries move with no first-order effect on the force, the pressure
being at cavitation there) [1]_.

These are the coefficients of the film with its grooves fixed in the bearing.
:func:`line_of_centres_stiffness` gives the stiffness of the other definition met
in tabulated data, with the film boundaries held relative to the line of centres
(the two agree for a film without grooves).

References
----------
.. [1] J. W. Lund, "Review of the concept of dynamic coefficients for fluid film
   journal bearings", J. Tribol. 109 (1987) 37-41.
.. [2] S. Someya (ed.), Journal-Bearing Databook, Springer, Berlin (1989).
"""

from __future__ import annotations

import numba as nb
import numpy as np

from turborotor.bearing.film.reynolds import (
    HALF_SOMMERFELD,
    factor_is_current,
    factor_jacobian,
    solve_factored,
)

__all__ = ["line_of_centres_stiffness", "linearise"]


@nb.njit(cache=True, error_model="numpy", nogil=True)
def _theta_face_terms(prob, work, dr):
    n, m = work.p.shape
    r_dth = prob.radius * prob.d_theta
    um = prob.u_mean
    for j in range(n):
        jm = (j - 1) % n
        cf, sf = prob.cos_f[j], prob.sin_f[j]
        for k in range(m):
            hf = work.h_thf[j, k]
            up = work.theta[jm, k] if um >= 0.0 else work.theta[j, k]
            dq = -3.0 * hf * hf / (12.0 * prob.mu_thf[j, k]) * (work.p[j, k] - work.p[jm, k])
            dq = (dq / r_dth + um * up) * prob.dz[k]
            # face j is the trailing face of cell j and the leading face of cell j - 1
            dr[0, j, k] += dq * cf
            dr[1, j, k] += dq * sf
            dr[0, jm, k] -= dq * cf
            dr[1, jm, k] -= dq * sf


@nb.njit(cache=True, error_model="numpy", nogil=True)
def _z_face_terms(prob, work, dr):
    n, m = work.p.shape
    r_dth = prob.radius * prob.d_theta
    pb0 = prob.p_scale * prob.u_end[0]
    pb1 = prob.p_scale * prob.u_end[1]
    for j in range(n):
        cc, sc = prob.cos_c[j], prob.sin_c[j]
        for k in range(m + 1):
            if k == 0:
                grad = (work.p[j, 0] - pb0) / prob.dz_f[0]
            elif k == m:
                grad = (pb1 - work.p[j, m - 1]) / prob.dz_f[m]
            else:
                grad = (work.p[j, k] - work.p[j, k - 1]) / prob.dz_f[k]
            hz = work.h_zf[j, k]
            dq = -3.0 * hz * hz / (12.0 * prob.mu_zf[j, k]) * grad * r_dth
            if k < m:
                dr[0, j, k] += dq * cc
                dr[1, j, k] += dq * sc
            if k > 0:
                dr[0, j, k - 1] -= dq * cc
                dr[1, j, k - 1] -= dq * sc


@nb.njit(cache=True, error_model="numpy", nogil=True)
def state_derivatives(prob, work):
    """``dr/dq`` for ``q = (e_x, e_y, v_x, v_y)``, shape (4, n_theta, n_z), m^3/s per unit of q.

    Uses ``dh/de_x = -cos theta``, ``dh/de_y = -sin theta`` at each face and
    ``dhdot/dv = (-cos theta, -sin theta)`` at the cell centres.
    """
    n, m = work.p.shape
    dr = np.zeros((4, n, m))
    _theta_face_terms(prob, work, dr)
    _z_face_terms(prob, work, dr)
    r_dth = prob.radius * prob.d_theta
    for j in range(n):
        for k in range(m):
            if prob.groove[j, k] >= 0:
                for a in range(4):
                    dr[a, j, k] = 0.0
                continue
            area = r_dth * prob.dz[k]
            dr[2, j, k] = -work.theta[j, k] * prob.cos_c[j] * area
            dr[3, j, k] = -work.theta[j, k] * prob.sin_c[j] * area
    return dr


@nb.njit(cache=True, error_model="numpy", nogil=True)
def linearise(prob, work, u, K, C, exact=True):
    """Stiffness ``K`` and damping ``C`` (2x2, N/m and N s/m) at the solved state ``u``.

    Needs :func:`~.reynolds.evaluate` (or a converged :func:`~.reynolds.newton`) at
    ``u``; reuses the Newton factorisation when it is current. With ``exact``
    False, ``K`` is solved with whatever factorisation the work arrays hold (stale
    after chord steps, so ``K`` is then an approximation, good for a search
    direction) and ``C`` is left NaN: what an equilibrium search needs, at two
    back-substitutions and no factorisation.
    """
    if not factor_is_current(work) and (exact or work.flags[1] == 0):
        factor_jacobian(prob, work, u)
    n, m = u.shape
    dr = state_derivatives(prob, work)
    rhs = np.empty((n, m))
    x = np.empty((n, m))
    r_dth = prob.radius * prob.d_theta
    clip = prob.model == HALF_SOMMERFELD
    if not exact:
        C[:] = np.nan
    for a in range(4 if exact else 2):
        for j in range(n):
            for k in range(m):
                rhs[j, k] = -dr[a, j, k]
        solve_factored(work, rhs, x)
        dfx = 0.0
        dfy = 0.0
        for j in range(n):
            s = 0.0
            for k in range(m):
                if clip and work.p[j, k] < 0.0:
                    continue
                s += work.dp[j, k] * x[j, k] * prob.dz[k]
            dfx -= s * prob.cos_c[j] * r_dth
            dfy -= s * prob.sin_c[j] * r_dth
        target = K if a < 2 else C
        target[0, a % 2] = -dfx
        target[1, a % 2] = -dfy


def line_of_centres_stiffness(
    K: np.ndarray, eccentricity: np.ndarray, force: np.ndarray
) -> np.ndarray:
    r"""Stiffness with the film boundaries held relative to the line of centres.

    Turning the whole film (journal, grooves, boundaries) by ``d psi`` about the
    bearing axis turns its force with it, ``dF = z x F d psi``, so a stiffness
    measured with the boundaries moving with the line of centres satisfies

    .. math::

        K_{loc}\,(\hat z \times e) = -\hat z \times F .

    A plain film (no grooves, uniform ends) meets this with its boundaries fixed
    in the bearing too. Grooves fixed in the bearing break it: a tangential
    displacement then also moves the line of centres relative to the grooves.
    This function keeps the response to a displacement along ``e`` (which does not
    turn the line of centres) and replaces the tangential one,

    .. math::

        K_{loc} = K + \frac{\left(-\hat z \times F - K t\right) t^T}{|e|^2},
        \qquad t = \hat z \times e = (-e_y, e_x).

    The two-axial-groove table of Someya's databook [2]_ obeys the identity to
    its rounding while the fixed-groove derivative does not
    (``docs/design/film-solver.md``); use this definition to compare with such
    tables, and :func:`linearise` (the default of ``solve_film``) for a bearing
    whose grooves stay put. The damping (a velocity at a fixed position, which
    does not turn the line of centres) is the same in both definitions.

    Parameters
    ----------
    K : ndarray, shape (2, 2)
        Stiffness with the grooves fixed in the bearing, ``K_ij = -dF_i/de_j``, N/m.
    eccentricity : ndarray, shape (2,)
        Journal centre relative to the bearing centre, m, nonzero.
    force : ndarray, shape (2,)
        Film force on the journal at that state, N.

    Returns
    -------
    ndarray, shape (2, 2)
        ``K_loc``, N/m.

    Raises
    ------
    ValueError
        For a centred journal (no line of centres) or arrays of the wrong shape.
    """
    K = np.asarray(K, dtype=float)
    e = np.asarray(eccentricity, dtype=float)
    f = np.asarray(force, dtype=float)
    if K.shape != (2, 2) or e.shape != (2,) or f.shape != (2,):
        raise ValueError(
            f"K, eccentricity and force must have shapes (2, 2), (2,), (2,); "
            f"got {K.shape}, {e.shape}, {f.shape}"
        )
    t = np.array([-e[1], e[0]])
    tt = float(t @ t)
    if not tt > 0.0:
        raise ValueError("a centred journal has no line of centres (eccentricity is zero)")
    z_cross_f = np.array([-f[1], f[0]])
    return K + np.outer(-z_cross_f - K @ t, t) / tt
