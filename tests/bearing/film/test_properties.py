"""Symmetry properties of the discrete film (hypothesis)."""

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from turborotor.bearing.film import Cavitation, FilmGeometry, FilmGrid, solve_film

R, C_R, MU, L = 0.01, 20e-6, 0.01, 0.008
GRID = FilmGrid(24, 4)
GEOMETRY = FilmGeometry(radius=R, length=L, clearance=C_R)
MODELS = st.sampled_from([Cavitation.NONE, Cavitation.HALF_SOMMERFELD, Cavitation.SWIFT_STIEBER])


def _rotate(vector, angle):
    c, s = math.cos(angle), math.sin(angle)
    return np.array([c * vector[0] - s * vector[1], s * vector[0] + c * vector[1]])


@settings(max_examples=25, deadline=None)
@given(
    eps=st.floats(0.05, 0.9),
    angle=st.floats(0, 2 * math.pi),
    shift=st.integers(1, GRID.n_theta - 1),
    speed=st.floats(-0.5, 0.5),
    model=MODELS,
)
def test_rotating_the_journal_by_whole_cells_rotates_the_film(eps, angle, shift, speed, model):
    # a plain bearing has no preferred direction: turning position and velocity by
    # k cells turns the force and the coefficients by the same angle, exactly on the
    # grid (the cells map onto each other); round-off only
    e = eps * C_R * np.array([math.cos(angle), math.sin(angle)])
    v = speed * C_R * 1000.0 * np.array([-math.sin(angle), math.cos(angle)])
    turn = shift * GRID.d_theta
    args = {
        "viscosity": MU,
        "omega_journal": 1000.0,
        "cavitation": model,
        "grid": GRID,
        "coefficients": True,
    }
    a = solve_film(GEOMETRY, eccentricity=e, squeeze_velocity=v, **args)
    b = solve_film(
        GEOMETRY, eccentricity=_rotate(e, turn), squeeze_velocity=_rotate(v, turn), **args
    )
    scale = np.abs(a.force).max() + 1e-30
    assert np.allclose(b.force, _rotate(a.force, turn), rtol=0, atol=1e-8 * scale)
    rot = np.array([[math.cos(turn), -math.sin(turn)], [math.sin(turn), math.cos(turn)]])
    assert np.allclose(b.K, rot @ a.K @ rot.T, rtol=0, atol=1e-8 * np.abs(a.K).max())
    assert np.allclose(b.C, rot @ a.C @ rot.T, rtol=0, atol=1e-8 * np.abs(a.C).max())
    assert np.allclose(
        np.roll(a.pressure, shift, axis=0), b.pressure, rtol=0, atol=1e-8 * np.abs(a.pressure).max()
    )


@settings(max_examples=15, deadline=None)
@given(eps=st.floats(0.05, 0.9), angle=st.floats(0, 2 * math.pi), model=MODELS)
def test_reversing_rotation_mirrors_the_film(eps, angle, model):
    # reversing the rotation is the mirror image theta -> -theta: mirror e, get the
    # mirrored force
    e = eps * C_R * np.array([math.cos(angle), math.sin(angle)])
    mirror = np.array([1.0, -1.0])
    args = {"viscosity": MU, "cavitation": model, "grid": GRID}
    a = solve_film(GEOMETRY, eccentricity=e, omega_journal=1000.0, **args)
    b = solve_film(GEOMETRY, eccentricity=e * mirror, omega_journal=-1000.0, **args)
    scale = np.abs(a.force).max() + 1e-30
    assert np.allclose(b.force, a.force * mirror, rtol=0, atol=1e-8 * scale)
    assert math.isclose(b.attitude_angle, a.attitude_angle, abs_tol=1e-8)
