"""Steady synchronous (1X) response to the rotor's imbalances.

An imbalance ``m e`` at phase ``phi`` on a rotor station exerts the force
``m e Omega^2 [cos(Omega t + phi), sin(Omega t + phi)]``, which is
``Re(F e^{i Omega t})`` with the complex amplitudes

.. math::

    F_x = m e \\Omega^2 e^{i\\phi}, \\qquad F_y = -i\\, m e \\Omega^2 e^{i\\phi}

(a force turning forward with the shaft). The steady response
``q(t) = Re(Q e^{i Omega t})`` solves, with the connection coefficients at Omega,

.. math::

    \\left[K + K_c(\\Omega) - \\Omega^2 M
    + i\\Omega \\left(C_c(\\Omega) + \\Omega G\\right)\\right] Q = F .

Each speed is one sparse LU factorisation (SuperLU) of this n x n complex matrix,
so time and memory grow linearly with the number of speeds and no dense
per-speed matrix is ever formed. Amplitudes are 0-peak.

References
----------
.. [1] M. I. Friswell, J. E. T. Penny, S. D. Garvey, A. W. Lees, Dynamics of
   Rotating Machines, Cambridge University Press (2010), Section 3.6 and 6.3.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse.linalg as spla
import xarray as xr

from turborotor.linear._operators import SpeedOperators, node_coords, speed_coords
from turborotor.model import Imbalance
from turborotor.rotor import AssembledModel
from turborotor.rotor.reduction import ReducedModel, expand_shapes, reduce_forces

__all__ = ["imbalance_forces", "unbalance_response"]


def imbalance_forces(model: AssembledModel, imbalances: tuple[Imbalance, ...]) -> np.ndarray:
    """Complex force amplitudes per unit ``Omega^2``, shape (n_dof,).

    ``F(Omega) = Omega^2 * imbalance_forces(...)``.
    """
    dm = model.dof_map
    rotor = model.system.rotor
    F = np.zeros(dm.n_dof, dtype=complex)
    for imb in imbalances:
        rotor.check_station(imb.station, f"imbalance {imb.name!r}")
        u = imb.amount * np.exp(1j * imb.phase)
        F[dm.dof(rotor.name, imb.station, "x")] += u
        F[dm.dof(rotor.name, imb.station, "y")] += -1j * u
    return F


def unbalance_response(
    model: AssembledModel | ReducedModel,
    speeds: np.ndarray | float,
    *,
    imbalances: tuple[Imbalance, ...] | None = None,
) -> xr.Dataset:
    """Synchronous response to imbalance at each shaft speed.

    Parameters
    ----------
    model : AssembledModel or ReducedModel
        (a reduced model's response is expanded to every node)
    speeds : array_like
        Shaft speeds, rad/s.
    imbalances : tuple of Imbalance, optional
        Defaults to ``model.system.imbalances``.

    Returns
    -------
    xarray.Dataset
        Dimensions ``speed`` (rpm, with ``speed_rad_s``), ``node`` (coordinates
        ``body``, ``station``, ``z``), ``direction`` (``x``, ``y``) and ``angle``
        (``theta_x``, ``theta_y``). Variables ``response`` (complex 0-pk
        displacement, m; ``x(t) = Re(X e^{i Omega t})``), ``amplitude`` (m) and
        ``phase`` (deg) of it, and ``rotation`` (complex, rad).
    """
    speeds = np.atleast_1d(np.asarray(speeds, dtype=float))
    if speeds.ndim != 1 or not np.all(np.isfinite(speeds)):
        raise ValueError("speeds must be a 1-D array of finite values in rad/s")
    imbs = model.system.imbalances if imbalances is None else tuple(imbalances)
    ops = SpeedOperators(model)
    Kcoef, Ccoef = ops.coefficients(speeds)
    F1 = reduce_forces(model, imbalance_forces(model, imbs))
    n_nodes = model.dof_map.n_nodes
    Q = np.zeros((speeds.size, n_nodes, 4), dtype=complex)
    if np.any(F1):
        for s, omega in enumerate(speeds):
            if omega == 0.0:
                continue  # no imbalance force at rest
            Z = ops.K - omega**2 * ops.M + ops.aligned(Kcoef[s])
            Z = Z + 1j * omega * (ops.aligned(Ccoef[s]) + omega * ops.G)
            q = spla.splu(ops.csc(Z)).solve(omega**2 * F1)
            Q[s] = expand_shapes(model, q).reshape(n_nodes, 4)
    coords = {**speed_coords(speeds), **node_coords(model)}
    coords["direction"] = ("direction", ["x", "y"])
    coords["angle"] = ("angle", ["theta_x", "theta_y"])
    disp = Q[..., :2]
    dims = ("speed", "node", "direction")
    data = {
        "response": (dims, disp, {"units": "m", "description": "complex 0-pk amplitude"}),
        "amplitude": (dims, np.abs(disp), {"units": "m", "description": "0-pk"}),
        "phase": (dims, np.degrees(np.angle(disp)), {"units": "deg"}),
        "rotation": (("speed", "node", "angle"), Q[..., 2:], {"units": "rad"}),
    }
    attrs = {
        "analysis": "unbalance_response",
        "solver": "SuperLU sparse LU per speed",
        "status": "ok",
        "convention": "x(t) = Re(X exp(i Omega t)); phase from +x in the sense of rotation",
        "imbalance_total": float(sum(i.amount for i in imbs)),
        "imbalance_total_units": "kg m",
        "theory": model.theory.value,
    }
    return xr.Dataset(data, coords=coords, attrs=attrs)
