"""Cost and grid convergence of the coupled THD solution on Case A (spec page 05).

Run: ``.venv/bin/python benchmarks/thd.py`` (``--no-grid`` skips the grid study).

Prints

- the time of one full operating point at 240 krpm from a cold start (both
  bearings, inner and outer films, thrust pads, ring conduction, coupled to
  convergence, force coefficients and the results Dataset included), the median
  and the range of a few runs; the first solve of the process, which loads the
  compiled kernels from numba's cache, is run beforehand and not counted;
- the time of the 15-speed sweep, 30 to 240 krpm in steps of 15 krpm (warm
  starts), and the iterations per speed;
- the grid study: the relative change of each result when one grid is refined
  (temperatures as rises above the supply temperature), at 45 and 240 krpm.
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np

from turborotor.bearing.film import FilmGrid
from turborotor.bearing.thd import (
    CASE_A_SPEEDS_RPM,
    THDSettings,
    case_a,
    rpm_to_rad_s,
    solve_thd,
    thd_sweep,
)
from turborotor.bearing.thrust import ThrustGrid

QUANTITIES = (
    "inner_temperature_mean",
    "inner_temperature_max",
    "outer_temperature_mean",
    "ring_bore_temperature_mean",
    "ring_bore_temperature_max",
    "ring_outer_temperature_mean",
    "thrust_temperature_mean",
    "inner_exit_temperature_thrust_side",
    "drag_power_inner",
    "drag_power_outer",
    "drag_power_thrust",
    "flow_inner",
    "flow_outer",
    "thrust_c_min",
    "heat_inner_to_ring",
    "heat_ring_to_outer",
    "heat_carried_by_oil",
    "K_inner",
    "C_inner",
    "K_outer",
    "C_outer",
)
REFINED = {
    "films 180x20/180x18": THDSettings(inner_grid=FilmGrid(180, 20), outer_grid=FilmGrid(180, 18)),
    "films axial 108x20/108x18": THDSettings(
        inner_grid=FilmGrid(108, 20), outer_grid=FilmGrid(108, 18)
    ),
    "ring 6 radial cells": THDSettings(ring_radial_cells=6),
    "main body 12 cells": THDSettings(ring_main_body_cells=12),
    "thrust 21x101": THDSettings(thrust_grid=ThrustGrid(n_r=21, n_theta=101)),
}


def _values(ds) -> dict[str, np.ndarray]:
    out = {}
    for name in QUANTITIES:
        x = np.asarray(ds[name].values, dtype=float)
        if name[:2] in ("K_", "C_"):
            x = np.abs(x).max(axis=(-1, -2))
        if "temperature" in name:
            x = x - 120.0
        out[name] = x.ravel()
    return out


def time_operating_point(repeats: int = 5) -> None:
    system, oil, conditions = case_a()
    solve_thd(system, oil, conditions, rpm_to_rad_s(200e3))  # loads the compiled kernels
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        ds = solve_thd(system, oil, conditions, rpm_to_rad_s(240e3))
        times.append(time.perf_counter() - start)
    print(
        f"one operating point, 240 krpm, cold start: median {statistics.median(times):.3f} s "
        f"(range {min(times):.3f}-{max(times):.3f} s over {repeats}); "
        f"{ds.attrs['status']}"
    )


def time_sweep() -> None:
    system, oil, conditions = case_a()
    start = time.perf_counter()
    ds = thd_sweep(system, oil, conditions, rpm_to_rad_s(CASE_A_SPEEDS_RPM))
    elapsed = time.perf_counter() - start
    print(f"15-speed sweep 30-240 krpm: {elapsed:.2f} s; {ds.attrs['status']}")
    print("  iterations per speed:", " ".join(str(int(k)) for k in ds["iterations"].values))
    print("  seconds per speed:  ", " ".join(f"{t:.2f}" for t in ds["wall_time"].values))


def grid_study() -> None:
    system, oil, conditions = case_a()
    for rpm in (45e3, 240e3):
        base = _values(solve_thd(system, oil, conditions, rpm_to_rad_s(rpm)))
        print(f"grid study at {rpm / 1e3:.0f} krpm (largest relative change over TB and CB):")
        header = "".join(f"{name[:26]:>28s}" for name in REFINED)
        print(f"{'':38s}{header}")
        changes = {}
        for label, settings in REFINED.items():
            fine = _values(solve_thd(system, oil, conditions, rpm_to_rad_s(rpm), settings=settings))
            changes[label] = {
                k: float(np.max(np.abs(base[k] - fine[k]) / np.abs(fine[k]))) for k in base
            }
        for name in QUANTITIES:
            row = "".join(f"{100 * changes[label][name]:27.2f}%" for label in REFINED)
            print(f"  {name:36s}{row}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--no-grid", action="store_true", help="skip the grid study")
    args = parser.parse_args()
    time_operating_point()
    time_sweep()
    if not args.no_grid:
        grid_study()


if __name__ == "__main__":
    main()
