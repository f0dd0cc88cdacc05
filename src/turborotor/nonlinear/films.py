"""The compiled film-force dispatcher of the transient: one tier code per film.

Every film of a :class:`~turborotor.nonlinear.system.TransientSystem` names its
model by an integer tier code, and :func:`film_loads` evaluates it with the same
arguments and outputs whatever the tier, so the equations of motion and the
integrators never see which model a film uses.

=====================  ====  ====================================================
tier                   code  model
=====================  ====  ====================================================
``SHORT_BEARING``      0     short-bearing pi-film closed form
                             (:func:`~turborotor.bearing.film.short_bearing_loads`),
                             stateless, analytic Jacobian
``FORCE_TABLE``        1     precomputed finite-length Reynolds force table
                             (:func:`~turborotor.bearing.film.force_table.table_force`),
                             stateless, the Jacobian of the interpolant
``REYNOLDS``           2     full Reynolds :func:`~turborotor.bearing.film.film_force`
                             at every evaluation (Newton, warm-started), exact ``K``,
                             ``C`` by linearisation
=====================  ====  ====================================================

The data of the tiers (tables, film problems, work arrays, Reynolds states) travel
in one :class:`FilmTierData` (numba typed lists, so that films of different table
sizes and grids share one compiled type whatever their number); ``slot[f]`` is
film ``f``'s index into its tier's lists. Where no film is of tier ``REYNOLDS``,
its list of film problems is None, and the dispatcher is compiled without that
tier: the Reynolds solve (Newton, factorisation, linearisation) is most of what
the transient's kernels cost to compile, over a minute of a cold run-up on the
other tiers.

Rule for the tier that carries a state (the Reynolds film's warm start, its
pressure field): a trial evaluation starts Newton from the *committed* state and
writes only the film's *trial* buffer; the integrator copies the trial buffers
to the committed states (:func:`commit_films`) when, and only when, it accepts a
step. The last evaluation of every step of both integrators is at the step's new
point ``y1`` (Dormand-Prince's FSAL stage, ROS34PW2's ``f(t + h, y1)``), so the
committed state is the film's solution at the accepted point, and a rejected or
failed step leaves no trace: each evaluation is a function of the state it is
given and of the committed film states only. Tiers ``SHORT_BEARING`` and
``FORCE_TABLE`` have no state.

Three rules make the Reynolds tier affordable and keep it running:

- A film symmetric about its mid-plane (every film of the run-up's tiers: uniform
  condition, supply at the middle, equal end pressures) is solved on its axial
  half (:func:`~turborotor.bearing.film.symmetry.axial_half`), loads and
  coefficients doubled: the same discrete solution to round-off, each solve about
  a quarter of the cost (factorisations of ``n_z / 2``-wide blocks).
- Where the Newton solve from the committed state fails (its line search finds no
  descent, or its iteration limit is reached), the film is solved again from the
  committed state along 4, then 16 equal steps of the kinematics from the committed
  state's to the asked ones, each step warm-started by the last
  (``FilmTierData.rescue_calls`` counts the evaluations so rescued). The committed
  kinematics travel with the committed state (``at_committed``), so this too is a
  function of the committed state only.
- Where that also fails, a JFO film is solved as the Swift-Stieber film
  (``p >= p_cav``, no content) from the committed state instead;
  ``FilmTierData.fallback_calls`` counts these per film (the run-up reports them).
  Only where that fails as well does the evaluation fail. The outer film of a
  pinned ring (it turns at about 0.01 of the shaft speed and sits near eps 0.96)
  meets such states as it whirls. At the one examined (Case B's CB outer film at
  240 krpm, eps 0.89, a squeeze velocity of 0.22 c Omega) a JFO solution does
  exist: a solve from scratch reaches it, and so does a continuation in 40 steps,
  though not in 2 to 16; the Swift-Stieber film's force there lies 0.08 % and
  0.5 % (x, y) from it. The force table, which rescues such nodes by restarts and
  continuation, holds the JFO loads. On Case B, 0.02 s from the equilibrium
  (outer films, CB and TB): at 60 krpm 15 fallbacks without the continuation, 19
  rescues and 1 fallback with it (1,429 steps, 41 rejected, then 1,409 and 36); at
  240 krpm 605 fallbacks, then 326 rescues and 204 fallbacks (4,119 steps, 250
  rejected, then 3,759 and 117); total motion and SSV amplitude the same within
  0.01 %. A third continuation of 64 steps left 181 fallbacks for 3,795 steps:
  not kept. The JFO solve is not cut short: giving up after 10 or 3 damped Newton
  steps (before the continuation was built) made 1,138 or 5,109 fallbacks at
  60 krpm, in the inner films too, and 2,033 or 3,720 steps (226 or 676 rejected:
  the switches between the two films' forces are what the error control
  rejects), for the same total motion and SSV amplitude within 0.1 %.

Status: 0 valid; ``OUTSIDE_CLEARANCE`` (2); ``UNSUPPORTED_TIER`` (3);
``NOT_CONVERGED`` (4, the Reynolds Newton solve failed); ``INVALID_STATE`` (5,
non-finite kinematics given to a table; the other tiers report them as outside
the clearance). A table evaluated beyond its nodes (``eps > eps_max`` or
``|u| > rho_max c omega_ref``) continues its edge linearly and is valid; it is
counted per film in ``FilmTierData.extrapolated`` (reported by the run-up), so it
is never silent. The finite-length tiers give no torque derivatives and no
derivatives with respect to the surface speeds (zero in the Jacobian): they are
built at fixed surface speeds, and a film with a ring spin state keeps the
short-bearing tier (:class:`~.system.FilmElement` refuses the others).
"""

from __future__ import annotations

import enum
from functools import lru_cache
from typing import NamedTuple

import numba as nb
import numpy as np
from numba.extending import overload
from numba.typed import List

from turborotor.bearing.film.force import NOT_CONVERGED as _FILM_NOT_CONVERGED
from turborotor.bearing.film.force import OUTSIDE_CLEARANCE as _FILM_OUTSIDE
from turborotor.bearing.film.force import film_force
from turborotor.bearing.film.force_table import EXTRAPOLATED as _TABLE_EXTRAPOLATED
from turborotor.bearing.film.force_table import INVALID as _TABLE_INVALID
from turborotor.bearing.film.force_table import OK as _TABLE_OK
from turborotor.bearing.film.force_table import TableData, table_force
from turborotor.bearing.film.reynolds import make_work
from turborotor.bearing.film.short_bearing import short_bearing_loads
from turborotor.bearing.film.symmetry import axial_half
from turborotor.model.cavitation import Cavitation

__all__ = [
    "FAILURE_REASONS",
    "INVALID_STATE",
    "NOT_CONVERGED",
    "N_STATUS",
    "OUTSIDE_CLEARANCE",
    "UNSUPPORTED_TIER",
    "FilmTier",
    "FilmTierData",
    "commit_films",
    "film_loads",
    "start_films",
    "tier_data",
]

#: statuses of :func:`film_loads` (0: valid)
OUTSIDE_CLEARANCE, UNSUPPORTED_TIER, NOT_CONVERGED, INVALID_STATE = 2, 3, 4, 5
#: number of status codes (the columns of ``FilmTierData.failures``)
N_STATUS = 6

#: what each failure status means, for reports
FAILURE_REASONS = {
    OUTSIDE_CLEARANCE: "journal outside the clearance",
    UNSUPPORTED_TIER: "film tier not supported",
    NOT_CONVERGED: "Reynolds film solve did not converge",
    INVALID_STATE: "non-finite film state",
}


class FilmTier(enum.Enum):
    """Film force model of one film of the transient (its integer code is the value)."""

    SHORT_BEARING = 0
    FORCE_TABLE = 1
    REYNOLDS = 2


_SHORT = FilmTier.SHORT_BEARING.value
_TABLE = FilmTier.FORCE_TABLE.value
_REYNOLDS = FilmTier.REYNOLDS.value


class FilmTierData(NamedTuple):
    """The compiled data of the finite-length tiers of ``m`` films.

    ``slot[f]`` indexes ``tables`` (tier ``FORCE_TABLE``) or ``problems``, ``works``,
    ``committed``, ``trial``, ``tol``, ``weight``, ``max_iter`` (tier ``REYNOLDS``); -1
    for a short-bearing film. A Reynolds film that is symmetric about its mid-plane is
    solved on its axial half (:func:`~turborotor.bearing.film.symmetry.axial_half`),
    its loads and coefficients doubled (``weight`` 2).
    """

    slot: np.ndarray  # (m,) int64
    tables: List  # ListType[TableData]
    problems: List | None  # ListType[FilmProblem]; None without a Reynolds film
    fallbacks: List | None  # ListType[FilmProblem]: the Swift-Stieber twin of a JFO film
    has_fallback: np.ndarray  # (k,) bool: a JFO film (its twin solved where its solve fails)
    works: List  # ListType[FilmWork]: scratch of every Newton solve
    committed: List  # ListType[(n_theta, n_z)] state at the last accepted point
    trial: List  # ListType[(n_theta, n_z)] state of the last evaluation
    at_committed: np.ndarray  # (k, 4) kinematics (e_x, e_y, v_x, v_y) of the committed state
    at_trial: np.ndarray  # (k, 4) kinematics of the trial state
    tol: np.ndarray  # (k,) Newton tolerance of each Reynolds film
    weight: np.ndarray  # (k,) loads of the film per loads of its problem (2: an axial half)
    max_iter: np.ndarray  # (k,) int64
    extrapolated: np.ndarray  # (m,) int64 table evaluations beyond the nodes
    newton_steps: np.ndarray  # (m,) int64 Newton steps of the Reynolds evaluations
    rescue_calls: np.ndarray  # (m,) int64 evaluations a continuation rescued
    fallback_calls: np.ndarray  # (m,) int64 evaluations that took the Swift-Stieber twin
    failures: np.ndarray  # (m, N_STATUS) int64 failed evaluations of each film by status
    last_failure: np.ndarray  # (2,) int64 film and status of the last failure (-1: none)
    table_jac: np.ndarray  # (2, 4) scratch
    k_scratch: np.ndarray  # (2, 2) scratch: -dF/de
    c_scratch: np.ndarray  # (2, 2) scratch: -dF/dv


def _normalised(record, readonly=False):
    """A NamedTuple of arrays and scalars with C-contiguous arrays (read-only views
    with ``readonly``), floats and ints: one numba type for every film."""
    values = []
    for v in record:
        if isinstance(v, np.ndarray):
            v = np.ascontiguousarray(v)
            if readonly:
                v = v.view()
                v.setflags(write=False)
            values.append(v)
        elif isinstance(v, int | np.integer) and not isinstance(v, bool):
            values.append(int(v))
        else:
            values.append(float(v))
    return type(record)(*values)


@lru_cache(maxsize=1)
def _types():
    """numba types of a table, a film problem, its work arrays and a state."""
    from turborotor.bearing.film.geometry import FilmGeometry
    from turborotor.bearing.film.kernel import FilmKernel
    from turborotor.model.grids import FilmGrid

    table = TableData(np.zeros((1, 1, 1, 1, 4)), *([0.0] * (len(TableData._fields) - 1)))
    geometry = FilmGeometry(radius=0.01, length=0.01, clearance=1e-5)
    kernel = FilmKernel(
        geometry, viscosity=0.01, omega_journal=1.0, grid=FilmGrid(8, 2),
        cavitation=Cavitation.HALF_SOMMERFELD,
    )  # fmt: skip
    return (
        nb.typeof(_normalised(table, readonly=True)),
        nb.typeof(_normalised(kernel.problem)),
        nb.typeof(make_work(8, 2)),
        nb.types.float64[:, ::1],
    )


def tier_data(films) -> FilmTierData:
    """Fresh compiled tier data of ``films`` (:class:`~.system.FilmElement`).

    A ``FORCE_TABLE`` film contributes ``film.table.data``; a ``REYNOLDS`` film its
    kernel's problem (its axial half where the film is symmetric about its mid-plane:
    the same solution at an eighth of the factorisation's cost), new work arrays, and
    its kernel's state as the committed and the trial state (:func:`start_films` sets
    them at a start state).
    """
    t_table, t_problem, t_work, t_state = _types()
    m = len(films)
    slot = np.full(m, -1, dtype=np.int64)
    tables = List.empty_list(t_table)
    problems = List.empty_list(t_problem)
    fallbacks = List.empty_list(t_problem)
    has_fallback = []
    works = List.empty_list(t_work)
    committed = List.empty_list(t_state)
    trial = List.empty_list(t_state)
    tol, weight, max_iter = [], [], []
    for f, film in enumerate(films):
        if film.tier is FilmTier.FORCE_TABLE:
            slot[f] = len(tables)
            tables.append(_normalised(film.table.data, readonly=True))
        elif film.tier is FilmTier.REYNOLDS:
            kernel = film.kernel
            slot[f] = len(problems)
            problem = _normalised(kernel.problem)
            half = axial_half(problem)
            n_z = kernel.grid.n_z if half is None else kernel.grid.n_z // 2
            problem = problem if half is None else _normalised(half)
            problems.append(problem)
            jfo = problem.model == Cavitation.JFO.value
            twin = problem._replace(model=Cavitation.SWIFT_STIEBER.value) if jfo else problem
            fallbacks.append(twin)
            has_fallback.append(jfo)
            works.append(make_work(kernel.grid.n_theta, n_z))
            state = np.ascontiguousarray(kernel.state[:, :n_z], dtype=float)
            committed.append(state.copy())
            trial.append(state.copy())
            tol.append(kernel.tol)
            weight.append(1.0 if half is None else 2.0)
            max_iter.append(kernel.max_iter)
    return FilmTierData(
        slot=slot,
        tables=tables,
        problems=problems if len(problems) else None,
        fallbacks=fallbacks if len(problems) else None,
        has_fallback=np.array(has_fallback, dtype=np.bool_),
        works=works,
        committed=committed,
        trial=trial,
        at_committed=np.zeros((len(problems), 4)),
        at_trial=np.zeros((len(problems), 4)),
        tol=np.array(tol, dtype=float),
        weight=np.array(weight, dtype=float),
        max_iter=np.array(max_iter, dtype=np.int64),
        extrapolated=np.zeros(m, dtype=np.int64),
        newton_steps=np.zeros(m, dtype=np.int64),
        rescue_calls=np.zeros(m, dtype=np.int64),
        fallback_calls=np.zeros(m, dtype=np.int64),
        failures=np.zeros((m, N_STATUS), dtype=np.int64),
        last_failure=np.full(2, -1, dtype=np.int64),
        table_jac=np.zeros((2, 4)),
        k_scratch=np.zeros((2, 2)),
        c_scratch=np.zeros((2, 2)),
    )


def start_films(films, data: FilmTierData, kinematics: np.ndarray) -> None:
    """Solve each Reynolds film from scratch at its start kinematics into its committed
    and trial states.

    ``kinematics`` (m, 4): ``(e_x, e_y, v_x, v_y)`` of every film, m and m/s. A
    film whose start lies outside its clearance keeps the state it has (the first
    evaluation reports the failure).
    """
    for f, film in enumerate(films):
        if film.tier is not FilmTier.REYNOLDS:
            continue
        e, v = kinematics[f, :2], kinematics[f, 2:]
        try:
            film.kernel.start(e, v)
        except (ValueError, RuntimeError):
            continue
        k = int(data.slot[f])
        n_z = data.committed[k].shape[1]  # the axial half's, where the film is solved on it
        data.committed[k][:, :] = film.kernel.state[:, :n_z]
        data.trial[k][:, :] = film.kernel.state[:, :n_z]
        data.at_committed[k] = kinematics[f]
        data.at_trial[k] = kinematics[f]


@nb.njit(cache=True, nogil=True)
def commit_films(data):
    """An accepted step: every Reynolds film's trial state becomes its committed state."""
    for k in range(len(data.committed)):
        data.committed[k][:, :] = data.trial[k]
        data.at_committed[k, :] = data.at_trial[k]


@nb.njit(cache=True, nogil=True)
def _table_loads(data, f, ex, ey, vx, vy, out, jac, want_jac):
    """Tier ``FORCE_TABLE`` (see the module notes on extrapolation and derivatives)."""
    J = data.table_jac
    st = table_force(data.tables[data.slot[f]], ex, ey, vx, vy, out, J)
    if st == _TABLE_EXTRAPOLATED:
        data.extrapolated[f] += 1
    elif st == _TABLE_INVALID:
        return INVALID_STATE
    elif st != _TABLE_OK:
        return OUTSIDE_CLEARANCE
    if want_jac:
        jac[:, :] = 0.0
        for r in range(2):
            for c in range(4):
                jac[r, c] = J[r, c]
    return 0


#: substeps of the continuations from the committed kinematics, tried in turn
_CONTINUATION = (4, 16)


@nb.njit(cache=True, nogil=True)
def _continued(data, k, ex, ey, vx, vy, out, K, C, want_jac, n):
    """Film ``k`` solved from its committed state along ``n`` equal steps of the
    kinematics from the committed to ``(ex, ey, vx, vy)``, each warm-started by the
    last (a path inside the clearance: it is a disc). Returns the status of the first
    failing step, or of the last, and the Newton steps of all."""
    u = data.trial[k]
    u[:, :] = data.committed[k]
    a = data.at_committed[k]
    total = 0
    st = 0
    for i in range(1, n + 1):
        s = i / n
        last = i == n
        st, steps, _ = film_force(
            data.problems[k], data.works[k], u, a[0] + s * (ex - a[0]), a[1] + s * (ey - a[1]),
            a[2] + s * (vx - a[2]), a[3] + s * (vy - a[3]), data.tol[k], data.max_iter[k], 1,
            out, K, C, want_jac and last,
        )  # fmt: skip
        total += steps
        if st != 0:
            break
    return st, total


@nb.njit(cache=True, nogil=True)
def _reynolds_loads(data, f, ex, ey, vx, vy, out, jac, want_jac):
    """Tier ``REYNOLDS``: Newton from the committed state into the trial state; where
    it fails, continuation from the committed kinematics, then the Swift-Stieber film
    (module notes)."""
    k = data.slot[f]
    u = data.trial[k]
    u[:, :] = data.committed[k]
    K, C = data.k_scratch, data.c_scratch
    work = data.works[k]
    st, steps, _ = film_force(
        data.problems[k], work, u, ex, ey, vx, vy, data.tol[k], data.max_iter[k], 1,
        out, K, C, want_jac,
    )  # fmt: skip
    data.newton_steps[f] += steps
    if st == _FILM_NOT_CONVERGED:
        for n in _CONTINUATION:
            st, steps = _continued(data, k, ex, ey, vx, vy, out, K, C, want_jac, n)
            data.newton_steps[f] += steps
            if st != _FILM_NOT_CONVERGED:
                break
        if st == 0:
            data.rescue_calls[f] += 1
    if st == _FILM_NOT_CONVERGED and data.has_fallback[k]:
        # no JFO solution reached from the committed state (module notes): Swift-Stieber
        u[:, :] = data.committed[k]
        work.flags[0] = 0  # the factorisation in hand is the JFO film's
        st, steps, _ = film_force(
            data.fallbacks[k], work, u, ex, ey, vx, vy, data.tol[k], data.max_iter[k], 1,
            out, K, C, want_jac,
        )  # fmt: skip
        work.flags[0] = 0
        data.newton_steps[f] += steps
        data.fallback_calls[f] += 1
    if st == _FILM_OUTSIDE:
        return OUTSIDE_CLEARANCE
    if st == _FILM_NOT_CONVERGED:
        return NOT_CONVERGED
    at = data.at_trial[k]
    at[0], at[1], at[2], at[3] = ex, ey, vx, vy
    w = data.weight[k]
    for r in range(4):
        out[r] *= w
    if want_jac:
        jac[:, :] = 0.0
        for r in range(2):
            for c in range(2):
                jac[r, c] = -w * K[r, c]
                jac[r, 2 + c] = -w * C[r, c]
    return 0


@nb.njit(cache=True, nogil=True)
def film_loads(tier, params, data, f, ex, ey, vx, vy, omega_j, omega_b, out, jac, want_jac):
    """Force and torques of film ``f``, dispatched on its tier code.

    Parameters
    ----------
    tier : int
        :class:`FilmTier` code.
    params : ndarray, shape (4,)
        ``(mu, R, L, c)``: effective viscosity, Pa s; radius, length, clearance, m
        (the short-bearing tier's inputs).
    data : FilmTierData
        The tables and Reynolds films (:func:`tier_data`).
    f : int
        The film's index.
    ex, ey, vx, vy : float
        Inner member's centre relative to the outer member's, m, and its velocity, m/s.
    omega_j, omega_b : float
        Spin speeds of the inner and outer surfaces, rad/s (the finite-length tiers
        use the speeds they were built at).
    out : ndarray, shape (4,)
        ``(F_x, F_y, T_j, T_b)``: force on the inner member, N; torques on the inner
        and outer surfaces, N m, positive in the direction of rotation.
    jac : ndarray, shape (4, 6)
        d(out)/d(ex, ey, vx, vy, omega_j, omega_b), when ``want_jac``.
    want_jac : bool

    Returns
    -------
    status : int
        0 when the outputs are valid; otherwise a failure code (module notes).
    """
    if tier == _SHORT:
        return short_bearing_loads(
            ex, ey, vx, vy, omega_j, omega_b, params[0], params[1], params[2], params[3],
            out, jac, want_jac,
        )  # fmt: skip
    if tier == _TABLE:
        return _table_loads(data, f, ex, ey, vx, vy, out, jac, want_jac)
    if tier == _REYNOLDS:
        return _reynolds_tier(data, f, ex, ey, vx, vy, out, jac, want_jac)
    return UNSUPPORTED_TIER


def _reynolds_tier(data, f, ex, ey, vx, vy, out, jac, want_jac):
    """Tier ``REYNOLDS`` where the data hold Reynolds films (compiled only then)."""
    raise NotImplementedError("compiled code only")


@overload(_reynolds_tier, jit_options={"cache": True, "nogil": True})
def _reynolds_tier_typed(data, f, ex, ey, vx, vy, out, jac, want_jac):
    """Chosen by the type of ``data``: without film problems, the tier is unsupported."""
    if isinstance(data.types[data.fields.index("problems")], nb.types.NoneType):
        return lambda data, f, ex, ey, vx, vy, out, jac, want_jac: UNSUPPORTED_TIER
    return lambda data, f, ex, ey, vx, vy, out, jac, want_jac: _reynolds_loads(
        data, f, ex, ey, vx, vy, out, jac, want_jac
    )
