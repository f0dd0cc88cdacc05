"""Thrust load law: the axial load grows as a power of speed (spec 05, Case A)."""

from __future__ import annotations

import numpy as np

from turborotor.model._validate import require_positive

__all__ = ["thrust_load"]


def thrust_load(
    speed: float | np.ndarray,
    *,
    reference_speed: float,
    reference_specific_load: float,
    pad_area: float,
    n_pads: int,
    exponent: float = 2.0,
) -> float | np.ndarray:
    """Axial thrust load at ``speed``, N.

    .. math::

        W(\\Omega) = p_{ref} A_{pad} N_{pad} \\left(\\frac{\\Omega}{\\Omega_{ref}}\\right)^n

    Case A of the reference takes ``n = 2`` with ``p_ref = W/(A_pad N_pad) =
    0.5 MPa`` at ``Omega_ref = 240 krpm`` [1]_, about 25 N on four 12.7 mm^2 pads.

    Parameters
    ----------
    speed : float or ndarray
        Shaft speed, rad/s (>= 0).
    reference_speed : float
        Omega_ref, rad/s.
    reference_specific_load : float
        p_ref, the load per unit pad area at ``reference_speed``, Pa.
    pad_area : float
        Area of one pad, m^2 (e.g. :attr:`ThrustPadGeometry.pad_area`).
    n_pads : int
        Number of pads sharing the load.
    exponent : float
        n, the power of speed.

    References
    ----------
    .. [1] Spec page 05, Case A, operating conditions (thrust load).
    """
    require_positive("reference_speed", reference_speed)
    require_positive("reference_specific_load", reference_specific_load)
    require_positive("pad_area", pad_area)
    require_positive("exponent", exponent)
    if isinstance(n_pads, bool) or not isinstance(n_pads, int) or n_pads < 1:
        raise ValueError(f"n_pads must be a positive integer, got {n_pads!r}")
    omega = np.asarray(speed, dtype=float)
    if not np.all(np.isfinite(omega) & (omega >= 0.0)):
        raise ValueError("speed must be finite and >= 0")
    load = reference_specific_load * pad_area * n_pads * (omega / reference_speed) ** exponent
    return float(load) if load.ndim == 0 else load
