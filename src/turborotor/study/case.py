"""One case of a study: the pipeline on one model, as a task any worker process can run.

:func:`run_case` is what a Dask worker executes: it runs the study's stages on
the case's model and returns a :class:`CaseOutcome` with every finished stage's
Dataset, or the error that stopped the case (so that one failing case is kept
with its message while the others go on). It writes nothing: the program that
submitted it saves the outcome, so a worker needs no access to the output folder
and a killed worker leaves nothing half written.

:func:`case_fingerprint` is the key a saved case is checked against: the exact
model it ran (its :mod:`turborotor.model.records` JSON, the file text aside), the
stages and the program version. A rerun reuses a saved case only if all three
are the same.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import os
import socket
import sys
import time
import traceback
from dataclasses import dataclass

import xarray as xr

import turborotor
from turborotor.model import Turbocharger, records
from turborotor.pipeline import Stage, stages

__all__ = ["CaseOutcome", "as_run", "case_fingerprint", "compiled_kernels", "run_case"]


@dataclass(frozen=True, slots=True)
class CaseOutcome:
    """What a case gave.

    Attributes
    ----------
    name : str
    results : dict of str to xarray.Dataset
        The Dataset of every stage that finished, by stage name.
    error : str or None
        The traceback of the exception that stopped the case; None if every stage ran.
    wall_time : float
        Seconds the case took in its worker.
    worker : str
        ``host:pid`` of the process that ran it.
    kernels_loaded : int
        Compiled kernels (numba overloads) this process compiled or loaded from the
        on-disk cache while running the case: nonzero for a worker's first case,
        zero afterwards (they are compiled once per worker, not once per case).
    """

    name: str
    results: dict[str, xr.Dataset]
    error: str | None
    wall_time: float
    worker: str
    kernels_loaded: int


def as_run(model: Turbocharger) -> Turbocharger:
    """The model as a study runs it: the transient's speeds in the worker's own process
    (the study already runs its cases in parallel; a worker spawns no processes)."""
    settings = model.analysis.transient
    if settings is None or settings.workers == 1:
        return model
    analysis = dataclasses.replace(
        model.analysis, transient=dataclasses.replace(settings, workers=1)
    )
    return dataclasses.replace(model, analysis=analysis)


def case_fingerprint(model: Turbocharger, study_stages: tuple[Stage, ...], options: dict) -> str:
    """SHA-256 of the model as run (its record, without the file text), stages, options
    and program version."""
    content = json.dumps(
        {
            "model": records.to_record(dataclasses.replace(model, source=None)),
            "stages": [s.value for s in study_stages],
            "options": options,
            "version": turborotor.__version__,
        },
        sort_keys=True,
    )
    return hashlib.sha256(content.encode()).hexdigest()


def compiled_kernels() -> int:
    """How many compiled overloads the numba kernels of turborotor hold in this process."""
    numba = sys.modules.get("numba")
    if numba is None:
        return 0
    from numba.core.registry import CPUDispatcher

    seen: set[int] = set()
    total = 0
    for name, module in list(sys.modules.items()):
        if not name.startswith("turborotor") or module is None:
            continue
        for value in list(vars(module).values()):
            if isinstance(value, CPUDispatcher) and id(value) not in seen:
                seen.add(id(value))
                total += len(value.overloads)
    return total


def run_case(
    name: str, model: Turbocharger, study_stages: tuple[Stage, ...], allow_unconverged: bool
) -> CaseOutcome:
    """Run ``study_stages`` on ``model``; never raises for a failure of the case itself."""
    before = compiled_kernels()
    start = time.perf_counter()
    results: dict[str, xr.Dataset] = {}
    error = None
    try:
        for result in stages(model, study_stages, allow_unconverged=allow_unconverged):
            results[result.stage.value] = result.dataset
    except Exception:  # a case's own failure is its result: recorded, the study goes on
        error = traceback.format_exc()
    return CaseOutcome(
        name=name,
        results=results,
        error=error,
        wall_time=time.perf_counter() - start,
        worker=f"{socket.gethostname()}:{os.getpid()}",
        kernels_loaded=compiled_kernels() - before,
    )
