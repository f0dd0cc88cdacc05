"""Shared inputs of the thrust pad tests: Case A of spec page 05."""

from __future__ import annotations

import math
from collections.abc import Callable

import pytest

from turborotor.bearing.thrust import ThrustPadGeometry


@pytest.fixture(scope="session")
def case_a_fields() -> dict:
    """Case A, spec page 05: ring bore and outer radii, 70 deg pads, taper to 0.78 of the arc."""
    return {
        "n_pads": 4,
        "inner_radius": 6.015e-3 / 2,
        "outer_radius": 10.920e-3 / 2,
        "pad_arc": math.radians(70.0),
        "taper_fraction": 0.78,
    }


@pytest.fixture(scope="session")
def case_a(case_a_fields) -> ThrustPadGeometry:
    """Case A thrust face, taper from the published angle 0.57 deg."""
    return ThrustPadGeometry(**case_a_fields, taper_angle=math.radians(0.57))


@pytest.fixture(scope="session")
def omega_240() -> float:
    """240 krpm in rad/s."""
    return 240e3 * 2.0 * math.pi / 60.0


@pytest.fixture(scope="session")
def case_a_viscosity() -> Callable[[float], float]:
    """10W30 of Case A: 6.39 cP at 120 degC, a = 0.03 1/degC (spec page 05), Pa s."""
    return lambda temperature: 6.39e-3 * math.exp(-0.03 * (temperature - 120.0))
