"""Builders of the transient tests: rigid rotors on films or on linear supports."""

import numpy as np
import pytest

from turborotor.nonlinear import FilmElement, TransientSystem

GRAVITY = 9.81


def rigid_rotor(
    *,
    mass=2.0,
    inertia_t=0.02,
    inertia_p=0.004,
    stations=(-0.1, 0.1),
):
    """M, G and the station rows of a rigid rotor in ``q = (x, y, a_x, a_y)``.

    ``x(z) = x + z a_x``, ``y(z) = y + z a_y``; ``G`` couples the tilts (skew).
    """
    M = np.diag([mass, mass, inertia_t, inertia_t])
    G = np.zeros((4, 4))
    G[2, 3], G[3, 2] = inertia_p, -inertia_p
    rows = []
    for z in stations:
        P = np.zeros((2, 4))
        P[0, 0], P[0, 2], P[1, 1], P[1, 3] = 1.0, z, 1.0, z
        rows.append(P)
    return M, G, rows


#: the short bearings of the film tests: L/D = 0.25, c/R = 2.5e-3
FILM = {"radius": 0.02, "length": 0.01, "clearance": 50e-6, "viscosity": 0.01}


def _rotor_on_short_bearings(speed, *, imbalance=None, **rotor):
    """Rigid rotor on two identical short-bearing films, under its weight."""
    M, G, rows = rigid_rotor(**rotor)
    films = tuple(FilmElement(inner_map=P, **FILM) for P in rows)
    f0 = np.array([0.0, -M[0, 0] * GRAVITY, 0.0, 0.0])
    zero = np.zeros((4, 4))
    return TransientSystem(
        M=M, C=zero, K=zero, G=G, speed=speed, static_force=f0, imbalance=imbalance, films=films
    )


@pytest.fixture
def rotor_on_short_bearings():
    """``build(speed) -> TransientSystem``: a rigid rotor on two short-bearing films."""
    return _rotor_on_short_bearings
