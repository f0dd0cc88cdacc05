"""Parametric study on Dask: wall time with 1 and 2 workers, and the Dask overhead per case.

Runs a study (by default the short study of the reference turbocharger,
``examples/studies/tc_sfrb_short.toml``) into fresh folders, on a local cluster of
1 and then 2 worker processes, and prints:

- the wall time of each run (cluster start, the cases, saving, study.nc), the
  cluster start alone, and the speed-up from 1 to 2 workers (target >= 1.8x);
- the Dask overhead per case, on 1 worker: the time between two cases finishing
  (as the program saw them, after saving) less the second case's time in the
  pipeline (its ``wall_s``), averaged from the second case on, against the mean case
  time (target < 5 %); and the fixed cost of a run (cluster start, the workers'
  first imports, study.nc), the wall time less the cases and their overheads;
- the time of ``--direct`` cases run by calling the pipeline in this process (the
  same function the workers run), against their time in a worker;
- the numba kernels each worker loaded per case (nonzero only for its first case);
- the speed-up the machine itself gives two processes of pure arithmetic, the
  bound on the study's.

The compiled kernels are kept in ``--numba-cache`` (set as ``NUMBA_CACHE_DIR`` for
this process and its workers, so that no other process of another source tree
prunes it during the run), filled first by one direct call of the base case.
``--full`` also runs examples/studies/tc_sfrb_full.toml on 2 workers (hours).

    PYTHONPATH=src python benchmarks/study.py [--study FILE] [--cases N] [--direct N] [--full]
"""

from __future__ import annotations

import argparse
import itertools
import json
import os
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


#: a fixed amount of pure-Python arithmetic, a few seconds of one core
_SPIN = "x = 0\nfor i in range(60_000_000):\n    x += i * i % 7\n"


def _machine_speedup() -> float:
    """The speed-up this machine itself gives two processes of pure arithmetic (no
    memory traffic, no I/O): the bound on any 2-worker study, printed beside it."""
    import subprocess
    import sys

    def wall(n: int) -> float:
        start = time.perf_counter()
        procs = [subprocess.Popen([sys.executable, "-c", _SPIN]) for _ in range(n)]
        for p in procs:
            p.wait()
        return time.perf_counter() - start

    one, two = wall(1), wall(2)
    return 2 * one / two


def _cluster_start(workers: int) -> float:
    """Seconds to start (and have ready) the local cluster ``run_study`` starts."""
    from turborotor.study.execute import _client

    start = time.perf_counter()
    with _client(None, workers) as client:
        client.wait_for_workers(workers)
        return time.perf_counter() - start


def _timed(study, workers: int) -> dict:
    from turborotor.study import journal, run_study

    with tempfile.TemporaryDirectory() as out:
        start = time.perf_counter()
        run = run_study(study, out, workers=workers, progress=False)
        wall = time.perf_counter() - start
        events = [e for e in journal(Path(out)) if e["event"] == "finished"]
    return {
        "wall": wall,
        "finished": [(e["time"], e["wall_s"]) for e in events],
        "cases": {e["case"]: e["wall_s"] for e in events},
        "kernels": {e["case"]: (e["worker"], e["kernels_loaded"]) for e in events},
        "failed": list(run.failed),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--study", default=str(ROOT / "examples/studies/tc_sfrb_short.toml"))
    parser.add_argument("--cases", type=int, default=None, help="only the first N cases")
    parser.add_argument("--direct", type=int, default=1, help="cases to run in this process")
    parser.add_argument("--full", action="store_true", help="also time the full study")
    parser.add_argument("--numba-cache", default=str(Path(tempfile.gettempdir()) / "tr-numba"))
    args = parser.parse_args()
    os.environ["NUMBA_CACHE_DIR"] = args.numba_cache  # before turborotor is imported

    from turborotor.study import load_study
    from turborotor.study.case import as_run, run_case
    from turborotor.study.spec import Study

    study = load_study(args.study)
    if args.cases:
        study = Study(**{**{f: getattr(study, f) for f in Study.__slots__},
                         "cases": study.cases[: args.cases]})  # fmt: skip
    n = len(study.cases)
    print(f"study {study.name!r}: {n} cases, stages {[s.value for s in study.stages]}")
    t0 = time.perf_counter()
    run_case("base", as_run(study.cases[0].model), study.stages, False)
    print(f"first direct call of 'base' (fills the kernel cache): {time.perf_counter() - t0:.1f} s")
    start = {w: _cluster_start(w) for w in (1, 2)}
    runs = {}
    for workers in (1, 2):
        runs[workers] = _timed(study, workers)
        r = runs[workers]
        in_cases = sum(r["cases"].values())
        mean_case = in_cases / n
        done = sorted(r["finished"])
        gaps = [b[0] - a[0] - b[1] for a, b in itertools.pairwise(done)]
        overhead = sum(gaps) / max(len(gaps), 1)
        print(f"{workers} worker(s): wall {r['wall']:.1f} s (cluster start "
              f"{start[workers]:.1f} s), cases {in_cases:.1f} s in the workers, "
              f"mean case {mean_case:.1f} s")  # fmt: skip
        if workers == 1:
            fixed = r["wall"] - in_cases - overhead * (n - 1)
            print(f"  Dask overhead per case (1 worker): {overhead:.3f} s = "
                  f"{100 * overhead / mean_case:.2f} % of the mean case; fixed cost of "
                  f"the run {fixed:.1f} s")  # fmt: skip
        print(f"  kernels loaded per case (worker, count): {json.dumps(r['kernels'])}")
        if r["failed"]:
            print(f"  failed cases: {r['failed']}")
    work = {w: runs[w]["wall"] - start[w] for w in (1, 2)}
    print(f"this machine, two processes of pure arithmetic: {_machine_speedup():.2f}x "
          "the throughput of one")  # fmt: skip
    print(f"speed-up 1 -> 2 workers: {runs[1]['wall'] / runs[2]['wall']:.2f}x on the wall time, "
          f"{work[1] / work[2]:.2f}x without the cluster start")  # fmt: skip
    for case in study.cases[: args.direct]:
        t0 = time.perf_counter()
        run_case(case.name, as_run(case.model), study.stages, False)
        direct = time.perf_counter() - t0
        worker = runs[1]["cases"][case.name]
        print(f"case {case.name!r}: direct call {direct:.1f} s, in a worker {worker:.1f} s "
              f"({100 * (worker - direct) / direct:+.1f} %)")  # fmt: skip
    if args.full:
        full = load_study(ROOT / "examples/studies/tc_sfrb_full.toml")
        r = _timed(full, 2)
        print(f"full study, 2 workers: {r['wall']:.0f} s for {len(full.cases)} cases")


if __name__ == "__main__":
    main()
