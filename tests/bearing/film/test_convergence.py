"""Grid convergence of the film force, and closure of the energy and moment balances."""

import math

import numpy as np
import pytest

from turborotor.bearing.film import Cavitation, FilmGeometry, FilmGrid, Groove, solve_film

R, C_R, MU, OMEGA = 0.025, 50e-6, 0.01, 300.0
E = 0.6 * C_R * np.array([math.cos(math.radians(-40)), math.sin(math.radians(-40))])


def _loads(geometry, model, grids, **kwargs):
    return np.array(
        [
            np.hypot(
                *solve_film(
                    geometry,
                    viscosity=MU,
                    omega_journal=OMEGA,
                    eccentricity=E,
                    cavitation=model,
                    grid=grid,
                    **kwargs,
                ).force
            )
            for grid in grids
        ]
    )


def _orders(values):
    d = np.diff(values)
    return np.log2(np.abs(d[:-1] / d[1:]))


def test_full_film_load_converges_at_second_order():
    # smooth solution, central fluxes and exact face thicknesses: order 2
    geometry = FilmGeometry(radius=R, length=0.5 * 2 * R, clearance=C_R)
    grids = [FilmGrid(36, 6), FilmGrid(72, 12), FilmGrid(144, 24)]
    orders = _orders(_loads(geometry, Cavitation.NONE, grids))
    # measured 1.98; +-0.15 separates second from first (1) or third (3) order
    assert orders == pytest.approx(2.0, abs=0.15)


@pytest.mark.parametrize("model", [Cavitation.SWIFT_STIEBER, Cavitation.JFO])
def test_cavitating_load_converges(model):
    # L/D = 0.7 fed by an axial groove at 1 bar. The free boundary is captured to a
    # cell, so the order drops below 2: measured 1.50 (SS) and 1.61 (JFO) on these
    # grids; more than 1.2 says the cavitation boundary converges faster than first
    # order and less than 2.2 that nothing fortuitous cancels
    length = 0.7 * 2 * R
    feed = Groove(
        theta_start=math.radians(85),
        theta_end=math.radians(95),
        z_start=0.0,
        z_end=length,
        pressure=1e5,
    )
    geometry = FilmGeometry(radius=R, length=length, clearance=C_R, grooves=(feed,))
    grids = [FilmGrid(72, 12), FilmGrid(144, 24), FilmGrid(288, 48)]
    loads = _loads(geometry, model, grids)
    (order,) = _orders(loads)
    assert 1.2 < order < 2.2
    # Richardson: the finest grid is within 0.5 % of the extrapolated load
    extrapolated = loads[-1] + (loads[-1] - loads[-2]) / (2**order - 1)
    assert loads[-1] == pytest.approx(extrapolated, rel=5e-3)


@pytest.mark.parametrize("model", [Cavitation.NONE, Cavitation.SWIFT_STIEBER])
def test_energy_and_moment_balances_close_under_refinement(model):
    # With p = 0 at the ends and no grooves, the power put in by the surfaces equals
    # the dissipation, and the film torques balance the moment of the film force
    # about the bearing centre: T_j + T_b + (e x F)_z = 0 (spec page 02 / Hamrock
    # ch. 7). Both hold to the discretisation error, which must fall at 2nd order.
    geometry = FilmGeometry(radius=R, length=0.5 * 2 * R, clearance=C_R)
    power_gap, moment_gap = [], []
    for grid in (FilmGrid(36, 6), FilmGrid(72, 12), FilmGrid(144, 24)):
        s = solve_film(
            geometry,
            viscosity=MU,
            omega_journal=OMEGA,
            omega_bearing=-50.0,
            eccentricity=E,
            cavitation=model,
            grid=grid,
        )
        power_gap.append(s.power_loss / s.drag_power - 1.0)
        moment = E[0] * s.force[1] - E[1] * s.force[0]
        total = s.friction_torque_journal + s.friction_torque_bearing + moment
        moment_gap.append(total / abs(s.friction_torque_journal))
    for gaps in (power_gap, moment_gap):
        ratios = np.abs(np.array(gaps[:-1]) / np.array(gaps[1:]))
        # measured ratios 3.9-4.2: second order (4); 3.5 leaves room, 2 would be first
        assert np.all(ratios > 3.5)
        # and at 72 x 12 the gap is already below 1e-3 (measured 5e-4 and 1e-4)
        assert abs(gaps[1]) < 1e-3
