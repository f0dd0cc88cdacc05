"""Run a study's cases on Dask, saving each as it finishes, resuming from what is saved.

Each case is one task (:func:`~turborotor.study.case.run_case`): a case is the
whole chain on one model, since its stages depend on each other (the THD sweep
continues from speed to speed and the rotor analyses use its films). By default
the cases run on a ``distributed.LocalCluster`` of one single-threaded worker
process per core, started and closed here; ``scheduler`` names an existing
cluster instead. The worker processes live for the whole study, so the numba
kernels are loaded (from the on-disk cache that every process of this source
shares, ``turborotor._numba_cache_folder``) once per worker, not once per case.

Output folder (``docs/design/study.md``)::

    OUT/cases/<case>.<stage>.npz   each finished stage's Dataset (DirectoryStore)
    OUT/cases/<case>.case.npz      written last: the case's record (status, error,
                                   model, program version, fingerprint)
    OUT/journal.jsonl              one line per event: started, finished, lost
    OUT/study.nc                   the combined Dataset (assemble.py)

A case counts as done when its ``.case`` entry is there; a rerun loads those
(checking their fingerprints) and submits only the others, so a study killed at
any point resumes with no finished case run twice, and gives the very results an
uninterrupted run gives (each case is computed once, by the same code on the same
model, in a single-threaded process).
"""

from __future__ import annotations

import contextlib
import json
import logging
import os
import time
import uuid
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path

import xarray as xr

import turborotor
from turborotor.model import records
from turborotor.study.case import CaseOutcome, as_run, case_fingerprint, run_case
from turborotor.study.spec import Case, Study

__all__ = ["CASE", "StudyRun", "case_entry", "journal", "run_study"]

#: the suffix of the entry that marks a case as done
CASE = "case"


@dataclass(frozen=True, slots=True)
class StudyRun:
    """What :func:`run_study` did: the cases it ran, found saved, and lost."""

    ran: tuple[str, ...]
    found: tuple[str, ...]
    lost: tuple[str, ...]
    failed: tuple[str, ...]
    wall_time: float
    dataset: xr.Dataset | None


def case_entry(case: Case, outcome: CaseOutcome | None, fingerprint: str, model) -> xr.Dataset:
    """The ``.case`` entry: the case's record, with the exact model it ran."""
    error = outcome.error if outcome is not None else None
    return xr.Dataset(
        attrs={
            "case": case.name,
            "group": case.group,
            "status": "ok" if error is None else "failed",
            "error": error or "",
            "stages": json.dumps(sorted(outcome.results) if outcome else []),
            "changes": json.dumps([list(c) for c in case.changes]),
            "model": records.dumps(model),
            "model_file": case.text,
            "turborotor_version": turborotor.__version__,
            "fingerprint": fingerprint,
        }
    )


def journal(out: Path) -> list[dict]:
    """The events of ``OUT/journal.jsonl`` (a line cut short by a kill is skipped)."""
    path = Path(out) / "journal.jsonl"
    if not path.is_file():
        return []
    events = []
    for line in path.read_text().splitlines():
        with contextlib.suppress(json.JSONDecodeError):
            events.append(json.loads(line))
    return events


class _Journal:
    def __init__(self, out: Path) -> None:
        self.path, self.session = out / "journal.jsonl", uuid.uuid4().hex[:12]

    def __call__(self, event: str, case: str, **fields) -> None:
        line = {"event": event, "case": case, "session": self.session, "time": time.time()}
        with open(self.path, "a") as f:
            f.write(json.dumps({**line, **fields}) + "\n")
            f.flush()
            os.fsync(f.fileno())


#: Dask settings of the local cluster: its diagnostics off or slowed down (the
#: workers' stack sampler every 10 ms, event-loop ticks every 20 ms, memory and system
#: monitors every 0.1-0.5 s). With the defaults the scheduler and each idle worker
#: burned about 0.03 s of CPU a second each, 5 % of this machine's two cores taken
#: from the cases; with these 0.006 and 0.002 s a second (benchmarks/study.py).
QUIET_CLUSTER = {
    "distributed.worker.profile.enabled": False,
    "distributed.admin.tick.interval": "1s",
    "distributed.admin.system-monitor.interval": "5s",
    "distributed.admin.system-monitor.gil.enabled": False,
    "distributed.worker.memory.monitor-interval": "1s",
}


@contextlib.contextmanager
def _client(scheduler: str | None, workers: int | None) -> Iterator:
    """A Dask client: on ``scheduler``, or on a local cluster started and closed here."""
    import dask
    from distributed import Client, LocalCluster

    if scheduler is not None:
        with Client(scheduler, set_as_default=False) as client:
            yield client
        return
    n = workers or os.cpu_count() or 1
    with (
        dask.config.set(QUIET_CLUSTER),
        LocalCluster(
            n_workers=n,
            threads_per_worker=1,
            processes=True,
            dashboard_address=None,
            silence_logs=logging.ERROR,
        ) as cluster,
        Client(cluster, set_as_default=False) as client,
    ):
        yield client


def _same_version(client, study: Study) -> None:
    """Refuse a cluster whose workers run another turborotor version than this program."""
    from turborotor.study.spec import StudyError

    found = client.run(_version)
    other = {v for v in found.values() if v != turborotor.__version__}
    if other:
        raise StudyError(
            study.path,
            None,
            None,
            "--scheduler",
            f"the cluster's workers run turborotor {sorted(other)}, this program "
            f"{turborotor.__version__}: install the same version on them",
        )


def _version() -> str:
    return turborotor.__version__


def _saved(study: Study, store, fingerprints: dict[str, str]) -> list[str]:
    """The cases whose ``.case`` entry is saved (StaleEntryError if from other inputs)."""
    done = []
    for case in study.cases:
        key = f"{case.name}.{CASE}"
        if store.has(key):
            store.load(key, fingerprints[case.name])
            done.append(case.name)
    return done


def _save(store, case: Case, outcome: CaseOutcome, fingerprint: str, model) -> None:
    for stage, ds in outcome.results.items():
        store.save(f"{case.name}.{stage}", ds, fingerprint)
    store.save(f"{case.name}.{CASE}", case_entry(case, outcome, fingerprint, model), fingerprint)


def run_study(
    study: Study,
    out: str | Path,
    *,
    scheduler: str | None = None,
    workers: int | None = None,
    allow_unconverged: bool = False,
    progress: bool = True,
    on_case: Callable[[CaseOutcome], None] | None = None,
) -> StudyRun:
    """Run the cases of ``study`` not yet saved in ``out``, then assemble ``out/study.nc``.

    Parameters
    ----------
    study : Study
    out : str or Path
        The output folder (module notes); created if needed.
    scheduler : str, optional
        Address of a running Dask scheduler (``tcp://host:8786``); by default a local
        cluster of ``workers`` processes (one per core) is started and closed.
    workers : int, optional
    allow_unconverged : bool
        Let the rotor analyses use the last iterates of THD speeds that did not converge.
    progress : bool
        A bar over the cases on stderr.
    on_case : callable, optional
        Called with each outcome after it is saved.

    Raises
    ------
    turborotor.store.StaleEntryError
        If ``out`` holds a case computed from another model, stages or version.
    """
    from tqdm import tqdm

    from turborotor.io import DirectoryStore, save_dataset
    from turborotor.study.assemble import assemble

    start = time.perf_counter()
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    store = DirectoryStore(out / "cases")
    models = {c.name: as_run(c.model) for c in study.cases}
    options = {"allow_unconverged": allow_unconverged}
    fingerprints = {n: case_fingerprint(m, study.stages, options) for n, m in models.items()}
    found = _saved(study, store, fingerprints)
    pending = [c for c in study.cases if c.name not in found]
    log = _Journal(out)
    ran, lost, failed = [], [], []
    bar = tqdm(total=len(study.cases), initial=len(found), desc=study.name, unit="case",
               disable=None if progress else True)  # fmt: skip
    if pending:
        with _client(scheduler, workers) as client:
            _same_version(client, study)
            futures = {}
            for case in pending:
                log("started", case.name)
                future = client.submit(
                    run_case, case.name, models[case.name], study.stages, allow_unconverged,
                    key=f"case-{case.name}-{fingerprints[case.name][:16]}", pure=False,
                )  # fmt: skip
                futures[future] = case
            done = _Done(ran, lost, failed)
            _collect(client, futures, store, models, fingerprints, log, bar, done, on_case)
    bar.close()
    dataset = assemble(study, store)
    save_dataset(dataset, out / "study.nc", study.case("base").model)
    return StudyRun(
        ran=tuple(ran),
        found=tuple(found),
        lost=tuple(lost),
        failed=tuple(failed),
        wall_time=time.perf_counter() - start,
        dataset=dataset,
    )


@dataclass(frozen=True, slots=True)
class _Done:
    ran: list[str]
    lost: list[str]
    failed: list[str]


def _collect(client, futures, store, models, fingerprints, log, bar, done, on_case) -> None:
    """Save each outcome as its task finishes; a task the cluster lost is left undone."""
    from distributed import as_completed

    ran, lost, failed = done.ran, done.lost, done.failed
    finished = as_completed(futures, with_results=True, raise_errors=False, loop=client.loop)
    for future, outcome in finished:
        case = futures[future]
        if future.status != "finished" or not isinstance(outcome, CaseOutcome):
            lost.append(case.name)
            log("lost", case.name, error=repr(outcome))
            bar.update(1)
            continue
        _save(store, case, outcome, fingerprints[case.name], models[case.name])
        ran.append(case.name)
        if outcome.error is not None:
            failed.append(case.name)
        log(
            "finished",
            case.name,
            status="ok" if outcome.error is None else "failed",
            wall_s=outcome.wall_time,
            worker=outcome.worker,
            kernels_loaded=outcome.kernels_loaded,
        )
        bar.update(1)
        if on_case is not None:
            on_case(outcome)
