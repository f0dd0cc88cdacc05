r"""The continuous run-up: one integration over a speed ramp of constant acceleration.

The shaft speed is ``Omega(t) = Omega_0 + alpha t`` (:class:`~turborotor.model.TransientRamp`);
the imbalance turns through ``phi(t) = Omega_0 t + alpha t^2 / 2`` and pushes with its
centrifugal force and the reaction to its tangential acceleration, the gyroscopic
matrix and the films' surface speeds follow ``Omega(t)``
(:mod:`turborotor.nonlinear.system`).

The run is integrated in chunks of ``chunk`` seconds. At each chunk's mean speed
the films take the THD's operating clearance and effective viscosity
(:func:`~.build.thd_films`), a held ring its speed ratio, and the linear
connections their coefficients; within the chunk these are constant and the
kinematics are continuous. Each chunk starts the integrator afresh from the end
state of the one before, so an uninterrupted run and one resumed from the store
(each finished chunk kept under ``continuous_<index>`` with the fingerprint of the
run's inputs) compute the same numbers, bit for bit.

The start is the static equilibrium at ``Omega_0`` plus the synchronous orbit of
the system linearised there (as each speed of the stepped run-up,
:mod:`.runup`), with a free ring at the THD's ring speed.

The result is the history at the fixed sample rate over the whole ramp, on dim
``time``, with the shaft speed on ``time`` beside it; :func:`continuous_spectra`
cuts it into sliding windows (:func:`~turborotor.signal.sliding_windows`) for the
spectra of the stepped run-up, one per window on dim ``speed`` (the window's mean
speed).
"""

from __future__ import annotations

import contextlib
import dataclasses
import hashlib
import time as _time

import numpy as np
import xarray as xr

from turborotor.model import RingKind, TransientSettings, Turbocharger, records
from turborotor.nonlinear.build import (
    TransientModel,
    build_transient,
    film_connections,
    pin_spin_ratio,
    thd_films,
)
from turborotor.nonlinear.equilibrium import EquilibriumError, state_matrix, static_equilibrium
from turborotor.nonlinear.integrate import integrate
from turborotor.nonlinear.runup import (
    _METHODS,
    EQUILIBRIUM_TOL,
    JACOBIAN_AGE,
    RUNUP_STATS,
    _model_text,
    _node_coords,
    _stored,
)
from turborotor.nonlinear.static_estimate import static_estimate
from turborotor.store import Store
from turborotor.units import rad_s_to_rpm

__all__ = [
    "chunk_key",
    "chunk_times",
    "continuous_run_up",
    "free_ring",
    "jacobian_age",
    "run_fingerprint",
]


def chunk_key(index: int) -> str:
    """Store key of the ``index``-th chunk: ``continuous_0000``."""
    return f"continuous_{index:04d}"


def chunk_times(settings: TransientSettings) -> np.ndarray:
    """First sample index of each chunk and the last one, shape (n_chunks + 1,)."""
    ramp = settings.ramp
    n = round(ramp.duration * settings.sample_rate)
    per = max(1, round(ramp.chunk * settings.sample_rate))
    return np.unique(np.r_[np.arange(0, n, per), n])


def free_ring(model: Turbocharger) -> bool:
    """Whether the model's ring spins free (a full floating ring with its own speed)."""
    b = model.bearing
    return (
        b is not None
        and model.system.ring is not None
        and (b.system.ring_kind is RingKind.FLOATING)
    )


def run_fingerprint(model: Turbocharger, settings: TransientSettings, thd_hash: str) -> str:
    """Fingerprint of a continuous run's inputs (model, settings less workers, THD)."""
    h = hashlib.sha256(_model_text(model))
    h.update(records.dumps(dataclasses.replace(settings, workers=0)).encode())
    h.update(str(thd_hash).encode())
    return h.hexdigest()[:16]


def _same_state(before: tuple, films: dict, ratio: float, speed: float) -> bool:
    """Whether the system built ``before`` (tm, films, ratio, speed) serves at ``speed``:
    the same films, ring ratio and linear connection coefficients."""
    tm, films0, ratio0, speed0 = before
    if films != films0 or ratio != ratio0:
        return False
    pattern = tm.reduced.pattern
    new, old = (pattern.coefficients(np.array([w])) for w in (speed, speed0))
    return all(np.array_equal(a, b) for a, b in zip(new, old, strict=True))


def _chunk_model(model, thd, settings, speed, cache=None) -> tuple[TransientModel, dict, float]:
    """The system at a chunk's speed; ``cache`` (a dict) keeps the last one built, which
    serves again where the operating state is the same (held films, constant springs)."""
    films, ratio = ({}, 0.0) if thd is None else thd_films(model, thd, speed)
    before = None if cache is None else cache.get("last")
    if before is not None and _same_state(before, films, ratio, speed):
        return before[0], films, ratio
    tm = build_transient(
        model,
        films,
        speed,
        ring_speed_ratio=ratio,
        output_stations=settings.output_stations,
        reduction_modes=settings.reduction_modes,
        reduction_rotations=settings.reduction_rotations,
        gravity=settings.gravity,
        free_ring=free_ring(model),
    )
    if cache is not None:
        cache["last"] = (tm, films, ratio, speed)
    return tm, films, ratio


def _start(model, settings, tm: TransientModel, films, ratio) -> np.ndarray:
    """Static equilibrium at ``Omega_0`` plus the linearised synchronous orbit."""
    s = tm.system
    n, w0 = s.n, s.speed
    omega = np.full(len(s.spin_inertia), ratio * w0)
    q = np.zeros(n)
    if films:
        est = static_estimate(
            model.system,
            films,
            w0,
            ring_speed_ratio=ratio,
            outer_spin_ratio=pin_spin_ratio(model) or 0.01,
            gravity=settings.gravity,
        )
        q = tm.coordinates(est.displacement)
    # where Newton fails the estimate starts the run; the synchronous orbit still applies
    with contextlib.suppress(EquilibriumError):
        q = static_equilibrium(s, q, omega=omega, tol=EQUILIBRIUM_TOL)
    y_eq = np.r_[q, np.zeros(n), omega]
    try:
        A = state_matrix(s, y_eq)
    except ValueError:
        return y_eq
    b = np.zeros(s.n_state, dtype=complex)
    b[n : 2 * n] = w0**2 * np.linalg.solve(s.M, s.imbalance)
    Y = np.linalg.solve(1j * w0 * np.eye(s.n_state) - A, b)
    return y_eq + Y.real


def jacobian_age(system) -> int:
    """Accepted steps a Rosenbrock-W Jacobian may serve in a continuous run-up.

    A held Jacobian saves its evaluation and the factorisation of the ``m = n + r``
    matrix, but the W method's error estimate with it holds the step shorter. Where
    the factorisation (``m^3 / 3`` multiply-adds) costs less than a few derivatives
    (``2 n^2`` each) a fresh one at every step is cheaper: on the floating-ring
    Jeffcott rotor (``n = 20``) 2,324 steps and 0.047 s against 4,712 steps and 0.077 s
    with :data:`~.runup.JACOBIAN_AGE` (0.1 s of its run-up at 600 Hz).
    """
    n, m = system.n, system.n + len(system.spin_inertia)
    return 1 if m**3 / 3 <= 8 * n**2 else JACOBIAN_AGE


def _atol(tm: TransientModel, settings: TransientSettings, speed: float) -> np.ndarray:
    """Displacements ``atol``, velocities ``atol Omega``, spin speeds ``atol Omega / c``."""
    s = tm.system
    c = min(f.clearance for f in s.films) if s.films else 1.0
    r = len(s.spin_inertia)
    a = settings.atol
    return np.r_[np.full(s.n, a), np.full(s.n, a * speed), np.full(r, a * speed / c)]


def _one_chunk(model, thd, settings, index, bounds, y0, cache=None) -> xr.Dataset:
    """Integrate chunk ``index`` from ``y0`` (``None``: the start); its part Dataset."""
    ramp = settings.ramp
    dt = 1.0 / settings.sample_rate
    j0, j1 = int(bounds[index]), int(bounds[index + 1])
    t0, t1 = j0 * dt, j1 * dt
    tm, films, ratio = _chunk_model(model, thd, settings, ramp.speed(0.5 * (t0 + t1)), cache)
    const = dataclasses.replace(tm.system, speed=float(ramp.start_speed))
    system = dataclasses.replace(const, acceleration=float(ramp.acceleration))
    if y0 is None:
        start_tm = _chunk_model(model, thd, settings, ramp.start_speed)
        start_sys = dataclasses.replace(start_tm[0].system, speed=float(ramp.start_speed))
        y0 = _start(model, settings, dataclasses.replace(start_tm[0], system=start_sys),
                    start_tm[1], start_tm[2])  # fmt: skip
    clock = _time.perf_counter()
    r = integrate(
        system,
        y0,
        t0=t0,
        t1=t0 + (j1 - j0) * dt,
        sample_rate=settings.sample_rate,
        rtol=settings.rtol,
        atol=_atol(tm, settings, ramp.speed(t1)),
        method=_METHODS[settings.method],
        jacobian_age=jacobian_age(system),
        film_names=tuple(tm.film_names),
    )
    last = index == len(bounds) - 2
    y = r["y"].values
    part = _part(model, tm, films, ratio, settings, j0, y if last else y[:-1], r.attrs)
    part["end_state"] = (("chunk", "state"), y[-1][None], {"units": "m, m/s, rad/s"})
    part["wall_time"] = (("chunk",), [_time.perf_counter() - clock], {"units": "s"})
    return part


def _part(model, tm, films, ratio, settings, j0, y, stats) -> xr.Dataset:
    """A chunk's history (dim ``time``) and its record (dim ``chunk``)."""
    s = tm.system
    n = s.n
    ramp = settings.ramp
    t = (j0 + np.arange(y.shape[0])) / settings.sample_rate
    w = ramp.speed(t)
    clear = np.array([films[f].clearance for f in tm.film_names])
    eps = np.zeros((t.size, 0))
    if s.films:
        rel = tm.film_relative(y[:, :n])
        eps = np.hypot(rel[..., 0], rel[..., 1]) / clear
    ring = y[:, 2 * n] / w if len(s.spin_inertia) else np.full(t.size, ratio)
    ch = ("chunk",)
    data = {
        "displacement": (("time", "node", "direction"), y[:, tm.node_rows], {"units": "m"}),
        "eccentricity_ratio": (("time", "film"), eps, {"units": "1"}),
        "ring_speed_ratio": (("time",), ring, {"units": "1", "long_name": "ring / shaft speed"}),
        "clearance": (("time", "film"), np.broadcast_to(clear, eps.shape), {"units": "m"}),
        "viscosity": (
            ("time", "film"),
            np.broadcast_to([films[f].viscosity for f in tm.film_names], eps.shape),
            {"units": "Pa s"},
        ),
        "chunk_start": (ch, [t[0]], {"units": "s"}),
        "integrator_status": (ch, [stats["status"]]),
        "integrator_ok": (ch, np.array([stats["ok"]], dtype=np.int8), {"units": "1"}),
        "integrate_time": (ch, [stats["wall_time"]], {"units": "s"}),
    }
    for name in RUNUP_STATS:
        data[name] = (ch, [stats[name]], {"units": "s" if name.endswith("_step") else "1"})
    coords = {
        "time": ("time", t, {"units": "s"}),
        "speed": ("time", rad_s_to_rpm(w), {"units": "rpm"}),
        "speed_rad_s": ("time", w, {"units": "rad/s"}),
        "direction": ("direction", ["x", "y"]),
        "film": ("film", list(tm.film_names)),
        **_node_coords(model, tm.nodes),
    }
    return xr.Dataset(data, coords=coords)


def continuous_run_up(
    model: Turbocharger,
    thd: xr.Dataset | None,
    settings: TransientSettings | None = None,
    *,
    store: Store | None = None,
    progress=None,
) -> xr.Dataset:
    """The continuous run-up of ``model`` on the films of a THD result.

    Parameters
    ----------
    model : Turbocharger
        With a ``[bearing]`` section (film geometry) and film connections.
    thd : xarray.Dataset or None
        The THD result over speeds that cover the ramp's (``None`` for a model
        without films: a rotor on linear connections).
    settings : TransientSettings, optional
        With a ``ramp`` (default: ``model.analysis.transient``).
    store : Store, optional
        Where each finished chunk is kept; a rerun resumes after the last one found.
    progress : callable, optional
        ``progress(done, total, note)`` at the start and after each chunk.

    Returns
    -------
    xarray.Dataset
        Dims ``time`` (s, the fixed-rate samples of the whole ramp), ``node``
        (``body``, ``station``, ``z``), ``direction`` (x, y), ``film``, ``chunk``,
        ``state``. On ``time``: the coordinates ``speed`` (rpm) and ``speed_rad_s``,
        ``displacement`` (m), ``eccentricity_ratio`` of each film, the films'
        ``clearance`` (m) and ``viscosity`` (Pa s) of the chunk, ``ring_speed_ratio``
        (the free ring's spin state over the shaft speed, or the held ratio). On
        ``chunk``: ``chunk_start`` (s), ``end_state`` and the integrator statistics.
    """
    settings = settings or model.analysis.transient
    if settings is None or settings.ramp is None:
        raise ValueError("the model asks for no continuous run-up ([analysis.transient] mode)")
    progress = progress or (lambda done, total, note="": None)
    if thd is None and film_connections(model):
        raise ValueError("the continuous run-up of a model with films needs a THD result")
    thd_hash = "" if thd is None else str(thd.attrs.get("inputs_hash", ""))
    bounds = chunk_times(settings)
    total = bounds.size - 1
    print_ = run_fingerprint(model, settings, thd_hash)
    parts: list[xr.Dataset] = []
    while len(parts) < total:
        found = _stored(store, chunk_key(len(parts)), f"{print_}-{len(parts)}")
        if found is None:
            break
        parts.append(found)
    progress(len(parts), total, "")
    cache: dict = {}
    for i in range(len(parts), total):
        y0 = None if i == 0 else parts[-1]["end_state"].values[0]
        part = _one_chunk(model, thd, settings, i, bounds, y0, cache)
        if store is not None:
            store.save(chunk_key(i), part, f"{print_}-{i}")
        parts.append(part)
        rpm = rad_s_to_rpm(settings.ramp.speed(bounds[i + 1] / settings.sample_rate))
        progress(len(parts), total, f"{rpm / 1e3:.1f} krpm")
    history = [p.drop_dims("chunk") for p in parts]
    record = [p.drop_dims("time") for p in parts]
    ds = xr.concat(history, dim="time", data_vars="minimal", coords="minimal",
                   compat="override")  # fmt: skip
    ds = ds.merge(xr.concat(record, dim="chunk"), compat="override")
    ds.attrs.update(_attrs(settings, thd_hash))
    return ds


def _attrs(settings: TransientSettings, thd_hash: str) -> dict:
    ramp = settings.ramp
    return {
        "analysis": "transient",
        "mode": "continuous",
        "title": "turborotor nonlinear transient: continuous run-up",
        "method": settings.method.value,
        "rtol": settings.rtol,
        "atol_m": settings.atol,
        "forces": settings.forces.value,
        "start_speed_rad_s": ramp.start_speed,
        "end_speed_rad_s": ramp.end_speed,
        "acceleration_rad_s2": ramp.acceleration,
        "duration_s": ramp.duration,
        "chunk_s": ramp.chunk,
        "sample_rate_hz": settings.sample_rate,
        "window_s": settings.window,
        "overlap": ramp.overlap,
        "gravity_m_s2": settings.gravity,
        "rub_fraction": settings.rub_fraction,
        "thd_fingerprint": thd_hash,
        "transient_settings": records.dumps(dataclasses.replace(settings, workers=0)),
        "conventions": "x horizontal, y vertical (gravity along -y), rotation from +x to +y",
    }
