"""Grid study and timings of the film solver (run: python benchmarks/film.py).

Not collected by pytest. Prints

1. the load of an L/D = 0.7 bearing at eps = 0.6 (JFO, fed by an axial groove at
   2 bar) on a ladder of grids, its error against the Richardson extrapolation
   of 144x24, 288x48, 576x96 (with their observed order), and the smallest grid
   within 1 %;
2. wall times: a cold JFO solve and a warm one at 72 x 16, a load-driven solve,
   the coefficient evaluation, and one warm kernel call (film force in compiled
   code, as a time integrator makes it).
"""

from __future__ import annotations

import math
import time

import numpy as np

from turborotor.bearing.film import (
    Cavitation,
    FilmGeometry,
    FilmGrid,
    FilmKernel,
    Groove,
    solve_film,
)

R, C_R, MU, OMEGA = 0.025, 50e-6, 0.01, 300.0
L = 0.7 * 2 * R
EPS, ATTITUDE = 0.6, math.radians(-40.0)


def _geometry() -> FilmGeometry:
    feed = Groove(
        theta_start=math.radians(80),
        theta_end=math.radians(100),
        z_start=0.0,
        z_end=L,
        pressure=2e5,
    )
    return FilmGeometry(radius=R, length=L, clearance=C_R, grooves=(feed,))


E = EPS * C_R * np.array([math.cos(ATTITUDE), math.sin(ATTITUDE)])


def _load(grid: FilmGrid) -> float:
    s = solve_film(_geometry(), viscosity=MU, omega_journal=OMEGA, eccentricity=E, grid=grid)
    return float(np.hypot(*s.force))


def _best_of(fn, repeat: int = 5) -> float:
    fn()
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def grid_study() -> None:
    ladder = [(n, m) for n in (36, 48, 72, 96, 144, 216) for m in (6, 8, 12, 16, 24)]
    fine = [_load(FilmGrid(144 * k, 24 * k)) for k in (1, 2, 4)]
    order = math.log2((fine[1] - fine[0]) / (fine[2] - fine[1]))
    reference = fine[2] + (fine[2] - fine[1]) / (2**order - 1)
    print(
        f"loads at 144x24, 288x48, 576x96: {fine[0]:.2f}, {fine[1]:.2f}, {fine[2]:.2f} N; "
        f"observed order {order:.2f}; Richardson reference {reference:.2f} N"
    )
    print(f"{'grid':>9} {'load N':>9} {'error %':>8} {'time ms':>8}")
    within = []
    for n, m in ladder:
        grid = FilmGrid(n, m)
        load = _load(grid)
        err = 100 * (load / reference - 1)
        t = 1e3 * _best_of(lambda g=grid: _load(g), repeat=3)
        print(f"{n:>4}x{m:<4} {load:9.2f} {err:8.2f} {t:8.2f}")
        if abs(err) <= 1.0:
            within.append((n * m, n, m))
    if within:
        _, n, m = min(within)
        print(f"smallest grid with the load within 1 %: {n} x {m}")


def timings() -> None:
    geometry, grid = _geometry(), FilmGrid(72, 16)
    kwargs = {"viscosity": MU, "omega_journal": OMEGA, "grid": grid}
    cold = _best_of(lambda: solve_film(geometry, eccentricity=E, **kwargs))
    base = solve_film(geometry, eccentricity=E, **kwargs)
    warm = _best_of(lambda: solve_film(geometry, eccentricity=E * 1.01, initial=base, **kwargs))
    coeff = _best_of(lambda: solve_film(geometry, eccentricity=E, coefficients=True, **kwargs))
    load = tuple(base.load)
    by_load = _best_of(lambda: solve_film(geometry, load=load, **kwargs))
    by_load_coeff = _best_of(lambda: solve_film(geometry, load=load, coefficients=True, **kwargs))
    warm_load = _best_of(
        lambda: solve_film(geometry, load=(load[0], 1.02 * load[1]), initial=base, **kwargs)
    )
    ss = _best_of(
        lambda: solve_film(geometry, eccentricity=E, cavitation=Cavitation.SWIFT_STIEBER, **kwargs)
    )
    kernel = FilmKernel(geometry, **kwargs)
    kernel.start(E)
    steps = np.linspace(0, 2 * math.pi, 200)
    t0 = time.perf_counter()
    for a in steps:
        # a small orbit about the equilibrium, with squeeze
        kernel.force(E + 0.01 * C_R * np.array([math.cos(a), math.sin(a)]), (0.0, 1e-4))
    per_call = (time.perf_counter() - t0) / steps.size
    print("timings at 72 x 16 (best of 5, after compilation):")
    print(f"  JFO solve, cold (nested start)           {1e3 * cold:7.2f} ms")
    print(f"  JFO solve, warm start                     {1e3 * warm:7.2f} ms")
    print(f"  JFO solve + K, C                          {1e3 * coeff:7.2f} ms")
    print(f"  Swift-Stieber solve, cold                 {1e3 * ss:7.2f} ms")
    print(f"  JFO load-driven solve, cold               {1e3 * by_load:7.2f} ms")
    print(f"  JFO load-driven solve + K, C, cold        {1e3 * by_load_coeff:7.2f} ms")
    print(f"  JFO load-driven solve, warm (load +2 %)   {1e3 * warm_load:7.2f} ms")
    print(f"  kernel call along an orbit (Python loop)  {1e3 * per_call:7.3f} ms")


if __name__ == "__main__":
    timings()
    grid_study()
