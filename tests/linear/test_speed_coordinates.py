"""Speed coordinates of the linear results: the rpm the model file wrote, exactly."""

from pathlib import Path

import numpy as np
import pytest

from turborotor.io import load_model
from turborotor.linear import campbell, unbalance_response
from turborotor.rotor import assemble
from turborotor.units import rpm_to_rad_s

SIMPLE = Path(__file__).parents[2] / "examples" / "simple_rotor.toml"


@pytest.fixture(scope="module")
def simple():
    return load_model(SIMPLE)


def test_campbell_speeds_are_the_file_rpm(simple):
    # the file: speeds = { start = "20 krpm", stop = "220 krpm", count = 21 }
    settings = simple.analysis.campbell
    ds = campbell(assemble(simple.system), settings.speeds, n_modes=4)
    assert np.array_equal(ds["speed"].values, np.arange(20e3, 221e3, 10e3))
    assert ds["speed"].attrs["units"] == "rpm"
    assert np.array_equal(ds["speed_rad_s"].values, settings.speeds)
    # mode_shape_speed = "100 krpm", and the film table's column in krpm
    at = ds.sel(speed=100_000)
    assert float(at["speed_rad_s"]) == settings.shape_speed
    column = [20_000, 60_000, 100_000, 140_000, 180_000, 220_000]
    assert ds.sel(speed=column).sizes["speed"] == len(column)


def test_unbalance_speeds_are_the_file_rpm(simple):
    # the file: speeds = { start = "20 krpm", stop = "220 krpm", count = 101 },
    # deflected_shape_speeds = ["60 krpm", "140 krpm", "220 krpm"]
    settings = simple.analysis.unbalance
    ds = unbalance_response(assemble(simple.system), settings.speeds)
    assert np.array_equal(ds["speed"].values, np.arange(20e3, 221e3, 2e3))
    for rpm, rad_s in zip((60_000, 140_000, 220_000), settings.deflected_shape_speeds, strict=True):
        assert float(ds.sel(speed=rpm)["speed_rad_s"]) == pytest.approx(rad_s, rel=1e-15)


@pytest.mark.parametrize("rpm", [12_345.678, 30_000.0, 99_999.0, 240_000.0])
def test_speeds_given_in_rad_s_come_back_as_their_rpm(simple, rpm):
    ds = unbalance_response(assemble(simple.system), rpm_to_rad_s(np.array([0.0, rpm])))
    assert ds["speed"].values.tolist() == [0.0, rpm]
