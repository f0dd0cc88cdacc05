"""Speed sweeps: kept per speed in a store as they finish, resumed bitwise from it."""

from __future__ import annotations

import os

import numpy as np
import pytest
import xarray as xr

from turborotor.bearing.thd import rpm_to_rad_s, thd_sweep
from turborotor.bearing.thd.sweep import JOIN, _stacked
from turborotor.io import DirectoryStore

RPM = np.array([60e3, 120e3, 180e3])


class StopSweepError(Exception):
    """Raised by a progress callback to stop a sweep."""


def _stop_after_first(i, n, speed):
    if i == 1:
        raise StopSweepError


def test_store_and_resume(case_a_inputs, tmp_path):
    """At the default grids: stopped after the first speed and run again, the sweep
    solves the two others, keeps one file per speed and gives bitwise the result of
    a sweep without a store (every start comes from what is stored with the speed
    before; test_thd_resume.py has the damaged, stale and failed cases)."""
    system, oil, conditions = case_a_inputs
    calls: list[tuple[int, int, float]] = []
    first = thd_sweep(
        system, oil, conditions, rpm_to_rad_s(RPM), progress=lambda *c: calls.append(c)
    )
    assert [c[:2] for c in calls] == [(1, 3), (2, 3), (3, 3)]
    np.testing.assert_allclose([c[2] for c in calls], rpm_to_rad_s(RPM))
    store = DirectoryStore(tmp_path)
    with pytest.raises(StopSweepError):
        thd_sweep(
            system, oil, conditions, rpm_to_rad_s(RPM), store=store, progress=_stop_after_first
        )
    stamp = os.stat(store.file("thd_000_60000rpm")).st_mtime_ns
    again = thd_sweep(system, oil, conditions, rpm_to_rad_s(RPM), store=store)
    assert os.stat(store.file("thd_000_60000rpm")).st_mtime_ns == stamp
    assert sorted(f.name for f in tmp_path.iterdir()) == [
        "thd_000_60000rpm.npz",
        "thd_001_120000rpm.npz",
        "thd_002_180000rpm.npz",
    ]
    assert again.attrs["converged"] is True
    np.testing.assert_array_equal(again["speed"].values, RPM)
    xr.testing.assert_identical(again.drop_vars("wall_time"), first.drop_vars("wall_time"))
    for name in first.data_vars:
        assert again[name].values.tobytes() == first[name].values.tobytes() or (
            name == "wall_time"
        ), name


def test_a_folder_is_not_a_store(case_a_inputs, tmp_path):
    system, oil, conditions = case_a_inputs
    with pytest.raises(TypeError, match="DirectoryStore"):
        thd_sweep(system, oil, conditions, rpm_to_rad_s(RPM[:1]), store=tmp_path)


@pytest.mark.parametrize("speeds", [[], [100.0, 100.0], [-5.0]])
def test_bad_speeds(case_a_inputs, speeds):
    system, oil, conditions = case_a_inputs
    with pytest.raises(ValueError, match="speeds"):
        thd_sweep(system, oil, conditions, speeds)


def test_speeds_are_joined_as_xarray_joins_them(case_a_sweep):
    """The sweep joins its speeds' Datasets with numpy (sweep._stacked); the result is
    identical to xr.concat's (every variable along speed, the rest the first's)."""
    parts = [case_a_sweep.isel(speed=[i]) for i in (0, 5, 14)]
    xr.testing.assert_identical(_stacked(parts), xr.concat(parts, **JOIN))
    # a variable without the speed dim: xr.concat itself, which stacks it along speed
    odd = [p.assign(extra=("bearing", [1.0, 2.0])) for p in parts]
    joined = _stacked(odd)
    assert joined["extra"].dims == ("speed", "bearing")
    xr.testing.assert_identical(joined, xr.concat(odd, **JOIN))
