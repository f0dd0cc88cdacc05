r"""The stepped run-up: the nonlinear transient at each speed of a sweep (spec page 04).

At each speed: the films at the THD's operating state (:func:`~.build.thd_films`),
the system (:func:`~.build.build_transient`), the short-bearing estimate of the
static equilibrium (:func:`~.static_estimate.static_estimate`), Newton from it
(:func:`~.equilibrium.static_equilibrium`; where Newton fails the estimate is the
start, and the result says so), the integration over ``duration``, and the last
``window`` of the kept stations' ``x, y`` and of the films' eccentricity ratios.

The start is the static equilibrium plus the synchronous orbit of the system
linearised there,

.. math::

    y(0) = y^* + \operatorname{Re} Y, \qquad
    (i \Omega I - A)\, Y = \begin{bmatrix} 0 \\ \Omega^2 M^{-1} u \end{bmatrix},

with ``A`` the state matrix at the equilibrium :math:`y^*`: the imbalance is then
in step with the motion from the first instant, and the reduced structure's
lightly damped high modes (above the reduction's frequency limit, artefacts of
the truncation) are not struck by a sudden load, which would otherwise hold the
error-controlled step to their period (about a hundred times more steps, measured
on the reference turbocharger). With ``start = "previous"`` a speed starts from
the end state of the speed before.

Independent speeds run in parallel threads of this process, the longest first:
the compiled step loop releases the GIL, so the threads share the cores with no
process start, no imports and no load of the compiled code per worker (on Case B
about 2.5 s of CPU time per worker process, an eighth of the whole run-up), and the
Python around each integration (the system's build, the equilibrium, the result,
some 0.1 s a speed) is short beside it. Each system's compiled arrays and scratch
buffers are its own (:meth:`~.system.TransientSystem.arrays`), so the threads
share nothing that they write. The dense algebra of the run-up (the equilibrium's
and the start's solves, a few hundred DOFs at most) runs on one BLAS thread:
threaded BLAS at these sizes spends more in its threads' start and spin than it
saves (on Case B 0.21 s of CPU time per speed against 0.04 s), and one thread per
worker keeps the results the same whatever the number of workers.

Each finished speed is kept in a :class:`~turborotor.store.Store` under
``transient_<index>_<rpm>rpm`` with the fingerprint of its inputs, so a rerun loads
it bit for bit.
"""

from __future__ import annotations

import concurrent.futures as cf
import dataclasses
import hashlib
import os
import pickle
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import xarray as xr
from threadpoolctl import threadpool_limits

from turborotor.model import (
    FilmForces,
    StationRef,
    TransientMethod,
    TransientSettings,
    TransientStart,
    Turbocharger,
    records,
)
from turborotor.nonlinear.build import TransientModel, build_transient, pin_spin_ratio, thd_films
from turborotor.nonlinear.equilibrium import EquilibriumError, state_matrix, static_equilibrium
from turborotor.nonlinear.integrate import Method, integrate
from turborotor.nonlinear.static_estimate import ShortFilm, static_estimate
from turborotor.nonlinear.tiers import film_tables, tier_films, tier_of, with_tier
from turborotor.store import DamagedEntryError, Store
from turborotor.units import rad_s_to_rpm

__all__ = ["RUNUP_STATS", "part_key", "run_up", "speed_fingerprint"]

#: integrator statistics recorded per speed
RUNUP_STATS = (
    "steps",
    "rejected",
    "film_failures",
    "derivative_evaluations",
    "jacobian_evaluations",
    "factorisations",
    "max_error",
    "mean_error",
    "min_step",
    "max_step",
)

#: Newton's tolerance on the largest acceleration over that of the static load: the
#: round-off floor of the reduced model's stiff modal coordinates lies near 1e-6
EQUILIBRIUM_TOL = 1e-5

_METHODS = {TransientMethod.ROSENBROCK: Method.ROS34PW2, TransientMethod.DOPRI5: Method.DOPRI5}

Progress = Callable[[int, int, str], None]


def part_key(index: int, speed: float) -> str:
    """Store key of the ``index``-th speed (rad/s): ``transient_000_30000rpm``."""
    return f"transient_{index:03d}_{rad_s_to_rpm(speed):.0f}rpm"


def _model_text(model: Turbocharger) -> bytes:
    if model.source is not None:
        return model.source.text.encode()
    return pickle.dumps((model.system, model.bearing), protocol=4)


def speed_fingerprint(
    model: Turbocharger,
    settings: TransientSettings,
    thd_hash: str,
    films: dict[str, ShortFilm],
    speed: float,
    before: tuple[float, ...] = (),
) -> str:
    """Fingerprint of one speed's inputs: the model, the settings (less ``workers``),
    the THD result's ``inputs_hash``, the films used, the speed and, for a chained
    start, the speeds before it."""
    h = hashlib.sha256(_model_text(model))
    h.update(records.dumps(dataclasses.replace(settings, workers=0)).encode())
    h.update(str(thd_hash).encode())
    h.update(repr(sorted((k, dataclasses.astuple(v)) for k, v in films.items())).encode())
    h.update(repr((float(speed), tuple(float(b) for b in before))).encode())
    return h.hexdigest()[:16]


@dataclass(frozen=True, slots=True, kw_only=True)
class _Job:
    """What one speed needs (picklable, for a worker process)."""

    index: int
    model: Turbocharger
    settings: TransientSettings
    films: dict[str, ShortFilm]
    ring_speed_ratio: float
    speed: float
    y0: np.ndarray | None = None
    tables: dict | None = None  # {film: ForceTable} of tier FORCE_TABLE


def _synchronous_start(tm: TransientModel, q: np.ndarray) -> np.ndarray:
    """Static equilibrium plus the linearised synchronous orbit (module notes)."""
    s = tm.system
    n = s.n
    y_eq = np.r_[q, np.zeros(n)]
    try:
        A = state_matrix(s, y_eq)
    except ValueError:
        return y_eq
    b = np.zeros(2 * n, dtype=complex)
    b[n:] = s.speed**2 * np.linalg.solve(s.M, s.imbalance)
    Y = np.linalg.solve(1j * s.speed * np.eye(2 * n) - A, b)
    return y_eq + Y.real


def _equilibrium(job: _Job, tm: TransientModel) -> tuple[np.ndarray, str, int]:
    """Newton from the short-bearing estimate; the estimate where Newton fails."""
    est = static_estimate(
        job.model.system,
        job.films,
        job.speed,
        ring_speed_ratio=job.ring_speed_ratio,
        outer_spin_ratio=pin_spin_ratio(job.model) or 0.01,
        gravity=job.settings.gravity,
    )
    p0 = tm.coordinates(est.displacement)
    try:
        return static_equilibrium(tm.system, p0, tol=EQUILIBRIUM_TOL), "newton", 1
    except EquilibriumError as exc:
        return p0, f"short-bearing estimate (Newton failed: {exc})", 0


#: accepted steps a Rosenbrock-W Jacobian and its factorisation are held for (the W
#: method keeps its order with any Jacobian): a third of the factorisations at the
#: default tolerances, total motion within 1e-3 of fresh Jacobians every step
JACOBIAN_AGE = 10


def _atol(tm: TransientModel, settings: TransientSettings) -> np.ndarray:
    n = tm.system.n
    return np.r_[np.full(n, settings.atol), np.full(n, settings.atol * tm.system.speed)]


def _one_speed(job: _Job) -> xr.Dataset:
    """The retained window of one speed, with its statistics (a worker's task)."""
    start = time.perf_counter()
    tm, q, eq_status, converged = _speed_system(job)
    y0 = _synchronous_start(tm, q) if job.y0 is None else job.y0
    r = _integrate(tm, job.settings, y0)
    keep = job.settings.samples_kept
    y = r["y"].values[-keep:]
    t = r["time"].values[-keep:]
    part = _part(job, tm, y, t, r.attrs, (eq_status, converged, q))
    part["wall_time"] = (("speed",), [time.perf_counter() - start], {"units": "s"})
    return _tier_statistics(part, r.attrs)


def _speed_system(job: _Job) -> tuple[TransientModel, np.ndarray, str, int]:
    """The transient model of one speed on its film tier, and its static equilibrium:
    ``(model, q, status, converged)``."""
    s = job.settings
    tm = build_transient(
        job.model,
        job.films,
        job.speed,
        ring_speed_ratio=job.ring_speed_ratio,
        output_stations=s.output_stations,
        reduction_modes=s.reduction_modes,
        reduction_rotations=s.reduction_rotations,
        gravity=s.gravity,
    )
    tm = _film_tier(job, tm)
    return (tm, *_equilibrium(job, tm))


def _integrate(tm: TransientModel, s: TransientSettings, y0: np.ndarray) -> xr.Dataset:
    """One speed's integration over ``s.duration`` from ``y0``, all samples."""
    return integrate(
        tm.system,
        y0,
        t1=s.duration,
        sample_rate=s.sample_rate,
        rtol=s.rtol,
        atol=_atol(tm, s),
        method=_METHODS[s.method],
        jacobian_age=JACOBIAN_AGE,
        film_names=tuple(tm.film_names),
    )


def _film_tier(job: _Job, tm: TransientModel) -> TransientModel:
    """The transient model with the films of ``job.settings.forces``
    (:mod:`~.tiers`)."""
    tier = tier_of(job.settings.forces)
    if job.settings.forces is FilmForces.SHORT:
        return tm
    films = tier_films(job.model, job.films, job.speed, job.ring_speed_ratio)
    return with_tier(tm, tier, films, job.tables)


def _tier_statistics(part: xr.Dataset, stats: dict) -> xr.Dataset:
    """Per film: table evaluations beyond the nodes, Newton steps of Reynolds films,
    failed evaluations (outside the clearance, Newton not converged), Reynolds
    evaluations a continuation rescued, and those that took the Swift-Stieber film."""
    for name, key in (
        ("table_extrapolated", "film_extrapolated"),
        ("reynolds_newton_steps", "film_newton_steps"),
        ("film_outside_clearance", "film_outside_clearance"),
        ("film_not_converged", "film_not_converged"),
        ("reynolds_rescues", "film_rescues"),
        ("reynolds_fallbacks", "film_fallbacks"),
    ):
        part[name] = (("speed", "film"), np.array([stats[key]], dtype=np.int64), {"units": "1"})
    return part


def _job_tables(
    model: Turbocharger, settings: TransientSettings, jobs: list[_Job], store: Store | None
) -> tuple[list[_Job], dict[str, float]]:
    """Tier ``FORCE_TABLE``: each job with its films' tables (from ``store`` or built,
    then kept there); and the build time of each table built."""
    if settings.forces is not FilmForces.TABLE:
        return jobs, {}
    out, built = [], {}
    for job in jobs:
        films = tier_films(model, job.films, job.speed, job.ring_speed_ratio)
        tables, times = film_tables(films, store)
        built.update(times)
        out.append(dataclasses.replace(job, tables=tables))
    return out, built


def _part(job: _Job, tm: TransientModel, y, t, stats, equilibrium) -> xr.Dataset:
    n = tm.system.n
    eq_status, converged, q_eq = equilibrium
    disp = y[:, tm.node_rows]  # (time, node, direction)
    clear = np.array([job.films[f].clearance for f in tm.film_names])
    rel = tm.film_relative(y[:, :n])  # (time, film, 2)
    eps = np.hypot(rel[..., 0], rel[..., 1]) / clear
    eps_eq = np.hypot(*tm.film_relative(q_eq).T) / clear
    # a failed integration leaves NaN samples: its minimum film is NaN too
    h_min = clear * (1.0 - np.max(eps, axis=0))
    sp = ("speed",)
    data = {
        "displacement": (("speed", "time", "node", "direction"), disp[None], {"units": "m"}),
        "eccentricity_ratio": (("speed", "time", "film"), eps[None], {"units": "1"}),
        "min_film": (("speed", "film"), h_min[None], {"units": "m"}),
        "clearance": (("speed", "film"), clear[None], {"units": "m"}),
        "viscosity": (
            ("speed", "film"),
            np.array([[job.films[f].viscosity for f in tm.film_names]]),
            {"units": "Pa s"},
        ),
        "static_eccentricity_ratio": (("speed", "film"), eps_eq[None], {"units": "1"}),
        "end_state": (("speed", "state"), y[-1][None], {"units": "m, m/s"}),
        "equilibrium_converged": (sp, np.array([converged], dtype=np.int8), {"units": "1"}),
        "equilibrium": (sp, np.array([eq_status])),
        "integrator_status": (sp, np.array([stats["status"]])),
        "integrator_ok": (sp, np.array([stats["ok"]], dtype=np.int8), {"units": "1"}),
        "integrate_time": (sp, [stats["wall_time"]], {"units": "s"}),
        "ring_speed_ratio": (sp, [tm.ring_speed_ratio], {"units": "1"}),
        "coordinates": (sp, [n], {"units": "1", "description": "reduced coordinates"}),
    }
    for name in RUNUP_STATS:
        data[name] = (sp, [stats[name]], {"units": "s" if name.endswith("_step") else "1"})
    coords = {
        "speed": ("speed", [rad_s_to_rpm(job.speed)], {"units": "rpm"}),
        "speed_rad_s": ("speed", [job.speed], {"units": "rad/s"}),
        "time": ("time", t, {"units": "s"}),
        "direction": ("direction", ["x", "y"]),
        "film": ("film", list(tm.film_names)),
        **_node_coords(job.model, tm.nodes),
    }
    return xr.Dataset(data, coords=coords)


def _node_coords(model: Turbocharger, nodes: tuple[StationRef, ...]) -> dict:
    bodies = model.system.bodies
    return {
        "node": ("node", np.arange(len(nodes))),
        "body": ("node", np.array([r.body for r in nodes])),
        "station": ("node", np.array([r.station for r in nodes], dtype=int)),
        "station_name": (
            "node",
            np.array([str(bodies[r.body].station_labels[r.station]) for r in nodes], dtype=str),
        ),
        "z": (
            "node",
            np.array([float(bodies[r.body].positions[r.station]) for r in nodes]),
            {"units": "m"},
        ),
    }


def _worker_count(settings: TransientSettings, jobs: int, workers: int | None) -> int:
    w = settings.workers if workers is None else workers
    if w == 0:
        w = os.cpu_count() or 1
    return max(1, min(w, jobs))


def _stored(store: Store | None, key: str, fingerprint: str) -> xr.Dataset | None:
    if store is None or not store.has(key):
        return None
    try:
        return store.load(key, fingerprint)
    except DamagedEntryError:
        return None


def run_up(
    model: Turbocharger,
    thd: xr.Dataset,
    settings: TransientSettings | None = None,
    *,
    store: Store | None = None,
    progress: Progress | None = None,
    workers: int | None = None,
) -> xr.Dataset:
    """The stepped run-up of ``model`` on the films of a THD result.

    Parameters
    ----------
    model : Turbocharger
        With a ``[bearing]`` section (film geometry) and film connections.
    thd : xarray.Dataset
        The THD result (``thd.nc``) over speeds that cover the run-up's.
    settings : TransientSettings, optional
        Default: ``model.analysis.transient``.
    store : Store, optional
        Where each finished speed is kept (and found on a rerun).
    progress : callable, optional
        ``progress(done, total, note)`` at the start and after each speed.
    workers : int, optional
        Threads for independent speeds (default: the settings'; 1 runs them in turn).

    Returns
    -------
    xarray.Dataset
        Dims ``speed`` (rpm as the file wrote it, ``speed_rad_s`` beside), ``time``
        (s, the retained window), ``node`` (``body``, ``station``, ``z``),
        ``direction`` (x, y), ``film``, ``state``: ``displacement`` (m),
        ``eccentricity_ratio`` of each film, ``min_film`` (m) over the window, the
        films' ``clearance`` and ``viscosity``, the integrator statistics and the
        equilibrium status per speed.
    """
    settings = settings or model.analysis.transient
    if settings is None:
        raise ValueError("the model asks for no transient ([analysis.transient])")
    progress = progress or (lambda done, total, note="": None)
    thd_hash = str(thd.attrs.get("inputs_hash", ""))
    speeds = np.asarray(settings.speeds, dtype=float)
    jobs, keys, prints = [], [], []
    chained = settings.start is TransientStart.PREVIOUS
    for i, w in enumerate(speeds):
        films, ratio = thd_films(model, thd, float(w))
        before = tuple(speeds[:i]) if chained else ()
        keys.append(part_key(i, float(w)))
        prints.append(speed_fingerprint(model, settings, thd_hash, films, float(w), before))
        jobs.append(_Job(index=i, model=model, settings=settings, films=films,
                         ring_speed_ratio=ratio, speed=float(w)))  # fmt: skip
    parts: dict[int, xr.Dataset] = {}
    for i in range(len(jobs)):
        found = _stored(store, keys[i], prints[i])
        if found is not None:
            parts[i] = found
    total = len(jobs)
    progress(len(parts), total, "")

    def finished(i: int, part: xr.Dataset) -> None:
        parts[i] = part
        if store is not None:
            store.save(keys[i], part, prints[i])
        progress(len(parts), total, f"{rad_s_to_rpm(jobs[i].speed) / 1e3:.0f} krpm")

    todo, _ = _job_tables(model, settings, [j for j in jobs if j.index not in parts], store)
    with threadpool_limits(limits=1, user_api="blas"):  # module notes: one BLAS thread
        if chained:
            for job in todo:
                prev = parts.get(job.index - 1)
                y0 = None if prev is None else prev["end_state"].values[0]
                finished(job.index, _one_speed(dataclasses.replace(job, y0=y0)))
        else:
            _run_parallel(todo, _worker_count(settings, len(todo), workers), finished)
    ds = xr.concat([parts[i] for i in range(total)], dim="speed", join="outer")
    ds.attrs.update(_attrs(settings, thd_hash))
    return ds


def _run_parallel(jobs: list[_Job], workers: int, finished) -> None:
    if workers <= 1:
        for job in jobs:
            finished(job.index, _one_speed(job))
        return
    with cf.ThreadPoolExecutor(max_workers=workers) as pool:
        futures = {pool.submit(_one_speed, job): job.index for job in _longest_first(jobs)}
        try:
            for fut in cf.as_completed(futures):
                finished(futures[fut], fut.result())
        except BaseException:
            for fut in futures:
                fut.cancel()
            raise


def _longest_first(jobs: list[_Job]) -> list[_Job]:
    """The jobs by falling cost, for a short tail on the workers (longest processing
    time first). A speed's steps follow its revolutions (tens of steps per revolution
    at any speed, the error control resolving the synchronous orbit), so its cost
    grows with the speed at a common duration."""
    return sorted(jobs, key=lambda job: -job.speed * job.settings.duration)


def _attrs(settings: TransientSettings, thd_hash: str) -> dict:
    return {
        "analysis": "transient",
        "title": "turborotor nonlinear transient: stepped run-up",
        "method": settings.method.value,
        "rtol": settings.rtol,
        "atol_m": settings.atol,
        "forces": settings.forces.value,
        "start": settings.start.value,
        "duration_s": settings.duration,
        "sample_rate_hz": settings.sample_rate,
        "window_s": settings.window,
        "gravity_m_s2": settings.gravity,
        "rub_fraction": settings.rub_fraction,
        "thd_fingerprint": thd_hash,
        "transient_settings": records.dumps(dataclasses.replace(settings, workers=0)),
        "conventions": "x horizontal, y vertical (gravity along -y), rotation from +x to +y",
    }
