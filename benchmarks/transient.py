"""Cost of the nonlinear run-up of Case B on each film tier (spec page 04).

Run: ``PYTHONPATH=src python benchmarks/transient.py [--speeds N] [--workers W]
[--forces short table reynolds] [--duration S] [--reynolds-speeds K]``.

Solves the bearing THD of ``examples/tc_sfrb.toml`` over the run-up speeds (not
timed with the run-up), then, for each film tier asked for, the stepped run-up
with the default ``[analysis.transient]`` settings (0.5 s of motion per speed,
20,480 samples per second, ROS34PW2 with the default tolerances; ``--duration``
shortens it), and prints the wall time of the whole run-up, the mean time per
speed and, per speed, the wall time, the steps, steps per revolution, rejected
steps and film force evaluations per second (four films per derivative and per
Jacobian). For the table tier it first builds every film's force table into an
empty :class:`~turborotor.io.store.DirectoryStore` (cold: the build time of each
table) and loads them again from it (cached), then runs the run-up on that store.
The Reynolds tier (a Newton film solve at every evaluation) runs on the first
``--reynolds-speeds`` speeds only.
"""

from __future__ import annotations

import argparse
import dataclasses
import tempfile
import time
from pathlib import Path

import numpy as np

from turborotor.bearing.thd import THDSettings, thd_sweep
from turborotor.io import load_model
from turborotor.io.store import DirectoryStore
from turborotor.model import FilmForces, TransientSettings
from turborotor.nonlinear.build import thd_films
from turborotor.nonlinear.runup import run_up
from turborotor.nonlinear.tiers import film_tables, tier_films
from turborotor.units import rad_s_to_hz, rad_s_to_rpm, rpm_to_rad_s

ROOT = Path(__file__).parents[1]


def _tables(model, thd, speeds, store) -> None:
    """Build every film table of the run-up into ``store`` (cold), then load them."""
    for label in ("cold", "cached"):
        start = time.perf_counter()
        built = {}
        for w in speeds:
            films, ratio = thd_films(model, thd, float(w))
            _, times = film_tables(tier_films(model, films, float(w), ratio), store)
            built.update(times)
        wall = time.perf_counter() - start
        each = ", ".join(f"{t:.1f}" for t in built.values())
        print(f"force tables, {label}: {wall:.1f} s wall, {len(built)} built ({each} s)")


def _run(model, thd, settings, store) -> None:
    start = time.perf_counter()
    ds = run_up(model, thd, settings, store=store)
    wall = time.perf_counter() - start
    speeds = np.asarray(settings.speeds)
    print(
        f"{settings.forces.value}: stepped run-up, {len(speeds)} speeds x "
        f"{settings.duration:g} s, {settings.sample_rate:g} Hz, {settings.method.value}, "
        f"rtol {settings.rtol:g}, atol {settings.atol:g} m: {wall:.1f} s wall, "
        f"{float(ds['wall_time'].mean()):.2f} s per speed"
    )
    header = ("krpm", "wall, s", "steps", "steps/rev", "rejected", "film ev/s", "ok")
    print(" ".join(f"{h:>{w}}" for h, w in zip(header, (6, 8, 8, 9, 8, 10, 3), strict=True)))
    for k, w in enumerate(speeds):
        one = ds.isel(speed=k)
        steps = int(one["steps"])
        revs = settings.duration * rad_s_to_hz(float(w))
        n_films = one.sizes["film"]
        evals = n_films * float(one["derivative_evaluations"] + one["jacobian_evaluations"])
        t = float(one["integrate_time"])
        print(
            f"{rad_s_to_rpm(float(w)) / 1e3:>6.0f} {float(one['wall_time']):>8.2f} {steps:>8d} "
            f"{steps / revs:>9.1f} {int(one['rejected']):>8d} {evals / t:>10.3g} "
            f"{int(one['integrator_ok']):>3d}"
        )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--speeds", type=int, default=15, help="speeds from 30 to 240 krpm")
    parser.add_argument("--workers", type=int, default=0, help="threads (0: the cores)")
    parser.add_argument(
        "--forces", nargs="+", default=["short", "table"], choices=[f.value for f in FilmForces]
    )
    parser.add_argument("--duration", type=float, default=None, help="s of motion per speed")
    parser.add_argument("--reynolds-speeds", type=int, default=2)
    parser.add_argument("--rtol", type=float, default=None, help="default: the settings'")
    parser.add_argument("--atol", type=float, default=None, help="m; default: the settings'")
    parser.add_argument(
        "--reduction-rotations", action="store_true", help="keep the boundary rotations"
    )
    args = parser.parse_args()
    model = load_model(ROOT / "examples" / "tc_sfrb.toml")
    speeds = rpm_to_rad_s(np.linspace(30e3, 240e3, args.speeds))
    b = model.bearing
    thd = thd_sweep(
        b.system, b.lubricant, b.conditions, speeds, settings=b.settings or THDSettings()
    )
    base = TransientSettings(
        speeds=speeds, workers=args.workers, reduction_rotations=args.reduction_rotations
    )
    for name in ("rtol", "atol"):
        if getattr(args, name) is not None:
            base = dataclasses.replace(base, **{name: getattr(args, name)})
    if args.duration is not None:
        base = dataclasses.replace(base, duration=args.duration, window=0.5 * args.duration)
    with tempfile.TemporaryDirectory() as folder:
        for forces in (FilmForces(f) for f in args.forces):
            store = DirectoryStore(Path(folder) / forces.value)
            settings = dataclasses.replace(base, forces=forces)
            if forces is FilmForces.TABLE:
                _tables(model, thd, speeds, store)
            if forces is FilmForces.REYNOLDS:
                settings = dataclasses.replace(settings, speeds=speeds[: args.reynolds_speeds])
            _run(model, thd, settings, store)


if __name__ == "__main__":
    main()
