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

__all__ = [
    "INVALID_STATE",
    "NOT_CONVERGED",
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
    ``committed``, ``trial``, ``tol``, ``max_iter`` (tier ``REYNOLDS``); -1 for a
    short-bearing film.
    """

    slot: np.ndarray  # (m,) int64
    tables: List  # ListType[TableData]
    problems: List | None  # ListType[FilmProblem]; None without a Reynolds film
    works: List  # ListType[FilmWork]: scratch of every Newton solve
    committed: List  # ListType[(n_theta, n_z)] state at the last accepted point
    trial: List  # ListType[(n_theta, n_z)] state of the last evaluation
    tol: np.ndarray  # (k,) Newton tolerance of each Reynolds film
    max_iter: np.ndarray  # (k,) int64
    extrapolated: np.ndarray  # (m,) int64 table evaluations beyond the nodes
    newton_steps: np.ndarray  # (m,) int64 Newton steps of the Reynolds evaluations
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
    from turborotor.model.cavitation import Cavitation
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
    kernel's problem, new work arrays, and its kernel's state as the committed and
    the trial state (:func:`start_films` sets them at a start state).
    """
    t_table, t_problem, t_work, t_state = _types()
    m = len(films)
    slot = np.full(m, -1, dtype=np.int64)
    tables = List.empty_list(t_table)
    problems = List.empty_list(t_problem)
    works = List.empty_list(t_work)
    committed = List.empty_list(t_state)
    trial = List.empty_list(t_state)
    tol, max_iter = [], []
    for f, film in enumerate(films):
        if film.tier is FilmTier.FORCE_TABLE:
            slot[f] = len(tables)
            tables.append(_normalised(film.table.data, readonly=True))
        elif film.tier is FilmTier.REYNOLDS:
            kernel = film.kernel
            slot[f] = len(problems)
            problems.append(_normalised(kernel.problem))
            works.append(make_work(*kernel.grid.shape))
            committed.append(np.ascontiguousarray(kernel.state, dtype=float).copy())
            trial.append(np.ascontiguousarray(kernel.state, dtype=float).copy())
            tol.append(kernel.tol)
            max_iter.append(kernel.max_iter)
    return FilmTierData(
        slot=slot,
        tables=tables,
        problems=problems if len(problems) else None,
        works=works,
        committed=committed,
        trial=trial,
        tol=np.array(tol, dtype=float),
        max_iter=np.array(max_iter, dtype=np.int64),
        extrapolated=np.zeros(m, dtype=np.int64),
        newton_steps=np.zeros(m, dtype=np.int64),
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
        data.committed[k][:, :] = film.kernel.state
        data.trial[k][:, :] = film.kernel.state


@nb.njit(cache=True, nogil=True)
def commit_films(data):
    """An accepted step: every Reynolds film's trial state becomes its committed state."""
    for k in range(len(data.committed)):
        data.committed[k][:, :] = data.trial[k]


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


@nb.njit(cache=True, nogil=True)
def _reynolds_loads(data, f, ex, ey, vx, vy, out, jac, want_jac):
    """Tier ``REYNOLDS``: Newton from the committed state into the trial state."""
    k = data.slot[f]
    u = data.trial[k]
    u[:, :] = data.committed[k]
    K, C = data.k_scratch, data.c_scratch
    st, steps, _ = film_force(
        data.problems[k], data.works[k], u, ex, ey, vx, vy, data.tol[k], data.max_iter[k], 1,
        out, K, C, want_jac,
    )  # fmt: skip
    data.newton_steps[f] += steps
    if st == _FILM_OUTSIDE:
        return OUTSIDE_CLEARANCE
    if st == _FILM_NOT_CONVERGED:
        return NOT_CONVERGED
    if want_jac:
        jac[:, :] = 0.0
        for r in range(2):
            for c in range(2):
                jac[r, c] = -K[r, c]
                jac[r, 2 + c] = -C[r, c]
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
