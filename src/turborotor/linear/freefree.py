"""Free-free elastic modes of one body (no supports, not spinning).

Without supports and spin the undamped modes solve ``K phi = omega^2 M phi``.
For an axisymmetric body the x-z and y-z planes are uncoupled and identical,
so each planar bending frequency is a degenerate pair; this module solves the
x-z plane alone (DOFs ``x`` and ``theta_y`` of every station) and reports each
physical frequency once.

A free body has two rigid-body modes per plane (translation and rotation,
``omega = 0``). They are recognised by their shape, not by a threshold on
``omega^2`` (round-off in ``omega^2`` grows with the mesh's highest frequency):
an eigenvector whose mass-weighted share in the span of the exact rigid motions
``x = 1, theta_y = 0`` and ``x = z, theta_y = 1`` exceeds one half is rigid.
Elastic modes are M-orthogonal to both, so their share is at round-off level.

References
----------
.. [1] M. I. Friswell, J. E. T. Penny, S. D. Garvey, A. W. Lees, Dynamics of
   Rotating Machines, Cambridge University Press (2010), Section 5.8.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg as sla
import xarray as xr

from turborotor.linear._operators import first_peak
from turborotor.model import Body
from turborotor.rotor import BeamTheory, ShearCoefficient, body_matrices

__all__ = ["free_free_modes"]


def _planar(body: Body, theory: BeamTheory, shear: ShearCoefficient):
    mats = body_matrices(body, theory=theory, shear=shear, spinning=False)
    idx = np.stack([4 * np.arange(body.n_stations), 4 * np.arange(body.n_stations) + 3], axis=1)
    idx = idx.ravel()  # [x0, theta_y0, x1, theta_y1, ...]
    return mats.K[idx][:, idx].toarray(), mats.M[idx][:, idx].toarray()


def _solve(K: np.ndarray, M: np.ndarray, n_want: int):
    n_want = min(n_want, K.shape[0])
    try:
        lam, V = sla.eigh(K, M, subset_by_index=[0, n_want - 1])
    except np.linalg.LinAlgError:
        # M singular (massless stations): the QZ algorithm handles infinite roots
        lam, V = sla.eig(K, M)
        keep = np.isfinite(lam)
        lam, V = np.real(lam[keep]), np.real(V[:, keep])
        order = np.argsort(lam)[:n_want]
        lam, V = lam[order], V[:, order]
    return lam, V


def _rigid_share(V: np.ndarray, M: np.ndarray, z: np.ndarray) -> np.ndarray:
    """Mass-weighted share of each column of V in the span of the rigid motions."""
    R = np.zeros((V.shape[0], 2))
    R[0::2, 0] = 1.0
    R[0::2, 1] = z - z.mean()
    R[1::2, 1] = 1.0
    G = R.T @ M @ R
    proj = R @ np.linalg.solve(G, R.T @ M @ V)
    num = np.einsum("ik,ij,jk->k", proj, M, proj)
    den = np.einsum("ik,ij,jk->k", V, M, V)
    return num / den


def free_free_modes(
    body: Body,
    n_modes: int = 4,
    *,
    theory: BeamTheory = BeamTheory.TIMOSHENKO,
    shear: ShearCoefficient = ShearCoefficient.COWPER,
) -> xr.Dataset:
    """The lowest elastic free-free modes of ``body``.

    Parameters
    ----------
    body : Body
    n_modes : int
        Number of elastic modes (each physical frequency counted once).
    theory, shear : BeamTheory, ShearCoefficient
        Element formulation (as :func:`turborotor.rotor.assemble`).

    Returns
    -------
    xarray.Dataset
        ``freefree_frequency`` (dim ``mode``, Hz) and ``mode_shape`` (dims
        ``mode``, ``station``; lateral displacement, real, scaled to
        ``max |.| = 1`` with that entry positive (the one nearest station 0 if
        several tie); coordinate ``z`` on ``station``,
        m). ``attrs["rigid_modes"]`` is the number of rigid-body modes dropped
        (in three dimensions: two per plane).
    """
    if not isinstance(n_modes, int | np.integer) or n_modes < 1:
        raise ValueError(f"n_modes must be a positive integer, got {n_modes!r}")
    K, M = _planar(body, theory, shear)
    if not np.any(np.diag(M) > 0):
        raise ValueError(f"body {body.name!r} has no mass: it has no free-free modes")
    z = body.positions
    n_want = n_modes + 2
    lam, V = _solve(K, M, n_want)
    rigid = _rigid_share(V, M, z) > 0.5
    # ask for more until enough are elastic or all are asked for; the count asked,
    # not the count returned, grows (a singular M returns fewer finite roots)
    while np.count_nonzero(~rigid) < n_modes and n_want < K.shape[0]:
        n_want = min(n_want + n_modes, K.shape[0])
        lam, V = _solve(K, M, n_want)
        rigid = _rigid_share(V, M, z) > 0.5
    n_rigid = int(np.count_nonzero(rigid))
    lam, V = lam[~rigid][:n_modes], V[:, ~rigid][:, :n_modes]
    shape = V[0::2].T  # lateral displacement x at each station, (mode, station)
    peak = shape[np.arange(shape.shape[0]), first_peak(np.abs(shape))]
    shape = shape / peak[:, None]
    freq = np.sqrt(np.maximum(lam, 0.0)) / (2.0 * np.pi)
    status = "ok" if lam.size == n_modes else f"only {lam.size} elastic modes in this mesh"
    return _dataset(body, freq, shape, n_rigid, status, theory, shear)


#: modes are numbered from 1, lowest elastic mode first, in every result
_MODE_ATTRS = {"long_name": "mode number (from 1, lowest frequency first)", "units": "1"}


def _dataset(body, freq, shape, n_rigid, status, theory, shear) -> xr.Dataset:
    return xr.Dataset(
        {
            "freefree_frequency": ("mode", freq, {"units": "Hz"}),
            "mode_shape": (("mode", "station"), shape, {"units": "1"}),
        },
        coords={
            "mode": ("mode", np.arange(1, freq.size + 1), _MODE_ATTRS),
            "station": np.arange(body.n_stations),
            "station_name": ("station", body.station_labels.astype(str)),
            "z": ("station", np.asarray(body.positions, dtype=float), {"units": "m"}),
        },
        attrs={
            "analysis": "free_free_modes",
            "body": body.name,
            "rigid_modes": 2 * n_rigid,
            "planes": "each bending frequency is a degenerate pair (x-z and y-z planes); "
            "reported once",
            "solver": "LAPACK generalized symmetric eigensolver, x-z plane",
            "status": status,
            "theory": theory.value,
            "shear_coefficient": shear.value,
        },
    )
