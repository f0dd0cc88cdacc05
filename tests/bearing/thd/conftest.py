"""Shared inputs of the THD tests: Case A (spec page 05) and its 30-240 krpm sweep."""

from __future__ import annotations

import numpy as np
import pytest
import xarray as xr

from turborotor.bearing.thd import CASE_A_SPEEDS_RPM, case_a, rpm_to_rad_s, thd_sweep
from turborotor.model.bearing import BearingSystem, OperatingConditions
from turborotor.model.lubricant import Lubricant


@pytest.fixture(scope="session")
def case_a_inputs() -> tuple[BearingSystem, Lubricant, OperatingConditions]:
    """The Case A bearing system, SAE 10W30 (a = 0.03 1/degC) and operating conditions."""
    return case_a()


@pytest.fixture(scope="session")
def case_a_sweep(case_a_inputs) -> xr.Dataset:
    """Case A at the source's 15 speeds, 30 to 240 krpm, default settings (about 5 s)."""
    system, oil, conditions = case_a_inputs
    return thd_sweep(system, oil, conditions, rpm_to_rad_s(CASE_A_SPEEDS_RPM))


@pytest.fixture
def check_ring_film_heat():
    """``check(ds, state, layout, settings)``: the heat into the ring under each film is
    what the film gives it, to the iteration's heat tolerance (``settings.heat_tol`` of
    the total energy flow), and each is a heat flow worth checking (above 100 times
    that). The films report the heat into their walls: the ring is wall 2 of the inner
    film and wall 1 of the outer film."""

    def check(ds, state, layout, settings):
        total = float(ds["total_energy_flow"].sum())
        ring = state.ring
        for b, bs in zip(layout.bearings, state.bearings, strict=True):
            for film, given, heat in (
                (b.inner, -float(bs.inner.energy.total_heat_wall_2), ring.bore_heat),
                (b.outer, -float(bs.outer.energy.total_heat_wall_1), ring.outer_heat),
            ):
                taken = float(np.sum(heat[:, film.cells]))
                assert abs(taken - given) <= settings.heat_tol * total, (film.label, taken, given)
                assert abs(given) > 100 * settings.heat_tol * total

    return check
