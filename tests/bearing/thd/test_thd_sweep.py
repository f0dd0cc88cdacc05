"""Speed sweeps: written per speed as they finish, resumed from what is on disk."""

from __future__ import annotations

import dataclasses
import os

import numpy as np
import pytest
import xarray as xr

from turborotor.bearing.thd import rpm_to_rad_s, thd_sweep
from turborotor.bearing.thd.sweep import JOIN, _stacked

RPM = np.array([60e3, 120e3, 180e3])


def test_store_and_resume(case_a_inputs, tmp_path):
    """Delete one finished speed: the rerun solves only that one and the result is the same.

    The rerun starts the missing speed from the file of the one before (temperatures,
    no film solutions), the first run from the state itself: both meet the same
    fixed point to the iteration tolerance (0.02 K, 1e-4 relative, see
    test_thd_convergence), asserted as 0.1 K and 1e-3.
    """
    system, oil, conditions = case_a_inputs
    calls: list[tuple[int, int, float]] = []
    first = thd_sweep(
        system,
        oil,
        conditions,
        rpm_to_rad_s(RPM),
        store=tmp_path,
        progress=lambda i, n, w: calls.append((i, n, w)),
    )
    assert [c[:2] for c in calls] == [(1, 3), (2, 3), (3, 3)]
    np.testing.assert_allclose([c[2] for c in calls], rpm_to_rad_s(RPM))
    files = sorted(tmp_path.glob("thd_*.nc"))
    assert [f.name for f in files] == [
        "thd_000_60000rpm.nc",
        "thd_001_120000rpm.nc",
        "thd_002_180000rpm.nc",
    ]
    stamps = {f.name: os.stat(f).st_mtime_ns for f in files}
    files[1].unlink()
    again = thd_sweep(system, oil, conditions, rpm_to_rad_s(RPM), store=tmp_path)
    assert os.stat(files[0]).st_mtime_ns == stamps[files[0].name]
    assert os.stat(files[2]).st_mtime_ns == stamps[files[2].name]
    assert files[1].exists()
    assert again.attrs["converged"] is True
    np.testing.assert_array_equal(again["speed"].values, RPM)
    np.testing.assert_allclose(
        again["inner_temperature_max"], first["inner_temperature_max"], atol=0.1
    )
    np.testing.assert_allclose(again["drag_power_inner"], first["drag_power_inner"], rtol=1e-3)
    assert not list(tmp_path.glob("*.partial"))


def test_store_of_other_inputs_is_refused(case_a_inputs, tmp_path):
    system, oil, conditions = case_a_inputs
    thd_sweep(system, oil, conditions, rpm_to_rad_s(RPM[:1]), store=tmp_path)
    hotter = dataclasses.replace(conditions, supply_temperature=110.0)
    with pytest.raises(ValueError, match="computed from other inputs"):
        thd_sweep(system, oil, hotter, rpm_to_rad_s(RPM[:1]), store=tmp_path)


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
