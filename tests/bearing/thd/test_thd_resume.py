"""A resumed THD sweep is bitwise the uninterrupted one; damaged, stale and failed speeds.

Coarse film grids (72 x 12 / 72 x 10) keep each sweep to a few seconds: these tests
are about what the sweep starts each speed from and what it keeps, not about the
grids' accuracy.
"""

from __future__ import annotations

import dataclasses
import shutil

import numpy as np
import pytest
import xarray as xr

import turborotor.bearing.thd.sweep as sweep_module
from turborotor.bearing.film import FilmGrid
from turborotor.bearing.thd import THDSettings, rpm_to_rad_s, thd_sweep
from turborotor.bearing.thd.continuation import (
    continuation_of,
    continuation_variables,
    continued,
    restart_arrays,
)
from turborotor.bearing.thd.layout import build_layout
from turborotor.bearing.thd.operating_point import solve_operating_point
from turborotor.io import DirectoryStore
from turborotor.store import MemoryStore, StaleEntryError

SETTINGS = THDSettings(inner_grid=FilmGrid(72, 12), outer_grid=FilmGrid(72, 10))
RPM = np.array([60e3, 90e3, 120e3, 150e3])
SPEEDS = rpm_to_rad_s(RPM)


class StopSweepError(Exception):
    """Raised by a progress callback to stop a sweep after some speeds."""


def _stop_after(k: int):
    def progress(i, n, speed):
        if i == k:
            raise StopSweepError

    return progress


@pytest.fixture
def solves(monkeypatch) -> list[float]:
    """The speeds (rad/s) the sweep solves, in order."""
    seen: list[float] = []

    def counted(*args, **kwargs):
        seen.append(float(args[3]))
        return solve_operating_point(*args, **kwargs)

    monkeypatch.setattr(sweep_module, "solve_operating_point", counted)
    return seen


@pytest.fixture(scope="module")
def uninterrupted(case_a_inputs) -> xr.Dataset:
    system, oil, conditions = case_a_inputs
    return thd_sweep(system, oil, conditions, SPEEDS, settings=SETTINGS)


@pytest.fixture(scope="module")
def stored(case_a_inputs, tmp_path_factory):
    """A folder store with the whole sweep in it."""
    folder = tmp_path_factory.mktemp("thd_parts")
    system, oil, conditions = case_a_inputs
    thd_sweep(system, oil, conditions, SPEEDS, settings=SETTINGS, store=DirectoryStore(folder))
    return folder


def assert_bitwise(a: xr.Dataset, b: xr.Dataset) -> None:
    """Every variable, coordinate and attribute identical, every array equal bit for bit
    (NaN where NaN), but the measured ``wall_time`` of each solve."""
    a, b = a.drop_vars("wall_time"), b.drop_vars("wall_time")
    xr.testing.assert_identical(a, b)
    assert list(a.variables) == list(b.variables)
    for name in a.variables:
        x, y = a[name].values, b[name].values
        assert x.dtype == y.dtype, name
        assert x.tobytes() == y.tobytes(), name
    assert a.attrs == b.attrs


@pytest.mark.parametrize("k", [1, 2])
def test_interrupted_sweep_resumes_bitwise(case_a_inputs, uninterrupted, tmp_path, solves, k):
    """Stopped after k speeds and run again: each speed solved once, the result
    bitwise that of the sweep that ran through (the start of every speed comes from
    what is stored with the speed before, in both runs)."""
    system, oil, conditions = case_a_inputs
    store = DirectoryStore(tmp_path)
    with pytest.raises(StopSweepError):
        thd_sweep(
            system, oil, conditions, SPEEDS, settings=SETTINGS, store=store, progress=_stop_after(k)
        )
    assert len(store.keys()) == k
    resumed = thd_sweep(system, oil, conditions, SPEEDS, settings=SETTINGS, store=store)
    np.testing.assert_array_equal(solves, SPEEDS)  # k before the stop, the others after
    assert_bitwise(resumed, uninterrupted)
    assert resumed.attrs["converged"] is True
    assert np.all(resumed["status"].values == list(uninterrupted["status"].values))


def test_complete_store_solves_nothing(case_a_inputs, uninterrupted, stored, solves):
    system, oil, conditions = case_a_inputs
    again = thd_sweep(
        system, oil, conditions, SPEEDS, settings=SETTINGS, store=DirectoryStore(stored)
    )
    assert solves == []
    assert_bitwise(again, uninterrupted)


def test_continuation_round_trips_exactly(case_a_inputs):
    """The state rebuilt from the stored arrays holds the same numbers, and of the same
    Python types, as the state it was taken from, and writes back the same arrays."""
    system, oil, conditions = case_a_inputs
    _, state = solve_operating_point(system, oil, conditions, SPEEDS[0], settings=SETTINGS)
    layout = build_layout(system, conditions, SETTINGS)
    flat = continued(state, SPEEDS[0], None)
    rebuilt = continuation_of(restart_arrays(continuation_variables(flat)), layout, SETTINGS)
    again = continued(rebuilt.state, SPEEDS[0], None)
    assert list(again) == list(flat)
    for name, value in flat.items():
        assert np.asarray(value).dtype == np.asarray(again[name]).dtype, name
        assert np.asarray(value).tobytes() == np.asarray(again[name]).tobytes(), name
    for old, new in zip(state.bearings, rebuilt.state.bearings, strict=True):
        for film in ("inner", "outer"):
            a, b = getattr(old, film).solution, getattr(new, film).solution
            assert b.grid == a.grid
            assert b.cavitation is a.cavitation
            np.testing.assert_array_equal(b.state, a.state)
            assert b.factorisation is None  # dropped: a factorisation is not stored
        assert new.thrust.solution.geometry == old.thrust.solution.geometry
        assert new.thrust.solution.friction_torque == old.thrust.solution.friction_torque
    assert rebuilt.state.coupling is None


def _truncate(path):
    data = path.read_bytes()
    path.write_bytes(data[: len(data) - 1000])


def _corrupt(path):
    data = bytearray(path.read_bytes())
    data[len(data) // 2] ^= 0xFF
    path.write_bytes(bytes(data))


def _alter(path):
    with np.load(path, allow_pickle=False) as npz:
        members = {k: npz[k] for k in npz.files}
    floats = next(k for k in members if k.startswith("v") and members[k].dtype.kind == "f")
    members[floats] = members[floats] * (1.0 + 1e-12)
    with open(path, "wb") as f:
        np.savez(f, **members)


@pytest.mark.parametrize("damage", [_truncate, _corrupt, _alter])
def test_damaged_part_is_solved_again(
    case_a_inputs, uninterrupted, stored, tmp_path, solves, damage
):
    """A truncated, corrupted or altered part: a one-line warning naming its file, that
    speed alone solved again (from the part before it) and saved over, the result
    bitwise the uninterrupted one."""
    system, oil, conditions = case_a_inputs
    folder = shutil.copytree(stored, tmp_path / "parts")
    store = DirectoryStore(folder)
    bad = store.file("thd_001_90000rpm")
    damage(bad)
    with pytest.warns(UserWarning, match="solving that speed again") as caught:
        again = thd_sweep(system, oil, conditions, SPEEDS, settings=SETTINGS, store=store)
    messages = [str(w.message) for w in caught if str(bad) in str(w.message)]
    assert len(messages) == 1
    assert "\n" not in messages[0]
    np.testing.assert_array_equal(solves, SPEEDS[1:2])
    assert_bitwise(again, uninterrupted)
    thd_sweep(system, oil, conditions, SPEEDS, settings=SETTINGS, store=store)
    assert len(solves) == 1  # the part saved over is whole again


def test_part_of_other_inputs_is_refused(case_a_inputs, stored, tmp_path, solves):
    """Other inputs, or other speeds before a part (its start depends on them): a
    StaleEntryError in one line naming the file, nothing solved or overwritten."""
    system, oil, conditions = case_a_inputs
    folder = shutil.copytree(stored, tmp_path / "parts")
    store = DirectoryStore(folder)
    stamps = {p: p.stat().st_mtime_ns for p in folder.iterdir()}
    hotter = dataclasses.replace(conditions, supply_temperature=110.0)
    with pytest.raises(StaleEntryError, match="computed from other inputs") as info:
        thd_sweep(system, oil, hotter, SPEEDS, settings=SETTINGS, store=store)
    assert str(store.file("thd_000_60000rpm")) in str(info.value)
    assert "\n" not in str(info.value)
    other_speeds = np.concatenate([SPEEDS[:1], rpm_to_rad_s([75e3]), SPEEDS[2:]])
    with pytest.raises(StaleEntryError, match="thd_002_120000rpm"):
        thd_sweep(system, oil, conditions, other_speeds, settings=SETTINGS, store=store)
    assert solves == [other_speeds[1]]  # the new speed; the one after it is refused
    assert {p: p.stat().st_mtime_ns for p in folder.iterdir() if p in stamps} == stamps


@pytest.mark.parametrize(
    ("k", "turbine_temperature", "error"),
    [(1, 20000.0, "ClearanceClosedError"), (0, 3000.0, "THDError")],
)
def test_failed_speed_is_recorded_and_the_sweep_goes_on(
    case_a_inputs, monkeypatch, k, turbine_temperature, error
):
    """The k-th speed's solve is given a turbine so hot that the shaft closes the inner
    clearance (ClearanceClosedError), or, from a cold start, pushes the first film
    equilibrium out of reach (THDError): that speed is recorded (converged 0, its
    message, NaN results) and the sweep goes on from the last good speed (or cold),
    exactly as a sweep without the failed speed."""
    system, oil, conditions = case_a_inputs
    hot = dataclasses.replace(conditions, turbine_temperature=turbine_temperature)
    speeds = SPEEDS[:3]

    def failing(system, oil, conditions, speed, **kwargs):
        if speed == speeds[k]:
            conditions = hot
        return solve_operating_point(system, oil, conditions, speed, **kwargs)

    monkeypatch.setattr(sweep_module, "solve_operating_point", failing)
    store = MemoryStore()
    ds = thd_sweep(system, oil, conditions, speeds, settings=SETTINGS, store=store)
    np.testing.assert_array_equal(ds["converged"].values, [int(i != k) for i in range(3)])
    assert str(ds["status"].values[k]).startswith(f"failed: {error}: ")
    assert ds.attrs["converged"] is False
    assert f"1 of 3 speeds failed (rpm: {RPM[k]:.0f})" in ds.attrs["status"]
    assert np.all(np.isnan(ds["inner_temperature_max"].values[k]))
    assert int(ds["iterations"].values[k]) == 0
    good = [i for i in range(3) if i != k]
    assert np.all(np.isfinite(ds["inner_temperature_max"].values[good]))
    without = thd_sweep(system, oil, conditions, speeds[good], settings=SETTINGS)
    for name in without.data_vars:
        if name not in ("wall_time", "status"):  # status: wider strings with the failure's
            assert ds[name].values[good].tobytes() == without[name].values.tobytes(), name
    assert list(ds["status"].values[good]) == list(without["status"].values)
    again = thd_sweep(system, oil, conditions, speeds, settings=SETTINGS, store=store)
    assert store.saves == 3  # the failed speed was stored too: nothing solved again
    assert_bitwise(again, ds)


@pytest.mark.slow
def test_case_a_sweep_resumes_bitwise(case_a_inputs, case_a_sweep, tmp_path):
    """Case A's 15 speeds at the default grids, stopped after 8 and run again: bitwise
    the sweep without a store (8 s here, with the 15-speed fixture)."""
    from turborotor.bearing.thd import CASE_A_SPEEDS_RPM

    system, oil, conditions = case_a_inputs
    speeds = rpm_to_rad_s(CASE_A_SPEEDS_RPM)
    store = DirectoryStore(tmp_path)
    with pytest.raises(StopSweepError):
        thd_sweep(system, oil, conditions, speeds, store=store, progress=_stop_after(8))
    resumed = thd_sweep(system, oil, conditions, speeds, store=store)
    assert_bitwise(resumed, case_a_sweep)
