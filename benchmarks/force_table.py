"""Cost and accuracy of the film force table (run: python benchmarks/force_table.py).

Not collected by pytest. For Case A's inner film (four bore grooves at 3 bar, JFO)
and outer film (half-moon casing groove, a pure squeeze film), at 60 and 240 krpm,
on the 72 x 16 film grid and the default :class:`TableAxes`, prints

1. the table build time of the first build in the process (with numba's cache
   cold, ``NUMBA_CACHE_DIR`` set to an empty folder, it includes compilation) and
   of a second, warm build, and the nodes solved from scratch;
2. evaluations per second of ``table_force`` (force, torques and Jacobian) in a
   compiled loop, against ``film_force`` per evaluation (warm-started along an
   orbit, the way a time integrator calls it, without and with its Jacobian);
3. the worst error ``|F_table - F| / max(|F|, F_ref)`` over 300 random states of the
   envelope (eps <= 0.9, |v| <= 0.5 c omega), where it lies, and the median.

``--no-symmetry`` builds as a film without rotational symmetry would (a THD film with
its clearance and viscosity fields): the inner film's four equal grooves otherwise
let the build solve a quarter of the nodes.
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path

import numba as nb
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests" / "bearing" / "film"))

from test_force_table import (
    _envelope,
    _force_reference,
    _inputs,
    _kernel,
    _reference,
)

from turborotor.bearing.film import FilmGrid, film_force
from turborotor.bearing.film import force_table_build as build_module
from turborotor.bearing.film.force_table import table_force
from turborotor.bearing.film.force_table_build import build_force_table

GRID = FilmGrid(72, 16)


@nb.njit(cache=True)
def _table_loop(data, states, out, jac):
    total = 0.0
    for i in range(states.shape[0]):
        table_force(data, states[i, 0], states[i, 1], states[i, 2], states[i, 3], out, jac)
        total += out[0] + jac[0, 0]
    return total


@nb.njit(cache=True)
def _film_loop(prob, work, u, states, tol, max_iter, jacobian):
    out = np.empty(4)
    k = np.empty((2, 2))
    c = np.empty((2, 2))
    total = 0.0
    for i in range(states.shape[0]):
        ex, ey, vx, vy = states[i, 0], states[i, 1], states[i, 2], states[i, 3]
        film_force(prob, work, u, ex, ey, vx, vy, tol, max_iter, 1, out, k, c, jacobian)
        total += out[0]
    return total


def _orbit(c, v_unit, half_omega, n):
    """A whirl orbit: eps 0.5 +- 0.2, whirl at 0.4 of the speed, n samples."""
    t = np.linspace(0.0, 2.0 * math.pi * 5, n)
    r = (0.5 + 0.2 * np.sin(0.3 * t)) * c
    ex, ey = r * np.cos(t), r * np.sin(t)
    whirl = 0.4 * 2.0 * half_omega if half_omega else v_unit / c
    vx, vy = -whirl * ey, whirl * ex
    return np.ascontiguousarray(np.stack([ex, ey, vx, vy], axis=1))


def _per_second(fn, n):
    fn()
    t0 = time.perf_counter()
    fn()
    return n / (time.perf_counter() - t0)


def _evaluations(table, inputs):
    c, v_unit = table.clearance, table.velocity_scale
    kernel = _kernel(inputs, v_unit)
    states = _orbit(c, v_unit, table.half_omega, 200_000)
    out, jac = np.empty(4), np.empty((2, 4))
    rate_table = _per_second(lambda: _table_loop(table.data, states, out, jac), len(states))
    few = states[:: len(states) // 2000]
    kernel.start(few[0, :2], few[0, 2:])
    args = (kernel.problem, kernel.work, kernel.state, few, kernel.tol, kernel.max_iter)
    rate_film = _per_second(lambda: _film_loop(*args, False), len(few))
    rate_film_j = _per_second(lambda: _film_loop(*args, True), len(few))
    return rate_table, rate_film, rate_film_j


def _accuracy(table, inputs, n=300):
    c, v_unit = table.clearance, table.velocity_scale
    kernel = _kernel(inputs, v_unit)
    f_ref = _force_reference(kernel, c, v_unit)
    e, v = _envelope(np.random.default_rng(11), n, c, v_unit)
    errors = []
    for ei, vi in zip(e, v, strict=True):
        exact = _reference(kernel, ei, vi)[:2]
        loads = table(ei, vi)[0][:2]
        errors.append(np.hypot(*(loads - exact)) / max(np.hypot(*exact), f_ref))
    errors = np.array(errors)
    worst = int(np.argmax(errors))
    where = (
        f"eps {np.hypot(*e[worst]) / c:.3f}, phi {math.degrees(math.atan2(*e[worst][::-1])):.0f} "
        f"deg, |v| {np.hypot(*v[worst]) / v_unit:.3f} c omega"
    )
    return errors[worst], where, float(np.median(errors))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--no-symmetry", action="store_true")
    parser.add_argument("--films", nargs="+", default=["inner", "outer"])
    parser.add_argument("--speeds", nargs="+", type=float, default=[60e3, 240e3], help="rpm")
    args = parser.parse_args()
    if args.no_symmetry:
        build_module._symmetry = lambda kernel, axes: 1
    print(f"film grid {GRID.n_theta} x {GRID.n_z}, default axes")
    first = True
    for film in args.films:
        for rpm in args.speeds:
            inputs = _inputs(film, rpm, GRID)
            table = build_force_table(**inputs)
            print(f"\n{film} film, {rpm / 1e3:.0f} krpm: {table.axes}")
            if first:  # compilation (with an empty numba cache) is in the first build
                cold = table.build_seconds
                table = build_force_table(**inputs)
                print(f"  build: first in process {cold:.1f} s", end="; ")
            first = False
            print(
                f"  build {table.build_seconds:.1f} s ({table.cold_starts} nodes rescued "
                f"from scratch or by continuation)"
            )
            rate_t, rate_f, rate_fj = _evaluations(table, inputs)
            print(
                f"  table_force {rate_t:,.0f} /s ({1e6 / rate_t:.2f} us, with Jacobian); "
                f"film_force {rate_f:,.0f} /s, with Jacobian {rate_fj:,.0f} /s "
                f"(table {rate_t / rate_fj:,.0f} x faster)"
            )
            worst, where, median = _accuracy(table, inputs)
            print(f"  worst force error {worst:.4f} at {where}; median {median:.2e}")


if __name__ == "__main__":
    main()
