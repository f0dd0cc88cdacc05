r"""Compiled finite-volume kernels of the Reynolds equation with cavitation.

Discretisation (cell-centred finite volumes on :class:`~.grid.FilmGrid`, uniform
or graded in z): the mass balance of cell ``(j, k)`` of area
``A_k = R dtheta dz_k`` is

.. math::

    r_{jk} = \left(q^\theta_{j+1/2} - q^\theta_{j-1/2}\right) \Delta z_k
           + \left(q^z_{k+1/2} - q^z_{k-1/2}\right) R\, d\theta
           + \vartheta_{jk}\, \dot h_{jk}\, A_k = 0,

with the face flows per unit length

.. math::

    q^\theta = -\frac{h_f^3}{12 \mu_f} \frac{p_j - p_{j-1}}{R\, d\theta}
                + U_m h_f \vartheta_{up}, \qquad
    q^z_{k-1/2} = -\frac{h_f^3}{12 \mu_f} \frac{p_k - p_{k-1}}{\delta z_{k-1/2}},
    \qquad U_m = R \frac{\omega_j + \omega_b}{2},

``delta z_{k-1/2} = (dz_{k-1} + dz_k) / 2`` the distance between the centres
beside the face (each centre midway between its cell's faces),

the film thickness evaluated exactly at each face, ``mu_f`` the harmonic mean of the
adjacent cells, ``vartheta_up`` the film content of the upwind cell (Couette
transport of the partial film, first order where the film is cavitated and exact,
``vartheta = 1``, in the full film, so the scheme is second order there), and the
end faces at half a cell (``dz_0 / 2``, ``dz_{m-1} / 2``) from the last centre
with the end pressure. On a uniform grid the z-difference is second order; where
the cell length changes it is the two-point gradient across the face, first order
in the change of length there (a smooth grading, or a piecewise-uniform one with
its breaks at groove edges, keeps the land flows exact: the 1-D land has a linear
pressure on any spacing). Summing
``r_jk`` over cells cancels every interior face, so the end and groove flows and
the squeeze storage balance to the residual of the solve: mass conservation is a
property of the discrete scheme, not of the solution's accuracy.

The state is the universal variable ``u`` of :mod:`turborotor.model.cavitation`; the Newton
Jacobian has the stencil of a periodic block-tridiagonal matrix and is factored by
:mod:`.blocksolve`. All functions here are pure array kernels: inputs a
:class:`FilmProblem` (constant per film and operating point) and a
:class:`FilmWork` of preallocated arrays that they overwrite.

References
----------
.. [1] H. G. Elrod, "A cavitation algorithm", J. Lubr. Technol. 103 (1981) 350-354.
.. [2] T. Woloszynski, P. Podsiadlo, G. W. Stachowiak, Tribol. Lett. 58 (2015) 18.
"""

from __future__ import annotations

from typing import NamedTuple

import numba as nb
import numpy as np

from turborotor.bearing.film.blocksolve import factor_cyclic, solve_cyclic

__all__ = [
    "CHORD_RATE",
    "CHORD_STEPS",
    "CHORD_TOL",
    "FilmProblem",
    "FilmWork",
    "adopt_factorisation",
    "assemble_jacobian",
    "evaluate",
    "factor_jacobian",
    "factorisation_of",
    "make_work",
    "newton",
    "set_kinematics",
    "solve_factored",
]

# model codes, equal to Cavitation.value
NONE, HALF_SOMMERFELD, SWIFT_STIEBER, JFO = 0, 1, 2, 3
# a cavitated JFO row with no transport (no rotation, no squeeze) has a zero
# Jacobian diagonal; this fraction of the row conductance keeps the Newton matrix
# regular without touching the residual, so the converged solution is unchanged
_REGULARISE = 1e-8
#: a chord step (stale factorisation) is kept if it divides the largest scaled
#: residual by at least 1 / CHORD_RATE (see :func:`newton`)
CHORD_RATE = 0.25
#: chord steps go on to this share of the tolerance: a chord step leaves an error of
#: the order of its residual (linear convergence) where a Newton step leaves its
#: square, and a load search resolves forces to load_tol of a load that may be a
#: thousandth of the film's force scale
CHORD_TOL = 1e-2
#: chord steps of one solve at most (a back-substitution and a residual cost about a
#: tenth of a factorisation)
CHORD_STEPS = 10
#: the work arrays that make up a factorisation (what :func:`solve_factored` reads)
_FACTOR_FIELDS = ("A", "C", "Minv", "G", "Sinv")


class FilmProblem(NamedTuple):
    """Constant data of one film at one operating point (SI; shapes n = n_theta, m = n_z)."""

    radius: float
    d_theta: float
    dz: np.ndarray  # (m,) axial cell lengths
    dz_f: np.ndarray  # (m + 1,) centre-to-centre distances across z-faces (half cells at ends)
    cos_c: np.ndarray  # (n,) cos theta at cell centres
    sin_c: np.ndarray
    cos_f: np.ndarray  # (n,) at theta-faces j - 1/2
    sin_f: np.ndarray
    c_cell: np.ndarray  # (n, m) clearance at cell centres
    c_thf: np.ndarray  # (n, m) at theta-faces
    c_zf: np.ndarray  # (n, m + 1) at z-faces
    mu_cell: np.ndarray  # (n, m) viscosity
    mu_thf: np.ndarray
    mu_zf: np.ndarray
    groove: np.ndarray  # (n, m) int64, -1 for film cells
    u_fixed: np.ndarray  # (n, m) universal variable held in groove cells
    u_end: np.ndarray  # (2,) universal variable at z = 0 and z = L
    u_mean: float  # Couette velocity R (omega_j + omega_b) / 2, m/s
    u_rel: float  # sliding velocity R (omega_j - omega_b), m/s
    model: int  # Cavitation code
    p_scale: float  # P_s, Pa
    p_cav: float  # cavitation pressure, Pa
    r_thf: np.ndarray  # (n, m) s / d of theta-faces: groove edge distance (1 off edges)
    r_zf: np.ndarray  # (n, m + 1) s / d of z-faces


class FilmWork(NamedTuple):
    """Preallocated work arrays of one film; every kernel overwrites them."""

    h: np.ndarray  # (n, m) film thickness at cell centres
    h_thf: np.ndarray  # (n, m)
    h_zf: np.ndarray  # (n, m + 1)
    g_thf: np.ndarray  # (n, m) h^3 / (12 mu) at theta-faces
    g_zf: np.ndarray  # (n, m + 1)
    hdot: np.ndarray  # (n, m) squeeze velocity dh/dt
    scale: np.ndarray  # (n, m) row conductance times P_s
    p: np.ndarray  # (n, m) pressure above p_cav
    theta: np.ndarray  # (n, m) film content
    dp: np.ndarray  # (n, m) dp/du
    dth: np.ndarray  # (n, m) dtheta/du
    q_theta: np.ndarray  # (n, m) flow per unit length, theta-faces
    q_z: np.ndarray  # (n, m + 1)
    res: np.ndarray  # (n, m) cell residuals, m^3/s
    A: np.ndarray  # Jacobian blocks, see blocksolve
    Bd: np.ndarray
    Bl: np.ndarray
    Bu: np.ndarray
    C: np.ndarray
    Minv: np.ndarray  # (n, m, m)
    G: np.ndarray  # (n, m, m)
    Sinv: np.ndarray  # (m, m)
    rhs: np.ndarray  # (n, m)
    du: np.ndarray
    u_trial: np.ndarray
    active: np.ndarray  # (n, m) int64 active set of the factored Jacobian
    flags: np.ndarray  # (2,) int64: [0] 1 when the factorisation matches the kinematics
    # and the active set; [1] 1 when the arrays hold a factorisation at all (maybe stale)
    kin: np.ndarray  # (5,) the kinematics (e_x, e_y, v_x, v_y) last set and their h_min


def make_work(n_theta: int, n_z: int) -> FilmWork:
    """Allocate the work arrays for an ``n_theta x n_z`` grid.

    Every kernel writes the arrays it reads later (:func:`set_kinematics` the
    thickness and conductances, :func:`evaluate` the state and flows, the Jacobian
    assembly and factorisation the rest), so they start uninitialised; only the
    flags (no factorisation) and the last kinematics (none) are set.
    """
    n, m = n_theta, n_z
    shapes = dict.fromkeys(FilmWork._fields, (n, m))
    shapes.update(h_zf=(n, m + 1), g_zf=(n, m + 1), q_z=(n, m + 1))
    shapes.update(Minv=(n, m, m), G=(n, m, m), Sinv=(m, m), flags=(2,), kin=(5,))
    integer = {"active", "flags"}
    work = FilmWork(
        **{
            name: np.empty(shape, dtype=np.int64 if name in integer else np.float64)
            for name, shape in shapes.items()
        }
    )
    work.flags[:] = 0
    work.kin[:] = np.nan
    return work


@nb.njit(cache=True, error_model="numpy", nogil=True)
def set_kinematics(prob, work, ex, ey, vx, vy):
    r"""Film thickness, conductances and squeeze velocity for a journal state.

    .. math:: h = c - e_x \cos\theta - e_y \sin\theta, \qquad
              \dot h = -\dot e_x \cos\theta - \dot e_y \sin\theta

    Returns the smallest film thickness (cells and faces), m; the caller must
    reject a state with a non-positive value. Setting the kinematics already set
    is free and keeps the factorisation (a work belongs to one film: geometry and
    viscosity must not change under it).
    """
    kin = work.kin
    if kin[0] == ex and kin[1] == ey and kin[2] == vx and kin[3] == vy:
        return kin[4]
    n, m = prob.c_cell.shape
    hmin = np.inf
    for j in range(n):
        cc, sc = prob.cos_c[j], prob.sin_c[j]
        cf, sf = prob.cos_f[j], prob.sin_f[j]
        for k in range(m):
            h = prob.c_cell[j, k] - ex * cc - ey * sc
            hf = prob.c_thf[j, k] - ex * cf - ey * sf
            work.h[j, k] = h
            work.h_thf[j, k] = hf
            work.g_thf[j, k] = hf * hf * hf / (12.0 * prob.mu_thf[j, k])
            work.hdot[j, k] = -(vx * cc + vy * sc)
            hmin = min(hmin, h, hf)
        for k in range(m + 1):
            hz = prob.c_zf[j, k] - ex * cc - ey * sc
            work.h_zf[j, k] = hz
            work.g_zf[j, k] = hz * hz * hz / (12.0 * prob.mu_zf[j, k])
            hmin = min(hmin, hz)
    r_dth = prob.radius * prob.d_theta
    for j in range(n):
        jp = (j + 1) % n
        for k in range(m):
            cond = (work.g_thf[jp, k] + work.g_thf[j, k]) * (prob.dz[k] / r_dth)
            cond += work.g_zf[j, k] * (r_dth / prob.dz_f[k])
            cond += work.g_zf[j, k + 1] * (r_dth / prob.dz_f[k + 1])
            work.scale[j, k] = cond * prob.p_scale
    work.flags[0] = 0
    kin[0], kin[1], kin[2], kin[3], kin[4] = ex, ey, vx, vy, hmin
    return hmin


@nb.njit(cache=True, error_model="numpy", nogil=True)
def _update_state(prob, work, u, clip):
    n, m = u.shape
    linear = prob.model <= HALF_SOMMERFELD and not clip
    jfo = prob.model == JFO
    for j in range(n):
        for k in range(m):
            if prob.groove[j, k] >= 0:
                work.p[j, k] = prob.p_scale * prob.u_fixed[j, k]
                work.theta[j, k] = 1.0
                work.dp[j, k] = 0.0
                work.dth[j, k] = 0.0
            elif linear or u[j, k] >= 0.0:
                work.p[j, k] = prob.p_scale * u[j, k]
                work.theta[j, k] = 1.0
                work.dp[j, k] = prob.p_scale
                work.dth[j, k] = 0.0
            else:
                work.p[j, k] = 0.0
                work.dp[j, k] = 0.0
                work.theta[j, k] = 1.0 + u[j, k] if jfo else 1.0
                work.dth[j, k] = 1.0 if jfo else 0.0


@nb.njit(cache=True, error_model="numpy", nogil=True)
def _fluxes(prob, work):
    n, m = work.p.shape
    p, th = work.p, work.theta
    r_dth = prob.radius * prob.d_theta
    pb0 = prob.p_scale * prob.u_end[0]
    pb1 = prob.p_scale * prob.u_end[1]
    um = prob.u_mean
    for j in range(n):
        jm = (j - 1) % n
        for k in range(m):
            up = th[jm, k] if um >= 0.0 else th[j, k]
            work.q_theta[j, k] = (
                -work.g_thf[j, k] * (p[j, k] - p[jm, k]) / r_dth + um * work.h_thf[j, k] * up
            )
        work.q_z[j, 0] = -work.g_zf[j, 0] * (p[j, 0] - pb0) / prob.dz_f[0]
        for k in range(1, m):
            work.q_z[j, k] = -work.g_zf[j, k] * (p[j, k] - p[j, k - 1]) / prob.dz_f[k]
        work.q_z[j, m] = -work.g_zf[j, m] * (pb1 - p[j, m - 1]) / prob.dz_f[m]


@nb.njit(cache=True, error_model="numpy", nogil=True)
def evaluate(prob, work, u, clip=False):
    """Pressure, content, face flows and cell residuals at ``u``.

    Returns ``(norm, merit)``: the largest residual scaled by its row conductance
    (dimensionless, like ``u``) and the sum of squares of the scaled residuals.
    ``clip`` evaluates the Gumbel output state of a linear solve: pressures below
    cavitation replaced, no content (its residuals are not a balance).
    """
    _update_state(prob, work, u, clip)
    _fluxes(prob, work)
    n, m = u.shape
    r_dth = prob.radius * prob.d_theta
    ss = prob.model == SWIFT_STIEBER
    norm = 0.0
    merit = 0.0
    for j in range(n):
        jp = (j + 1) % n
        for k in range(m):
            if prob.groove[j, k] >= 0:
                r = u[j, k] - prob.u_fixed[j, k]
                work.res[j, k] = r
            else:
                r = (work.q_theta[jp, k] - work.q_theta[j, k]) * prob.dz[k]
                r += (work.q_z[j, k + 1] - work.q_z[j, k]) * r_dth
                r += work.theta[j, k] * work.hdot[j, k] * (r_dth * prob.dz[k])
                if ss and u[j, k] < 0.0:
                    r += work.scale[j, k] * u[j, k]
                work.res[j, k] = r
                r /= work.scale[j, k]
            norm = max(norm, abs(r))
            merit += r * r
    return norm, merit


@nb.njit(cache=True, error_model="numpy", nogil=True)
def _active_code(work, j, k):
    return (1 if work.dp[j, k] != 0.0 else 0) + (2 if work.dth[j, k] != 0.0 else 0)


@nb.njit(cache=True, error_model="numpy", nogil=True)
def factor_is_current(work):
    """Whether the stored factorisation is the Jacobian at the present state."""
    if work.flags[0] == 0:
        return False
    n, m = work.p.shape
    for j in range(n):
        for k in range(m):
            if work.active[j, k] != _active_code(work, j, k):
                return False
    return True


@nb.njit(cache=True, error_model="numpy", nogil=True)
def factor_jacobian(prob, work, u):
    """Assemble and factor the (generalised) Jacobian dr/du at the present state.

    Needs :func:`evaluate` at ``u`` first (it uses the state arrays ``dp``, ``dth``).
    """
    assemble_jacobian(prob, work, u)
    factor_cyclic(work.A, work.Bd, work.Bl, work.Bu, work.C, work.Minv, work.G, work.Sinv)
    work.flags[0] = 1
    work.flags[1] = 1


@nb.njit(cache=True, error_model="numpy", nogil=True)
def assemble_jacobian(prob, work, u):
    """The blocks ``A, Bd, Bl, Bu, C`` of the generalised Jacobian dr/du (see blocksolve)."""
    n, m = u.shape
    r_dth = prob.radius * prob.d_theta
    um = prob.u_mean
    jfo = prob.model == JFO
    ss = prob.model == SWIFT_STIEBER
    dp, dth = work.dp, work.dth
    for j in range(n):
        jp, jm = (j + 1) % n, (j - 1) % n
        for k in range(m):
            dz = prob.dz[k]
            ath = dz / r_dth
            work.active[j, k] = _active_code(work, j, k)
            if prob.groove[j, k] >= 0:
                work.Bd[j, k] = 1.0
                work.A[j, k] = 0.0
                work.C[j, k] = 0.0
                work.Bl[j, k] = 0.0
                work.Bu[j, k] = 0.0
                continue
            ae = work.g_thf[jp, k] * ath
            aw = work.g_thf[j, k] * ath
            a_s = work.g_zf[j, k] * (r_dth / prob.dz_f[k])
            a_n = work.g_zf[j, k + 1] * (r_dth / prob.dz_f[k + 1])
            diag = (ae + aw + a_s + a_n) * dp[j, k]
            west = -aw * dp[jm, k]
            east = -ae * dp[jp, k]
            work.Bl[j, k] = -a_s * dp[j, k - 1] if k > 0 else 0.0
            work.Bu[j, k] = -a_n * dp[j, k + 1] if k < m - 1 else 0.0
            if jfo:
                if um >= 0.0:
                    diag += um * work.h_thf[jp, k] * dz * dth[j, k]
                    west -= um * work.h_thf[j, k] * dz * dth[jm, k]
                else:
                    east += um * work.h_thf[jp, k] * dz * dth[jp, k]
                    diag -= um * work.h_thf[j, k] * dz * dth[j, k]
                diag += work.hdot[j, k] * (r_dth * dz) * dth[j, k]
                if dth[j, k] != 0.0 and abs(diag) < _REGULARISE * work.scale[j, k]:
                    diag = _REGULARISE * work.scale[j, k]
            if ss and dp[j, k] == 0.0:
                diag += work.scale[j, k]
            work.Bd[j, k] = diag
            work.A[j, k] = west
            work.C[j, k] = east


@nb.njit(cache=True, error_model="numpy", nogil=True)
def solve_factored(work, rhs, x):
    """``x = J^{-1} rhs`` with the stored factorisation."""
    solve_cyclic(work.A, work.C, work.Minv, work.G, work.Sinv, rhs, x)


@nb.njit(cache=True, error_model="numpy", nogil=True)
def newton(prob, work, u, tol, max_iter, min_iter=0, reuse=False, patience=-1):
    """Solve the film equations for ``u`` in place (semismooth Newton, line search).

    The residual is continuous and piecewise linear in ``u`` (linear for ``NONE``
    and ``HALF_SOMMERFELD``), so a step taken with the right active set is exact;
    the Armijo line search on the sum of squared scaled residuals guards the steps
    that change it. :func:`set_kinematics` must have been called.

    With ``reuse``, a factorisation left in the work arrays by an earlier solve (at
    other kinematics, or of a film with a slightly different viscosity or
    clearance, :func:`adopt_factorisation`) serves as long as it contracts: chord
    steps ``u <- u - J_0^{-1} r(u)`` are kept while each cuts the largest scaled
    residual by :data:`CHORD_RATE` or more, up to :data:`CHORD_STEPS` of them, and
    go on to :data:`CHORD_TOL` times ``tol``; a step that does not contract enough
    is discarded, and Newton goes on with the Jacobian at the present state.
    A chord step costs one back-substitution instead of a factorisation; the
    converged state meets the same tolerance either way.

    ``patience`` (if >= 0) is the number of Newton steps the line search may
    shorten before the solve gives up (returns not converged): a warm start whose
    cavitation boundary lies far from the solution's moves it a few cells per
    damped step, and a solve from scratch on nested grids is then cheaper.

    Returns
    -------
    converged : bool
    iterations : int
        Steps taken, chord steps included (factorisations are reused while the
        active set and the kinematics do not change).
    norm : float
        Largest scaled residual at the returned ``u``.
    """
    n, m = u.shape
    for j in range(n):
        for k in range(m):
            if prob.groove[j, k] >= 0:
                u[j, k] = prob.u_fixed[j, k]
    norm, merit = evaluate(prob, work, u)
    it = 0
    chord = reuse and work.flags[1] == 1
    damped = 0
    while (norm > (CHORD_TOL * tol if chord else tol) or it < min_iter) and it < max_iter:
        if chord and not factor_is_current(work):
            for j in range(n):
                for k in range(m):
                    work.rhs[j, k] = -work.res[j, k]
            solve_factored(work, work.rhs, work.du)
            for j in range(n):
                for k in range(m):
                    work.u_trial[j, k] = u[j, k] + work.du[j, k]
            norm_t, merit_t = evaluate(prob, work, work.u_trial)
            if norm_t <= CHORD_TOL * tol or (norm_t <= CHORD_RATE * norm and it < CHORD_STEPS):
                for j in range(n):
                    for k in range(m):
                        u[j, k] = work.u_trial[j, k]
                norm, merit = norm_t, merit_t
                it += 1
                continue
            # no longer contracting: Newton from u with its own Jacobian
            chord = False
            norm, merit = evaluate(prob, work, u)
        if not factor_is_current(work):
            factor_jacobian(prob, work, u)
        for j in range(n):
            for k in range(m):
                work.rhs[j, k] = -work.res[j, k]
        solve_factored(work, work.rhs, work.du)
        alpha = 1.0
        accepted = False
        for _ in range(40):
            for j in range(n):
                for k in range(m):
                    work.u_trial[j, k] = u[j, k] + alpha * work.du[j, k]
            norm_t, merit_t = evaluate(prob, work, work.u_trial)
            if merit_t <= (1.0 - 1e-4 * alpha) * merit or norm_t <= min(tol, norm):
                accepted = True
                break
            alpha *= 0.5
        it += 1
        if not accepted:
            norm, merit = evaluate(prob, work, u)
            break
        for j in range(n):
            for k in range(m):
                u[j, k] = work.u_trial[j, k]
        norm, merit = norm_t, merit_t
        damped += alpha < 1.0
        if 0 <= patience < damped and norm > tol:
            break
    return norm <= tol, it, norm


def adopt_factorisation(work: FilmWork, factorisation: tuple) -> None:
    """Copy a factorisation (:func:`factorisation_of`) into ``work`` as a stale one.

    The next :func:`newton` with ``reuse`` starts with chord steps on it; nothing
    else reads it until a factorisation of the present state replaces it.
    """
    for name, array in zip(_FACTOR_FIELDS, factorisation, strict=True):
        np.copyto(getattr(work, name), array)
    work.flags[0] = 0
    work.flags[1] = 1


def factorisation_of(work: FilmWork) -> tuple | None:
    """The arrays of the factorisation in ``work`` (not copies), or None if it holds none."""
    if work.flags[1] == 0:
        return None
    return tuple(getattr(work, name) for name in _FACTOR_FIELDS)


@nb.njit(cache=True, error_model="numpy", nogil=True)
def content_guess(prob, work, u):
    """Turn a Swift-Stieber state into a starting JFO state, in place.

    In each axial row the film content of the cavitated cells is carried from the
    last full cell upstream with the Couette flow conserved face to face,
    ``vartheta_j h_{j+1/2} = vartheta_{j-1} h_{j-1/2}`` (axial inflow neglected),
    which is the JFO content where the cavitated film only streams. Needs
    :func:`evaluate` at ``u``.
    """
    n, m = u.shape
    step = 1 if prob.u_mean >= 0.0 else -1
    for k in range(m):
        start = -1
        for j in range(n):
            if prob.groove[j, k] >= 0 or u[j, k] >= 0.0:
                start = j
                break
        if start < 0:
            continue
        content = 1.0
        j = start
        for _ in range(n):
            j = (j + step) % n
            if prob.groove[j, k] >= 0 or u[j, k] >= 0.0:
                content = 1.0
                continue
            jn = (j + 1) % n
            h_in = work.h_thf[j, k] if step > 0 else work.h_thf[jn, k]
            h_out = work.h_thf[jn, k] if step > 0 else work.h_thf[j, k]
            content = min(content * h_in / h_out, 1.0)
            u[j, k] = min(content - 1.0, -1e-12)
