"""Cost of the thrust-face step of the THD iteration on Case A (240 krpm).

Run: ``.venv/bin/python benchmarks/thrust.py`` (``--reps N``, default 30).

Solves Case A at 240 krpm from a cold start once and keeps the arguments of every
:func:`turborotor.bearing.thd.thrust_faces.thrust_face` call (both faces, every
iterate), then replays them and prints medians over the repetitions, the two
variants alternated in each repetition:

- ``compiled``: the pad solve as the package runs it (compiled operator, active
  set and banded Cholesky solves, compiled torque and edge flows);
- ``spsolve``: the same calls with the readable NumPy operator
  (``build_operator_reference``), the NumPy active-set loop with SciPy's sparse
  direct solves (``solve_complementarity_reference``) and the NumPy torque, the
  baseline the compiled path replaced;

per call of ``thrust_face``, per operating point (all calls of one solve), and
per pad solve (``solve_thrust_pad`` alone, at the last call's land film and
viscosity), then the largest relative differences of the land film, load,
torque and film temperature between the two variants. The remaining parts of
the package's path (cached grid data, the secant search) are shared by both.
"""

from __future__ import annotations

import argparse
import statistics
import time
from contextlib import contextmanager

import turborotor.bearing.thd.iterate as iterate
from turborotor.bearing.thd import case_a, rpm_to_rad_s, solve_thd
from turborotor.bearing.thd.thrust_faces import thrust_face
from turborotor.bearing.thrust import numpy_reference
from turborotor.bearing.thrust import solve as pad_solve


def _capture() -> list[tuple[tuple, dict]]:
    """The arguments of every ``thrust_face`` call of one Case A solve at 240 krpm."""
    calls = []
    step = iterate.thrust_face

    def spy(*args, **kwargs):
        calls.append((args, kwargs))
        return step(*args, **kwargs)

    iterate.thrust_face = spy
    try:
        solve_thd(*case_a(), rpm_to_rad_s(240e3))
    finally:
        iterate.thrust_face = step
    return calls


@contextmanager
def _spsolve_path():
    """Send the pad solve through the NumPy / SciPy reference functions."""
    saved = (pad_solve.build_operator, pad_solve.solve_complementarity, pad_solve._friction_torque)
    pad_solve.build_operator = numpy_reference.build_operator_reference
    pad_solve.solve_complementarity = numpy_reference.solve_complementarity_reference
    pad_solve._friction_torque = pad_solve._friction_torque_reference
    try:
        yield
    finally:
        (
            pad_solve.build_operator,
            pad_solve.solve_complementarity,
            pad_solve._friction_torque,
        ) = saved


def _replay(calls):
    return [thrust_face(*args, **kwargs) for args, kwargs in calls]


def _timed(fn) -> tuple[float, object]:
    start = time.perf_counter()
    out = fn()
    return time.perf_counter() - start, out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--reps", type=int, default=30)
    reps = parser.parse_args().reps

    calls = _capture()
    last_args, last_kwargs = calls[-1]
    found = thrust_face(*last_args, **last_kwargs).solution
    geometry = last_args[0]
    grid = found.grid

    def one_pad():
        return pad_solve.solve_thrust_pad(
            geometry,
            c_min=found.c_min,
            viscosity=found.mean_viscosity,
            omega=found.omega,
            grid=grid,
        )

    times = {"compiled": [], "spsolve": []}
    pad_times = {"compiled": [], "spsolve": []}
    outputs = {}
    for _ in range(reps):
        for name in ("compiled", "spsolve"):
            if name == "spsolve":
                with _spsolve_path():
                    t, outputs[name] = _timed(lambda: _replay(calls))
                    pad_times[name].append(min(_timed(one_pad)[0] for _ in range(5)))
            else:
                t, outputs[name] = _timed(lambda: _replay(calls))
                pad_times[name].append(min(_timed(one_pad)[0] for _ in range(5)))
            times[name].append(t)

    n = len(calls)
    print(
        f"Case A, 240 krpm: {n} thrust_face calls in one cold solve, grid {grid.n_r} x "
        f"{grid.n_theta}; medians of {reps} replays"
    )
    print(f"{'':28}{'compiled':>12}{'spsolve':>12}{'ratio':>9}")
    rows = (
        ("thrust_face per call, ms", {k: statistics.median(v) / n for k, v in times.items()}),
        ("thrust step per point, ms", {k: statistics.median(v) for k, v in times.items()}),
        ("solve_thrust_pad, ms", {k: statistics.median(v) for k, v in pad_times.items()}),
    )
    for label, value in rows:
        a, b = value["compiled"], value["spsolve"]
        print(f"{label:28}{a * 1e3:12.4f}{b * 1e3:12.4f}{b / a:9.2f}")

    def rel(get):
        pairs = zip(outputs["compiled"], outputs["spsolve"], strict=True)
        return max(abs(get(x) - get(y)) / abs(get(y)) for x, y in pairs)

    print("largest relative difference, compiled against spsolve:")
    print(
        f"  c_min {rel(lambda s: s.c_min):.2e}, load {rel(lambda s: s.solution.load):.2e}, "
        f"torque {rel(lambda s: s.solution.friction_torque):.2e}, "
        f"mean temperature {rel(lambda s: s.mean_temperature):.2e}"
    )


if __name__ == "__main__":
    main()
