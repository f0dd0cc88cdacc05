"""The stepped run-up: resume from a store bit for bit, statistics, refusals."""

import dataclasses
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from turborotor.io import parse_model
from turborotor.nonlinear.runup import run_up
from turborotor.nonlinear.spectra import runup_spectra
from turborotor.store import MemoryStore

ROOT = Path(__file__).parents[2]

SHORT = """
[analysis.transient]
speeds = ["60 krpm", "120 krpm", "180 krpm"]
duration = "0.02 s"
window = "0.01 s"
"""


def _without_transient(text: str) -> str:
    """The shipped example less its own [analysis.transient] section (the last one)."""
    return text[: text.index("\n[analysis.transient]")]


class _StopError(Exception):
    pass


@pytest.fixture(scope="module")
def short_model():
    text = _without_transient((ROOT / "examples" / "tc_sfrb.toml").read_text()) + SHORT
    return parse_model(text, path="tc_short.toml")


def _measured(ds: xr.Dataset) -> xr.Dataset:
    # wall times are measurements of this run, not results
    return ds.drop_vars(["wall_time", "integrate_time"])


def test_an_interrupted_run_up_resumes_bit_for_bit(short_model, held_thd):
    thd = held_thd(short_model, [30e3, 240e3])
    whole = run_up(short_model, thd, workers=1)
    store = MemoryStore()

    def stop_after_one(done, total, note=""):
        if done == 1 and note:
            raise _StopError

    with pytest.raises(_StopError):
        run_up(short_model, thd, store=store, progress=stop_after_one, workers=1)
    assert len(store.keys()) == 1
    calls = []
    resumed = run_up(short_model, thd, store=store, workers=1, progress=lambda *a: calls.append(a))
    assert calls[0][:2] == (1, 3)  # one speed found in the store
    assert store.saves == 3
    xr.testing.assert_identical(_measured(resumed), _measured(whole))
    again = run_up(short_model, thd, store=store, workers=1)
    xr.testing.assert_identical(again, resumed)  # all from the store, timings included


def test_the_result_records_speeds_statistics_and_equilibria(short_model, held_thd):
    ds = run_up(short_model, held_thd(short_model, [30e3, 240e3]), workers=1)
    np.testing.assert_array_equal(ds["speed"].values, [60000.0, 120000.0, 180000.0])
    assert ds.sizes["time"] == short_model.analysis.transient.samples_kept
    assert list(ds["direction"].values) == ["x", "y"]
    assert set(ds["body"].values) == {"rotor", "ring"}
    assert np.all(ds["integrator_ok"].values == 1)
    assert np.all(ds["equilibrium_converged"].values == 1)
    assert np.all(ds["steps"].values > 0)
    # every film keeps a film: 0 < h_min < c
    assert np.all((ds["min_film"] > 0) & (ds["min_film"] < ds["clearance"]))
    sp = runup_spectra(ds)
    assert np.all(np.isfinite(sp["amp_1x"].values))
    # 1X at the shaft frequency
    f1x = sp["freq_1x"].values
    shaft = np.broadcast_to(sp["shaft_frequency"].values[:, None, None], f1x.shape)
    # the tone estimator's frequency error is a few 1e-3 bin (docs/design/signal.md)
    np.testing.assert_allclose(f1x, shaft, rtol=1e-3)
    # the deflected shape at the SSV frequency: at its reference node it is that
    # node's SSV component (phase zero); a speed without SSV there has no shape. The
    # shape fits the SSV tone jointly with the 1X tone, the components estimate each
    # peak alone: their leakage corrections differ (measured 2.3e-6), hence 1e-4

    ref = sp.attrs["ssv_shape_reference"]
    node = [f"{b}:{s}" for b, s in zip(sp["body"].values, sp["station"].values, strict=True)].index(
        ref
    )
    at_ref = sp.isel(node=node).sel(direction="y")
    has = at_ref["has_ssv"].values.astype(bool)
    np.testing.assert_allclose(
        at_ref["ssv_shape_amplitude"].values[has], at_ref["amp_ssv"].values[has], rtol=1e-4
    )
    np.testing.assert_allclose(at_ref["ssv_shape_phase"].values[has], 0.0, atol=1e-9)
    assert np.all(np.isnan(at_ref["ssv_shape_amplitude"].values[~has]))


def test_a_failed_speed_keeps_the_others_and_its_films_before_the_failure(short_model, held_thd):
    # A failed integration leaves NaN samples from the failure on (runup.py). The
    # spectra must still be computed: the failed speeds' spectra NaN, their films
    # from the samples before the failure, and the speeds said to have failed.
    ds = run_up(short_model, held_thd(short_model, [30e3, 240e3]), workers=1)
    good = runup_spectra(ds)
    failed = ds.copy(deep=True)
    half = ds.sizes["time"] // 2
    for name in ("displacement", "eccentricity_ratio"):
        values = failed[name].values
        values[1, half:] = np.nan  # failed within the window
        values[2] = np.nan  # failed before it
    failed["integrator_ok"].values[1:] = 0
    sp = runup_spectra(failed)
    np.testing.assert_array_equal(sp["integrator_ok"].values, [1, 0, 0])
    assert (sp.attrs["failed_speeds"], good.attrs["failed_speeds"]) == (2, 0)
    xr.testing.assert_identical(
        sp.isel(speed=0).drop_attrs(deep=False), good.isel(speed=0).drop_attrs(deep=False)
    )
    assert np.all(np.isnan(sp["total_motion"].values[1:]))
    assert np.all(np.isnan(sp["amp_1x"].values[1:]))
    # the speed that failed in the window: its films over the samples it kept
    eps = ds["eccentricity_ratio"].isel(speed=1, time=slice(None, half)).max("time")
    expected = ds["clearance"].isel(speed=1) * (1.0 - eps)
    np.testing.assert_allclose(sp["min_film"].isel(speed=1), expected, rtol=1e-12)
    # the speed that kept no sample: no film seen, no rub claimed
    assert np.all(np.isnan(sp["min_film"].values[2]))
    assert not np.any(sp["rub"].values[2])


@pytest.mark.slow
def test_parallel_speeds_give_the_serial_numbers(short_model, held_thd):
    thd = held_thd(short_model, [30e3, 240e3])
    serial = run_up(short_model, thd, workers=1)
    parallel = run_up(short_model, thd, workers=2)
    xr.testing.assert_identical(_measured(parallel), _measured(serial))


def test_speeds_outside_the_thd_result_are_refused(short_model, held_thd):
    with pytest.raises(ValueError, match="outside the THD result"):
        run_up(short_model, held_thd(short_model, [90e3, 240e3]), workers=1)


@pytest.mark.slow
def test_chained_start_runs_from_the_speed_before(short_model, held_thd):
    settings = dataclasses.replace(
        short_model.analysis.transient, start=type(short_model.analysis.transient.start)("previous")
    )
    ds = run_up(short_model, held_thd(short_model, [30e3, 240e3]), settings, workers=1)
    assert np.all(ds["integrator_ok"].values == 1)
    assert ds.attrs["start"] == "previous"
