"""Shared inputs of the THD tests: Case A (spec page 05) and its 30-240 krpm sweep."""

from __future__ import annotations

import pytest
import xarray as xr

from turborotor.bearing.lubricant import Lubricant
from turborotor.bearing.thd import CASE_A_SPEEDS_RPM, case_a, rpm_to_rad_s, thd_sweep
from turborotor.model.bearing import BearingSystem, OperatingConditions


@pytest.fixture(scope="session")
def case_a_inputs() -> tuple[BearingSystem, Lubricant, OperatingConditions]:
    """The Case A bearing system, SAE 10W30 (a = 0.03 1/degC) and operating conditions."""
    return case_a()


@pytest.fixture(scope="session")
def case_a_sweep(case_a_inputs) -> xr.Dataset:
    """Case A at the source's 15 speeds, 30 to 240 krpm, default settings (about 5 s)."""
    system, oil, conditions = case_a_inputs
    return thd_sweep(system, oil, conditions, rpm_to_rad_s(CASE_A_SPEEDS_RPM))
