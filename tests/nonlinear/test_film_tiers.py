"""The finite-length film tiers (force table, Reynolds) of the transient on a rigid rotor.

The rotor of ``conftest.py`` on two plain films (L/D = 0.25, c/R = 2.5e-3,
half-Sommerfeld), each film once as its force table and once as the Reynolds film
solved at every evaluation. References: the linear analysis at the static
equilibrium, with the films' ``K``, ``C`` from the linearised Reynolds film
(``bearing/film/linearise.py``, through ``state_matrix``), and the rule that a
rejected step leaves no trace in a Reynolds film's state.
"""

import dataclasses
import json
import math

import numpy as np
import pytest

from turborotor.bearing.film import FilmGeometry, FilmKernel, Groove
from turborotor.bearing.film.force_table_build import build_force_table
from turborotor.model.cavitation import Cavitation
from turborotor.model.grids import FilmGrid
from turborotor.nonlinear import Method, integrate, state_matrix, static_equilibrium
from turborotor.nonlinear.equations import derivative
from turborotor.nonlinear.films import (
    FilmTier,
    commit_films,
    film_loads,
    start_films,
    tier_data,
)
from turborotor.nonlinear.integrate import rosenbrock
from turborotor.nonlinear.integrate.base import make_work
from turborotor.nonlinear.system import FilmElement
from turborotor.units import rpm_to_rad_s

from .conftest import FILM, _rotor_on_short_bearings

#: a coarse film grid keeps the Reynolds runs short; the checks compare each tier
#: with the linearisation of the same discrete film, so the grid does not enter
GRID = FilmGrid(48, 8)
SPEED = 800.0  # rad/s
_REYNOLDS = FilmTier.REYNOLDS.value


def _film_inputs(speed):
    geometry = FilmGeometry(
        radius=FILM["radius"], length=FILM["length"], clearance=FILM["clearance"]
    )
    kw = {
        "viscosity": FILM["viscosity"],
        "omega_journal": speed,
        "cavitation": Cavitation.HALF_SOMMERFELD,
        "grid": GRID,
    }
    return geometry, kw


def _kernel(speed):
    geometry, kw = _film_inputs(speed)
    kernel = FilmKernel(geometry, **kw)
    kernel.start((0.0, 0.0))
    return kernel


@pytest.fixture(scope="module")
def table():
    geometry, kw = _film_inputs(SPEED)
    return build_force_table(geometry, **kw)


def _tiered(speed, tier, table=None):
    system = _rotor_on_short_bearings(speed)
    films = []
    for film in system.films:
        extra = {"table": table} if tier is FilmTier.FORCE_TABLE else {"kernel": _kernel(speed)}
        films.append(dataclasses.replace(film, tier=tier, **extra))
    return dataclasses.replace(system, films=tuple(films))


def _whirl_mode(system, q0):
    q = static_equilibrium(system, q0)
    y_eq = np.r_[q, np.zeros(4)]
    lam, V = np.linalg.eig(state_matrix(system, y_eq))
    k = np.argmax(lam.real)  # the forward whirl mode (the least damped)
    return y_eq, lam[k], V[:, k], np.linalg.inv(V)[k]


def _observed(system, y_eq, v, w_left, duration=0.04):
    """Growth rate and frequency of a perturbation of 1e-3 c along the mode ``v``."""
    y0 = y_eq + 1e-3 * FILM["clearance"] * np.real(v) / np.abs(v[:2]).max()
    r = integrate(
        system, y0, t1=duration, sample_rate=50 * SPEED / (2 * np.pi), rtol=1e-8, atol=1e-16,
        method=Method.ROS34PW2,
    )  # fmt: skip
    assert r.attrs["ok"] == 1
    z = (r.y.values - y_eq) @ w_left
    t = r.time.values
    keep = t > 0.25 * duration  # let the other modes die out
    growth = np.polyfit(t[keep], np.log(np.abs(z[keep])), 1)[0]
    omega = np.polyfit(t[keep], np.unwrap(np.angle(z[keep])), 1)[0]
    return growth + 1j * omega, r


@pytest.fixture(scope="module")
def reynolds_linear():
    """The Reynolds system at 800 rad/s, its equilibrium and its linear whirl mode."""
    system = _tiered(SPEED, FilmTier.REYNOLDS)
    q_short = static_equilibrium(_rotor_on_short_bearings(SPEED))
    return (system, *_whirl_mode(system, q_short))


def test_reynolds_tier_follows_its_linear_eigenvalue(reynolds_linear):
    system, y_eq, lam, v, w_left = reynolds_linear
    observed, r = _observed(system, y_eq, v, w_left)
    # growth rate and frequency within 2 % (asked) of the eigenvalue with the
    # linearised film's K, C; the perturbation of 1e-3 c leaves the film linear to
    # ~1e-3 (measured: 2e-5 and 1e-6)
    assert observed.real == pytest.approx(lam.real, rel=0.02)
    assert observed.imag == pytest.approx(lam.imag, rel=0.02)
    # warm starts: about one Newton step per evaluation (min_iter = 1)
    evaluations = r.attrs["derivative_evaluations"] + r.attrs["jacobian_evaluations"]
    assert max(r.attrs["film_newton_steps"]) < 2 * evaluations


def test_table_tier_follows_the_reynolds_linear_eigenvalue(reynolds_linear, table):
    _, y_eq_r, lam_r, _, _ = reynolds_linear
    tabled = _tiered(SPEED, FilmTier.FORCE_TABLE, table)
    y_eq, lam, v, w_left = _whirl_mode(tabled, y_eq_r[:4])
    # the table's equilibrium within 1 % of the clearance of the film's, its whirl
    # eigenvalue within 2 % (asked) of the linearised film's: the table interpolates
    # force and Jacobian to about 1 % (docs/design/force-table.md)
    assert np.abs(y_eq - y_eq_r)[:2].max() < 0.01 * FILM["clearance"]
    assert lam.real == pytest.approx(lam_r.real, rel=0.02)
    assert lam.imag == pytest.approx(lam_r.imag, rel=0.02)
    observed, r = _observed(tabled, y_eq, v, w_left)
    assert observed.real == pytest.approx(lam_r.real, rel=0.02)
    assert observed.imag == pytest.approx(lam_r.imag, rel=0.02)
    assert r.attrs["film_extrapolated"] == [0, 0]  # the motion stays inside the nodes


def test_a_rejected_step_leaves_no_trace_in_the_reynolds_state(reynolds_linear):
    system, y_eq, _, v, _ = reynolds_linear
    s = system.arrays()
    y = y_eq + 0.05 * FILM["clearance"] * np.real(v) / np.abs(v[:2]).max()
    system.start_films(s, y)
    before = [u.copy() for u in s.film_data.committed]
    f_before = np.empty(system.n_state)
    assert derivative(0.0, y, s, f_before) == 0
    # a trial step far too long for the tolerance: its stages solve the films at
    # states far from y (into the trial buffers only)
    w = make_work(system.n, system.n_state, rosenbrock.N_STAGES)
    w.y[:] = y
    w.f0[:] = f_before
    from turborotor.nonlinear.equations import jacobian

    jacobian(0.0, w.y, s, w.jz)
    h = 2e-3  # 1.6 whirl periods: rejected by any tolerance
    rosenbrock.factor(s, h, w)
    rosenbrock.step(s, 0.0, h, w)
    assert any(np.any(t != c) for t, c in zip(s.film_data.trial, before, strict=True))
    for u, u0 in zip(s.film_data.committed, before, strict=True):
        np.testing.assert_array_equal(u, u0)  # bit for bit
    f_after = np.empty(system.n_state)
    assert derivative(0.0, y, s, f_after) == 0
    np.testing.assert_array_equal(f_after, f_before)
    # and an accepted point is committed: the trial state there becomes the state
    commit_films(s.film_data)
    for u, t in zip(s.film_data.committed, s.film_data.trial, strict=True):
        np.testing.assert_array_equal(u, t)


def test_rejected_steps_in_a_run_leave_the_state_of_the_last_accepted_point(reynolds_linear):
    system, y_eq, _, v, _ = reynolds_linear
    y0 = y_eq + 0.05 * FILM["clearance"] * np.real(v) / np.abs(v[:2]).max()
    s = system.arrays()
    system.start_films(s, y0)
    w = make_work(system.n, system.n_state, rosenbrock.N_STAGES)
    w.y[:] = y0
    samples = np.full((11, system.n_state), np.nan)
    stats = np.zeros(12)
    atol = np.full(system.n_state, 1e-12)
    # h0 of a whirl period: the first steps are rejected
    rosenbrock.solve(s, 0.0, 0.005, 0.0005, 1e-6, atol, 8e-3, np.inf, 100_000, 1, w, samples, stats)
    assert stats[1] > 0  # rejected steps
    # the committed states are the films' solutions at the last accepted point: a
    # cold solve there agrees to the Newton tolerance (1e-8 of the scaled residual)
    kin = np.zeros((2, 4))
    for k, film in enumerate(system.films):
        d = film.difference_map(system.n)
        kin[k] = np.r_[d @ w.y[:4], d @ w.y[4:8]]
        kernel = _kernel(SPEED)
        kernel.start(kin[k, :2], kin[k, 2:])
        got = s.film_data.committed[int(s.film_data.slot[k])]
        ref = kernel.state[:, : got.shape[1]]  # the film is solved on its axial half
        assert np.abs(got - ref).max() < 1e-5 * np.abs(ref).max()


def test_a_symmetric_reynolds_film_is_solved_on_its_axial_half():
    system = _tiered(SPEED, FilmTier.REYNOLDS)
    s = system.arrays()
    data = s.film_data
    assert list(data.weight) == [2.0, 2.0]
    assert [u.shape for u in data.committed] == [(GRID.n_theta, GRID.n_z // 2)] * 2
    c = FILM["clearance"]
    e, v = np.array([0.5 * c, -0.2 * c]), np.array([0.05, 0.1]) * c * SPEED
    system.start_films(s, np.zeros(system.n_state))
    out, jac = np.empty(4), np.empty((4, 6))
    assert film_loads(_REYNOLDS, np.zeros(4), data, 0, *e, *v, 0.0, 0.0, out, jac, True) == 0
    # the whole film solved on the same grid: loads and K, C agree to the Newton
    # tolerance of the two solves (1e-8 of the scaled residual; 1e-6 of each scale)
    loads, K, C = _kernel(SPEED).force(e, v, coefficients=True)
    for got, ref in ((out, loads), (-jac[:2, :2], K), (-jac[:2, 2:4], C)):
        assert np.allclose(got, ref, rtol=0, atol=1e-6 * np.abs(ref).max())


def _plain_table(l_over_d, grid):
    """Table of a plain film (no grooves): R 10 mm, c 20 um, 10 mPa s, 1000 rad/s."""
    from turborotor.bearing.film.force_table import TableAxes

    geometry = FilmGeometry(radius=0.01, length=l_over_d * 0.02, clearance=20e-6)
    axes = TableAxes(n_radius=6, n_angle=24, n_speed=3, n_direction=24)
    return build_force_table(
        geometry, viscosity=0.01, omega_journal=1000.0, cavitation=Cavitation.HALF_SOMMERFELD,
        grid=grid, axes=axes,
    )  # fmt: skip


def _equilibrium_on_table(table, load):
    """Static equilibrium of the rigid rotor of conftest on two copies of ``table``,
    ``load`` (N) on each film; the journal's eccentricity ratio and attitude angle."""
    from turborotor.nonlinear import FilmElement, TransientSystem

    from .conftest import GRAVITY, rigid_rotor

    M, G, rows = rigid_rotor(mass=2.0 * load / GRAVITY)
    geo = json.loads(table.description)
    size = {k: geo[k] for k in ("radius", "length", "clearance")}
    films = tuple(
        FilmElement(inner_map=P, viscosity=0.01, tier=FilmTier.FORCE_TABLE, table=table, **size)
        for P in rows
    )
    zero = np.zeros((4, 4))
    system = TransientSystem(
        M=M, C=zero, K=zero, G=G, speed=1000.0,
        static_force=np.array([0.0, -2.0 * load, 0.0, 0.0]), films=films,
    )  # fmt: skip
    # the table's round-off (relative 1e-12 of its forces) is the floor of the residual
    q0 = np.array([0.0, -0.3 * geo["clearance"], 0.0, 0.0])
    q = static_equilibrium(system, q0, tol=1e-9, max_iter=200)
    return np.hypot(q[0], q[1]) / geo["clearance"], np.arctan2(q[0], -q[1])


def test_table_tier_equilibrium_approaches_the_short_bearing_limit():
    """The rotor's static equilibrium on table films, under the load that the short
    bearing carries at eps = 0.5: its eccentricity ratio approaches 0.5 as L/D falls
    from 1/4 to 1/8 (the short bearing neglects the circumferential pressure flow, of
    relative order (L/D)^2, so the gap must at least halve; measured 0.0090 and 0.0022,
    a quarter, as (L/D)^2). At 1/8 the rest is within the grid's and the table's own
    force error (1.3 % median, tests/bearing/film, which moves eps by about 0.003 at
    eps = 0.5, where d ln F / d ln eps = 2.3). The long-bearing limit
    of the same tables is checked on the table itself
    (tests/bearing/film/test_force_table.py::test_long_bearing_limit)."""
    from turborotor.bearing.film.closed_form import short_bearing_force

    radius, c, mu, omega, eps0 = 0.01, 20e-6, 0.01, 1000.0, 0.5
    gaps = []
    for ld in (0.25, 0.125):
        f = short_bearing_force(
            radius=radius, length=ld * 2 * radius, clearance=c, viscosity=mu, omega=omega,
            eccentricity=(eps0 * c, 0.0), velocity=(0.0, 0.0),
        )  # fmt: skip
        eps, _ = _equilibrium_on_table(_plain_table(ld, FilmGrid(120, 8)), float(np.hypot(*f)))
        gaps.append(abs(eps - eps0))
    print(f"|eps - 0.5| at L/D 1/4, 1/8: {gaps}")
    assert gaps[1] < 0.5 * gaps[0]
    assert gaps[1] < 0.005


def _cb_outer_film_at_240_krpm(cavitation=Cavitation.JFO):
    """Case B's CB outer film at 240 krpm (equivalent spin 0.01 Omega): its geometry
    and a Reynolds film element on it; the velocity scale is ``c Omega``."""
    omega = rpm_to_rad_s(240e3)
    length, c = 5e-3, 35.159e-6
    # the 140 deg half-moon casing groove centred at 270 deg over the middle half, 3 bar
    groove = Groove(
        theta_start=math.radians(200.0), theta_end=math.radians(340.0),
        z_start=0.25 * length, z_end=0.75 * length, pressure=3e5,
    )  # fmt: skip
    geometry = FilmGeometry(radius=5.46e-3, length=length, clearance=c, grooves=(groove,))
    kernel = FilmKernel(
        geometry, viscosity=5.7e-3, omega_journal=0.01 * omega, grid=FilmGrid(72, 16),
        velocity_scale=c * omega, cavitation=cavitation,
    )  # fmt: skip
    return FilmElement(
        inner_map=np.eye(2), radius=geometry.radius, length=length, clearance=c,
        viscosity=5.7e-3, tier=FilmTier.REYNOLDS, inner_speed_ratio=0.01, kernel=kernel,
    )  # fmt: skip


def _reynolds_at(state):
    """The CB outer film's Reynolds tier at ``state`` (e, v), committed at the same
    position without squeeze (the JFO film solves there): status, loads, tier data."""
    element = _cb_outer_film_at_240_krpm()
    data = tier_data([element])
    start_films([element], data, np.r_[state[:2], 0.0, 0.0][None])
    out, jac = np.empty(4), np.empty((4, 6))
    status = film_loads(_REYNOLDS, np.zeros(4), data, 0, *state, 0.0, 0.0, out, jac, False)
    return status, out, data


def _solved_from_scratch(state, cavitation):
    kernel = _cb_outer_film_at_240_krpm(cavitation).kernel
    kernel.start(state[:2], state[2:])
    return kernel.force(state[:2], state[2:])


def test_where_the_jfo_solve_fails_a_continuation_from_the_committed_state_rescues_it():
    """The CB outer film at eps 0.89 with a squeeze velocity of 0.06 c Omega: the JFO
    Newton solve from the film without squeeze fails, the same solve along 4 steps of
    the kinematics from the committed ones converges; the tier gives the JFO loads
    (those of a solve from scratch), counted as a rescue, not a fallback."""
    state = np.array([-3.01676180e-06, -3.12224545e-05, 0.0489218780, 0.0195926730])
    status, out, data = _reynolds_at(state)
    assert status == 0
    assert (data.rescue_calls[0], data.fallback_calls[0]) == (1, 0)
    ref = _solved_from_scratch(state, Cavitation.JFO)
    # both solves meet the Newton tolerance (1e-8 of the scaled residual)
    assert np.allclose(out, ref, rtol=0, atol=1e-6 * np.abs(ref).max())


def test_where_the_jfo_solve_fails_the_reynolds_tier_takes_the_swift_stieber_film():
    """The CB outer film where the JFO Newton solve from the film without squeeze
    fails (eps 0.89, a squeeze velocity of 0.22 c Omega; its line search stalls at a
    residual of 1e-4 after 44 steps) and so do continuations in 4 and 16 steps: the
    tier solves the Swift-Stieber film there (it converges in 7 steps), counts it,
    and gives that film's loads."""
    state = np.array([7.4786e-6, -30.369e-6, -0.18342, 0.05517])
    status, out, data = _reynolds_at(state)
    assert status == 0
    assert (data.rescue_calls[0], data.fallback_calls[0]) == (0, 1)
    ref = _solved_from_scratch(state, Cavitation.SWIFT_STIEBER)
    # both solves meet the Newton tolerance (1e-8 of the scaled residual)
    assert np.allclose(out, ref, rtol=0, atol=1e-6 * np.abs(ref).max())
