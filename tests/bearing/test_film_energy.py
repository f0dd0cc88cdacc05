"""Film energy transport: closed forms of 1-D channels, convergence, global balance."""

import dataclasses
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from turborotor.bearing.energy.flow import FilmFlow, FilmThermalConditions
from turborotor.bearing.energy.solution import EnergyStatus
from turborotor.bearing.energy.solve import dissipation_function, solve_film_energy
from turborotor.model.cavitation import CavitationExchange
from turborotor.model.convection import ConvectionModel
from turborotor.model.lubricant import lubricant

OIL = lubricant("10W30 THD")
RHO_CP = OIL.density * OIL.specific_heat
R, L, H_FILM, MU = 3.0e-3, 4.3e-3, 7.5e-6, 6.39e-3
ADIABATIC = ConvectionModel(fixed_coefficient=0.0)
# Laminar plane channel, both walls at uniform temperature (Shah & London 1978).
H_LAMINAR = 7.541 * OIL.conductivity / (2.0 * H_FILM)
# A balance of ~1e4 cells summed in double precision: 1e-12 relative allows a
# growth of round-off by 1e4 over machine epsilon and nothing more.
BALANCE_ROUNDOFF = 1e-12


def _uniform_flow(n_theta, n_z, *, q_z, q_theta=0.0, speed_1=0.0, speed_2=0.0, **kw):
    """Plane film of uniform thickness with uniform fluxes (exact discrete continuity)."""
    return FilmFlow(
        radius=R,
        length=L,
        thickness=np.full((n_theta, n_z), H_FILM),
        flux_theta=np.full((n_theta, n_z), q_theta),
        flux_z=np.full((n_theta, n_z + 1), q_z),
        viscosity=MU,
        speed_1=speed_1,
        speed_2=speed_2,
        **kw,
    )


def _conditions(t_1, t_2, t_in):
    return FilmThermalConditions(
        wall_temperature_1=t_1, wall_temperature_2=t_2, supply_temperature=t_in
    )


@pytest.mark.parametrize("direction", [1.0, -1.0])
@pytest.mark.parametrize(
    ("n_theta", "n_z", "q_theta"), [(1, 7, 0.0), (12, 25, 3e-5), (5, 1, -1e-5)]
)
def test_adiabatic_throughflow_rise_is_power_over_heat_capacity_flow(
    direction, n_theta, n_z, q_theta
):
    # 1-D axial throughflow, uniform dissipation, adiabatic walls: first law gives
    # dT = P / (rho c_p Q). The scheme is exact for this linear profile (each cell
    # passes on the exact value of its downstream face and holds the mean of its
    # faces), so exit and cell values match the closed form to round-off.
    q = direction * 2.0e-6
    phi = 3.0e4  # W/m^2
    flow = _uniform_flow(n_theta, n_z, q_z=q, q_theta=q_theta)
    sol = solve_film_energy(
        flow, _conditions(0.0, 0.0, 120.0), OIL, convection=ADIABATIC, dissipation=phi
    )
    power, q_total = phi * 2 * math.pi * R * L, abs(q) * 2 * math.pi * R
    rise = power / (RHO_CP * q_total)
    exit_stream = sol.exit_end if direction > 0 else sol.exit_start
    assert sol.status is EnergyStatus.SOLVED
    assert exit_stream.flow == pytest.approx(q_total, rel=1e-14)
    assert exit_stream.temperature - 120.0 == pytest.approx(rise, rel=1e-12)
    faces = (np.arange(n_z) + 1.0) * L / n_z
    downstream = faces if direction > 0 else L - faces + L / n_z
    expected = 120.0 + phi * downstream / (RHO_CP * abs(q))
    np.testing.assert_allclose(
        sol.outflow_temperature, np.broadcast_to(expected, (n_theta, n_z)), rtol=1e-13
    )
    centre = expected - 0.5 * phi * (L / n_z) / (RHO_CP * abs(q))
    np.testing.assert_allclose(sol.temperature, np.broadcast_to(centre, (n_theta, n_z)), rtol=1e-13)
    assert sol.drag_power == pytest.approx(power, rel=1e-13)
    assert sol.energy_carried == pytest.approx(power, rel=1e-12)


def test_couette_poiseuille_dissipation_is_shear_plus_pumping_power():
    # Plane Couette-Poiseuille film (shaft speed U, axial pressure drop dp over L):
    # mechanical power = wall shear x speed + flow x pressure drop,
    # mu U^2 / h A + Q dp, with q = h^3 dp / (12 mu L). Discretely exact.
    u_s, dp = 60.0, 3.0e5
    q = H_FILM**3 * dp / (12 * MU * L)
    flow = _uniform_flow(16, 10, q_z=q, q_theta=H_FILM * u_s / 2, speed_1=u_s)
    area = 2 * math.pi * R * L
    mechanical = MU * u_s**2 / H_FILM * area + q * 2 * math.pi * R * dp
    sol = solve_film_energy(flow, _conditions(0.0, 0.0, 120.0), OIL, convection=ADIABATIC)
    assert sol.drag_power == pytest.approx(mechanical, rel=1e-13)
    assert sol.exit_end.temperature - 120.0 == pytest.approx(
        mechanical / (RHO_CP * q * 2 * math.pi * R), rel=1e-12
    )


@pytest.mark.parametrize("eps", [0.2, 0.5, 0.8])
def test_long_bearing_drag_power_is_sommerfeld_friction_power(eps):
    # Full-Sommerfeld long bearing, h = c (1 + eps cos theta): the constant
    # circumferential flow is q = U c (1 - eps^2) / (2 + eps^2) and the journal
    # friction power per unit length is
    # 4 pi mu U^2 R (1 + 2 eps^2) / (c sqrt(1 - eps^2) (2 + eps^2))
    # (the classical full-Sommerfeld friction, e.g. Hamrock, Schmid & Jacobson,
    # Fundamentals of Fluid Film Lubrication, 2nd ed., 2004). The midpoint
    # rule is spectrally accurate for this smooth periodic integrand (error ratio
    # per cell ((1 - sqrt(1 - eps^2)) / eps) <= 0.5): on 128 cells only round-off
    # of the sum remains, hence 1e-12.
    c, u_s, n = 10e-6, 50.0, 128
    theta = (np.arange(n) + 0.5) * 2 * math.pi / n
    h = c * (1 + eps * np.cos(theta))[:, None]
    q = u_s * c * (1 - eps**2) / (2 + eps**2)
    flow = FilmFlow(
        radius=R,
        length=L,
        thickness=h,
        flux_theta=np.full((n, 1), q),
        flux_z=np.zeros((n, 2)),
        viscosity=MU,
        speed_1=u_s,
        speed_2=0.0,
    )
    power = (dissipation_function(flow) * flow.cell_area).sum()
    exact = (
        4
        * math.pi
        * MU
        * u_s**2
        * R
        * (1 + 2 * eps**2)
        / (c * math.sqrt(1 - eps**2) * (2 + eps**2))
    )
    assert power == pytest.approx(exact * L, rel=1e-12)


def test_cavitated_streamers_dissipate_their_share():
    # A ruptured Couette film (fraction phi, streamers moving at U/2): the oil
    # shears over phi of the area, Phi = phi mu U^2 / h.
    u_s, share = 80.0, 0.37
    flow = _uniform_flow(
        8, 3, q_z=0.0, q_theta=share * H_FILM * u_s / 2, speed_1=u_s, fraction=share
    )
    np.testing.assert_allclose(dissipation_function(flow), share * MU * u_s**2 / H_FILM, rtol=1e-14)


def _random_flow(rng, n_theta, n_z, *, cavitated_share=0.0):
    """A continuity-satisfying random film: stream function, throughflow and grooves.

    Every z-face carries positive flow (the stream function's axial part stays
    below the base throughflow; sources leave towards +z, sinks draw from -z),
    so every cell traces back to the inlet at z = 0. Sources lie in grooves (some
    grooves hold several cells); sinks lie in grooves or, as oil drawn off at the
    cell temperature, outside them.
    """
    dz, dtheta = L / n_z, 2 * math.pi / n_theta
    q0 = rng.uniform(1e-7, 1e-6)
    psi = rng.uniform(-0.4, 0.4, (n_theta, n_z + 1)) * q0 * R * dtheta  # m^3/s
    f_theta = (psi[:, 1:] - psi[:, :-1]) + rng.uniform(-1, 1) * q0 * dz * 50
    f_z = -(np.roll(psi, -1, axis=0) - psi) + q0 * R * dtheta
    grooves = np.full((n_theta, n_z), -1)
    for _ in range(rng.integers(1, 8)):
        j, k = rng.integers(n_theta), rng.integers(n_z)
        strength = rng.uniform(-0.5, 1.0) * q0 * R * dtheta
        label = grooves.max() + 1 if rng.random() < 0.6 or grooves.max() < 0 else grooves.max()
        if strength > 0:
            f_z[j, k + 1 :] += strength
            grooves[j, k] = label if grooves[j, k] < 0 else grooves[j, k]
        else:
            f_z[j, : k + 1] -= strength
            if grooves[j, k] < 0 and rng.random() < 0.5:
                grooves[j, k] = label
    fraction = np.where(rng.random((n_theta, n_z)) < cavitated_share, rng.uniform(0.2, 0.9), 1.0)
    return FilmFlow(
        radius=R,
        length=L,
        thickness=rng.uniform(3e-6, 20e-6, (n_theta, n_z)),
        flux_theta=f_theta / dz,
        flux_z=f_z / (R * dtheta),
        viscosity=rng.uniform(2e-3, 8e-3, (n_theta, n_z)),
        speed_1=rng.uniform(0, 100),
        speed_2=rng.uniform(0, 5),
        fraction=fraction,
        grooves=grooves,
    )


@settings(max_examples=25, deadline=None)
@given(
    seed=st.integers(0, 2**32 - 1),
    cavitation=st.sampled_from(list(CavitationExchange)),
    shape=st.sampled_from([(3, 2), (16, 7), (40, 12)]),
)
def test_global_balance_closes_to_roundoff_for_random_fields(seed, cavitation, shape):
    rng = np.random.default_rng(seed)
    flow = _random_flow(rng, *shape, cavitated_share=0.3)
    conditions = FilmThermalConditions(
        wall_temperature_1=rng.uniform(150, 220, shape),
        wall_temperature_2=rng.uniform(100, 160, shape),
        supply_temperature=rng.uniform(100, 130, flow.n_grooves),
        inlet_temperature_start=rng.uniform(100, 130, shape[0]),
        inlet_temperature_end=rng.uniform(100, 130, shape[0]),
    )
    sol = solve_film_energy(flow, conditions, OIL, cavitation=cavitation)
    assert sol.status is EnergyStatus.SOLVED
    assert sol.relative_balance_residual < BALANCE_ROUNDOFF
    # Mass: what enters leaves (the random fluxes conserve it exactly).
    assert sol.unbalanced.flow == 0.0
    into = sol.inlet_start.flow + sol.inlet_end.flow + sol.sources.flow
    out = sol.exit_start.flow + sol.exit_end.flow + sol.sinks.flow
    assert out == pytest.approx(into, rel=1e-12)


@settings(max_examples=15, deadline=None)
@given(seed=st.integers(0, 2**32 - 1))
def test_adiabatic_film_mixed_exit_obeys_first_law(seed):
    # Whatever the flow pattern, oil entering at one temperature through inlets
    # and grooves leaves, mixed, hotter by P / (rho c_p Q) when the walls are
    # adiabatic: the steady first law for the whole film.
    rng = np.random.default_rng(seed)
    flow = _random_flow(rng, 24, 9)
    sol = solve_film_energy(flow, _conditions(500.0, -50.0, 110.0), OIL, convection=ADIABATIC)
    streams = (sol.exit_start, sol.exit_end, sol.sinks)
    q_out = sum(s.flow for s in streams)
    mixed = sum(s.enthalpy for s in streams) / q_out
    q_in = sol.inlet_start.flow + sol.inlet_end.flow + sol.sources.flow
    assert mixed - 110.0 == pytest.approx(sol.drag_power / (RHO_CP * q_in), rel=1e-10)
    assert sol.total_heat_wall_1 == 0.0
    assert sol.total_heat_wall_2 == 0.0


@pytest.mark.parametrize("supplies", [True, False])
def test_groove_mixes_the_oil_it_takes_in_with_its_supply(supplies):
    # One circumferential ring of cells with a groove under cells 0-2. The film
    # carries oil into the groove through face 0 and takes it out through face 3;
    # film cells leak axially (the groove supplies the leaks) or are fed axially
    # at the supply temperature (the groove returns the excess). The groove is
    # well mixed: all its cells hold the classical mixing temperature
    # (sum Q_in T_in + Q_sup T_sup) / (sum Q_in + Q_sup), whatever flows between
    # them, and the oil leaves it at that temperature.
    n, leak, t_sup = 36, 2e-9, 100.0  # leak in m^3/s per film cell
    sign = 1.0 if supplies else -1.0
    big = 1e-7
    f_theta = np.empty(n)  # face j lies between cells j-1 and j
    f_theta[3:] = big - sign * leak * np.arange(n - 3)  # film cells gain or lose a leak
    f_theta[0] = big - sign * leak * (n - 3)  # back into the groove
    f_theta[1], f_theta[2] = 0.2 * f_theta[0], 3.0 * big  # inside the groove: no effect
    f_z = np.zeros((n, 2))
    f_z[3:, 1 if supplies else 0] = leak  # out through z = L, or in through z = 0
    phi = np.full((n, 1), 5e4)
    phi[:3] = 0.0  # the deep groove is not sheared
    grooves = np.full((n, 1), -1)
    grooves[:3] = 0
    flow = FilmFlow(
        radius=R,
        length=L,
        thickness=np.full((n, 1), H_FILM),
        flux_theta=(f_theta / L)[:, None],
        flux_z=f_z / (R * 2 * math.pi / n),
        viscosity=MU,
        speed_1=0.0,
        speed_2=0.0,
        grooves=grooves,
    )
    sol = solve_film_energy(
        flow, _conditions(0.0, 0.0, t_sup), OIL, convection=ADIABATIC, dissipation=phi
    )
    taken_in = f_theta[0]  # from cell n - 1, at the temperature it passes on
    t_in = sol.outflow_temperature[-1, 0]
    q_sup = (n - 3) * leak if supplies else 0.0
    given_out = f_theta[3]
    assert given_out == pytest.approx(taken_in + sign * (n - 3) * leak, rel=1e-12)
    mix = (taken_in * t_in + q_sup * t_sup) / (taken_in + q_sup)
    assert sol.groove_temperature[0] == pytest.approx(mix, rel=1e-13)
    np.testing.assert_array_equal(sol.temperature[:3, 0], sol.groove_temperature[0])
    np.testing.assert_array_equal(sol.outflow_temperature[:3, 0], sol.groove_temperature[0])
    assert sol.sources.flow == pytest.approx(q_sup, rel=1e-12)
    out = sol.exit_end if supplies else sol.sinks
    assert out.flow == pytest.approx((n - 3) * leak, rel=1e-10)
    assert out.temperature - t_sup == pytest.approx(
        sol.drag_power / (RHO_CP * (n - 3) * leak), rel=1e-12
    )


def test_unbalanced_flow_enters_at_the_cell_temperature():
    # A flux that grows along z without a groove (as a cavitation model that does
    # not conserve mass gives): the extra oil brings no enthalpy of its own, so
    # rho c_p F_in,k (T_k - T_k-1) = Phi A in each cell (the advective form).
    n_z, phi = 8, 2e4
    q = 1e-6 * (1.0 + 0.1 * np.arange(n_z + 1))
    flow = FilmFlow(
        radius=R,
        length=L,
        thickness=np.full((1, n_z), H_FILM),
        flux_theta=np.zeros((1, n_z)),
        flux_z=q[None, :],
        viscosity=MU,
        speed_1=0.0,
        speed_2=0.0,
    )
    sol = solve_film_energy(
        flow, _conditions(0.0, 0.0, 120.0), OIL, convection=ADIABATIC, dissipation=phi
    )
    area, width = flow.cell_area, 2 * math.pi * R
    expected = 120.0 + np.cumsum(phi * area / (RHO_CP * q[:-1] * width))
    np.testing.assert_allclose(sol.outflow_temperature[0], expected, rtol=1e-13)
    # adiabatic: each cell's mean lies half-way between its inflow and outflow
    inflow = np.concatenate([[120.0], expected[:-1]])
    np.testing.assert_allclose(sol.temperature[0], 0.5 * (inflow + expected), rtol=1e-13)
    assert sol.unbalanced.flow == pytest.approx((q[-1] - q[0]) * width, rel=1e-12)
    assert sol.relative_balance_residual < BALANCE_ROUNDOFF


def test_cavitated_cells_exchange_no_heat():
    rng = np.random.default_rng(7)
    flow = _random_flow(rng, 30, 10, cavitated_share=0.4)
    cavitated = flow.fraction < 1.0
    conditions = _conditions(210.0, 130.0, 120.0)
    insulated = solve_film_energy(flow, conditions, OIL)
    assert np.all(insulated.heat_wall_1[cavitated] == 0.0)
    assert np.all(insulated.heat_wall_2[cavitated] == 0.0)
    land = ~cavitated & (flow.grooves < 0)
    assert np.all(insulated.heat_wall_1[land] != 0.0)  # the full film does exchange
    assert np.all(insulated.heat_wall_1[flow.grooves >= 0] == 0.0)  # deep grooves do not
    assert insulated.relative_balance_residual < BALANCE_ROUNDOFF
    scaled = solve_film_energy(flow, conditions, OIL, cavitation=CavitationExchange.SCALED)
    # Laminar everywhere in this field: H = phi Nu kappa / (2 h) in cavitated cells.
    h_full = 7.541 * OIL.conductivity / (2 * flow.thickness)
    np.testing.assert_allclose(
        scaled.heat_transfer_coefficient,
        np.where(cavitated, flow.fraction, 1.0) * np.where(flow.grooves >= 0, 0.0, h_full),
        rtol=1e-14,
    )


def test_closed_insulated_streamlines_are_reported_singular():
    # Circumferential flow with no axial flow and adiabatic walls: the ring of oil
    # has no inflow and no loss, so no steady temperature exists.
    flow = _uniform_flow(12, 3, q_z=0.0, q_theta=1e-4)
    sol = solve_film_energy(
        flow, _conditions(0.0, 0.0, 120.0), OIL, convection=ADIABATIC, dissipation=1e3
    )
    assert sol.status is EnergyStatus.SINGULAR
    assert "closed streamlines" in sol.message
    assert np.all(np.isnan(sol.temperature))
    # With wall exchange the same flow is well posed: T = wall + Phi / (2H).
    sol = solve_film_energy(flow, _conditions(150.0, 150.0, 120.0), OIL, dissipation=1e3)
    assert sol.status is EnergyStatus.SOLVED
    np.testing.assert_allclose(sol.temperature, 150.0 + 1e3 / (2 * H_LAMINAR), rtol=1e-13)


def test_dry_cells_are_pinned_and_reported():
    # Cells with no oil flow, cavitated (insulated) and without dissipation hold
    # no moving oil: the rest of the film is solved and the balance still closes.
    flow = _uniform_flow(6, 4, q_z=1e-6)
    flux_z = flow.flux_z.copy()
    flux_z[2, :] = 0.0
    fraction = np.ones(flow.shape)
    fraction[2, :] = 0.0
    dry = dataclasses.replace(flow, flux_z=flux_z, fraction=fraction)
    sol = solve_film_energy(dry, _conditions(180.0, 140.0, 120.0), OIL)
    assert sol.status is EnergyStatus.SOLVED
    assert "4 cells or grooves without flow or wall contact" in sol.message
    np.testing.assert_array_equal(sol.temperature[2], 160.0)
    assert sol.relative_balance_residual < BALANCE_ROUNDOFF


@pytest.mark.parametrize("model", ["JFO", "SWIFT_STIEBER"])
def test_film_solver_solution_feeds_the_energy_balance(model):
    # Case A's inner film at 240 krpm on the film solver (four axial grooves at
    # supply pressure): the oil the grooves supply is what leaves the sides, the
    # energy balance closes, and the drag power agrees with the film solver's.
    film = pytest.importorskip("turborotor.bearing.film.solve")
    from turborotor.bearing.film.geometry import FilmGeometry, Groove
    from turborotor.model.cavitation import Cavitation
    from turborotor.model.grids import FilmGrid

    c, width, mu = 7.5e-6, math.radians(20.0), OIL.viscosity(150.0)
    grooves = tuple(
        Groove(
            theta_start=math.radians(45 + 90 * i) - width / 2,
            theta_end=math.radians(45 + 90 * i) + width / 2,
            z_start=0.0,
            z_end=L,
            pressure=3e5,
        )
        for i in range(4)
    )
    geometry = FilmGeometry(radius=R, length=L, clearance=c, grooves=grooves)
    omega = 240e3 * 2 * math.pi / 60
    solution = film.solve_film(
        geometry,
        viscosity=mu,
        omega_journal=omega,
        eccentricity=(0.0, -0.6 * c),
        cavitation=Cavitation[model],
        grid=FilmGrid(108, 12),  # 10/3 deg cells: the groove edges lie on cell centres
    )
    flow = FilmFlow.from_solution(solution, geometry, viscosity=mu, speed_1=omega * R, speed_2=0.0)
    sol = solve_film_energy(flow, _conditions(213.0, 150.0, 120.0), OIL)
    assert sol.status is EnergyStatus.SOLVED
    assert sol.relative_balance_residual < BALANCE_ROUNDOFF
    # Same fluxes, so the same groove and side flows up to round-off of the sums.
    scale = np.abs(solution.groove_flow).max()
    np.testing.assert_allclose(sol.groove_flow, solution.groove_flow, rtol=0, atol=1e-12 * scale)
    net_sides = [sol.exit_start.flow - sol.inlet_start.flow, sol.exit_end.flow - sol.inlet_end.flow]
    np.testing.assert_allclose(net_sides, solution.side_flow, rtol=0, atol=1e-12 * scale)
    # JFO conserves mass, Swift-Stieber does not: only the latter leaves flow unbalanced.
    assert (sol.unbalanced.flow == 0.0) == (model == "JFO")
    # Two discretisations of the integral of Phi (cell-centre velocities from face
    # fluxes here, the film solver's own there) differ near the cavitation and
    # groove edges: measured 1.5e-4 (JFO) and 2.4e-5 (Swift-Stieber) on this grid.
    # (With groove edges off the cell centres the solver's power_loss, which gives
    # groove cells no land share, differs by up to 2.3e-3 at 48 x 8.)
    assert sol.drag_power == pytest.approx(solution.power_loss, rel=1e-3)


def test_dataset_round_trip(tmp_path):
    import xarray as xr

    sol = solve_film_energy(
        _uniform_flow(8, 5, q_z=1e-6, speed_1=40.0), _conditions(200.0, 130.0, 120.0), OIL
    )
    ds = sol.to_dataset()
    assert ds.temperature.dims == ("theta", "z")
    assert ds.temperature.attrs["units"] == "degC"
    assert ds.attrs["status"] == "solved"
    assert float(ds.drag_power) == pytest.approx(sol.drag_power, rel=1e-15)
    ds.to_netcdf(tmp_path / "film.nc", engine="h5netcdf")
    with xr.open_dataset(tmp_path / "film.nc", engine="h5netcdf") as back:
        np.testing.assert_array_equal(back.temperature.values, sol.temperature)
        assert back.exit_end_temperature.attrs["units"] == "degC"


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"thickness": np.full((4, 3), -1e-6)}, "film thickness must be positive"),
        ({"flux_z": np.zeros((4, 3))}, r"flux_z must have shape \(n_theta, n_z \+ 1\)"),
        ({"flux_theta": np.zeros((3, 3))}, "flux_theta must be a number or an array of shape"),
        ({"fraction": 1.5}, "film fraction must lie in"),
        ({"viscosity": 0.0}, "film viscosity must be positive"),
        ({"viscosity": math.nan}, "film viscosity holds non-finite"),
        ({"radius": 0.0}, "film radius must be a positive number"),
        ({"speed_1": math.inf}, "film speed_1 must be a finite"),
        ({"thickness": np.ones(4)}, "film thickness must be a 2-D array"),
    ],
)
def test_bad_flow_input(change, message):
    base = {
        "radius": R,
        "length": L,
        "thickness": np.full((4, 3), H_FILM),
        "flux_theta": np.zeros((4, 3)),
        "flux_z": np.zeros((4, 4)),
        "viscosity": MU,
        "speed_1": 0.0,
        "speed_2": 0.0,
    }
    with pytest.raises(ValueError, match=message):
        FilmFlow(**(base | change))


def test_bad_temperature_shape():
    flow = _uniform_flow(4, 3, q_z=1e-6)
    conditions = FilmThermalConditions(
        wall_temperature_1=np.zeros((3, 3)), wall_temperature_2=0.0, supply_temperature=0.0
    )
    with pytest.raises(ValueError, match="wall_temperature_1 must be a number or an array"):
        solve_film_energy(flow, conditions, OIL)


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"wall_temperature_1": math.nan}, "wall_temperature_1 holds non-finite"),
        ({"supply_temperature": "hot"}, "supply_temperature must be a number"),
        ({"inlet_temperature_end": [120.0, math.inf]}, "inlet_temperature_end holds non-finite"),
    ],
)
def test_bad_temperatures_are_refused_at_construction(kwargs, message):
    base = {"wall_temperature_1": 200.0, "wall_temperature_2": 150.0, "supply_temperature": 120.0}
    with pytest.raises(ValueError, match=message):
        FilmThermalConditions(**(base | kwargs))


def test_per_groove_supply_needs_inlet_temperatures():
    flow = _uniform_flow(4, 3, q_z=1e-6, grooves=np.zeros((4, 3), int))
    conditions = FilmThermalConditions(
        wall_temperature_1=200.0, wall_temperature_2=150.0, supply_temperature=[120.0]
    )
    with pytest.raises(ValueError, match="inlet_temperature_start is needed"):
        solve_film_energy(flow, conditions, OIL)


@pytest.mark.parametrize(
    "dz_fractions",
    [np.full(9, 1 / 9), np.array([1, 1, 1, 6, 6, 6, 1, 1, 1]) / 24, np.geomspace(1, 30, 9)],
    ids=["uniform", "segments", "geometric"],
)
def test_exponential_channel_is_exact_on_graded_cells(dz_fractions):
    """1-D axial throughflow between walls at T_w with a fixed coefficient H, no
    dissipation: T relaxes as T_w + (T_in - T_w) exp(-z / lambda), lambda = rho c_p q /
    (2 H). The exponential cell scheme is exact per cell, whatever its length: every
    passed-on value is the exact face temperature and every cell mean the exact mean
    of the profile over the cell, on uniform and graded cells alike."""
    h_wall, q, t_wall, t_in = 4.0e4, 2.0e-6, 180.0, 120.0
    dz = L * np.asarray(dz_fractions) / np.sum(dz_fractions)
    n_z = dz.size
    flow = FilmFlow(
        radius=R,
        length=L,
        thickness=np.full((1, n_z), H_FILM),
        flux_theta=np.zeros((1, n_z)),
        flux_z=np.full((1, n_z + 1), q),
        viscosity=MU,
        speed_1=0.0,
        speed_2=0.0,
        dz=dz,
    )
    sol = solve_film_energy(
        flow,
        _conditions(t_wall, t_wall, t_in),
        OIL,
        convection=ConvectionModel(fixed_coefficient=h_wall),
        dissipation=0.0,
    )
    lam = RHO_CP * q / (2.0 * h_wall)
    faces = np.concatenate([[0.0], np.cumsum(dz)])
    assert lam < L  # the oil relaxes over the film: a strongly curved profile
    exact_faces = t_wall + (t_in - t_wall) * np.exp(-faces / lam)
    exact_means = t_wall + (t_in - t_wall) * lam / dz * -np.diff(np.exp(-faces / lam))
    # rel 1e-12: round-off of the exponential weights and the direct solve
    np.testing.assert_allclose(sol.outflow_temperature[0], exact_faces[1:], rtol=1e-12)
    np.testing.assert_allclose(sol.temperature[0], exact_means, rtol=1e-12)
    assert sol.exit_end.temperature == pytest.approx(exact_faces[-1], rel=1e-12)
    assert sol.relative_balance_residual < BALANCE_ROUNDOFF
    np.testing.assert_allclose(sol.to_dataset()["z"].values, faces[:-1] + 0.5 * dz, rtol=1e-14)


def test_cell_lengths_must_tile_the_film():
    kwargs = {
        "radius": R,
        "length": L,
        "thickness": np.full((2, 3), H_FILM),
        "flux_theta": np.zeros((2, 3)),
        "flux_z": np.zeros((2, 4)),
        "viscosity": MU,
        "speed_1": 0.0,
        "speed_2": 0.0,
    }
    with pytest.raises(ValueError, match="sum to"):
        FilmFlow(**kwargs, dz=np.full(3, L / 4))
    with pytest.raises(ValueError, match="positive"):
        FilmFlow(**kwargs, dz=np.array([L, L, -L]))
    with pytest.raises(ValueError, match="shape"):
        FilmFlow(**kwargs, dz=np.full(4, L / 4))
    np.testing.assert_allclose(FilmFlow(**kwargs).cell_area, R * math.pi * L / 3)
