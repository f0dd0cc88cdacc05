"""The results contract of the THD Dataset (the names the issue's checks read)."""

from __future__ import annotations

import numpy as np

from turborotor.bearing.thd import THDSettings
from turborotor.io.results import open_dataset, save_dataset

SCALARS = (
    "inner_clearance",
    "outer_clearance",
    "inner_viscosity",
    "outer_viscosity",
    "drag_power_inner",
    "drag_power_outer",
    "drag_power_thrust",
    "flow_inner",
    "flow_outer",
    "flow_thrust",
    "heat_shaft_to_inner",
    "heat_inner_to_ring",
    "heat_ring_to_outer",
    "heat_outer_to_casing",
    "heat_shaft_to_thrust",
    "heat_thrust_to_ring",
    "heat_ring_to_main_body",
    "heat_carried_by_oil",
    "journal_eccentricity_ratio",
    "journal_attitude_angle",
    "ring_eccentricity_ratio",
    "ring_attitude_angle",
    "inner_temperature_mean",
    "inner_temperature_max",
    "outer_temperature_mean",
    "outer_temperature_max",
    "ring_bore_temperature_mean",
    "ring_bore_temperature_max",
    "ring_outer_temperature_mean",
    "ring_outer_temperature_max",
    "inner_exit_temperature",
    "outer_exit_temperature",
    "thrust_c_min",
    "thrust_load",
    "thrust_peak_pressure",
)


def test_variables_dims_and_units(case_a_sweep):
    ds = case_a_sweep
    assert ds["speed"].attrs["units"] == "rpm"
    np.testing.assert_allclose(ds["speed_rad_s"], ds["speed"] * 2 * np.pi / 60)
    assert list(ds["bearing"].values) == ["TB", "CB"]
    for name in SCALARS:
        assert ds[name].dims == ("speed", "bearing"), name
        assert np.all(np.isfinite(ds[name].values)), name
    for name in ("K_inner", "C_inner", "K_outer", "C_outer"):
        assert ds[name].dims == ("speed", "bearing", "row", "col")
    assert list(ds["row"].values) == ["x", "y"] == list(ds["col"].values)
    assert ds["inner_pressure_map"].dims == ("speed", "bearing", "theta", "z_inner")
    assert ds["inner_temperature_map"].dims == ("speed", "bearing", "theta", "z_inner")
    assert ds["outer_pressure_map"].dims == ("speed", "bearing", "theta", "z_outer")
    # the ring has theta cells of its own (THDSettings.ring_theta_cells)
    assert ds["ring_temperature"].dims == ("speed", "r", "theta_ring", "z_ring")
    assert ds["ring_bore_temperature_map"].dims == ("speed", "theta_ring", "z_ring")
    assert ds["ring_face_temperature_map"].dims == ("speed", "bearing", "r", "theta_ring")
    assert ds.sizes["theta"] == 180
    assert ds.sizes["theta_ring"] == THDSettings().ring_n_theta
    assert ds["thrust_pressure_map"].dims == ("speed", "bearing", "r_pad", "theta_pad")
    assert ds["energy_balance_residual"].dims == ("speed", "bearing")
    assert ds["balance_residual"].dims == ("speed", "balance")
    assert ds["ring_speed_ratio"].dims == ("speed",)
    for name in ds.data_vars:
        assert "units" in ds[name].attrs, name
    for name in ("converged", "iterations", "residual_temperature", "residual_heat"):
        assert ds[name].dims == ("speed",)


def test_netcdf_round_trip(case_a_sweep, tmp_path):
    path = save_dataset(case_a_sweep, tmp_path / "thd.nc")
    back = open_dataset(path)
    for name in ("inner_temperature_map", "K_inner", "heat_share", "ring_temperature"):
        np.testing.assert_array_equal(back[name].values, case_a_sweep[name].values)
    assert back.attrs["converged"] == 1
