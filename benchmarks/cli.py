"""What a user waits for: each command of ``turborotor`` as a whole process.

Run: ``.venv/bin/python benchmarks/cli.py`` from the repository root
(``--quick`` leaves out ``thd`` and ``run``, which take minutes; ``--reps N``
repeats the short commands, default 5; ``--thd-reps N`` the warm ``thd`` command
and its compute, alternated, default 3; ``--thd-only`` runs the ``thd`` rows
alone).

Every command runs as a subprocess (``python -m turborotor.cli.main ...``), so the
interpreter's start, the imports, numba's loading or compiling of kernels, the
files and the figures are all counted. "cold" runs with ``NUMBA_CACHE_DIR`` set
to a fresh folder (a fresh install: every kernel compiles), "warm" with the same
folder again (the kernels load from the cache). Each run writes into a fresh
``--out`` folder, so the THD never resumes from an earlier run's parts.

Prints, for each row, the wall time (median and best of the repetitions; the best
is the cost with the least of the other load on a shared machine), the least CPU
time (user + system) of the process, which a loaded machine inflates far less
than the wall (on an idle machine the wall is about the CPU time), the target,
and for ``thd`` the ratio of the command's wall time to the sweep's own compute
time, measured in the same run from Python (``turborotor.pipeline.thd`` on the
loaded model, warm kernels, no files and no figures): the best command over the
best compute, and the median of the ratios of each alternated pair.

Rows: ``--help``; a refused model file of each kind (an unknown field at the end
of the Case B file, read in full; a NaN, refused from the text alone; a misspelt
unit, refused with a did-you-mean without importing pint); ``modes`` and ``campbell`` on
``examples/simple_rotor.toml``; ``thd examples/tc_sfrb.toml`` against its
compute time; ``run`` on a temporary copy of ``examples/tc_sfrb.toml`` cut
before its ``[analysis.transient]`` section (the analyses before the transient:
free-free modes, THD, Campbell, imbalance response, balance, report), cold in a
numba cache folder of its own (a fresh install: every kernel compiles), then warm
in the same folder. The
machine's load average is printed with the results: on a shared machine the walls
grow with it.

Figures are drawn in processes of their own beside the numerical work
(:mod:`turborotor.cli.drawing`); the CPU column counts theirs too, so on an idle
machine with free cores the wall can be below the CPU time.
"""

from __future__ import annotations

import argparse
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SIMPLE = ROOT / "examples" / "simple_rotor.toml"
CASE_B = ROOT / "examples" / "tc_sfrb.toml"

#: the targets, seconds (None: no target, shown for reference)
TARGETS = {
    "--help": 0.5,
    "refused": 0.5,
    "modes": 2.0,
    "campbell": 2.0,
    "run": 15.0,
    "run cold": 60.0,
}
THD_RATIO_TARGET = 1.5

_COMPUTE = """
import sys, time
from turborotor.io import load_model
from turborotor.pipeline import thd
model = load_model(sys.argv[1])
start = time.perf_counter()
thd(model)
print(time.perf_counter() - start)
"""


def _environment(cache: Path) -> dict[str, str]:
    env = dict(os.environ)
    env["NUMBA_CACHE_DIR"] = str(cache)
    # as a user's Python: it writes the modules' bytecode (pip compiles it at the
    # install); a shell with this set makes every command compile them all again
    env.pop("PYTHONDONTWRITEBYTECODE", None)
    env["PYTHONPATH"] = os.pathsep.join([str(ROOT / "src"), env.get("PYTHONPATH", "")])
    env.setdefault("MPLBACKEND", "Agg")
    return env


#: CPU seconds (user + system) of each timed subprocess, in order: on a loaded
#: machine the wall grows with the load, the CPU time much less
CPU: list[float] = []


def _children_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def _timed(args: list[str], env: dict[str, str], expect: int) -> float:
    start, cpu = time.perf_counter(), _children_cpu()
    done = subprocess.run(
        [sys.executable, *args], env=env, capture_output=True, text=True, check=False
    )
    wall = time.perf_counter() - start
    CPU.append(_children_cpu() - cpu)
    if done.returncode != expect:
        raise RuntimeError(
            f"{' '.join(args)} exited {done.returncode}, expected {expect}:\n{done.stderr[-2000:]}"
        )
    return wall


def _command(name: str, *args: str, out: Path | None = None) -> list[str]:
    extra = ["--out", str(out)] if out is not None else []
    return ["-m", "turborotor.cli.main", name, *args, *extra]


def _refused_files(folder: Path) -> dict[str, Path]:
    text = CASE_B.read_text()
    files = {
        "refused (unknown field, last line of Case B)": text + "\n[analysis.campbel]\n",
        "refused (nan, text check)": text.replace("kxx = 0.1", "kxx = nan", 1),
        "refused (misspelt unit, did-you-mean)": text.replace('"6 mm"', '"6 mmm"', 1),
    }
    out = {}
    for n, (label, body) in enumerate(files.items()):
        path = folder / f"bad_{n}.toml"
        path.write_text(body)
        out[label] = path
    return out


def _without_transient(folder: Path) -> Path:
    """A copy in ``folder`` of the Case B file without its ``[analysis.transient]``
    section, the file's last (the file names no other file, so it reads alike there)."""
    text = CASE_B.read_text()
    path = folder / "tc_sfrb_no_transient.toml"
    path.write_text(text[: text.index("\n[analysis.transient]")] + "\n")
    return path


def _row(label: str, times: list[float], target: float | None, cpu: float | None = None) -> None:
    """One printed row; ``cpu`` defaults to the least of the last ``len(times)`` runs."""
    median, best = statistics.median(times), min(times)
    if cpu is None:
        cpu = min(CPU[-len(times) :]) if len(CPU) >= len(times) else float("nan")
    verdict = "" if target is None else ("  ok" if best <= target else "  OVER")
    goal = "" if target is None else f"target {target:5.1f} s"
    print(
        f"  {label:<52s} median {median:7.2f} s  best {best:7.2f} s  cpu {cpu:6.2f} s  "
        f"{goal}{verdict}"
    )


def _short_rows(folder: Path, env: dict[str, str], reps: int, phase: str) -> None:
    fresh = iter(range(10**6))
    _row(
        f"--help ({phase})",
        [_timed(["-m", "turborotor.cli.main", "--help"], env, 0) for _ in range(reps)],
        TARGETS["--help"],
    )
    for label, path in _refused_files(folder).items():
        times = [_timed(_command("run", str(path), out=folder / "r"), env, 2) for _ in range(reps)]
        _row(f"{label} ({phase})", times, TARGETS["refused"])
    for name in ("modes", "campbell"):
        count = 1 if phase == "cold" else reps
        times = [
            _timed(_command(name, str(SIMPLE), out=folder / f"o{next(fresh)}"), env, 0)
            for _ in range(count)
        ]
        _row(f"{name} simple_rotor ({phase})", times, TARGETS[name] if phase == "warm" else None)


def _thd_rows(folder: Path, env: dict[str, str], reps: int) -> None:
    """``thd`` on Case B against its sweep's compute time, alternated ``reps`` times."""
    walls, cpus, computes = [], [], []
    for k in range(reps):
        walls.append(_timed(_command("thd", str(CASE_B), out=folder / f"thd-warm-{k}"), env, 0))
        cpus.append(CPU[-1])
        done = subprocess.run(
            [sys.executable, "-c", _COMPUTE, str(CASE_B)],
            env=env,
            capture_output=True,
            text=True,
            check=True,
        )
        computes.append(float(done.stdout.strip().splitlines()[-1]))
    _row("thd tc_sfrb (warm), command", walls, None, min(cpus))
    # the sweep alone is timed inside its process: no CPU time of its own here
    _row("thd tc_sfrb sweep compute from Python (warm)", computes, None, float("nan"))
    ratio = min(walls) / min(computes)
    pairs = statistics.median(w / c for w, c in zip(walls, computes, strict=True))
    flag = "ok" if ratio <= THD_RATIO_TARGET else "OVER"
    print(
        f"  thd command / sweep compute = {ratio:.2f} (best / best; median of the "
        f"{reps} pairs {pairs:.2f})  (target <= {THD_RATIO_TARGET}) {flag}"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--reps", type=int, default=5)
    parser.add_argument("--quick", action="store_true", help="leave out thd and run")
    parser.add_argument("--thd-reps", type=int, default=3, help="thd command and compute pairs")
    parser.add_argument(
        "--thd-only", action="store_true", help="the thd rows alone (after its cold run)"
    )
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        env = _environment(folder / "numba-cache")
        print(
            f"python {sys.version.split()[0]}, {os.cpu_count()} cores, "
            f"load average at start {os.getloadavg()[0]:.1f}"
        )
        base = [_timed(["-c", "pass"], env, 0) for _ in range(args.reps)]
        _row("python -c pass (interpreter start)", base, None)
        print("cold numba cache (a fresh folder):")
        if not args.thd_only:
            _short_rows(folder, env, args.reps, "cold")
        if not args.quick:
            wall = _timed(_command("thd", str(CASE_B), out=folder / "thd-cold"), env, 0)
            _row("thd tc_sfrb (cold)", [wall], None)
        print("warm numba cache (the same folder again):")
        if not args.thd_only:
            _short_rows(folder, env, args.reps, "warm")
        if not args.quick:
            _thd_rows(folder, env, args.thd_reps)
        if not args.quick and not args.thd_only:
            cut = _without_transient(folder)
            # a cache of its own: cold for every kernel the run calls, then warm for all
            run_env = _environment(folder / "numba-cache-run")
            cold = _timed(_command("run", str(cut), out=folder / "run-cold"), run_env, 0)
            _row("run tc_sfrb without [analysis.transient] (cold)", [cold], TARGETS["run cold"])
            times = [
                _timed(_command("run", str(cut), out=folder / f"run-warm-{k}"), run_env, 0)
                for k in range(max(1, args.reps // 2))
            ]
            _row("run tc_sfrb without [analysis.transient] (warm)", times, TARGETS["run"])
        print(
            f"load average at end {os.getloadavg()[0]:.1f} "
            f"(a shared machine: the walls grow with it)"
        )


if __name__ == "__main__":
    main()
