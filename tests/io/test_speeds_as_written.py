"""The model file's speeds, read in rad/s, come back as the rpm the file wrote."""

from pathlib import Path

import numpy as np
import pytest

from turborotor.io import parse_model
from turborotor.units import rad_s_to_rpm

TEXT = (Path(__file__).parents[2] / "examples" / "simple_rotor.toml").read_text()


def test_simple_rotor_speeds_come_back_as_written():
    model = parse_model(TEXT)
    analysis = model.analysis
    # speeds = { start = "20 krpm", stop = "220 krpm", count = 21 }
    assert np.array_equal(rad_s_to_rpm(analysis.campbell.speeds), np.arange(20e3, 221e3, 10e3))
    assert rad_s_to_rpm(analysis.campbell.shape_speed) == 100e3
    assert rad_s_to_rpm(analysis.unbalance.deflected_shape_speeds[1]) == 140e3
    assert rad_s_to_rpm(analysis.balance.speed) == 220e3
    # speed_unit = "krpm", speed = [20, 60, 100, 140, 180, 220]
    tables = {c.name: c.coefficients for c in model.system.connections}
    column = rad_s_to_rpm(tables["CB inner"].speeds)
    assert column.tolist() == [20e3, 60e3, 100e3, 140e3, 180e3, 220e3]


@pytest.mark.parametrize(
    ("written", "rpm"),
    [
        ('["12.5 krpm", "30 krpm", "123456 rpm"]', [12.5e3, 30e3, 123456.0]),
        ('{ values = [12.5, 30, 123.456], unit = "krpm" }', [12.5e3, 30e3, 123456.0]),
        ('["500 Hz", "1 kHz"]', [30e3, 60e3]),
    ],
)
def test_analysis_speed_lists_come_back_as_written(written, rpm):
    old = 'speeds = { start = "20 krpm", stop = "220 krpm", count = 21 }'
    model = parse_model(TEXT.replace(old, f"speeds = {written}"))
    assert rad_s_to_rpm(model.analysis.campbell.speeds).tolist() == rpm
