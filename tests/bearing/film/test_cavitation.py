"""Mass conservation and complementarity of the cavitation models."""

import math

import numpy as np
import pytest

from turborotor.bearing.film import Cavitation, FilmGeometry, FilmGrid, Groove, solve_film

R, C_R, MU, OMEGA = 0.025, 50e-6, 0.01, 300.0
L = 0.7 * 2 * R
P_SUPPLY = 2e5


def _fed_geometry(pressure=P_SUPPLY, **kwargs):
    feed = Groove(
        theta_start=math.radians(80),
        theta_end=math.radians(100),
        z_start=0.0,
        z_end=L,
        pressure=pressure,
    )
    return FilmGeometry(radius=R, length=L, clearance=C_R, grooves=(feed,), **kwargs)


def _e(eps, angle_deg):
    a = math.radians(angle_deg)
    return eps * C_R * np.array([math.cos(a), math.sin(a)])


CASES = [
    # (eccentricity, squeeze velocity m/s, bearing speed rad/s)
    (_e(0.6, -60), (0.0, 0.0), 0.0),
    (_e(0.8, 200), (2e-3, -1e-3), 0.0),
    (_e(0.5, 30), (-1e-3, 3e-3), -120.0),
]


@pytest.mark.parametrize(("e", "v", "omega_b"), CASES)
def test_jfo_conserves_mass(e, v, omega_b):
    solution = solve_film(
        _fed_geometry(ambient_pressure_end=5e3),
        viscosity=MU,
        omega_journal=OMEGA,
        omega_bearing=omega_b,
        eccentricity=e,
        squeeze_velocity=v,
        grid=FilmGrid(72, 16),
    )
    assert solution.converged
    assert solution.cavitated.any()  # the case has a cavitated region
    supply = solution.groove_flow.sum()
    imbalance = supply - solution.side_flow.sum() - solution.squeeze_flow
    # interior faces cancel in the sum, so the balance is the sum of the cell
    # residuals: each is below the solver tolerance (1e-10 of its row conductance
    # times the pressure scale), so 1e-9 of the throughflow is a solver-tolerance
    # bound (measured: 2e-16, round-off, as the piecewise-linear Newton ends exact)
    throughflow = np.abs(solution.flux_theta).max() * L
    assert abs(imbalance) < 1e-9 * throughflow
    # and the cell-by-cell balance holds with the partial film transported
    r_dth = R * solution.grid.d_theta
    d_z = L / solution.grid.n_z
    q_t, q_z = solution.flux_theta, solution.flux_z
    outflow = (np.roll(q_t, -1, axis=0) - q_t) * d_z + np.diff(q_z, axis=1) * r_dth
    hdot = -(v[0] * np.cos(solution.theta) + v[1] * np.sin(solution.theta))[:, None]
    storage = solution.fraction * hdot * r_dth * d_z
    film = ~_groove_cells(solution)
    assert np.abs((outflow + storage)[film]).max() < 1e-9 * throughflow * d_z / L


def _groove_cells(solution):
    theta = np.degrees(solution.theta)[:, None] * np.ones(solution.grid.shape)
    return (theta >= 80) & (theta <= 100)


@pytest.mark.parametrize("model", [Cavitation.JFO, Cavitation.SWIFT_STIEBER])
def test_complementarity(model):
    solution = solve_film(
        _fed_geometry(),
        viscosity=MU,
        omega_journal=OMEGA,
        eccentricity=_e(0.7, -60),
        cavitation=model,
        grid=FilmGrid(72, 16),
    )
    p_gauge = solution.pressure - 0.0
    frac = solution.fraction
    assert np.all(p_gauge >= 0.0)
    assert np.all((frac > 0.0) & (frac <= 1.0))
    # (p - p_cav)(1 - vartheta) = 0 exactly: one of them is zero in every cell
    assert np.all(p_gauge * (1.0 - frac) == 0.0)
    assert np.all(p_gauge[solution.cavitated] == 0.0)
    if model is Cavitation.JFO:
        assert np.all(frac[solution.cavitated] < 1.0)


@pytest.mark.parametrize("eps", [0.3, 0.6, 0.85])
def test_flooded_jfo_load_matches_swift_stieber(eps):
    # fed on the maximum-film line at a supply pressure small against the film
    # pressures (2e4 Pa, 3 % of mu omega (R/c)^2): the film is flooded and the
    # mass-conserving reformation changes the load little; tolerance of the issue, 2 %
    # (measured 0.35, 0.13, 0.03 %; at 1 bar supply JFO carries 1-2.4 % more, the
    # groove pressure refilling the cavitated zone that Swift-Stieber drops)
    geometry = _fed_geometry(pressure=2e4)
    loads = {}
    for model in (Cavitation.SWIFT_STIEBER, Cavitation.JFO):
        solution = solve_film(
            geometry,
            viscosity=MU,
            omega_journal=OMEGA,
            eccentricity=_e(eps, 270),
            cavitation=model,
            grid=FilmGrid(144, 24),
        )
        loads[model] = np.hypot(*solution.force)
    assert loads[Cavitation.JFO] == pytest.approx(loads[Cavitation.SWIFT_STIEBER], rel=0.02)


def test_jfo_rejects_a_film_without_supply():
    geometry = FilmGeometry(radius=R, length=L, clearance=C_R)
    with pytest.raises(ValueError, match="JFO needs an oil supply"):
        solve_film(geometry, viscosity=MU, omega_journal=OMEGA, eccentricity=_e(0.5, 0))
    # an end pressure above cavitation supplies it: the film draws oil from the ends
    fed = FilmGeometry(radius=R, length=L, clearance=C_R, ambient_pressure=1e4)
    solution = solve_film(fed, viscosity=MU, omega_journal=OMEGA, eccentricity=_e(0.5, 0))
    assert solution.converged
    assert solution.side_flow.sum() == pytest.approx(0.0, abs=1e-9 * np.abs(solution.flux_z).max())


def test_half_sommerfeld_clips_the_full_film_solution():
    geometry = FilmGeometry(radius=R, length=L, clearance=C_R)
    kwargs = {
        "viscosity": MU,
        "omega_journal": OMEGA,
        "eccentricity": _e(0.5, 0),
        "grid": FilmGrid(72, 12),
    }
    full = solve_film(geometry, cavitation=Cavitation.NONE, **kwargs)
    half = solve_film(geometry, cavitation=Cavitation.HALF_SOMMERFELD, **kwargs)
    assert full.pressure.min() < 0
    # Gumbel: the same field with sub-cavitation pressures replaced (round-off)
    assert np.allclose(
        half.pressure, np.maximum(full.pressure, 0.0), rtol=0, atol=1e-9 * full.pressure.max()
    )
    assert np.array_equal(half.cavitated, full.pressure < 0)
