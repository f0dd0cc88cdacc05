"""Run one integrator of the transient: :func:`integrate` -> samples and statistics.

Each method's compiled loop (``dopri5.solve``, ``rosenbrock.solve``) calls the
compiled equations directly, so nothing in Python runs per step and the
compiled code is cached across processes (a jitted function passed as an
argument would make the cache miss every run).
"""

from __future__ import annotations

import enum
import time

import numpy as np
import xarray as xr

from turborotor.nonlinear.films import FAILURE_REASONS, NOT_CONVERGED, OUTSIDE_CLEARANCE
from turborotor.nonlinear.integrate import dopri5, rosenbrock
from turborotor.nonlinear.integrate.base import FILM_FAILURE, STAT_NAMES, SUCCESS, make_work
from turborotor.nonlinear.system import TransientSystem

__all__ = ["Method", "integrate"]

_STATUS = {0: "ok", 1: "max_steps reached", 2: "film failure"}


def _status(status: int, last_failure: np.ndarray, names) -> str:
    """The run's status in words; a film failure names the film and why it failed."""
    text = _STATUS.get(status, str(status))
    if status == FILM_FAILURE and last_failure[0] >= 0:
        f, code = int(last_failure[0]), int(last_failure[1])
        film = names[f] if names is not None else f"film {f}"
        text += f" ({FAILURE_REASONS.get(code, f'status {code}')}: {film})"
    return text


class Method(enum.Enum):
    """Integrator of :func:`integrate`."""

    DOPRI5 = "dopri5"  #: explicit Dormand-Prince 5(4)
    ROS34PW2 = "ros34pw2"  #: linearly implicit Rosenbrock-W 3(2), for stiff films


_MODULES = {Method.DOPRI5: dopri5, Method.ROS34PW2: rosenbrock}


def _atol_vector(system: TransientSystem, atol) -> np.ndarray:
    a = np.broadcast_to(np.asarray(atol, dtype=float), (system.n_state,)).copy()
    if not np.all(a > 0):
        raise ValueError("atol must be positive")
    return a


def integrate(
    system: TransientSystem,
    y0: np.ndarray,
    *,
    t0: float = 0.0,
    t1: float,
    sample_rate: float,
    rtol: float = 1e-6,
    atol: float | np.ndarray = 1e-9,
    method: Method = Method.ROS34PW2,
    h0: float = 0.0,
    h_max: float = np.inf,
    max_steps: int = 10_000_000,
    jacobian_age: int = 1,
    film_names: tuple[str, ...] | None = None,
) -> xr.Dataset:
    """Integrate the transient from ``y0`` at ``t0`` to ``t1``, sampled at a fixed rate.

    Parameters
    ----------
    system : TransientSystem
    y0 : ndarray, shape (N,)
        Initial state ``[q, q', omega_k]``.
    t1 : float
        End time, s.
    sample_rate : float
        Output samples per second (the samples are ``t0 + j / sample_rate``).
    rtol : float
    atol : float or ndarray of shape (N,)
        Tolerances of the weighted RMS error norm (per state component; give the
        displacements, velocities and spin speeds their own scales).
    method : Method
    h0, h_max : float
        First step (0: automatic) and largest step, s.
    max_steps : int
        Limit of step attempts.
    jacobian_age : int
        Implicit methods: accepted steps one Jacobian and its factorisation may
        serve (1: fresh at every step); see :mod:`.rosenbrock`.
    film_names : tuple of str, optional
        Names of ``system.films`` for the status of a run that a film stopped.

    Returns
    -------
    xarray.Dataset
        ``y`` (time, state) with coordinate ``time`` (s); attrs: the statistics
        (``steps``, ``rejected``, ``film_failures``, ``derivative_evaluations``,
        ``jacobian_evaluations``, ``factorisations``, ``max_error`` and ``mean_error``
        (local error norms of the accepted steps, relative to the tolerance: <= 1),
        ``min_step``, ``max_step``, ``t_end``), ``status``, ``wall_time``; per film
        ``film_extrapolated`` (table evaluations beyond its nodes) and
        ``film_newton_steps`` (Newton steps of a Reynolds film),
        ``film_outside_clearance`` and ``film_not_converged`` (failed evaluations:
        each shortens the step, and where they stop the run, ``status`` names the
        film and the reason), ``film_rescues`` (evaluations of a Reynolds film whose
        solve from the committed state failed and a continuation from the committed
        kinematics reached) and ``film_fallbacks`` (evaluations of a JFO Reynolds film
        that took its Swift-Stieber twin, :mod:`~turborotor.nonlinear.films`).
    """
    if not (np.isfinite(t1) and t1 > t0):
        raise ValueError(f"t1 must be finite and after t0, got {t1!r}")
    if not sample_rate > 0:
        raise ValueError(f"sample_rate must be positive, got {sample_rate!r}")
    if not 0 < rtol < 1:
        raise ValueError(f"rtol must be in (0, 1), got {rtol!r}")
    if int(jacobian_age) < 1:
        raise ValueError(f"jacobian_age must be at least 1, got {jacobian_age!r}")
    y0 = np.asarray(y0, dtype=float)
    if y0.shape != (system.n_state,) or not np.all(np.isfinite(y0)):
        raise ValueError(f"y0 must be finite with shape ({system.n_state},)")
    module = _MODULES[Method(method)]
    dt = 1.0 / sample_rate
    n_out = int(np.floor((t1 - t0) / dt * (1 + 1e-12))) + 1
    s = system.arrays()
    system.start_films(s, y0)
    w = make_work(system.n, system.n_state, module.N_STAGES)
    w.y[:] = y0
    samples = np.full((n_out, system.n_state), np.nan)
    stats = np.zeros(len(STAT_NAMES))
    start = time.perf_counter()
    status = module.solve(
        s, float(t0), float(t1), dt, float(rtol), _atol_vector(system, atol),
        float(h0), float(h_max), int(max_steps), int(jacobian_age), w, samples, stats,
    )  # fmt: skip
    wall = time.perf_counter() - start
    record = dict(zip(STAT_NAMES, stats.tolist(), strict=True))
    steps = max(record["steps"], 1.0)
    attrs = {k: (int(v) if k not in ("max_error", "sum_error", "min_step", "max_step", "t_end")
                 else float(v)) for k, v in record.items() if k != "status"}  # fmt: skip
    attrs.pop("sum_error")
    attrs["mean_error"] = record["sum_error"] / steps
    attrs["status"] = _status(int(status), s.film_data.last_failure, film_names)
    attrs["ok"] = int(status == SUCCESS)
    attrs["method"] = Method(method).value
    attrs["rtol"] = float(rtol)
    attrs["jacobian_age"] = int(jacobian_age)
    attrs["wall_time"] = wall
    attrs["speed_rad_s"] = float(system.speed)
    attrs["film_extrapolated"] = s.film_data.extrapolated.tolist()
    attrs["film_newton_steps"] = s.film_data.newton_steps.tolist()
    attrs["film_outside_clearance"] = s.film_data.failures[:, OUTSIDE_CLEARANCE].tolist()
    attrs["film_not_converged"] = s.film_data.failures[:, NOT_CONVERGED].tolist()
    attrs["film_rescues"] = s.film_data.rescue_calls.tolist()
    attrs["film_fallbacks"] = s.film_data.fallback_calls.tolist()
    time_ = t0 + dt * np.arange(n_out)
    return xr.Dataset(
        {"y": (("time", "state"), samples, {"description": "state [q, dq/dt, omega_k]"})},
        coords={"time": ("time", time_, {"units": "s"}), "state": np.arange(system.n_state)},
        attrs=attrs,
    )
