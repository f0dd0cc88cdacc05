"""The solution's derived fields and its labelled Dataset."""

import math

import numpy as np
import pytest
import xarray as xr

from turborotor.bearing.film import Cavitation, FilmGeometry, FilmGrid, Groove, solve_film

R, C_R, MU, L = 0.01, 20e-6, 0.01, 0.008
OMEGA_J, OMEGA_B = 1500.0, 300.0


def _solution(**kwargs):
    feed = Groove(theta_start=2.9, theta_end=3.3, z_start=0.001, z_end=L - 0.001, pressure=1e5)
    geometry = FilmGeometry(radius=R, length=L, clearance=C_R, grooves=(feed,))
    args = {
        "viscosity": MU,
        "omega_journal": OMEGA_J,
        "omega_bearing": OMEGA_B,
        "eccentricity": (12e-6, -4e-6),
        "grid": FilmGrid(48, 8),
        "coefficients": True,
    }
    args.update(kwargs)
    return solve_film(geometry, **args)


def test_centred_journal_is_pure_couette():
    # concentric, no supply gradient across the film: Petroff. Shear stress mu dU / c
    # on both surfaces, torques equal and opposite, drag = dissipation = T dOmega
    geometry = FilmGeometry(radius=R, length=L, clearance=C_R, ambient_pressure=1e4)
    s = solve_film(
        geometry,
        viscosity=MU,
        omega_journal=OMEGA_J,
        omega_bearing=OMEGA_B,
        eccentricity=(0.0, 0.0),
        grid=FilmGrid(24, 4),
    )
    d_u = R * (OMEGA_J - OMEGA_B)
    petroff = MU * d_u / C_R * 2 * math.pi * R * L * R
    assert np.allclose(s.pressure, 1e4)
    assert s.friction_torque_journal == pytest.approx(-petroff, rel=1e-12)
    assert s.friction_torque_bearing == pytest.approx(petroff, rel=1e-12)
    assert s.drag_power == pytest.approx(petroff * (OMEGA_J - OMEGA_B), rel=1e-12)
    assert s.power_loss == pytest.approx(s.drag_power, rel=1e-12)
    assert np.allclose(s.shear_rate, d_u / C_R, rtol=1e-12)
    # Couette flow around: U_m c per unit length through every theta-face
    assert np.allclose(s.flux_theta, 0.5 * R * (OMEGA_J + OMEGA_B) * C_R, rtol=1e-12)
    assert math.isnan(s.attitude_angle)


def test_solution_fields_are_consistent():
    s = _solution()
    theta = s.theta[:, None]
    h = C_R - 12e-6 * np.cos(theta) + 4e-6 * np.sin(theta)
    assert np.allclose(s.h, h, rtol=1e-14)
    assert s.eccentricity_ratio == pytest.approx(math.hypot(12e-6, -4e-6) / C_R)
    assert np.array_equal(s.load, -s.force)
    assert s.shear_rate.min() >= 0
    # the shear rate includes the Poiseuille part: never below the Couette rate
    film = s.dissipation > 0
    couette = R * (OMEGA_J - OMEGA_B) / s.h
    assert np.all(s.shear_rate[film] >= couette[film] * (1 - 1e-12))
    with pytest.raises(ValueError, match="read-only"):
        s.pressure[0, 0] = 1.0


def test_dataset_round_trips_through_netcdf(tmp_path):
    s = _solution(cavitation=Cavitation.JFO)
    ds = s.to_dataset()
    assert ds["pressure"].dims == ("theta", "z")
    assert ds["flux_z"].dims == ("theta", "z_face")
    assert ds["K"].dims == ("direction", "direction_to")
    assert ds["pressure"].attrs["units"] == "Pa"
    assert ds.attrs["converged"] == 1
    path = tmp_path / "film.nc"
    ds.to_netcdf(path, engine="h5netcdf")
    with xr.open_dataset(path, engine="h5netcdf") as back:
        xr.testing.assert_identical(back.load(), ds)
