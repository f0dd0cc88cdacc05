"""Linear rotordynamics benchmark: turborotor against ROSS on the Case B turbocharger.

Builds the model of ``examples/tc_sfrb.toml`` (rotor of 60 elements, ring of 20,
four films) in turborotor and, element by element, in ROSS
(:func:`turborotor.interop.to_ross`), and times in the same run, for both codes:

- import (a fresh interpreter per repetition);
- model build (turborotor: ``assemble``; ROSS: ``CoAxialRotor`` construction);
  turborotor's model-file read (``load_model``) is shown on its own;
- free-free modes of the rotor alone (4 elastic modes);
- damped modes at one speed (12 modes, 150 krpm);
- a 50-speed Campbell sweep (12 modes, 30-240 krpm);
- a 500-speed imbalance response (30-240 krpm), with its peak memory (increase of
  the process's peak resident set; for turborotor also the tracemalloc peak).

Each code runs in worker subprocesses of its own, so that neither pays for the
other's imports and BLAS threads can be fixed before NumPy loads (``--threads``).
Every timing is the median of ``--reps`` repetitions after one untimed warm-up
call; ROSS gets a fresh rotor for every repetition (it caches results per rotor
instance) and its first ``run_modal`` call in a process, which compiles a numba
function, is reported on its own. ROSS's 500-speed response holds three dense
(n_dof x n_dof x n_speeds) complex arrays, several GB, so it runs ``--ross-unbalance-reps``
times (1 by default).

Run ``python benchmarks/linear.py`` from the repository root; see benchmarks/README.md.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import resource
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
MODEL = ROOT / "examples" / "tc_sfrb.toml"
RPM = math.pi / 30.0
SHAPE_SPEED = 150e3 * RPM
N_MODES = 12
CAMPBELL = (30e3, 240e3, 50)
UNBALANCE = (30e3, 240e3, 500)

#: targets of the project (printed beside the figures)
SPEEDUP_TARGET = 10.0
IMPORT_TARGET_S = 1.0
UNBALANCE_MEMORY_TARGET_MB = 200.0


def _median_time(func, reps: int, setup=None) -> float:
    times = []
    for _ in range(reps):
        arg = setup() if setup is not None else None
        start = time.perf_counter()
        func(arg)
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def _rss_mb() -> float:
    with open("/proc/self/status") as status:
        for line in status:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024.0
    return float("nan")


def _peak_rss_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def _speeds(spec: tuple[float, float, int]):
    import numpy as np

    return np.linspace(spec[0], spec[1], spec[2]) * RPM


# --- workers (run in subprocesses) ------------------------------------------------------


def work_turborotor(reps: int) -> dict[str, float]:
    """Timings of turborotor's analyses on Case B."""
    from turborotor.io import load_model
    from turborotor.linear import campbell, damped_modes, free_free_modes
    from turborotor.rotor import assemble

    load_model(MODEL)  # warm-up: pint registry, parser
    out = {"read": _median_time(lambda _: load_model(MODEL), reps)}
    system = load_model(MODEL).system
    assemble(system)
    out["build"] = _median_time(lambda _: assemble(system), reps)
    model = assemble(system)
    out["n_dof"] = model.n_dof
    free_free_modes(system.rotor, 4)
    out["free_free"] = _median_time(lambda _: free_free_modes(system.rotor, 4), reps)
    damped_modes(model, [SHAPE_SPEED], N_MODES)
    out["damped"] = _median_time(lambda _: damped_modes(model, [SHAPE_SPEED], N_MODES), reps)
    sweep = _speeds(CAMPBELL)
    out["campbell"] = _median_time(lambda _: campbell(model, sweep, N_MODES), max(1, reps // 2))
    return out


def work_turborotor_unbalance(reps: int) -> dict[str, float]:
    """Time and memory of turborotor's 500-speed imbalance response on Case B."""
    import tracemalloc

    from turborotor.io import load_model
    from turborotor.linear import unbalance_response
    from turborotor.rotor import assemble

    model = assemble(load_model(MODEL).system)
    speeds = _speeds(UNBALANCE)
    unbalance_response(model, speeds[:5])  # warm-up
    before = _rss_mb()
    out = {"unbalance": _median_time(lambda _: unbalance_response(model, speeds), reps)}
    out["unbalance_rss_mb"] = _peak_rss_mb() - before
    tracemalloc.start()
    result = unbalance_response(model, speeds)
    out["unbalance_tracemalloc_mb"] = tracemalloc.get_traced_memory()[1] / 2**20
    tracemalloc.stop()
    out["unbalance_result_mb"] = result.nbytes / 2**20
    return out


def work_ross(reps: int) -> dict[str, float]:
    """Timings of ROSS's analyses on the same Case B model."""
    import warnings

    warnings.filterwarnings("ignore")
    from turborotor.interop import to_ross
    from turborotor.io import load_model
    from turborotor.model import RotorSystem

    system = load_model(MODEL).system
    to_ross(system)  # warm-up: imports ROSS
    out = {"build": _median_time(lambda _: to_ross(system), reps)}
    fresh = lambda: to_ross(system)  # noqa: E731
    rotor = fresh()
    out["n_dof"] = rotor.ndof
    start = time.perf_counter()
    rotor.run_modal(SHAPE_SPEED, num_modes=2 * (N_MODES + 2))
    out["damped_first_call"] = time.perf_counter() - start
    # free-free: the dense solver (ROSS's sparse shift-invert is far slower on a free
    # body, whose stiffness matrix is singular); it drops the rigid-body roots itself
    free = lambda: to_ross(RotorSystem(rotor=system.rotor))  # noqa: E731
    free().run_modal(0.0, sparse=False)
    out["free_free"] = _median_time(lambda r: r.run_modal(0.0, sparse=False), reps, free)
    # damped modes: num_modes as run_campbell asks for N_MODES frequencies
    out["damped"] = _median_time(
        lambda r: r.run_modal(SHAPE_SPEED, num_modes=2 * (N_MODES + 2)), reps, fresh
    )
    sweep = _speeds(CAMPBELL)
    out["campbell"] = _median_time(
        lambda r: r.run_campbell(sweep, frequencies=N_MODES), max(1, reps // 2), fresh
    )
    return out


def work_ross_unbalance(reps: int) -> dict[str, float]:
    """Time and memory of ROSS's 500-speed imbalance response on Case B."""
    import warnings

    warnings.filterwarnings("ignore")
    from turborotor.interop import to_ross
    from turborotor.io import load_model

    system = load_model(MODEL).system
    imbalances = system.imbalances
    args = (
        [i.station for i in imbalances],
        [i.amount for i in imbalances],
        [i.phase for i in imbalances],
    )
    speeds = _speeds(UNBALANCE)
    to_ross(system).run_unbalance_response(*args, frequency=speeds[:5])  # warm-up
    before = _rss_mb()
    out = {
        "unbalance": _median_time(
            lambda r: r.run_unbalance_response(*args, frequency=speeds),
            reps,
            lambda: to_ross(system),
        )
    }
    out["unbalance_rss_mb"] = _peak_rss_mb() - before
    return out


WORKERS = {
    "turborotor": work_turborotor,
    "turborotor-unbalance": work_turborotor_unbalance,
    "ross": work_ross,
    "ross-unbalance": work_ross_unbalance,
}


# --- driver -------------------------------------------------------------------------------


def _env(threads: int | None) -> dict[str, str]:
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(ROOT / "src"), env.get("PYTHONPATH")]))
    if threads is not None:
        for name in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
            env[name] = str(threads)
    return env


def run_worker(name: str, reps: int, threads: int | None) -> dict[str, float]:
    """Run one worker in a fresh interpreter and return its JSON result."""
    cmd = [sys.executable, str(Path(__file__).resolve()), "--worker", name, "--reps", str(reps)]
    proc = subprocess.run(
        cmd, capture_output=True, text=True, env=_env(threads), cwd=ROOT, check=False
    )
    if proc.returncode != 0:
        raise RuntimeError(f"worker {name} failed:\n{proc.stderr[-4000:]}")
    return json.loads(proc.stdout.strip().splitlines()[-1])


def import_time(statement: str, reps: int, threads: int | None) -> float:
    """Median wall time of ``statement`` in a fresh interpreter."""
    # the time goes out with a marker: ROSS prints notices on import (some from C code)
    code = (
        f"import time\nt = time.perf_counter()\n{statement}\n"
        "print('IMPORT_S', time.perf_counter() - t)"
    )
    times = []
    for _ in range(reps):
        proc = subprocess.run(
            [sys.executable, "-c", code],
            capture_output=True,
            text=True,
            env=_env(threads),
            cwd=ROOT,
            check=True,
        )
        marked = [line for line in proc.stdout.splitlines() if line.startswith("IMPORT_S ")]
        times.append(float(marked[-1].split()[1]))
    return statistics.median(times)


def _fmt_s(seconds: float) -> str:
    if seconds != seconds:  # NaN: not measured for this code
        return f"{'-':>12}"
    return f"{seconds * 1e3:9.1f} ms" if seconds < 1.0 else f"{seconds:9.2f} s "


def _row(label: str, ours: float, theirs: float, target: str, met: str) -> str:
    ratio = f"{theirs / ours:8.1f}x" if ours == ours and theirs == theirs else "        -"
    return f"{label:<34}{_fmt_s(ours)}  {_fmt_s(theirs)}  {ratio}   {target:<22}{met}"


def report(args: argparse.Namespace) -> None:
    """Run every measurement and print the table."""
    threads = args.threads
    imp_tr = import_time("import turborotor", args.import_reps, threads)
    imp_tr_lin = import_time(
        "import turborotor.io, turborotor.rotor, turborotor.linear", args.import_reps, threads
    )
    imp_ross = import_time(
        "import ross",
        args.import_reps,
        threads,
    )
    tr = run_worker("turborotor", args.reps, threads)
    tr.update(run_worker("turborotor-unbalance", args.unbalance_reps, threads))
    ross = run_worker("ross", args.reps, threads)
    ross.update(run_worker("ross-unbalance", args.ross_unbalance_reps, threads))

    load = os.getloadavg()
    print("Linear rotordynamics benchmark: Case B turbocharger (examples/tc_sfrb.toml)")
    print(
        f"model: rotor 60 + ring 20 elements, 4 films; {tr['n_dof']} DOFs in turborotor, "
        f"{ross['n_dof']} in ROSS (6 per node)"
    )
    print(
        f"machine: {os.cpu_count()} cores, BLAS threads "
        f"{threads if threads is not None else 'default'}, load average "
        f"{load[0]:.1f} {load[1]:.1f} {load[2]:.1f}; python {sys.version.split()[0]}"
    )
    print(
        f"medians of {args.reps} repetitions (Campbell {max(1, args.reps // 2)}, "
        f"unbalance {args.unbalance_reps} turborotor / {args.ross_unbalance_reps} ROSS, "
        f"imports {args.import_reps})"
    )
    print()
    print(f"{'':<34}{'turborotor':>12}  {'ROSS':>11}  {'ROSS/tr':>9}   {'target':<22}met")

    def speed_row(label: str, key: str) -> str:
        ratio = ross[key] / tr[key]
        met = "yes" if ratio >= SPEEDUP_TARGET else "NO"
        return _row(label, tr[key], ross[key], f">= {SPEEDUP_TARGET:.0f}x faster", met)

    print(
        _row(
            "import turborotor",
            imp_tr,
            float("nan"),
            f"< {IMPORT_TARGET_S:.0f} s",
            "yes" if imp_tr < IMPORT_TARGET_S else "NO",
        )
    )
    print(_row("import for analysis / import ross", imp_tr_lin, imp_ross, "", ""))
    print(_row("read model file (load_model)", tr["read"], float("nan"), "", ""))
    print(speed_row("model build", "build"))
    print(speed_row("free-free modes (4)", "free_free"))
    print(speed_row("damped modes, 1 speed (12)", "damped"))
    print(
        _row("  ROSS first run_modal in process", float("nan"), ross["damped_first_call"], "", "")
    )
    print(speed_row("Campbell, 50 speeds (12 modes)", "campbell"))
    print(speed_row("unbalance response, 500 speeds", "unbalance"))
    mem_tr, mem_ross = tr["unbalance_rss_mb"], ross["unbalance_rss_mb"]
    mem_ok = "yes" if mem_tr < UNBALANCE_MEMORY_TARGET_MB else "NO"
    print(
        f"{'  peak memory (RSS increase)':<34}{mem_tr:9.1f} MB  {mem_ross:9.1f} MB  "
        f"{mem_ross / max(mem_tr, 1e-3):8.1f}x   {'< 200 MB':<22}{mem_ok}"
    )
    print(
        f"{'  turborotor tracemalloc peak':<34}{tr['unbalance_tracemalloc_mb']:9.1f} MB"
        f"  (result Dataset {tr['unbalance_result_mb']:.1f} MB)"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--reps", type=int, default=5, help="repetitions of each timing")
    parser.add_argument("--import-reps", type=int, default=3)
    parser.add_argument("--unbalance-reps", type=int, default=3)
    parser.add_argument("--ross-unbalance-reps", type=int, default=1)
    parser.add_argument(
        "--threads", type=int, default=None, help="BLAS threads of every subprocess"
    )
    parser.add_argument("--worker", choices=sorted(WORKERS), help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.worker:
        print(json.dumps(WORKERS[args.worker](args.reps)))
        return
    report(args)


if __name__ == "__main__":
    main()
