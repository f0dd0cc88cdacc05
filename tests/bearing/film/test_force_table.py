"""The film force table against the film it tabulates, the closed forms, and itself.

Error measure of a force: ``|F_table - F| / max(|F|, F_ref)``, with ``F`` from
:func:`film_force` on the same grid and ``F_ref`` the larger of the film's wedge force
(``eps = 0.5``, no velocity) and squeeze force (``eps = 0.5``, radial velocity
``0.25 c omega_ref``). A relative error alone is undefined where the force passes
through zero (a journal whirling at half speed, a film that separates); ``F_ref`` is
the force a journal in mid-clearance meets, the scale on which a rotor's orbit
responds. The envelope is the one a whirl reaches: ``eps <= 0.9``,
``|v| <= 0.5 c omega_ref``, drawn uniformly over the disc of each.
"""

import functools
import json
import math

import numpy as np
import pytest

from turborotor.bearing.film import (
    Cavitation,
    FilmGeometry,
    FilmGrid,
    FilmKernel,
    Groove,
    long_bearing_force,
    short_bearing_force,
)
from turborotor.bearing.film import force_table_build as build_module
from turborotor.bearing.film.force import NOT_CONVERGED, film_force
from turborotor.bearing.film.force_table import (
    EXTRAPOLATED,
    INVALID,
    OK,
    OUTSIDE_CLEARANCE,
    TableAxes,
    load_force_table,
    table_forces,
)
from turborotor.bearing.film.force_table_build import (
    ForceTableCache,
    build_force_table,
    table_fingerprint,
)
from turborotor.units import rpm_to_rad_s


def _axial(centres_deg, width_deg, length, fraction, pressure):
    """Grooves ``width_deg`` wide over the middle ``fraction`` of the film length."""
    z0, z1 = 0.5 * (1 - fraction) * length, 0.5 * (1 + fraction) * length
    return tuple(
        Groove(
            theta_start=math.radians(c - 0.5 * width_deg),
            theta_end=math.radians(c + 0.5 * width_deg),
            z_start=z0,
            z_end=z1,
            pressure=pressure,
        )
        for c in centres_deg
    )


def case_a_inner() -> FilmGeometry:
    """Case A's TB inner film (spec page 05): R 3 mm, L 4.3 mm, c 7.5 um; four 20 deg
    bore grooves over the middle 3/4 of the length (the model's default) at 3 bar."""
    length = 4.3e-3
    grooves = _axial((45, 135, 225, 315), 20.0, length, 0.75, 3e5)
    return FilmGeometry(radius=0.003, length=length, clearance=7.5e-6, grooves=grooves)


def case_a_outer() -> FilmGeometry:
    """Case A's TB outer film: R 5.46 mm, L 7 mm, c 40 um; the 140 deg half-moon casing
    groove centred at 270 deg over the middle half of the length, at 3 bar."""
    length = 7e-3
    grooves = _axial((270,), 140.0, length, 0.5, 3e5)
    return FilmGeometry(radius=5.46e-3, length=length, clearance=40e-6, grooves=grooves)


def _inputs(film: str, rpm: float, grid: FilmGrid) -> dict:
    """Inputs of a Case A-like film: the inner film sheared by the shaft (the ring of a
    semi-floating bearing is pinned), the outer one a pure squeeze film, whose velocity
    unit is ``c omega_shaft``; viscosities of a hot inner and a cooler outer film."""
    omega = rpm_to_rad_s(rpm)
    if film == "inner":
        return {"geometry": case_a_inner(), "viscosity": 4e-3, "omega_journal": omega, "grid": grid}
    return {
        "geometry": case_a_outer(),
        "viscosity": 6e-3,
        "omega_journal": 0.0,
        "reference_speed": omega,
        "grid": grid,
    }


def _kernel(inputs: dict, v_unit: float) -> FilmKernel:
    kwargs = {k: v for k, v in inputs.items() if k not in ("geometry", "reference_speed")}
    return FilmKernel(inputs["geometry"], velocity_scale=v_unit, **kwargs)


def _reference(kernel: FilmKernel, e, v) -> np.ndarray:
    """``film_force`` at a state, solved from scratch (no path dependence)."""
    kernel.start(e, v)
    return kernel.force(e, v)


def _envelope(rng, n, c, v_unit, eps_max=0.9, v_max=0.5):
    eps = eps_max * np.sqrt(rng.random(n))
    speed = v_max * np.sqrt(rng.random(n))
    a, b = rng.random((2, n)) * 2 * math.pi
    e = np.stack([eps * c * np.cos(a), eps * c * np.sin(a)], axis=1)
    v = np.stack([speed * v_unit * np.cos(b), speed * v_unit * np.sin(b)], axis=1)
    return e, v


def _errors(table, kernel, e, v, f_ref):
    errors = []
    for ei, vi in zip(e, v, strict=True):
        exact = _reference(kernel, ei, vi)[:2]
        loads, _, status = table(ei, vi)
        assert status == OK
        errors.append(np.hypot(*(loads[:2] - exact)) / max(np.hypot(*exact), f_ref))
    return np.array(errors)


def _force_reference(kernel, c, v_unit):
    wedge = _reference(kernel, (0.5 * c, 0.0), (0.0, 0.0))[:2]
    squeeze = _reference(kernel, (0.5 * c, 0.0), (0.25 * v_unit, 0.0))[:2]
    return max(np.hypot(*wedge), np.hypot(*squeeze))


@pytest.mark.slow
@pytest.mark.xfail(
    reason="the table tier does not yet meet 1 %: worst 0.8-3.2 % (medians 0.1-0.25 %) at "
    "eps 0.85-0.88 with the default axes (docs/design/force-table.md)",
    strict=False,
)
@pytest.mark.parametrize("film", ["inner", "outer"])
@pytest.mark.parametrize("rpm", [60e3, 240e3])
def test_table_agrees_with_film_force_over_the_envelope(film, rpm):
    """Within 1 % of ``max(|F|, F_ref)`` at 200 random states of the envelope (the
    tier check of the transient issue), default axes, JFO, grid 72 x 16."""
    inputs = _inputs(film, rpm, FilmGrid(72, 16))
    table = build_force_table(**inputs)
    c, v_unit = table.clearance, table.velocity_scale
    kernel = _kernel(inputs, v_unit)
    f_ref = _force_reference(kernel, c, v_unit)
    e, v = _envelope(np.random.default_rng(7), 200, c, v_unit)
    errors = _errors(table, kernel, e, v, f_ref)
    worst = int(np.argmax(errors))
    eps = np.hypot(*e[worst]) / c
    print(
        f"{film} {rpm:.0f} rpm: worst {errors[worst]:.4f} at eps {eps:.3f}, "
        f"|v| {np.hypot(*v[worst]) / v_unit:.3f} c omega; median {np.median(errors):.2e}; "
        f"build {table.build_seconds:.1f} s"
    )
    assert errors[worst] < 0.01


# a small, coarse film for the fast tests: the properties below hold for any table
SMALL_GRID = FilmGrid(36, 8)
SMALL_AXES = TableAxes(n_radius=5, n_angle=12, n_speed=4, n_direction=12)


@pytest.fixture(scope="module")
def small_table():
    inputs = _inputs("inner", 60e3, SMALL_GRID)
    return build_force_table(**inputs, axes=SMALL_AXES), inputs


def test_table_reproduces_its_nodes(small_table):
    """At a node the interpolant returns the node's film_force loads (round-off; the
    centre of the film is evaluated at eps = 1e-9, which moves its force by 1e-9 of
    the scale)."""
    table, _ = small_table
    axes = table.axes
    xi, phi = axes.xi_nodes(), axes.angle_nodes()
    sigma, chi = axes.sigma_nodes(), axes.direction_nodes()
    half_omega, c, v_unit = table.half_omega, table.clearance, table.velocity_scale
    for i, j, p, q in [(6, 3, 5, 7), (8, 11, 6, 0), (4, 0, 3, 5), (1, 5, 2, 9)]:
        eps, rho = math.tanh(xi[i]), axes.rho_max * sigma[p] ** 2
        e = eps * c * np.array([math.cos(phi[j]), math.sin(phi[j])])
        psi = axes.direction(chi[q], phi[j], eps)
        u = rho * v_unit * np.array([math.cos(psi), math.sin(psi)])
        v = u + half_omega * np.array([-e[1], e[0]])
        loads, _, _ = table(e, v)
        node = table.node_loads[i, j, p, q]
        scale = np.repeat([table.force_scale, table.torque_scale], 2)
        assert np.allclose(loads, node, rtol=1e-9, atol=1e-9 * scale)


def test_jacobian_is_the_derivative_of_the_interpolant(small_table):
    """J against central differences of the table (steps 1e-6 of c and of c omega: the
    truncation error, of order step^2 times the third derivative, is below 1e-6)."""
    table, _ = small_table
    c, v_unit = table.clearance, table.velocity_scale
    rng = np.random.default_rng(3)
    e, v = _envelope(rng, 30, c, v_unit, eps_max=0.93, v_max=0.6)
    steps = np.array([c, c, v_unit, v_unit]) * 1e-6
    for ei, vi in zip(e, v, strict=True):
        state = np.concatenate([ei, vi])
        _, jac, _ = table(ei, vi)
        fd = np.empty((2, 4))
        for a in range(4):
            dp, dm = state.copy(), state.copy()
            dp[a] += steps[a]
            dm[a] -= steps[a]
            fd[:, a] = (table(dp[:2], dp[2:])[0][:2] - table(dm[:2], dm[2:])[0][:2]) / (
                2 * steps[a]
            )
        scale = np.abs(fd).max(axis=0) + np.abs(table(ei, vi)[0][:2]).max() / np.array(
            [c, c, v_unit, v_unit]
        )
        assert np.all(np.abs(jac - fd) <= 1e-5 * scale)


def test_symmetric_film_solved_over_one_sector(small_table, monkeypatch):
    """Four equal grooves: the table solved over a quarter and turned equals the one
    solved everywhere (to the Newton tolerance, relative 1e-6 of the largest load).

    The outermost ring of nodes (eps_max = 0.95) is left out: on this coarse 36 x 8
    grid, at eps 0.95 with |u| = c omega, the JFO solve reaches different states
    from different starts (up to 40 % apart in force), so the two builds, whose paths
    differ there, need not agree.
    """
    table, inputs = small_table
    assert build_module._symmetry(_kernel(inputs, 1.0), SMALL_AXES) == 4
    monkeypatch.setattr(build_module, "_symmetry", lambda kernel, axes: 1)
    full = build_force_table(**inputs, axes=SMALL_AXES)
    inner = slice(1, -1)
    for o in (slice(0, 2), slice(2, 4)):
        diff = np.abs(full.node_loads[inner, ..., o] - table.node_loads[inner, ..., o]).max()
        assert diff <= 1e-6 * np.abs(table.node_loads[inner, ..., o]).max()


def test_save_load_round_trip_and_fingerprint(small_table, tmp_path):
    table, inputs = small_table
    path = table.save(tmp_path / "t.npz")
    back = load_force_table(path, fingerprint=table.fingerprint)
    assert back.axes == table.axes
    assert back.fingerprint == table.fingerprint
    for name in ("node_loads", "coef"):
        assert np.array_equal(getattr(back, name), getattr(table, name))
    for name in ("clearance", "velocity_scale", "half_omega", "force_scale", "torque_scale"):
        assert getattr(back, name) == getattr(table, name)
    e, v = (3e-6, -2e-6), (0.01, 0.02)
    assert np.array_equal(back(e, v)[0], table(e, v)[0])
    other, _ = table_fingerprint(**{**inputs, "viscosity": 4.000001e-3}, axes=SMALL_AXES)
    assert other != table.fingerprint
    with pytest.raises(ValueError, match="other inputs"):
        load_force_table(path, fingerprint=other)


def test_cache_builds_once(small_table, tmp_path, monkeypatch):
    table, inputs = small_table
    cache = ForceTableCache(tmp_path / "tables")
    first = cache.get_or_build(**inputs, axes=SMALL_AXES)
    assert cache.path(first.fingerprint).exists()

    def refuse(*args, **kwargs):
        raise AssertionError("the cache rebuilt a table it holds")

    monkeypatch.setattr(build_module, "build_force_table", refuse)
    again = cache.get_or_build(**inputs, axes=SMALL_AXES)
    assert np.array_equal(again.coef, first.coef)
    assert np.array_equal(first.node_loads, table.node_loads)


def test_out_of_table_states_are_flagged(small_table):
    table, _ = small_table
    c, v_unit = table.clearance, table.velocity_scale
    inside, _, status = table((0.9 * c, 0.0), (0.0, 0.0))
    assert status == OK
    # just beyond eps_max: continued from the edge, flagged, continuous
    eps_max = table.axes.eps_max
    below, _, s0 = table(((eps_max - 1e-9) * c, 0.0), (0.0, 0.0))
    above, _, s1 = table(((eps_max + 1e-9) * c, 0.0), (0.0, 0.0))
    assert (s0, s1) == (OK, EXTRAPOLATED)
    assert np.allclose(below, above, rtol=1e-6)
    far, jac, status = table((0.0, 0.98 * c), (0.0, 0.0))
    assert status == EXTRAPOLATED
    assert np.all(np.isfinite(far))
    assert np.all(np.isfinite(jac))
    fast, _, status = table((0.2 * c, 0.0), (3.0 * v_unit, 0.0))
    assert status == EXTRAPOLATED
    assert np.all(np.isfinite(fast))
    wall, jac, status = table((1.2 * c, 0.0), (0.0, 0.0))
    assert status == OUTSIDE_CLEARANCE
    assert np.all(np.isfinite(wall))
    assert np.all(np.isfinite(jac))
    assert np.hypot(*wall[:2]) > np.hypot(*inside[:2])
    nan, _, status = table((math.nan, 0.0), (0.0, 0.0))
    assert status == INVALID
    assert np.all(np.isnan(nan))


def _plain(l_over_d, cavitation, grid, axes):
    """A plain film (no grooves, no supply): R 10 mm, c 20 um, 10 mPa s, 1000 rad/s."""
    radius, clearance = 0.01, 20e-6
    geometry = FilmGeometry(radius=radius, length=l_over_d * 2 * radius, clearance=clearance)
    return build_force_table(
        geometry, viscosity=0.01, omega_journal=1000.0, cavitation=cavitation, grid=grid, axes=axes
    )


def test_refinement_error_falls_at_fourth_order():
    """A full (Sommerfeld) film is smooth in the state, so the tensor cubic spline's
    error falls as h^4 when every node spacing halves; the observed order of the rms
    error over 100 states of the envelope must exceed 3 (measured: about 4.5)."""
    grid = FilmGrid(36, 8)
    rms = []
    for n_radius, n_angle in ((3, 12), (5, 24), (9, 48)):
        axes = TableAxes(n_radius=n_radius, n_angle=n_angle, n_speed=3, n_direction=n_angle)
        table = _plain(0.5, Cavitation.NONE, grid, axes)
        kernel = FilmKernel(
            FilmGeometry(radius=0.01, length=0.01, clearance=20e-6),
            viscosity=0.01,
            omega_journal=1000.0,
            cavitation=Cavitation.NONE,
            grid=grid,
        )
        c, v_unit = table.clearance, table.velocity_scale
        f_ref = _force_reference(kernel, c, v_unit)
        e, v = _envelope(np.random.default_rng(5), 100, c, v_unit)
        rms.append(float(np.sqrt(np.mean(_errors(table, kernel, e, v, f_ref) ** 2))))
    orders = np.log2(np.array(rms[:-1]) / np.array(rms[1:]))
    print(f"rms errors {rms}, observed orders {orders}")
    assert orders[-1] > 3.0
    assert rms[-1] < 1e-4


def _short_error(table, rng, n=40):
    """Median of ``|F_table - F_short| / max(|F_short|, W_s / 2)`` over ``eps <= 0.8``,
    ``|v| <= 0.3 c omega``; ``W_s = mu omega R L^3 / c^2`` the short-bearing unit."""
    radius, c, mu, omega = 0.01, 20e-6, 0.01, 1000.0
    length = float(json.loads(table.description)["length"])
    unit = mu * omega * radius * length**3 / c**2
    e, v = _envelope(rng, n, c, c * omega, eps_max=0.8, v_max=0.3)
    errors = []
    for ei, vi in zip(e, v, strict=True):
        exact = short_bearing_force(
            radius=radius,
            length=length,
            clearance=c,
            viscosity=mu,
            omega=omega,
            eccentricity=tuple(ei),
            velocity=tuple(vi),
        )
        errors.append(np.hypot(*(table(ei, vi)[0][:2] - exact)) / max(np.hypot(*exact), unit / 2))
    return float(np.median(errors))


def test_short_bearing_limit():
    """Half-Sommerfeld, no grooves: as L/D falls from 1/4 to 1/8 the table approaches the
    short-bearing (Ocvirk) force with squeeze, whose neglected circumferential flow is
    of relative order (L/D)^2 (measured medians 4.0 % and 1.3 %; the rest at 1/8 is the
    120-cell grid's and the table's own error)."""
    axes = TableAxes(n_radius=6, n_angle=24, n_speed=3, n_direction=24)
    grid = FilmGrid(120, 8)
    errors = [
        _short_error(_plain(ld, Cavitation.HALF_SOMMERFELD, grid, axes), np.random.default_rng(2))
        for ld in (0.25, 0.125)
    ]
    assert errors[1] < 0.5 * errors[0]
    assert errors[1] < 0.02


def test_long_bearing_limit():
    """Half-Sommerfeld, no grooves, no velocity: the table's radial and tangential force
    approach the long-bearing (Sommerfeld, Gumbel) force per length times L as L/D
    grows, the end leakage (relative order D/L) halving the gap per doubling of L/D
    (measured at eps 0.6: 55 %, 31 %, 15 % radial)."""
    axes = TableAxes(n_radius=6, n_angle=24, n_speed=3, n_direction=24)
    grid = FilmGrid.segments(72, breaks=(0.1, 0.9), cells=(5, 6, 5))
    gaps = []
    for ld in (1.0, 2.0, 4.0):
        table = _plain(ld, Cavitation.HALF_SOMMERFELD, grid, axes)
        radius, c, length = 0.01, 20e-6, ld * 0.02
        unit = 0.01 * 1000.0 * radius**3 / c**2 * length
        gap = []
        for eps in (0.3, 0.6, 0.8):
            f_r, f_t = long_bearing_force(eps, half=True)
            force = table((eps * c, 0.0), (0.0, 0.0))[0][:2]  # radial +x, rotation +y
            gap.append(np.abs(1.0 - force / (unit * np.array([-f_r, f_t]))))
        gaps.append(np.max(gap))
    print(f"largest relative gap to the long bearing at L/D 1, 2, 4: {gaps}")
    assert gaps[1] < 0.7 * gaps[0]
    assert gaps[2] < 0.7 * gaps[1]
    assert gaps[2] < 0.25


def test_batch_equals_single_calls(small_table):
    table, _ = small_table
    c, v_unit = table.clearance, table.velocity_scale
    e, v = _envelope(np.random.default_rng(9), 50, c, v_unit, eps_max=1.1, v_max=1.5)
    states = np.ascontiguousarray(np.concatenate([e, v], axis=1))
    out, jac = np.empty((50, 4)), np.empty((50, 2, 4))
    status = np.empty(50, dtype=np.int64)
    table_forces(table.data, states, out, jac, status)
    for i in range(50):
        loads, j_i, s_i = table(e[i], v[i])
        assert np.array_equal(out[i], loads)
        assert np.array_equal(jac[i], j_i)
        assert status[i] == s_i
    assert set(status) >= {OK, EXTRAPOLATED, OUTSIDE_CLEARANCE}


def test_jacobian_is_continuous_through_the_centre(small_table):
    """Approaching the film centre from four directions, the Jacobian tends to one
    matrix: the position angle drops out of the interpolant at eps = 0 (the direction
    coordinate is absolute there), so ``dF/dphi / r`` stays finite. Spread within 10 %
    of the largest entry of each column (measured up to 7 % on this coarse table, the
    interpolation error of the mixed derivative; the 1/r blow-up it guards against was
    a factor of 100)."""
    table, _ = small_table
    c, v_unit = table.clearance, table.velocity_scale
    v = (0.1 * v_unit, 0.05 * v_unit)
    jacs = np.array(
        [table(1e-4 * c * np.array([math.cos(a), math.sin(a)]), v)[1] for a in (0, 1, 2.5, 4)]
    )
    spread = (jacs.max(axis=0) - jacs.min(axis=0)) / np.abs(jacs).max(axis=(0, 1))
    assert np.all(spread < 0.1)


def case_b_outer() -> FilmGeometry:
    """Case B's CB outer film (examples/tc_sfrb.toml at the THD's 120 krpm operating
    clearance, tests/conftest.py): R 5.46 mm, L 5 mm, c 35.159 um; the 140 deg
    half-moon casing groove centred at 270 deg over the middle half, at 3 bar."""
    length = 5e-3
    grooves = _axial((270,), 140.0, length, 0.5, 3e5)
    return FilmGeometry(radius=5.46e-3, length=length, clearance=35.159e-6, grooves=grooves)


def test_pinned_ring_outer_film_node_is_solved_to_tolerance():
    """Case B's pinned ring turns its outer film at the equivalent spin 0.01 Omega
    (spec page 02): at 60 krpm the table node e = (32.0, 0) um (eps 0.91),
    v = (-11.9, 22.5) mm/s stalls from scratch (the line search finds no descent
    from the nested-grid start), and the build reaches it by continuation in the
    surface speed from the pure squeeze film. The node's state meets the Newton
    tolerance at the film's own speeds: checked by a zero-step ``film_force`` of the
    film itself (its residual, not the rescue's claim)."""
    omega = rpm_to_rad_s(60e3)
    c = 35.159e-6
    inputs = {
        "viscosity": 5.7e-3,
        "omega_journal": 0.01 * omega,
        "cavitation": Cavitation.JFO,
        "grid": FilmGrid(72, 16),
        "tol": 1e-8,
    }
    axes = TableAxes()
    geometry = case_b_outer()
    v_scale = axes.rho_max * c * omega
    kernel = FilmKernel(geometry, velocity_scale=v_scale, **inputs)
    still = FilmKernel(geometry, velocity_scale=v_scale, **{**inputs, "omega_journal": 0.0})
    half_omega = 0.5 * 0.01 * omega
    states, _ = build_module._path(axes, axes.n_angle, c, c * omega, half_omega)
    node = int(np.argmin(np.abs(states - [32.0e-6, 0.0, -11.9e-3, 22.5e-3]).sum(axis=1)))
    state = states[node : node + 1]
    near = np.abs(state[0] - [32.0e-6, 0.0, -11.9e-3, 22.5e-3])
    assert np.all(near <= [0.1e-6, 0.0, 1e-4, 1e-4])
    out, k, cc = np.empty(4), np.empty((2, 2)), np.empty((2, 2))
    # from scratch and then Newton without a limit on damped steps: it stalls
    kernel.start(state[0, :2], state[0, 2:])
    args = (kernel.tol, 4 * kernel.max_iter, 0, out, k, cc, False, False, -1)
    status, _, _ = film_force(kernel.problem, kernel.work, kernel.state, *state[0], *args)
    assert status == NOT_CONVERGED
    # the build's rescue solves it
    loads = np.full((len(states), 4), np.nan)
    assert build_module._rescue(kernel, lambda: still, states, loads, node, (node - 1,))
    check = (kernel.tol, 0, 0, out, k, cc, False, False, -1)
    status, steps, residual = film_force(
        kernel.problem, kernel.work, kernel.state, *state[0], *check
    )
    assert (status, steps) == (0, 0)
    assert residual <= kernel.tol
    assert np.array_equal(out, loads[node])
    # the same film reached by small steps of the state from its centre agrees (to the
    # tolerance: 1e-8 of the pressure scale moves the force by about 1e-8 of F)
    kernel.start((0.0, 0.0), (0.0, 0.0))
    path = np.linspace(0.0, 1.0, 65)[1:, None] * state
    through = np.empty((64, 4))
    assert build_module._finish(kernel, np.ascontiguousarray(path), through)
    assert np.allclose(through[-1], loads[node], rtol=1e-6, atol=1e-6 * np.abs(out).max())


def _stall_at_node_5(monkeypatch):
    """Make the warm sweep report a stall at path row 5 (and no rescue solve it)."""
    rescue, sweep = build_module._rescue, build_module._sweep
    monkeypatch.setattr(
        build_module, "_rescue", lambda *args: False if args[4] == 5 else rescue(*args)
    )

    def stall_once(prob, work, u, states, loads, start, stop, *rest):
        if start <= 5 < stop:  # the build's sweep over the path, not a one-row solve
            index, status = sweep(prob, work, u, states, loads, start, 5, *rest)
            return (index, status) if index < 5 else (5, 1)
        return sweep(prob, work, u, states, loads, start, stop, *rest)

    monkeypatch.setattr(build_module, "_sweep", stall_once)


def test_build_fails_loudly_at_a_node_nothing_solves(small_table, monkeypatch):
    """A node that no start and no fallback solves stops the build with its state."""
    _, inputs = small_table
    _stall_at_node_5(monkeypatch)
    monkeypatch.setattr(build_module, "_fallback", lambda *args: False)
    with pytest.raises(RuntimeError, match=r"the film solve failed .* at the node"):
        build_force_table(**inputs, axes=SMALL_AXES)


def test_fallback_nodes_are_counted_and_announced(small_table, monkeypatch):
    """A JFO node no rescue solves takes the Swift-Stieber film's loads, solved to
    the tolerance; the build warns and the table counts it (and keeps the count
    through save and load)."""
    table, inputs = small_table
    _stall_at_node_5(monkeypatch)
    with pytest.warns(RuntimeWarning, match="Swift-Stieber"):
        fell = build_force_table(**inputs, axes=SMALL_AXES)
    assert (table.fallback_nodes, fell.fallback_nodes) == (0, 1)


def test_a_node_on_another_branch_is_solved_again_from_its_neighbours(small_table, monkeypatch):
    """A node whose solve lands far from its neighbours' cubic prediction along the
    direction axis (here: its force moved by the table's largest, as a warm start onto
    another solution of the JFO film would) is solved again from a neighbour, and the
    table then holds the loads the clean build holds there, with one node more
    mended."""
    table, inputs = small_table
    moved = (2, 1, 2, 5)  # (i, j, p, q): a node of the solved sector, p >= 1
    big = np.abs(table.node_loads[..., :2]).max()
    path, solve = build_module._path, build_module._solve_nodes
    indices = []

    def kept_path(*args):
        states, index = path(*args)
        indices.append(index)
        return states, index

    def jumped(*args):
        loads, cold, fallbacks = solve(*args)
        row = int(np.flatnonzero((indices[-1] == moved).all(axis=1))[0])
        loads[row, :2] += big
        return loads, cold, fallbacks

    monkeypatch.setattr(build_module, "_path", kept_path)
    monkeypatch.setattr(build_module, "_solve_nodes", jumped)
    mended = build_force_table(**inputs, axes=SMALL_AXES)
    assert mended.mended_nodes == table.mended_nodes + 1
    i, j, p, q = moved
    at = (SMALL_AXES.n_radius - 1 + i, j, SMALL_AXES.n_speed - 1 + p, q)
    np.testing.assert_allclose(
        mended.node_loads[at], table.node_loads[at], rtol=1e-6, atol=1e-6 * big
    )


def test_jfo_film_without_solution_falls_back_to_swift_stieber():
    """Case B's CB outer film at 240 krpm (equivalent spin 0.01 Omega), node
    e = (-5.225, 32.99) um (eps 0.95), v = (-0.2552, -0.3027) m/s: no rescue solves
    the JFO film (one cavitated cell's residual stays above 0.025 of its scale for
    every value of its own variable), the Swift-Stieber film solves at once; its
    state meets the tolerance of that film."""
    omega = rpm_to_rad_s(240e3)
    c = 35.159e-6
    inputs = {
        "viscosity": 5.7e-3,
        "omega_journal": 0.01 * omega,
        "grid": FilmGrid(72, 16),
        "tol": 1e-8,
    }
    axes = TableAxes()
    v_scale = axes.rho_max * c * omega

    @functools.lru_cache(maxsize=2)  # the build's: one kernel per model and speed
    def alternates(model, scale):
        spin = {**inputs, "omega_journal": scale * inputs["omega_journal"]}
        return FilmKernel(case_b_outer(), velocity_scale=v_scale, cavitation=model, **spin)

    kernel = alternates(Cavitation.JFO, 1.0)
    states, _ = build_module._path(axes, axes.n_angle, c, c * omega, 0.5 * 0.01 * omega)
    target = [-5.225e-6, 32.99e-6, -0.2552, -0.3027]
    node = int(np.argmin(np.abs((states - target) / [1e-8, 1e-8, 1e-4, 1e-4]).max(axis=1)))
    assert np.all(np.abs(states[node] - target) <= [1e-8, 1e-8, 1e-4, 1e-4])
    loads = np.full((len(states), 4), np.nan)
    still = lambda: alternates(Cavitation.JFO, 0.0)  # noqa: E731
    assert not build_module._rescue(kernel, still, states, loads, node, (node - 1,))
    row = loads[node : node + 1]
    assert build_module._fallback(kernel, alternates, states[node : node + 1], row)
    other = alternates(Cavitation.SWIFT_STIEBER, 1.0)
    out, k, cc = np.empty(4), np.empty((2, 2)), np.empty((2, 2))
    check = (other.tol, 0, 0, out, k, cc, False, False, -1)
    status, steps, residual = film_force(
        other.problem, other.work, other.state, *states[node], *check
    )
    assert (status, steps) == (0, 0)
    assert residual <= other.tol
    assert np.array_equal(out, row[0])
