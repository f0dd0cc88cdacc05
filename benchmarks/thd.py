"""Cost and grid convergence of the coupled THD solution on Case A (spec page 05).

Run: ``.venv/bin/python benchmarks/thd.py`` (``--no-grid`` skips the grid study).

Prints

- the time of one full operating point at 240 krpm from a cold start (both
  bearings, inner and outer films, thrust pads, ring conduction, coupled to
  convergence, force coefficients and the results Dataset included), the median
  and the best of seven runs (the best is the cost with the least of the other
  load on this shared machine), at the default grids and at the coarse film grids
  of :data:`COARSE`, and in the same run two baselines at the default grids:
  without the half-grid start (``half_grid_start=False``) and with the bearings'
  films in two threads (``workers=2``), runs of the three interleaved; the first
  solve of the process, which loads the compiled kernels from numba's cache, is
  run beforehand and not counted;
- the time of the 15-speed sweep, 30 to 240 krpm in steps of 15 krpm (warm
  starts), three runs at the default grids and one at the coarse ones, and the
  iterations per speed;
- the time of one ring factorisation (``build_coupling``, once per operating point)
  and one ring solve on the default ring grid and on the films' theta cells
  (``ring_theta_cells = None``), alternated, medians;
- the grid study at 45 and 240 krpm: the relative change of each result
  (temperatures as rises above the supply temperature) when one grid is refined,
  and of the default and coarse film grids against the fine film grids of
  :data:`FINE`.
"""

from __future__ import annotations

import argparse
import statistics
import time
from dataclasses import replace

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
from turborotor.bearing.thd.layout import build_layout
from turborotor.bearing.thd.results import GRID_STUDY_QUANTITIES
from turborotor.bearing.thd.ring import FilmGaps, build_coupling
from turborotor.bearing.thrust import ThrustGrid

QUANTITIES = GRID_STUDY_QUANTITIES
#: film grids far finer than the default, the ring on their 252 theta cells (the grid
#: study's reference)
FINE = THDSettings(
    inner_grid=FilmGrid(252, 68), outer_grid=FilmGrid(252, 34), ring_theta_cells=None
)
#: the film grids of earlier versions: a point about 2.4x cheaper, errors up to 5 %
COARSE = THDSettings(inner_grid=FilmGrid(108, 12), outer_grid=FilmGrid(108, 10))
REFINED = {
    "films 252x44/252x42": THDSettings(inner_grid=FilmGrid(252, 44), outer_grid=FilmGrid(252, 42)),
    "ring 8 radial cells": THDSettings(ring_radial_cells=8),
    "main body 12 cells": THDSettings(ring_main_body_cells=12),
    "ring 180 theta cells": THDSettings(ring_theta_cells=None),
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


def _grids(settings: THDSettings) -> str:
    i, o = settings.inner_grid, settings.outer_grid
    return f"films {i.n_theta}x{i.n_z}/{o.n_theta}x{o.n_z}"


def time_operating_points(cases: dict[str, THDSettings], repeats: int = 7) -> None:
    """Cold 240 krpm points of each settings, their runs interleaved (the machine's
    load changes over a run), medians and ranges, and each median over the first's.

    The best run is the cost with the least of the other load this shared machine
    carries (which only ever adds time); the median includes that load."""
    system, oil, conditions = case_a()
    for settings in cases.values():  # loads the compiled kernels
        solve_thd(system, oil, conditions, rpm_to_rad_s(200e3), settings=settings)
    times: dict[str, list[float]] = {label: [] for label in cases}
    status = {}
    for _ in range(repeats):
        for label, settings in cases.items():
            start = time.perf_counter()
            ds = solve_thd(system, oil, conditions, rpm_to_rad_s(240e3), settings=settings)
            times[label].append(time.perf_counter() - start)
            status[label] = ds.attrs["status"]
    first = statistics.median(next(iter(times.values())))
    for label, t in times.items():
        median = statistics.median(t)
        print(
            f"one operating point, 240 krpm, cold start, {label}: median {median:.3f} s, "
            f"best {min(t):.3f} s (worst {max(t):.3f} s, {repeats} runs; median "
            f"{median / first:.2f} x the first's); {status[label]}"
        )


def time_sweep(settings: THDSettings, repeats: int = 1) -> None:
    system, oil, conditions = case_a()
    elapsed = []
    for _ in range(repeats):
        start = time.perf_counter()
        speeds = rpm_to_rad_s(CASE_A_SPEEDS_RPM)
        ds = thd_sweep(system, oil, conditions, speeds, settings=settings)
        elapsed.append(time.perf_counter() - start)
    runs = ", ".join(f"{t:.2f}" for t in elapsed)
    summary = f"{runs} s" if repeats == 1 else f"{runs} s (median {statistics.median(elapsed):.2f})"
    print(f"15-speed sweep 30-240 krpm, {_grids(settings)}: {summary}; {ds.attrs['status']}")
    print("  iterations per speed:", " ".join(str(int(k)) for k in ds["iterations"].values))
    half = ds["half_grid_iterations"].values
    print("  before them on the half film grids:", " ".join(str(int(k)) for k in half))
    print("  seconds per speed:  ", " ".join(f"{t:.2f}" for t in ds["wall_time"].values))


def time_ring(repeats: int = 7) -> None:
    system, oil, conditions = case_a()
    cases = {"default": THDSettings(), "films' theta cells": THDSettings(ring_theta_cells=None)}
    layouts = {k: build_layout(system, conditions, s) for k, s in cases.items()}
    factor = {k: [] for k in cases}
    solve = {k: [] for k in cases}
    for _ in range(repeats):
        for k, s in cases.items():
            gaps = FilmGaps.nominal(system, layouts[k])
            start = time.perf_counter()
            coupling = build_coupling(system, oil, s, layouts[k], gaps, thrust=True)
            factor[k].append(time.perf_counter() - start)
            start = time.perf_counter()
            coupling.operator.solve(bore=130.0, outer=125.0, face_min=128.0, face_max=128.0)
            solve[k].append(time.perf_counter() - start)
    for k in cases:
        g = layouts[k].ring_grid
        f, s = statistics.median(factor[k]), 1e3 * statistics.median(solve[k])
        print(
            f"ring {g.n_r} x {g.n_theta} x {g.n_z} ({k}): factorisation {f:.3f} s, solve {s:.1f} ms"
        )


def _change(base: dict, fine: dict) -> dict[str, float]:
    return {k: float(np.max(np.abs(base[k] - fine[k]) / np.abs(fine[k]))) for k in base}


def _table(title: str, columns: dict[str, dict[str, float]]) -> None:
    print(title)
    print(f"{'':38s}" + "".join(f"{label[:26]:>28s}" for label in columns))
    for name in QUANTITIES:
        row = "".join(f"{100 * change[name]:27.2f}%" for change in columns.values())
        print(f"  {name:36s}{row}")


def grid_study() -> None:
    system, oil, conditions = case_a()
    for rpm in (45e3, 240e3):
        speed = rpm_to_rad_s(rpm)
        base = _values(solve_thd(system, oil, conditions, speed))
        refined = {
            label: _change(base, _values(solve_thd(system, oil, conditions, speed, settings=s)))
            for label, s in REFINED.items()
        }
        _table(
            f"grid study at {rpm / 1e3:.0f} krpm: change when one grid is refined "
            "(largest over TB and CB)",
            refined,
        )
        fine = _values(solve_thd(system, oil, conditions, speed, settings=FINE))
        coarse = _values(solve_thd(system, oil, conditions, speed, settings=COARSE))
        _table(
            f"grid study at {rpm / 1e3:.0f} krpm: departure from the {_grids(FINE)} solution",
            {
                f"default {_grids(THDSettings())}": _change(base, fine),
                f"coarse {_grids(COARSE)}": _change(coarse, fine),
            },
        )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--no-grid", action="store_true", help="skip the grid study")
    args = parser.parse_args()
    default = THDSettings()
    time_operating_points(
        {
            _grids(default): default,
            "no half-grid start": replace(default, half_grid_start=False),
            "films in two threads": replace(default, workers=2),
        }
    )
    time_operating_points({_grids(COARSE): COARSE})
    time_sweep(default, repeats=3)
    time_sweep(COARSE)
    time_ring()
    if not args.no_grid:
        grid_study()


if __name__ == "__main__":
    main()
