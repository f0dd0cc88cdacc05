"""Thrust load law of Case A (spec 05): W/(A_pad N_pad) ~ Omega^2, 0.5 MPa at 240 krpm."""

from __future__ import annotations

import numpy as np
import pytest

from turborotor.bearing.thrust import thrust_load


def test_reference_point_and_square_law(case_a, omega_240):
    speeds = omega_240 * np.array([0.125, 0.5, 1.0])
    loads = thrust_load(
        speeds,
        reference_speed=omega_240,
        reference_specific_load=0.5e6,
        pad_area=case_a.pad_area,
        n_pads=4,
    )
    # 0.5 MPa x 4 x 12.7 mm^2 = 25.4 N; the computed pad area matches 12.7 mm^2 to 0.4 %
    assert loads[-1] == pytest.approx(25.4, rel=0.004)
    np.testing.assert_allclose(loads / loads[-1], [1 / 64, 1 / 4, 1.0], rtol=1e-15)
    assert isinstance(
        thrust_load(
            omega_240,
            reference_speed=omega_240,
            reference_specific_load=1.0,
            pad_area=1.0,
            n_pads=1,
        ),
        float,
    )


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"reference_speed": 0.0}, "reference_speed"),
        ({"pad_area": -1.0}, "pad_area"),
        ({"n_pads": 0}, "n_pads"),
        ({"speed": -1.0}, "speed"),
    ],
)
def test_bad_input(kwargs, message):
    args = {
        "speed": 100.0,
        "reference_speed": 100.0,
        "reference_specific_load": 1.0,
        "pad_area": 1.0,
        "n_pads": 1,
        **kwargs,
    }
    speed = args.pop("speed")
    with pytest.raises(ValueError, match=message):
        thrust_load(speed, **args)
