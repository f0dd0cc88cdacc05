"""The run-up's kernels compiled in a forked process while the THD runs."""

import sys
from pathlib import Path

import pytest

from turborotor.cli.precompiling import RunupPrecompiling
from turborotor.io import load_model
from turborotor.nonlinear import precompile

ROOT = Path(__file__).parents[2]

pytestmark = pytest.mark.skipif(not sys.platform.startswith("linux"), reason="forks on Linux")


@pytest.fixture(scope="module")
def model():
    return load_model(ROOT / "examples" / "tc_sfrb.toml")


def test_the_kernels_compile_into_the_cache_in_a_process_of_their_own(model, monkeypatch):
    monkeypatch.setattr(precompile, "runup_kernels_cached", lambda: False)  # as if cold
    with RunupPrecompiling(model, ["free_free", "thd", "campbell", "transient"]) as compiling:
        assert compiling.started
        compiling.wait()
    # the run-up of a few milliseconds ran to its end in the forked process ...
    assert compiling.status == 0
    monkeypatch.undo()
    # ... and left the integrator's step loop in numba's cache for the real run-up
    assert precompile.runup_kernels_cached()


@pytest.mark.parametrize(
    "stages",
    [["thd", "campbell"], ["campbell", "transient", "spectra"]],
    ids=["no run-up", "no THD to run beside"],
)
def test_nothing_is_forked_where_nothing_is_gained(model, monkeypatch, stages):
    monkeypatch.setattr(precompile, "runup_kernels_cached", lambda: False)
    with RunupPrecompiling(model, stages) as compiling:
        assert not compiling.started


def test_nothing_is_forked_where_the_cache_holds_the_kernels(model, monkeypatch):
    monkeypatch.setattr(precompile, "runup_kernels_cached", lambda: True)
    with RunupPrecompiling(model, ["thd", "transient"]) as compiling:
        assert not compiling.started
