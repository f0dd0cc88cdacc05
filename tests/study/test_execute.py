"""A study on Dask: killed and resumed, or on another cluster, it gives the same results.

The study is tiny (linear stages on the model file's film tables, a dozen speeds)
so that the checks run in the suite; what they check does not depend on the
stages: each case is computed once, in a single-threaded worker process, saved
by the program as it finishes, and found again on a rerun.
"""

import contextlib
import dataclasses
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
from click.testing import CliRunner

from turborotor.cli.main import main
from turborotor.io.store import DirectoryStore, read_entry
from turborotor.store import StaleEntryError
from turborotor.study import Study, journal, load_study, open_study, run_study

ROOT = Path(__file__).parents[2]
SRC = ROOT / "src"

TINY = f"""name = "tiny"
base = "{ROOT / "examples" / "tc_sfrb.toml"}"
stages = ["campbell", "unbalance"]

[common]
"analysis.campbell.speeds" = {{ start = "30 krpm", stop = "240 krpm", count = 12 }}
"analysis.unbalance.speeds" = {{ start = "30 krpm", stop = "240 krpm", count = 12 }}

[[sweeps]]
name = "neck"
fields = ["rotor.segments[8].outer_diameter"]
values = ["3.5 mm", "3.7 mm", "4.0 mm", "4.2 mm"]

[[variants]]
name = "heavy_nose"
"rotor.imbalances[0].amount" = "0.030 g*mm"
"""


def _env() -> dict:
    return {**os.environ, "PYTHONPATH": os.pathsep.join([str(SRC), os.environ.get(
        "PYTHONPATH", "")])}  # fmt: skip


@pytest.fixture(scope="module")
def study_file(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("study") / "tiny.toml"
    path.write_text(TINY)
    return path


@pytest.fixture(scope="module")
def reference(study_file, tmp_path_factory) -> Path:
    """The study run through on the default local cluster (two worker processes)."""
    out = tmp_path_factory.mktemp("reference")
    run = run_study(load_study(study_file), out, workers=2, progress=False)
    assert sorted(run.ran) == sorted(c.name for c in load_study(study_file).cases)
    return out


def _assert_same(a: Path, b: Path) -> None:
    """Every saved entry and study.nc identical, every array bit for bit."""
    keys = DirectoryStore(a / "cases").keys()
    assert keys == DirectoryStore(b / "cases").keys()
    for key in keys:
        ds_a, _, fp_a = read_entry(DirectoryStore(a / "cases").file(key))
        ds_b, _, fp_b = read_entry(DirectoryStore(b / "cases").file(key))
        assert fp_a == fp_b
        xr.testing.assert_identical(ds_a, ds_b)
        for name in ds_a.variables:
            assert ds_a[name].values.tobytes() == ds_b[name].values.tobytes(), (key, name)
    with (
        xr.open_dataset(a / "study.nc", engine="h5netcdf") as sa,
        xr.open_dataset(b / "study.nc", engine="h5netcdf") as sb,
    ):
        # "history" records when each file was written (CF): not a result
        a_ds, b_ds = sa.load(), sb.load()
        assert a_ds.attrs.pop("history").endswith(b_ds.attrs.pop("history")[20:])
        xr.testing.assert_identical(a_ds, b_ds)


def _finished_once(out: Path, cases: list[str]) -> None:
    finished = [e["case"] for e in journal(out) if e["event"] == "finished"]
    assert sorted(finished) == sorted(cases)  # every case finished, none twice


def _done(out: Path) -> list[str]:
    keys = DirectoryStore(out / "cases").keys()
    return [k.removesuffix(".case") for k in keys if k.endswith(".case")]


def test_study_nc_holds_the_variants_with_their_changed_fields(reference, study_file):
    with open_study(reference) as ds:  # lazily
        assert list(ds["variant"].values) == [c.name for c in load_study(study_file).cases]
        neck = ds["field__rotor.segments.8.outer_diameter"]
        assert neck.attrs["units"] == "mm"
        np.testing.assert_allclose(neck.values, [3.8573, 3.5, 3.7, 4.0, 4.2, 3.8573])
        assert set(ds["status"].values) == {"ok"}
        # heavier compressor-nose imbalance: the response is linear in it; the nose
        # amplitude grows, though by less than the 2x of that one imbalance
        change = ds["summary_change"].sel(variant="heavy_nose", metric="unbalance_amplitude_max")
        assert 0 < float(change) < 100
        # the same rotor frequencies: imbalance does not enter the Campbell diagram
        freq = ds["forward_frequency"]
        np.testing.assert_array_equal(freq.sel(variant="heavy_nose"), freq.sel(variant="base"))
        from turborotor.plots.study import study_figures

        figures = study_figures(ds.load())
    assert set(figures) == {"study_modes", "study_unbalance", "study_changes"}


def test_killed_program_resumes_bitwise_with_no_case_run_twice(reference, study_file, tmp_path):
    out = tmp_path / "killed"
    command = [sys.executable, "-m", "turborotor.cli.main", "study", str(study_file),
               "--out", str(out), "--workers", "1"]  # fmt: skip
    proc = subprocess.Popen(command, env=_env(), start_new_session=True,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)  # fmt: skip
    deadline = time.monotonic() + 600
    try:
        while len(_done(out)) < 2 and proc.poll() is None and time.monotonic() < deadline:
            time.sleep(0.1)
    finally:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(proc.pid, signal.SIGKILL)  # the program and its worker processes
        proc.wait()
    before = {k: (out / "cases" / f"{k}.case.npz").stat().st_mtime_ns for k in _done(out)}
    cases = [c.name for c in load_study(study_file).cases]
    assert 2 <= len(before) < len(cases), "the kill came too late to interrupt the study"
    resumed = run_study(load_study(study_file), out, workers=2, progress=False)
    assert sorted(resumed.found) == sorted(before)
    assert sorted(resumed.ran) == sorted(set(cases) - set(before))
    after = {k: (out / "cases" / f"{k}.case.npz").stat().st_mtime_ns for k in before}
    assert after == before  # saved cases were not written again
    _finished_once(out, cases)
    _assert_same(reference, out)


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture
def loopback_cluster():
    """A scheduler and two nanny-watched worker processes on 127.0.0.1."""
    from distributed import Client

    address = f"tcp://127.0.0.1:{_free_port()}"
    started = [
        subprocess.Popen([sys.executable, "-m", "distributed.cli.dask_scheduler", "--host",
                          "127.0.0.1", "--port", address.rsplit(":", 1)[1], "--no-dashboard"],
                         env=_env(), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL),
    ]  # fmt: skip
    try:
        started.append(
            subprocess.Popen([sys.executable, "-m", "distributed.cli.dask_worker", address,
                              "--nworkers", "2", "--nthreads", "1", "--host", "127.0.0.1",
                              "--no-dashboard"],
                             env=_env(), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        )  # fmt: skip
        with Client(address, timeout=120) as client:
            client.wait_for_workers(2, timeout=300)
        yield address
    finally:
        for p in reversed(started):
            p.terminate()
        for p in started:
            try:
                p.wait(30)
            except subprocess.TimeoutExpired:
                p.kill()


def test_explicit_cluster_with_a_killed_worker_gives_the_same_results(
    reference, study_file, tmp_path, loopback_cluster
):
    from distributed import Client

    with Client(loopback_cluster) as client:
        pids = list(client.run(os.getpid).values())
    killed = []

    def kill_a_worker(outcome) -> None:
        if not killed:
            busy = [p for p in pids if not outcome.worker.endswith(f":{p}")]
            os.kill(busy[0], signal.SIGKILL)  # the other worker, in the middle of its case
            killed.append(busy[0])

    out = tmp_path / "explicit"
    study = load_study(study_file)
    run = run_study(study, out, scheduler=loopback_cluster, on_case=kill_a_worker, progress=False)
    assert killed
    assert not run.lost
    _finished_once(out, [c.name for c in study.cases])
    _assert_same(reference, out)

    # a case that fails is kept with its error while the others go on
    broken = dataclasses.replace(
        study.cases[1],
        model=dataclasses.replace(
            study.cases[1].model,
            analysis=dataclasses.replace(study.cases[1].model.analysis, campbell=None),
        ),
    )
    partial = Study(**{**{f.name: getattr(study, f.name) for f in dataclasses.fields(Study)},
                       "cases": (study.cases[0], broken, study.cases[2])})  # fmt: skip
    run = run_study(partial, tmp_path / "failing", scheduler=loopback_cluster, progress=False)
    assert run.failed == (broken.name,)
    status = dict(zip(run.dataset["variant"].values, run.dataset["status"].values, strict=True))
    assert status == {"base": "ok", broken.name: "failed", study.cases[2].name: "ok"}
    assert "analysis.campbell" in str(run.dataset["error"].sel(variant=broken.name).values)


def test_invalid_study_is_refused_before_any_case_runs(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text(TINY.replace('"rotor.imbalances[0].amount" = "0.030 g*mm"',
                                '"rotor.imbalances[0].amount" = "0.030 g"'))  # fmt: skip
    result = CliRunner().invoke(main, ["study", str(bad), "--out", str(tmp_path / "o")])
    assert result.exit_code == 2
    line = TINY.splitlines().index('"rotor.imbalances[0].amount" = "0.030 g*mm"') + 1
    assert f"{bad}:{line}: variant 'heavy_nose': rotor.imbalances[0].amount" in result.output
    assert "wrong units" in result.output
    assert not (tmp_path / "o").exists()


def test_a_folder_of_another_study_is_refused(reference, study_file, tmp_path):
    changed = tmp_path / "tiny.toml"
    changed.write_text(TINY.replace('"0.030 g*mm"', '"0.031 g*mm"'))
    with pytest.raises(StaleEntryError, match=r"heavy_nose\.case"):
        run_study(load_study(changed), reference, progress=False)
