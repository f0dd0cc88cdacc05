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
                             (not yet available: status ``UNSUPPORTED_TIER``)
``REYNOLDS``           2     full Reynolds :func:`~turborotor.bearing.film.film_force`
                             (not yet available: status ``UNSUPPORTED_TIER``)
=====================  ====  ====================================================

Rule for the tiers that will carry a state (the Reynolds film's warm start): a
trial evaluation inside a step writes only to trial buffers; the integrator
copies them to the committed state when, and only when, it accepts the step, so
a rejected step leaves no trace. Tier ``SHORT_BEARING`` has no state.
"""

from __future__ import annotations

import enum

import numba as nb

from turborotor.bearing.film.short_bearing import short_bearing_loads

__all__ = ["UNSUPPORTED_TIER", "FilmTier", "film_loads"]

#: status of :func:`film_loads` for a tier code it does not evaluate
UNSUPPORTED_TIER = 3


class FilmTier(enum.Enum):
    """Film force model of one film of the transient (its integer code is the value)."""

    SHORT_BEARING = 0
    FORCE_TABLE = 1
    REYNOLDS = 2


_SHORT = FilmTier.SHORT_BEARING.value


@nb.njit(cache=True, nogil=True)
def film_loads(tier, params, ex, ey, vx, vy, omega_j, omega_b, out, jac, want_jac):
    """Force and torques of one film, dispatched on its tier code.

    Parameters
    ----------
    tier : int
        :class:`FilmTier` code.
    params : ndarray, shape (4,)
        ``(mu, R, L, c)``: effective viscosity, Pa s; radius, length, clearance, m.
    ex, ey, vx, vy : float
        Inner member's centre relative to the outer member's, m, and its velocity, m/s.
    omega_j, omega_b : float
        Spin speeds of the inner and outer surfaces, rad/s.
    out : ndarray, shape (4,)
        ``(F_x, F_y, T_j, T_b)``: force on the inner member, N; torques on the inner
        and outer surfaces, N m, positive in the direction of rotation.
    jac : ndarray, shape (4, 6)
        d(out)/d(ex, ey, vx, vy, omega_j, omega_b), when ``want_jac``.
    want_jac : bool

    Returns
    -------
    status : int
        0 when the outputs are valid; otherwise the tier's failure code
        (``OUTSIDE_CLEARANCE`` = 2, ``UNSUPPORTED_TIER`` = 3).
    """
    if tier == _SHORT:
        return short_bearing_loads(
            ex, ey, vx, vy, omega_j, omega_b, params[0], params[1], params[2], params[3],
            out, jac, want_jac,
        )  # fmt: skip
    return UNSUPPORTED_TIER
