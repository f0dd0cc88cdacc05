"""The film energy network's direct solver against sparse LU of the same matrix.

The solve substitutes along the flow and closes the cycles with a dense Schur
complement on a feedback set (``_film_energy_network``, *the solve*): it must give
the sparse LU solution to round-off whatever the flow pattern, fall back to LU
where the cycles are many, and find small feedback sets on the flows a bearing
film has (circulation around the film, grooves, eddies).
"""

import dataclasses
import decimal
import math

import numpy as np
import pytest
import scipy.sparse.linalg
from hypothesis import example, given, settings
from hypothesis import strategies as st

from turborotor.bearing.energy import network, network_solve
from turborotor.bearing.energy import solve as film_energy
from turborotor.bearing.energy.flow import FilmFlow, FilmThermalConditions, OilStream
from turborotor.bearing.energy.solution import EnergyStatus
from turborotor.bearing.energy.solve import solve_film_energy
from turborotor.model.cavitation import CavitationExchange
from turborotor.model.lubricant import lubricant

OIL = lubricant("10W30 THD")
RHO_CP = OIL.density * OIL.specific_heat
R, L = 3.0e-3, 4.3e-3
#: the two direct solves differ by the round-off of their eliminations only
SOLVE_ROUNDOFF = 1e-12


def _flows(rng, n, m, *, swirl, eddies, through):
    """Face flows (m^3/s) that conserve mass: a random stream function on the
    face corners (eddies), a uniform circumferential flow (swirl) and an axial
    throughflow."""
    psi = rng.uniform(-1.0, 1.0, (n, m + 1)) * eddies
    f_theta = (psi[:, 1:] - psi[:, :-1]) + swirl
    f_z = -(np.roll(psi, -1, axis=0) - psi) + through
    return f_theta, f_z


def _grooves(rng, n, m, count):
    labels = np.full((n, m), -1)
    for g in range(count):
        j, k = rng.integers(n), rng.integers(m)
        rows = np.arange(j, j + rng.integers(1, 4)) % n
        labels[np.ix_(rows, np.arange(k, min(k + rng.integers(1, 4), m)))] = g
    # labels must run 0 .. n_g - 1
    used = np.unique(labels[labels >= 0])
    return np.where(labels >= 0, np.searchsorted(used, labels), -1), used.size


def _network(rng, n, m, *, swirl, eddies, through=0.0, n_grooves=0, supply=0.0):
    f_theta, f_z = _flows(rng, n, m, swirl=swirl, eddies=eddies, through=through)
    labels, n_g = _grooves(rng, n, m, n_grooves)
    for g in range(n_g):  # a groove that supplies oil: flow leaves it towards +z
        j, k = np.argwhere(labels == g)[0]
        f_z[j, k + 1 :] += supply
    return network.assemble(
        f_theta,
        f_z,
        dz=np.ones(m),
        r_dtheta=1.0,
        grooves=labels,
        n_grooves=n_g,
        conductance=rng.uniform(0.0, 2e-3, (n, m)),
        dissipated=rng.uniform(0.0, 1e-2, (n, m)),
        wall_1=rng.uniform(150.0, 220.0, (n, m)),
        wall_2=rng.uniform(100.0, 160.0, (n, m)),
        supply=rng.uniform(100.0, 130.0, n_g),
        inlet_start=rng.uniform(100.0, 130.0, n),
        inlet_end=rng.uniform(100.0, 130.0, n),
        rho_cp=RHO_CP,
    )


def _feedback_count(net):
    _, ok, n_f = network_solve._solve_feedback(
        net.begin, net.end, net.up, net.value, net.diagonal, net.rhs, net.cut, 10**9
    )
    assert ok
    return n_f


def _assert_matches_lu(net, passed):
    reference = scipy.sparse.linalg.spsolve(network.matrix(net).tocsc(), net.rhs)
    scale = np.max(np.abs(reference))
    np.testing.assert_allclose(passed, reference, rtol=0, atol=SOLVE_ROUNDOFF * scale)


# (swirl, eddies, through, grooves) in units of a cell's flow; m^3/s below
REGIMES = {
    "throughflow only (acyclic)": (0.0, 0.0, 1.0, 2),
    "circulation around the film": (1.0, 0.05, 0.0, 0),
    "circulation and grooves": (1.0, 0.1, 0.0, 4),
    "eddies against the circulation": (1.0, 0.45, 0.0, 2),
    "eddies, no circulation": (0.0, 1.0, 0.0, 1),
}


@pytest.mark.parametrize("regime", list(REGIMES))
@pytest.mark.parametrize("shape", [(1, 5), (2, 3), (7, 1), (30, 8), (90, 14)])
def test_substitution_equals_sparse_lu(regime, shape):
    swirl, eddies, through, n_grooves = REGIMES[regime]
    q = 2e-9
    rng = np.random.default_rng(sum(map(ord, regime)) + shape[0])
    net = _network(
        rng, *shape, swirl=swirl * q, eddies=eddies * q, through=through * q, n_grooves=n_grooves
    )
    assert net.undetermined == 0
    sol = network_solve.solve(net, max_feedback=10**9)
    assert sol.solved
    assert sol.message.startswith("substitution along the flow")
    _assert_matches_lu(net, sol.passed)
    lu = network_solve.solve(net, max_feedback=-1)
    assert lu.message.startswith("sparse LU")
    np.testing.assert_allclose(sol.mean, lu.mean, rtol=0, atol=SOLVE_ROUNDOFF * 220.0)


def test_feedback_sets_of_bearing_like_flows_are_small():
    # No cycle: no feedback node. Circulation around the film: every cycle crosses
    # a theta column, so at most one column's nodes (here with axial noise that a
    # plain search turns into thousands). Grooves close more cycles (oil leaving a
    # groove's axial edge and flowing back into it downstream).
    q, n, m = 2e-9, 180, 28
    rng = np.random.default_rng(7)
    assert _feedback_count(_network(rng, n, m, swirl=0.0, eddies=0.0, through=q)) == 0
    swirling = _network(rng, n, m, swirl=q, eddies=0.1 * q)
    assert 0 < _feedback_count(swirling) <= m
    grooved = _network(rng, n, m, swirl=q, eddies=0.1 * q, n_grooves=6)
    assert grooved.cut.size <= m
    assert _feedback_count(grooved) <= 2 * m


def test_many_cycles_fall_back_to_sparse_lu():
    # Eddies of every cell's size, both ways round: cycles everywhere.
    rng = np.random.default_rng(3)
    net = _network(rng, 60, 20, swirl=0.0, eddies=2e-9)
    assert _feedback_count(net) > network_solve.MAX_FEEDBACK
    sol = network_solve.solve(net)
    assert sol.solved
    assert sol.message.startswith("sparse LU")
    _assert_matches_lu(net, sol.passed)


def test_singular_network_is_reported_before_the_solve():
    # Pure circulation around the film, no wall exchange, no inflow: no steady state.
    n, m = 12, 3
    net = network.assemble(
        np.full((n, m), 1e-9),
        np.zeros((n, m + 1)),
        dz=np.ones(m),
        r_dtheta=1.0,
        grooves=np.full((n, m), -1),
        n_grooves=0,
        conductance=np.zeros((n, m)),
        dissipated=np.ones((n, m)),
        wall_1=np.zeros((n, m)),
        wall_2=np.zeros((n, m)),
        supply=np.zeros(0),
        inlet_start=np.zeros(n),
        inlet_end=np.zeros(n),
        rho_cp=RHO_CP,
    )
    assert net.undetermined == n * m
    sol = network_solve.solve(net)
    assert not sol.solved
    assert np.all(np.isnan(sol.passed))


def _reference_weight(beta: float) -> float:
    """w(beta) = ((1 - e^-b)/b - e^-b) / (1 - e^-b) in 40-digit decimal arithmetic."""
    with decimal.localcontext() as ctx:
        ctx.prec = 40
        b = decimal.Decimal(beta)
        e = (-b).exp()
        return float(((1 - e) / b - e) / (1 - e))


@pytest.mark.parametrize(
    "beta", [1e-8, 1e-3, 0.0499, 0.05, 0.0501, 0.3, 1.0, 7.0, 49.9, 50.0, 50.1, 700.0, 1e5]
)
def test_exchange_weight_is_exact_to_roundoff(beta):
    # the difference 1/beta - 1/(e^beta - 1) loses up to 40 ulp near beta = 0.05
    expected = _reference_weight(beta)
    assert network._weight(beta) == pytest.approx(expected, rel=1e-14)
    assert float(network.exchange_weight(beta)) == pytest.approx(expected, rel=1e-14)
    # the bound that keeps the matrix an M-matrix
    assert network._weight(beta) <= min(0.5, 1.0 / beta)


def _film(rng, n, m, *, swirl, eddies, n_grooves):
    """A random film (FilmFlow) with mass-conserving fluxes and grooves."""
    dz, r_dtheta = L / m, R * 2 * math.pi / n
    f_theta, f_z = _flows(rng, n, m, swirl=swirl, eddies=eddies, through=0.0)
    labels, _ = _grooves(rng, n, m, n_grooves)
    return FilmFlow(
        radius=R,
        length=L,
        thickness=rng.uniform(4e-6, 15e-6, (n, m)),
        flux_theta=f_theta / dz,
        flux_z=f_z / r_dtheta,
        viscosity=rng.uniform(3e-3, 8e-3, (n, m)),
        speed_1=rng.uniform(20.0, 80.0),
        speed_2=rng.uniform(0.0, 10.0),
        fraction=np.where(rng.random((n, m)) < 0.2, rng.uniform(0.3, 0.9, (n, m)), 1.0),
        grooves=labels,
    )


@settings(max_examples=20, deadline=None)
@given(
    seed=st.integers(0, 2**32 - 1),
    shape=st.sampled_from([(4, 3), (36, 7), (120, 16)]),
    eddies=st.sampled_from([0.02, 0.2, 0.6]),
    cavitation=st.sampled_from(list(CavitationExchange)),
)
# a film of grooves only: no dissipation, no wall exchange
@example(seed=348796, shape=(4, 3), eddies=0.02, cavitation=CavitationExchange.INSULATED)
def test_film_energy_solution_is_that_of_sparse_lu(seed, shape, eddies, cavitation):
    # The whole solve (fields, streams, balance) through substitution and through
    # sparse LU of the same matrix.
    rng = np.random.default_rng(seed)
    flow = _film(rng, *shape, swirl=3e-9, eddies=eddies * 3e-9, n_grooves=3)
    n_g = flow.n_grooves
    conditions = FilmThermalConditions(
        wall_temperature_1=rng.uniform(150.0, 220.0, shape),
        wall_temperature_2=rng.uniform(100.0, 160.0, shape),
        supply_temperature=rng.uniform(100.0, 130.0, n_g) if n_g else 120.0,
        inlet_temperature_start=rng.uniform(100.0, 130.0, shape[0]),
        inlet_temperature_end=rng.uniform(100.0, 130.0, shape[0]),
    )
    fast = solve_film_energy(flow, conditions, OIL, cavitation=cavitation)
    solve = network_solve.solve
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(film_energy.network_solve, "solve", lambda net: solve(net, max_feedback=-1))
        slow = solve_film_energy(flow, conditions, OIL, cavitation=cavitation)
    assert slow.message.startswith("sparse LU")
    assert fast.status is slow.status
    if fast.status is not EnergyStatus.SOLVED:  # closed insulated streamlines: both NaN
        assert np.all(np.isnan(fast.temperature))
        assert np.all(np.isnan(slow.temperature))
        return
    assert fast.message.startswith("substitution along the flow")
    for field in dataclasses.fields(fast):
        a, b = getattr(fast, field.name), getattr(slow, field.name)
        if isinstance(a, np.ndarray):
            scale = max(float(np.max(np.abs(b), initial=0.0)), 1e-300)
            np.testing.assert_allclose(a, b, rtol=0, atol=SOLVE_ROUNDOFF * scale)
        elif isinstance(a, OilStream):
            assert a.flow == b.flow
            assert a.temperature == pytest.approx(b.temperature, rel=SOLVE_ROUNDOFF, nan_ok=True)
    # E is a difference of enthalpy flows: round-off of the largest of them (the
    # relative residual is no measure where E is all: a film of grooves only)
    streams = ("inlet_start", "inlet_end", "sources", "exit_start", "exit_end", "sinks")
    enthalpy = RHO_CP * sum(getattr(fast, name).enthalpy for name in streams)
    scale = (
        enthalpy + fast.drag_power + np.abs(fast.heat_wall_1).sum() + np.abs(fast.heat_wall_2).sum()
    )
    assert abs(fast.balance_residual) < 1e-12 * scale
    assert fast.energy_carried == pytest.approx(slow.energy_carried, abs=SOLVE_ROUNDOFF * scale)
