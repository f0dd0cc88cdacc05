"""Cost of the nonlinear run-up of Case B on short-bearing films (spec page 04).

Run: ``.venv/bin/python benchmarks/transient.py [--speeds N] [--workers W]``.

Solves the bearing THD of ``examples/tc_sfrb.toml`` over the run-up speeds (not
timed with the run-up), then the stepped run-up with the default
``[analysis.transient]`` settings (0.5 s of motion per speed, 20,480 samples per
second, ROS34PW2 with the default tolerances) on the short-bearing tier, and
prints the wall time of the whole run-up, and per speed the wall time, the steps,
steps per revolution, rejected steps and film evaluations per second.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from turborotor.bearing.thd import THDSettings, thd_sweep
from turborotor.io import load_model
from turborotor.model import TransientSettings
from turborotor.nonlinear.runup import run_up
from turborotor.units import rad_s_to_hz, rad_s_to_rpm, rpm_to_rad_s

ROOT = Path(__file__).parents[1]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--speeds", type=int, default=15, help="speeds from 30 to 240 krpm")
    parser.add_argument("--workers", type=int, default=0, help="processes (0: the cores)")
    args = parser.parse_args()
    model = load_model(ROOT / "examples" / "tc_sfrb.toml")
    speeds = rpm_to_rad_s(np.linspace(30e3, 240e3, args.speeds))
    b = model.bearing
    thd = thd_sweep(
        b.system, b.lubricant, b.conditions, speeds, settings=b.settings or THDSettings()
    )
    settings = TransientSettings(speeds=speeds, workers=args.workers)
    start = time.perf_counter()
    ds = run_up(model, thd, settings)
    wall = time.perf_counter() - start
    print(
        f"stepped run-up, {args.speeds} speeds x {settings.duration:g} s, "
        f"{settings.sample_rate:g} Hz, {settings.method.value}, rtol {settings.rtol:g}, "
        f"atol {settings.atol:g} m: {wall:.1f} s wall"
    )
    header = ("krpm", "wall, s", "steps", "steps/rev", "rejected", "film ev/s")
    print(" ".join(f"{h:>{w}}" for h, w in zip(header, (6, 8, 8, 9, 8, 10), strict=True)))
    for k, w in enumerate(speeds):
        one = ds.isel(speed=k)
        steps = int(one["steps"])
        revs = settings.duration * rad_s_to_hz(float(w))
        evals = 4.0 * float(one["derivative_evaluations"])  # 4 films per evaluation
        t = float(one["wall_time"])
        print(
            f"{rad_s_to_rpm(float(w)) / 1e3:>6.0f} {t:>8.2f} {steps:>8d} {steps / revs:>9.1f} "
            f"{int(one['rejected']):>8d} {evals / t:>10.3g}"
        )


if __name__ == "__main__":
    main()
