"""Calibration of a body's section properties to measured free-free frequencies.

An impact test of the bare rotor gives its first elastic free-free natural
frequencies; a finite element model reproduces them only after the properties
that the drawings leave uncertain (wheel hub stiffness, the effective section of
clamped sleeves, a relieved neck) are tuned. :func:`calibrate` fits chosen factors
of element *groups* so that the computed frequencies match the measured ones, in
the bounded least-squares sense

.. math::

    \\min_{\\mathbf{p}} \\sum_{i=1}^{n_t}
    \\left(\\frac{f_i(\\mathbf{p})}{\\hat f_i} - 1\\right)^2,
    \\qquad p_j^{lo} \\le p_j \\le p_j^{hi},

with ``f_i`` the i-th elastic free-free frequency of the model and ``\\hat f_i``
the measured one. The fit works on ``log p`` (the factors are positive and span
decades) with SciPy's trust-region reflective method [1]_.

Two kinds of factor (:class:`CalibrationQuantity`):

- ``DIAMETER_SCALE`` ``s`` multiplies the outer and inner diameters of every
  element of the group; mass, rotary inertia and stiffness all change
  (``EI`` as ``s^4``, ``rho A`` as ``s^2``, so a slender section's bending
  frequency goes as ``s``);
- ``STIFFNESS_FACTOR`` ``k`` sets the element ``stiffness_factor`` (it multiplies
  E and G) of every element of the group; the mass does not change, so a
  calibration with stiffness factors alone keeps the measured mass and centre of
  mass of the rotor.

The free-free frequencies come from an injected function ``frequencies(body,
n_modes)``; by default :func:`turborotor.linear.free_free_modes`.

References
----------
.. [1] M. A. Branch, T. F. Coleman, Y. Li, "A subspace, interior, and conjugate
   gradient method for large-scale bound-constrained minimization problems",
   SIAM J. Sci. Comput. 21 (1999) 1-23.
.. [2] M. I. Friswell, J. E. Mottershead, Finite Element Model Updating in
   Structural Dynamics, Kluwer (1995), Chapter 6 (sensitivity-based updating).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
import xarray as xr

from turborotor.model import Body
from turborotor.model.analysis import CalibrationParameter, CalibrationQuantity

__all__ = [
    "CalibrationParameter",
    "CalibrationQuantity",
    "CalibrationResult",
    "FrequencyFunction",
    "apply_parameters",
    "calibrate",
    "parameter_label",
]

#: ``frequencies(body, n_modes) -> ndarray (n_modes,)``: the lowest ``n_modes``
#: elastic free-free natural frequencies of ``body`` in Hz, ascending.
FrequencyFunction = Callable[[Body, int], np.ndarray]


def parameter_label(parameter: CalibrationParameter) -> str:
    """``"group:quantity"``, the parameter's name in results."""
    return f"{parameter.group}:{parameter.quantity.value}"


@dataclass(frozen=True, slots=True, kw_only=True)
class CalibrationResult:
    """The outcome of :func:`calibrate`.

    Attributes
    ----------
    body : Body
        The tuned body (the best fit found, also when not converged).
    parameters : tuple of CalibrationParameter
        As given.
    values : tuple of float
        The fitted factor of each parameter, in the order of ``parameters``.
    dataset : xarray.Dataset
        Parameter values and bounds (dim ``parameter``), target, initial and
        computed frequencies and relative errors (dim ``mode``); solver status
        in ``attrs``.
    converged : bool
        True if every target is matched within the tolerance.
    message : str
        What happened, in words; names the parameters stuck at a bound.
    """

    body: Body
    parameters: tuple[CalibrationParameter, ...]
    values: tuple[float, ...]
    dataset: xr.Dataset
    converged: bool
    message: str

    def value_of(self, group: str, quantity: CalibrationQuantity) -> float:
        """The fitted value of the parameter acting on ``group`` with ``quantity``."""
        for parameter, value in zip(self.parameters, self.values, strict=True):
            if parameter.group == group and parameter.quantity is quantity:
                return value
        raise KeyError(f"no calibration parameter for group {group!r} and {quantity.value}")


def apply_parameters(
    body: Body, parameters: Sequence[CalibrationParameter], values: Sequence[float]
) -> Body:
    """A copy of ``body`` with the calibration ``values`` applied to its groups.

    Parameters
    ----------
    body : Body
    parameters : sequence of CalibrationParameter
    values : sequence of float
        One positive factor per parameter.

    Returns
    -------
    Body
        Diameter scales multiply the diameters of ``body``; stiffness factors
        replace the elements' ``stiffness_factor``.
    """
    if len(parameters) != len(values):
        raise ValueError(f"{len(parameters)} calibration parameters but {len(values)} values")
    scale: dict[str, float] = {}
    stiffness: dict[str, float] = {}
    for parameter, value in zip(parameters, values, strict=True):
        target = scale if parameter.quantity is CalibrationQuantity.DIAMETER_SCALE else stiffness
        target[parameter.group] = float(value)
    elements = []
    for element in body.elements:
        changes: dict[str, float] = {}
        if element.group in scale:
            s = scale[element.group]
            changes["outer_diameter"] = element.outer_diameter * s
            changes["inner_diameter"] = element.inner_diameter * s
        if element.group in stiffness:
            changes["stiffness_factor"] = stiffness[element.group]
        elements.append(dataclasses.replace(element, **changes) if changes else element)
    return dataclasses.replace(body, elements=tuple(elements))


def _default_frequencies(body: Body, n_modes: int) -> np.ndarray:
    from turborotor.linear import free_free_modes

    modes = free_free_modes(body, n_modes)
    return np.asarray(modes["freefree_frequency"].values, dtype=float)


def _check_parameters(body: Body, parameters: Sequence[CalibrationParameter]) -> None:
    if not parameters:
        raise ValueError("calibration needs at least one parameter")
    groups = {element.group for element in body.elements}
    seen = set()
    for parameter in parameters:
        if not isinstance(parameter, CalibrationParameter):
            raise TypeError(f"expected a CalibrationParameter, got {parameter!r}")
        if parameter.group not in groups:
            known = ", ".join(sorted(repr(g) for g in groups if g)) or "none"
            raise ValueError(
                f"calibration parameter {parameter_label(parameter)!r}: body {body.name!r} has "
                f"no element in group {parameter.group!r} (groups: {known})"
            )
        key = (parameter.group, parameter.quantity)
        if key in seen:
            raise ValueError(f"calibration parameter {parameter_label(parameter)!r} is given twice")
        seen.add(key)


def _initial_values(body: Body, parameters: Sequence[CalibrationParameter]) -> np.ndarray:
    """Start from the body as given: scale 1, the group's mean stiffness factor."""
    values = []
    for parameter in parameters:
        if parameter.quantity is CalibrationQuantity.DIAMETER_SCALE:
            value = 1.0
        else:
            factors = [e.stiffness_factor for e in body.elements if e.group == parameter.group]
            value = float(np.exp(np.mean(np.log(factors))))
        values.append(value)
    return np.asarray(values)


def _checked_targets(targets_hz: Sequence[float]) -> np.ndarray:
    targets = np.atleast_1d(np.asarray(targets_hz, dtype=float))
    if targets.ndim != 1 or targets.size == 0:
        raise ValueError("calibration targets_hz must be a non-empty 1-D sequence of frequencies")
    if not np.all(np.isfinite(targets)) or np.any(targets <= 0):
        raise ValueError(f"calibration targets_hz must be positive and finite, got {targets}")
    if np.any(np.diff(targets) < 0):
        raise ValueError(
            f"calibration targets_hz must be in ascending order (lowest elastic mode first), "
            f"got {targets}"
        )
    return targets


def _evaluate(frequencies: FrequencyFunction, body: Body, n_modes: int) -> np.ndarray:
    computed = np.asarray(frequencies(body, n_modes), dtype=float).ravel()
    if computed.size < n_modes:
        raise ValueError(
            f"the frequency function returned {computed.size} free-free frequencies of body "
            f"{body.name!r}, {n_modes} were asked for"
        )
    return computed[:n_modes]


def calibrate(
    body: Body,
    targets_hz: Sequence[float],
    parameters: Sequence[CalibrationParameter],
    n_modes: int | None = None,
    *,
    frequencies: FrequencyFunction | None = None,
    tolerance: float = 5e-3,
    max_evaluations: int = 200,
) -> CalibrationResult:
    """Fit group factors of ``body`` so that its free-free frequencies match a test.

    Parameters
    ----------
    body : Body
        The body as built from drawings (the starting point of the fit).
    targets_hz : sequence of float
        Measured elastic free-free frequencies, Hz, lowest first; target ``i`` is
        matched to the model's ``i``-th elastic mode.
    parameters : sequence of CalibrationParameter
        The factors to fit, each within its bounds.
    n_modes : int, optional
        Number of elastic modes computed and reported (at least
        ``len(targets_hz)``, the default).
    frequencies : callable, optional
        ``frequencies(body, n_modes)`` -> the lowest ``n_modes`` elastic free-free
        frequencies, Hz. Default: :func:`turborotor.linear.free_free_modes`.
    tolerance : float
        Largest relative frequency error accepted as converged (default 0.5 %).
    max_evaluations : int
        Limit on evaluations of the residual.

    Returns
    -------
    CalibrationResult
        ``converged`` is False (and ``message`` says why) when the fit cannot reach
        the targets within the bounds; the best fit found is returned all the same.
    """
    targets = _checked_targets(targets_hz)
    parameters = tuple(parameters)
    _check_parameters(body, parameters)
    n_fit = targets.size
    n_modes = n_fit if n_modes is None else int(n_modes)
    if n_modes < n_fit:
        raise ValueError(f"n_modes ({n_modes}) must be at least the number of targets ({n_fit})")
    if not (math.isfinite(tolerance) and tolerance > 0):
        raise ValueError(f"calibration tolerance must be a positive number, got {tolerance!r}")
    freq = _default_frequencies if frequencies is None else frequencies
    lower = np.log([p.lower for p in parameters])
    upper = np.log([p.upper for p in parameters])
    x0 = np.clip(np.log(_initial_values(body, parameters)), lower, upper)
    fit = _fit(body, parameters, targets, freq, x0, (lower, upper), max_evaluations)
    return _finish(body, parameters, targets, freq, x0, fit, n_modes, tolerance)


def _fit(body, parameters, targets, freq, x0, bounds, max_evaluations):
    """Bounded least squares of the relative frequency errors in log-factor space."""
    from scipy.optimize import least_squares

    def residual(x: np.ndarray) -> np.ndarray:
        trial = apply_parameters(body, parameters, np.exp(x))
        return _evaluate(freq, trial, targets.size) / targets - 1.0

    # diff_step: the eigen-solves of meshes with a large stiffness contrast (short,
    # thick hub elements beside a slender shaft) carry ~1e-8 relative noise; a weak
    # sensitivity (1e-2 per unit log p) needs a step of 1e-4 to rise above it. The
    # step only affects the Jacobian, not the solution the residual converges to.
    return least_squares(
        residual,
        x0,
        bounds=bounds,
        method="trf",
        diff_step=1e-4,
        xtol=1e-12,
        ftol=1e-14,
        gtol=1e-14,
        max_nfev=max_evaluations,
    )


def _finish(body, parameters, targets, freq, x0, fit, n_modes, tolerance) -> CalibrationResult:
    """Evaluate the fitted body, judge convergence, and label the results."""
    n_fit = targets.size
    values = np.exp(fit.x)
    tuned = apply_parameters(body, parameters, values)
    computed = _evaluate(freq, tuned, n_modes)
    start = _evaluate(freq, apply_parameters(body, parameters, np.exp(x0)), n_modes)
    errors = computed[:n_fit] / targets - 1.0
    worst = float(np.max(np.abs(errors)))
    converged = worst <= tolerance
    message = _message(parameters, fit, errors, tolerance, converged)
    dataset = _result_dataset(
        body,
        parameters,
        np.exp(x0),
        values,
        targets,
        start,
        computed,
        fit,
        tolerance,
        converged,
        message,
    )
    return CalibrationResult(
        body=tuned,
        parameters=parameters,
        values=tuple(float(v) for v in values),
        dataset=dataset,
        converged=converged,
        message=message,
    )


def _at_bounds(parameters: Sequence[CalibrationParameter], x: np.ndarray) -> list[str]:
    out = []
    for parameter, xi in zip(parameters, x, strict=True):
        lo, hi = math.log(parameter.lower), math.log(parameter.upper)
        # trf keeps iterates strictly inside; "at a bound" means within 1e-6 of the span
        span = hi - lo
        if xi - lo <= 1e-6 * span:
            out.append(f"{parameter_label(parameter)} at its lower bound {parameter.lower:g}")
        elif hi - xi <= 1e-6 * span:
            out.append(f"{parameter_label(parameter)} at its upper bound {parameter.upper:g}")
    return out


def _message(parameters, fit, errors: np.ndarray, tolerance: float, converged: bool) -> str:
    worst = int(np.argmax(np.abs(errors)))
    summary = (
        f"largest relative frequency error {100 * abs(errors[worst]):.3g} % (target {worst + 1}); "
        f"tolerance {100 * tolerance:.3g} %; {fit.nfev} evaluations"
    )
    if converged:
        return f"calibration converged: {summary}"
    bounds = _at_bounds(parameters, fit.x)
    why = "; ".join(bounds) if bounds else f"solver stopped: {fit.message}"
    return (
        f"calibration did not reach the targets within the bounds: {summary}; {why}. "
        f"Widen the bounds or tune other groups."
    )


def _result_dataset(
    body, parameters, initial, values, targets, start, computed, fit, tolerance, converged, message
) -> xr.Dataset:
    n_modes = computed.size
    target_full = np.full(n_modes, np.nan)
    target_full[: targets.size] = targets
    labels = [parameter_label(p) for p in parameters]
    hz = {"units": "Hz"}
    return xr.Dataset(
        {
            "value": ("parameter", values, {"long_name": "fitted factor", "units": "1"}),
            "initial_value": ("parameter", initial, {"long_name": "starting factor", "units": "1"}),
            "lower": ("parameter", [p.lower for p in parameters], {"units": "1"}),
            "upper": ("parameter", [p.upper for p in parameters], {"units": "1"}),
            "group": ("parameter", [p.group for p in parameters]),
            "quantity": ("parameter", [p.quantity.value for p in parameters]),
            "target_frequency": ("mode", target_full, {"long_name": "measured frequency", **hz}),
            "initial_frequency": ("mode", start, {"long_name": "before calibration", **hz}),
            "computed_frequency": ("mode", computed, {"long_name": "after calibration", **hz}),
            "relative_error": (
                "mode",
                computed / target_full - 1.0,
                {"long_name": "computed / target - 1", "units": "1"},
            ),
        },
        coords={"parameter": labels, "mode": np.arange(1, n_modes + 1)},
        attrs={
            "analysis": "calibration",
            "body": body.name,
            "converged": int(converged),
            "message": message,
            "solver": "scipy.optimize.least_squares (trf, log factors)",
            "solver_status": int(fit.status),
            "solver_message": str(fit.message),
            "evaluations": int(fit.nfev),
            "tolerance": float(tolerance),
            "max_relative_error": float(np.nanmax(np.abs(computed / target_full - 1.0))),
        },
    )
