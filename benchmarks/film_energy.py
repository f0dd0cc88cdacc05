"""Cost of the film energy step of the THD iteration on Case A's four films (240 krpm).

Run: ``.venv/bin/python benchmarks/film_energy.py`` (``--reps N``, default 30).

Solves Case A at 240 krpm from a cold start once, keeps the arguments of the
last iterate's four calls of :func:`turborotor.bearing.thd.films.film_energy`
(inner and outer film of both bearings: 180 x 28 and 180 x 26 cells) and prints,
per film, medians over the repetitions with the compared variants alternated in
each repetition:

- the energy step (``film_energy``: ``FilmFlow.from_solution``, the groove land
  dissipation, ``solve_film_energy``) and its parts;
- the linear solve alone: the network's substitution along the flow with the
  Schur complement on its feedback nodes (``energy.network_solve.solve``), against
  SuperLU (``splu``, the fill-reducing ordering the solver falls back to) and a
  plain ``scipy.sparse.linalg.spsolve`` of the same matrix;
- ``solve_film_energy`` with the solve sent to SuperLU, the baseline of the step;
- the largest differences of the temperatures and heat flows between the two
  ``solve_film_energy`` runs, relative to their largest magnitude.
"""

from __future__ import annotations

import argparse
import statistics
import time
from dataclasses import replace

import numpy as np
import scipy.sparse.linalg

import turborotor.bearing.thd.iterate as iterate
from turborotor.bearing import energy as fe
from turborotor.bearing.energy import network, network_solve
from turborotor.bearing.energy import solve as energy_solve
from turborotor.bearing.film import Cavitation
from turborotor.bearing.thd import case_a, films, rpm_to_rad_s, solve_thd
from turborotor.bearing.thd.grooves import land_dissipation
from turborotor.model import CavitationExchange

FIELDS = ("temperature", "outflow_temperature", "heat_wall_1", "heat_wall_2", "groove_temperature")


def _capture() -> list[tuple[tuple, dict]]:
    """The arguments of every ``film_energy`` call of one Case A solve at 240 krpm."""
    calls = []
    step = iterate.film_energy

    def spy(*args, **kwargs):
        calls.append((args, kwargs))
        return step(*args, **kwargs)

    iterate.film_energy = spy
    try:
        solve_thd(*case_a(), rpm_to_rad_s(240e3))
    finally:
        iterate.film_energy = step
    return calls


def _flow(args, kwargs):
    """The film's flow, as ``film_energy`` builds it."""
    layout, solution, viscosity = args
    return fe.FilmFlow.from_solution(
        solution,
        layout.template,
        viscosity=viscosity,
        speed_1=kwargs["speed_1"],
        speed_2=kwargs["speed_2"],
        land=layout.land,
    )


def _energy_inputs(args, kwargs):
    """What ``film_energy`` hands to ``solve_film_energy`` (as it builds them)."""
    layout, solution, viscosity = args
    settings = kwargs["settings"]
    flow = _flow(args, kwargs)
    exchange = settings.cavitation_exchange
    if exchange is CavitationExchange.INSULATED and settings.cavitation is Cavitation.JFO:
        flow = replace(flow, fraction=films.exchange_share(solution, settings))
        exchange = CavitationExchange.SCALED
    conditions = fe.FilmThermalConditions(
        wall_temperature_1=kwargs["wall_1"],
        wall_temperature_2=kwargs["wall_2"],
        supply_temperature=kwargs["supply_temperature"],
    )
    phi = land_dissipation(
        solution, layout.template, layout.land, viscosity, kwargs["speed_1"] - kwargs["speed_2"]
    )
    options = {"convection": settings.convection, "cavitation": exchange, "dissipation": phi}
    return flow, conditions, kwargs["oil"], options


def _network_of(flow, conditions, oil, options):
    """The assembled network of a solve (captured from ``solve_film_energy``)."""
    seen = []
    solve = energy_solve.network_solve.solve

    def keep(net, **kw):
        seen.append(net)
        return solve(net, **kw)

    energy_solve.network_solve.solve = keep
    try:
        fe.solve_film_energy(flow, conditions, oil, **options)
    finally:
        energy_solve.network_solve.solve = solve
    return seen[0]


def _lu_solve(flow, conditions, oil, options):
    solve = energy_solve.network_solve.solve
    energy_solve.network_solve.solve = lambda net: solve(net, max_feedback=-1)
    try:
        return fe.solve_film_energy(flow, conditions, oil, **options)
    finally:
        energy_solve.network_solve.solve = solve


def _timed(fn) -> float:
    t = time.perf_counter()
    fn()
    return time.perf_counter() - t


def _film(args, kwargs, reps: int) -> dict[str, float]:
    layout, solution, viscosity = args
    flow, conditions, oil, options = _energy_inputs(args, kwargs)
    net = _network_of(flow, conditions, oil, options)
    csc = network.matrix(net).tocsc()
    sliding = kwargs["speed_1"] - kwargs["speed_2"]
    variants = {
        "energy step (film_energy)": lambda: films.film_energy(*args, **kwargs),
        "  FilmFlow.from_solution": lambda: _flow(args, kwargs),
        "  land_dissipation": lambda: land_dissipation(
            solution, layout.template, layout.land, viscosity, sliding
        ),
        "  solve_film_energy": lambda: fe.solve_film_energy(flow, conditions, oil, **options),
        "    network solve (substitution)": lambda: network_solve.solve(net),
        "solve_film_energy, SuperLU solve": lambda: _lu_solve(flow, conditions, oil, options),
        "linear solve: SuperLU splu": lambda: network_solve.sparse_lu(net),
        "linear solve: scipy spsolve": lambda: scipy.sparse.linalg.spsolve(csc, net.rhs),
    }
    for fn in variants.values():  # warm-up (compiled kernels, caches)
        fn()
    times: dict[str, list[float]] = {name: [] for name in variants}
    for _ in range(reps):
        for name, fn in variants.items():
            times[name].append(_timed(fn))
    out = {name: statistics.median(t) for name, t in times.items()}
    fast = fe.solve_film_energy(flow, conditions, oil, **options)
    slow = _lu_solve(flow, conditions, oil, options)
    diff = 0.0
    for name in FIELDS:
        a, b = getattr(fast, name), getattr(slow, name)
        if b.size:
            diff = max(diff, float(np.max(np.abs(a - b)) / np.max(np.abs(b))))
    reference = scipy.sparse.linalg.spsolve(csc, net.rhs)
    passed = network_solve.solve(net).passed
    node_diff = float(np.max(np.abs(passed - reference)) / np.max(reference))
    out["max rel diff, fields (substitution vs SuperLU)"] = diff
    out["max rel diff, node values (vs spsolve)"] = node_diff
    out["feedback nodes"] = float(network_solve.solve(net).message.split(", ")[1].split()[0])
    out["cells"] = float(flow.thickness.size)
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--reps", type=int, default=30)
    reps = parser.parse_args().reps
    calls = _capture()
    last = calls[-4:]
    print(f"Case A, 240 krpm: {len(calls)} film_energy calls in the solve; timing the last 4")
    results = [_film(args, kwargs, reps) for args, kwargs in last]
    names = ["inner, bearing 1", "outer, bearing 1", "inner, bearing 2", "outer, bearing 2"]
    shapes = [f"{a[1].grid.n_theta} x {a[1].grid.n_z}" for a, _ in last]
    width = max(map(len, results[0]))
    print(f"{'':{width}}  " + "  ".join(f"{n:>16}" for n in names))
    print(f"{'grid':{width}}  " + "  ".join(f"{s:>16}" for s in shapes))
    for key in results[0]:
        if key == "cells":
            continue
        values = [r[key] for r in results]
        if key.startswith("max rel"):
            row = "  ".join(f"{v:16.1e}" for v in values)
        elif key == "feedback nodes":
            row = "  ".join(f"{v:16.0f}" for v in values)
        else:
            row = "  ".join(f"{v * 1e3:13.3f} ms" for v in values)
        print(f"{key:{width}}  {row}")
    mean = {k: statistics.fmean(r[k] for r in results) for k in results[0]}
    step = mean["energy step (film_energy)"]
    base = mean["solve_film_energy, SuperLU solve"] - mean["  solve_film_energy"] + step
    print()
    print(f"energy step, mean over the four films: {step * 1e3:.3f} ms (target 3 ms)")
    print(
        f"  with the SuperLU solve instead: {base * 1e3:.3f} ms ({base / step:.1f}x); "
        f"linear solve {mean['linear solve: SuperLU splu'] * 1e3:.3f} ms SuperLU, "
        f"{mean['linear solve: scipy spsolve'] * 1e3:.3f} ms spsolve, "
        f"{mean['    network solve (substitution)'] * 1e3:.3f} ms substitution"
    )


if __name__ == "__main__":
    main()
