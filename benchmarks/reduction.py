"""Reduced rotor model benchmark: Campbell diagram of Case B, full against Craig-Bampton.

For ``examples/tc_sfrb.toml`` (rotor 60 + ring 20 elements, 328 DOFs) this prints,
in one run:

- the reduction's cost (``craig_bampton``) and size (coordinates, modes kept,
  frequency limit);
- the worst relative error of the damped natural frequencies below 8 kHz (twice
  the top speed, ``|lambda| / 2 pi``) at 30, 120 and 240 krpm against the full
  model, for several numbers of rotor modes per plane (ring: its default), so the
  smallest count that meets 0.1 % can be read off;
- a 50-speed Campbell sweep (12 modes, 30-240 krpm) on the full model (its default
  sparse solver) and on the reduced one, medians of ``--reps`` runs after a
  warm-up, BLAS limited to one thread as in the sweep itself.

Run ``python benchmarks/reduction.py`` from the repository root.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

import numpy as np  # noqa: E402
from scipy.optimize import linear_sum_assignment  # noqa: E402

from turborotor.io import load_model  # noqa: E402
from turborotor.linear import EigenMethod, campbell, damped_modes  # noqa: E402
from turborotor.rotor import assemble  # noqa: E402
from turborotor.rotor.reduction import craig_bampton  # noqa: E402
from turborotor.units import rpm_to_rad_s  # noqa: E402

MODEL = ROOT / "examples" / "tc_sfrb.toml"
W_MAX = 2.0 * np.pi * 8e3
CHECK_SPEEDS = (30e3, 120e3, 240e3)
CAMPBELL = (30e3, 240e3, 50)
TARGET_S = 0.2


def _median(func, reps: int) -> float:
    func()
    times = []
    for _ in range(reps):
        start = time.perf_counter()
        func()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def _worst_error(ref, reduced, speeds) -> tuple[float, float, float]:
    """Worst relative damped-frequency error, its speed (rpm) and frequency (Hz)."""
    ds = damped_modes(reduced, speeds, 60, method=EigenMethod.DENSE)
    worst = (0.0, float("nan"), float("nan"))
    for s, rpm in enumerate(CHECK_SPEEDS):
        lf, lr = ref.eigenvalue.values[s], ds.eigenvalue.values[s]
        lf, lr = lf[np.isfinite(lf)], lr[np.isfinite(lr)]
        a = lf[np.abs(lf) < W_MAX]
        if lr.size < a.size:
            return (float("inf"), rpm, float("nan"))
        _, j = linear_sum_assignment(np.abs(a[:, None] - lr[None, :]))
        err = np.abs(lr[j].imag / a.imag - 1.0)
        k = int(np.argmax(err))
        if err[k] > worst[0]:
            worst = (float(err[k]), rpm, float(a[k].imag / (2.0 * np.pi)))
    return worst


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--reps", type=int, default=5, help="repetitions of each timing")
    args = parser.parse_args()
    system = load_model(MODEL).system
    full = assemble(system)
    reduced = craig_bampton(full)
    t_reduce = _median(lambda: craig_bampton(full), args.reps)
    load = os.getloadavg()
    print("Reduced rotor model benchmark: Case B (examples/tc_sfrb.toml)")
    print(
        f"machine: {os.cpu_count()} cores, load average {load[0]:.1f} {load[1]:.1f} "
        f"{load[2]:.1f}; python {sys.version.split()[0]}"
    )
    print(
        f"full model {full.n_dof} DOFs; Craig-Bampton {reduced.n_dof} coordinates "
        f"(modal {reduced.n_modes}, first mode left out "
        f"{reduced.frequency_limit / (2 * np.pi) / 1e3:.1f} kHz), built in "
        f"{t_reduce * 1e3:.1f} ms"
    )
    print()
    speeds = rpm_to_rad_s(np.asarray(CHECK_SPEEDS))
    ref = damped_modes(full, speeds, 60, method=EigenMethod.DENSE)
    print("worst damped-frequency error below 8 kHz at 30, 120, 240 krpm (ring: default modes)")
    print(f"{'rotor modes/plane':>18}{'coordinates':>13}{'worst error':>13}  at")
    for n in (2, 4, 6, 7, 8, 10, 12):
        red = craig_bampton(full, {"rotor": n})
        err, rpm, hz = _worst_error(ref, red, speeds)
        print(f"{n:>18}{red.n_dof:>13}{err:>13.2e}  {rpm / 1e3:.0f} krpm, {hz:.0f} Hz")
    print()
    sweep = rpm_to_rad_s(np.linspace(*CAMPBELL[:2], CAMPBELL[2]))
    t_full = _median(lambda: campbell(full, sweep, 12), args.reps)
    t_red = _median(lambda: campbell(reduced, sweep, 12), args.reps)
    met = "yes" if t_red < TARGET_S else "NO"
    print(f"Campbell, {CAMPBELL[2]} speeds, 12 modes (medians of {args.reps})")
    print(f"  full model     {t_full * 1e3:8.1f} ms")
    print(
        f"  reduced model  {t_red * 1e3:8.1f} ms   ({t_full / t_red:.1f}x faster; "
        f"target < {TARGET_S * 1e3:.0f} ms: {met})"
    )


if __name__ == "__main__":
    main()
