"""Time of the HTML report of a results folder (target: under 5 s for a full run).

    python benchmarks/report.py DIR [--reps N]

DIR is a folder of ``turborotor run`` (``turborotor transient --out DIR`` adds the
run-up). Two cases are timed: the folder as it is (the figures that the command
line drew are embedded), and its result files alone in a scratch folder (every
figure drawn from the Datasets, as for a folder without PNGs). Wall and CPU time
are printed; on a shared machine the CPU time is the one to compare.
"""

from __future__ import annotations

import argparse
import shutil
import statistics
import tempfile
import time
from pathlib import Path

from turborotor.report import write_report

TARGET_S = 5.0


def _time(folder: Path, out: Path, reps: int) -> tuple[float, float]:
    walls, cpus = [], []
    for _ in range(reps):
        wall, cpu = time.perf_counter(), time.process_time()
        write_report(folder, out)
        walls.append(time.perf_counter() - wall)
        cpus.append(time.process_time() - cpu)
    return statistics.median(walls), statistics.median(cpus)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folder", type=Path)
    parser.add_argument("--reps", type=int, default=3)
    args = parser.parse_args()
    import matplotlib  # noqa: F401  (imported before timing, as in `turborotor run`)
    import plotly.graph_objects  # noqa: F401

    with tempfile.TemporaryDirectory() as scratch:
        bare = Path(scratch) / "results"
        bare.mkdir()
        for path in args.folder.glob("*.nc"):
            shutil.copy(path, bare)
        out = Path(scratch) / "report.html"
        print(f"report of {args.folder} (median of {args.reps}; target {TARGET_S:g} s)")
        for label, folder in (("figures of the folder", args.folder), ("figures drawn", bare)):
            wall, cpu = _time(folder, out, args.reps)
            size = out.stat().st_size / 1e6
            verdict = "ok" if wall < TARGET_S else "SLOWER than the target"
            print(f"  {label:<22} wall {wall:6.2f} s  cpu {cpu:6.2f} s  {size:5.1f} MB  {verdict}")


if __name__ == "__main__":
    main()
