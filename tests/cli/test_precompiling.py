"""THD and run-up kernels compiled in a forked process beside the THD."""

import sys
from pathlib import Path

import pytest

from turborotor.bearing.thd import precompile as thd_precompile
from turborotor.cli.precompiling import Precompiling
from turborotor.io import load_model
from turborotor.nonlinear import precompile

ROOT = Path(__file__).parents[2]

pytestmark = pytest.mark.skipif(not sys.platform.startswith("linux"), reason="forks on Linux")


@pytest.fixture(scope="module")
def model():
    return load_model(ROOT / "examples" / "tc_sfrb.toml")


def test_the_kernels_compile_into_the_cache_in_a_process_of_their_own(model, monkeypatch):
    monkeypatch.setattr(precompile, "runup_kernels_cached", lambda: False)  # as if cold
    monkeypatch.setattr(thd_precompile, "thd_kernels_cached", lambda: False)
    with Precompiling(model, ["free_free", "thd", "campbell", "transient"]) as compiling:
        assert compiling.started
        compiling.wait()
    # the run-up of a few milliseconds ran to its end in the forked process ...
    assert compiling.status == 0
    monkeypatch.undo()
    # ... and left the integrator's step loop, the thrust pads' solve and the film
    # energy's assembly in numba's cache for the real run-up and the THD
    assert precompile.runup_kernels_cached()
    assert thd_precompile.thd_kernels_cached()


def test_a_thd_without_a_run_up_has_its_kernels_compiled(model, monkeypatch):
    monkeypatch.setattr(thd_precompile, "thd_kernels_cached", lambda: False)
    with Precompiling(model, ["free_free", "thd", "campbell"]) as compiling:
        assert compiling.started
        compiling.wait()
    # the thrust pads and the films' energy solved once at the first speed, to the end,
    # in the forked process
    assert compiling.status == 0


@pytest.mark.parametrize(
    "stages",
    [["thd", "campbell"], ["campbell", "transient", "spectra"]],
    ids=["no run-up, THD kernels cached", "no THD to run beside"],
)
def test_nothing_is_forked_where_nothing_is_gained(model, monkeypatch, stages):
    monkeypatch.setattr(precompile, "runup_kernels_cached", lambda: False)
    monkeypatch.setattr(thd_precompile, "thd_kernels_cached", lambda: True)
    with Precompiling(model, stages) as compiling:
        assert not compiling.started


def test_nothing_is_forked_where_the_cache_holds_the_kernels(model, monkeypatch):
    monkeypatch.setattr(precompile, "runup_kernels_cached", lambda: True)
    monkeypatch.setattr(thd_precompile, "thd_kernels_cached", lambda: True)
    with Precompiling(model, ["thd", "transient"]) as compiling:
        assert not compiling.started
