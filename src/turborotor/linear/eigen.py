"""Damped complex modes of the assembled model versus shaft speed (Campbell diagram).

At each shaft speed Omega the connection coefficients are taken at Omega and the
free motion ``M q'' + C_t q' + K_t q = 0`` with ``K_t = K + K_c(Omega)`` and
``C_t = C_c(Omega) + Omega G`` is written in first order with ``x = [q, q']``:

.. math::

    \\begin{bmatrix} 0 & I \\\\ -K_t & -C_t \\end{bmatrix} x
    = \\lambda \\begin{bmatrix} I & 0 \\\\ 0 & M \\end{bmatrix} x .

Each underdamped mode is a pair ``lambda = -zeta omega_n +- i omega_d``; this
module keeps the root with ``Im(lambda) > 0`` and reports the damped natural
frequency ``f = Im(lambda) / 2 pi``, the damping ratio
``zeta = -Re(lambda) / |lambda|`` and the logarithmic decrement
``delta = -2 pi Re(lambda) / Im(lambda)`` [1]_. A mode with ``Re(lambda) > 0``
grows: it is unstable.

Solvers
-------
Both solvers work on the inverted operator ``T = (A - sigma B)^{-1} B``, whose
eigenvalues ``mu = 1 / (lambda - sigma)`` are largest for the roots nearest the
shift, so the low modes come out with an error relative to themselves and not
to the stiffest element of the mesh (a direct QZ solution of the pencil loses
digits in proportion to ``||K|| / ||M||``). T is applied with one sparse LU
factorisation of ``K_t + sigma C_t + sigma^2 M`` (n x n, not 2n x 2n), from

.. math::

    (K_t + \\sigma C_t + \\sigma^2 M)\\, y_1 = -M r_2 - (C_t + \\sigma M) r_1,
    \\qquad y_2 = r_1 + \\sigma y_1,

with the shift ``sigma`` = 0, or a small negative real number when ``K_t`` is
singular (e.g. a free rotor). ``SPARSE`` finds the eigenvalues of largest
``|mu|`` by implicitly restarted Arnoldi (ARPACK); the roots nearest 0 are the
lowest-frequency ones unless a mode is so heavily damped that
``|lambda| > omega_d`` of the highest mode kept, and such modes may be missed:
the variable ``search_radius`` gives, per speed, the radius about the shift
within which the list of roots is complete.
``DENSE`` forms T and finds all its eigenvalues with LAPACK (no such caveat,
cost O(n^3)); ``AUTO`` takes ``DENSE`` for small models (fewer than
:data:`DENSE_MAX_DOF` DOFs).

Mode order: at each speed the kept modes are sorted by damped natural
frequency, so ``mode = k`` is the k-th lowest underdamped mode at that speed; a
curve of the Campbell diagram that crosses another changes index there.
:func:`~turborotor.linear.tracking.track_modes` re-indexes them so that each
index follows one mode along speed (as the ``campbell`` stage of the pipeline does).

References
----------
.. [1] M. I. Friswell, J. E. T. Penny, S. D. Garvey, A. W. Lees, Dynamics of
   Rotating Machines, Cambridge University Press (2010), Sections 2.4 and 3.7.
"""

from __future__ import annotations

import enum
import warnings

import numpy as np
import scipy.linalg as sla
import scipy.sparse.linalg as spla
import xarray as xr
from threadpoolctl import threadpool_limits

from turborotor.linear._operators import SpeedOperators, first_peak, node_coords, speed_coords
from turborotor.linear.classify import ModeClassifier, whirl_direction
from turborotor.rotor import DIRECTIONS, AssembledModel
from turborotor.rotor.reduction import ReducedModel, Reduction, expand_shapes, reduce_model

__all__ = ["DENSE_MAX_DOF", "EigenMethod", "campbell", "damped_modes"]

#: below this many DOFs ``AUTO`` uses the dense solver: on a 2-core machine the two
#: cost the same near 50 DOFs (dense 8.7 ms, sparse 7.1 ms per speed at 60 DOFs;
#: dense 41 ms, sparse 12 ms at 136), and the dense one finds every root
DENSE_MAX_DOF = 60

#: modes with Im(lambda) below this share of |lambda| count as overdamped (real)
_REAL_TOL = 1e-9


class EigenMethod(enum.Enum):
    """Eigen solver of :func:`damped_modes`."""

    AUTO = "auto"
    DENSE = "dense"
    SPARSE = "sparse"


_SOLVERS = {
    EigenMethod.DENSE: "dense eigenproblem of the inverted operator (LAPACK geev)",
    EigenMethod.SPARSE: "shift-invert Arnoldi (ARPACK) with a sparse LU (SuperLU)",
}
_RADIUS = "every root with |lambda - shift| below this was found (inf: all roots)"
_WHIRL = "+1 forward, -1 backward, 0 straight-line orbit (no whirl sense)"


def _factor(ops: SpeedOperators, Kt: np.ndarray, Ct: np.ndarray):
    """LU of ``Z = K_t + sigma C_t + sigma^2 M``, the shift sigma, and ``C_t + sigma M``.

    sigma = 0 unless K_t is singular (a free body); then a small negative real
    shift, which keeps ``|lambda - sigma|`` increasing with frequency for lightly
    damped modes; its size only needs to lift Z well above the round-off of K_t.
    """
    try:
        lu = spla.splu(ops.csc(Kt))
        pivots = np.abs(lu.U.diagonal())
        if pivots.min() > 1e-12 * pivots.max():
            return lu, 0.0, ops.csc(Ct)
    except RuntimeError:  # exactly singular
        pass
    diag_K = np.abs(ops.csc(Kt).diagonal())
    diag_M = np.abs(ops.csc(ops.M).diagonal())
    scale = np.sqrt(np.median(diag_K[diag_K > 0]) / np.median(diag_M[diag_M > 0]))
    sigma = -1e-3 * scale
    lu = spla.splu(ops.csc(Kt + sigma * Ct + sigma**2 * ops.M))
    return lu, sigma, ops.csc(Ct + sigma * ops.M)


def _velocity_scale(solve, ops: SpeedOperators) -> float:
    """``s ~ ||Z^-1 M||^(1/2) ~ 1 / omega_1``, from a few power iterations.

    ``solve(b)`` is ``Z^-1 b``. The state ``[q, s q']`` balances the blocks of T, so
    that ``||T|| ~ 1 / |lambda_1|`` (its spectral radius) instead of 1; the
    eigensolvers' round-off scales with ``||T||``, so the low modes gain the digits
    that the unit block would cost.
    """
    v = np.full(ops.n, 1.0 / np.sqrt(ops.n))
    norm = 0.0
    for _ in range(6):
        w = solve(ops.mass_matvec(v))
        norm = float(np.linalg.norm(w))
        if norm == 0.0:
            return 1.0
        v = w / norm
    return float(np.sqrt(norm))


def _dense_factor(K: np.ndarray, C: np.ndarray, M: np.ndarray):
    """Dense LU of ``Z = K_t + sigma C_t + sigma^2 M``, sigma, and ``C_t + sigma M``.

    The dense counterpart of :func:`_factor` (same shift rule): for a small model
    LAPACK on dense arrays costs less than the sparse LU and its bookkeeping.
    """
    with warnings.catch_warnings():
        # an exactly singular K (a free body) warns; the pivot test below handles it
        warnings.simplefilter("ignore", sla.LinAlgWarning)
        lu = sla.lu_factor(K, check_finite=False)
    pivots = np.abs(np.diag(lu[0]))
    if pivots.min() > 1e-12 * pivots.max():
        return lu, 0.0, C
    diag_K, diag_M = np.abs(np.diag(K)), np.abs(np.diag(M))
    scale = np.sqrt(np.median(diag_K[diag_K > 0]) / np.median(diag_M[diag_M > 0]))
    sigma = -1e-3 * scale
    lu = sla.lu_factor(K + sigma * C + sigma**2 * M, check_finite=False)
    return lu, sigma, C + sigma * M


def _dense_eigs(ops: SpeedOperators, Kt: np.ndarray, Ct: np.ndarray):
    """All eigenvalues of the (scaled) inverted operator, by LAPACK on dense arrays."""
    n = ops.n
    M = ops.dense(ops.M)
    lu, sigma, C_shift = _dense_factor(ops.dense(Kt), ops.dense(Ct), M)

    def solve(b: np.ndarray) -> np.ndarray:
        return sla.lu_solve(lu, b, check_finite=False)

    s = _velocity_scale(solve, ops)
    ZC, ZM = np.split(solve(np.hstack([C_shift, M])), 2, axis=1)
    T = np.block([[-ZC, -ZM / s], [s * (np.eye(n) - sigma * ZC), -sigma * ZM]])
    mu, V = sla.eig(T, check_finite=False, overwrite_a=True)
    keep = np.abs(mu) > 0.0
    return sigma + 1.0 / mu[keep], V[:n, keep], sigma, np.inf


def _sparse_eigs(ops: SpeedOperators, Kt: np.ndarray, Ct: np.ndarray, k: int, v0: np.ndarray):
    """The k eigenvalues nearest the shift, by ARPACK on the (scaled) inverted operator.

    ``v0`` starts the Arnoldi iteration: the same vector at every speed, so that a
    speed's roots do not depend on which speeds were solved before it in the call
    (chunks of a sweep, a resumed study give the same numbers). Starting each speed
    from the last one's Ritz vectors instead saved no time on Case B (50 speeds:
    0.52-0.67 s against 0.45-0.61 s, alternated), and with it a root of a two-speed
    sweep moved by 6.5e-4 with the split of the speeds into calls.
    """
    n = ops.n
    lu, sigma, C_shift = _factor(ops, Kt, Ct)
    s = _velocity_scale(lu.solve, ops)

    def matvec(r: np.ndarray) -> np.ndarray:
        r = np.ravel(r)
        y1 = lu.solve(-ops.mass_matvec(r[n:] / s) - C_shift @ r[:n])
        return np.concatenate([y1, s * (r[:n] + sigma * y1)])

    op = spla.LinearOperator((2 * n, 2 * n), matvec=matvec, dtype=float)
    ncv = min(2 * n, max(2 * k + 1, 20))
    while True:
        try:
            mu, V = spla.eigs(op, k=k, which="LM", ncv=ncv, v0=v0)
            break
        except spla.ArpackNoConvergence as err:
            # ARPACK can stall with all k Ritz pairs converged when the k-th and
            # (k+1)-th values are a conjugate pair; the converged pairs are exact
            mu, V = err.eigenvalues, err.eigenvectors
            if mu.size >= k or ncv >= 2 * n:
                break
            ncv = min(2 * n, 2 * ncv)
    keep = np.abs(mu) > 0.0
    # every root with |lambda - sigma| below the largest one returned has been found
    radius = np.inf if mu.size >= 2 * n - 1 else float(np.max(1.0 / np.abs(mu[keep])))
    return sigma + 1.0 / mu[keep], V[:n, keep], sigma, radius


def _select(lam: np.ndarray, V: np.ndarray, n_modes: int, sigma: float, limit: float):
    """The n_modes underdamped roots of lowest Im(lambda) > 0, sorted.

    With a shift, rigid-body roots (lambda = 0, a double root per rigid motion)
    come back as ``sigma + 1/mu`` with ``mu ~ -1/sigma``: a cancellation that
    leaves round-off up to ~1e-5 |sigma| (measured 3e-6 |sigma|); roots below
    1e-4 |sigma|, i.e. 1e-7 of a typical element frequency, are those and are
    dropped. So are roots beyond ``limit`` (rad/s) from the shift: a reduced model's
    roots above its lowest omitted mode are not roots of the full model.
    """
    under = (lam.imag > _REAL_TOL * np.abs(lam)) & (np.abs(lam) > 1e-4 * abs(sigma))
    under &= np.abs(lam - sigma) < limit
    lam, V = lam[under], V[:, under]
    order = np.argsort(lam.imag)[:n_modes]
    return lam[order], V[:, order]


def _modes_at(ops, Kt, Ct, n_modes: int, method: EigenMethod, v0: np.ndarray, limit: float):
    """Selected roots and shapes at one speed, the shift and the search radius."""
    if method is EigenMethod.DENSE:
        lam, V, sigma, radius = _dense_eigs(ops, Kt, Ct)
        return (*_select(lam, V, n_modes, sigma, limit), sigma, min(radius, limit))
    k = min(2 * n_modes + 8, 2 * ops.n - 2)
    while True:
        lam, V, sigma, radius = _sparse_eigs(ops, Kt, Ct, k, v0)
        lam_s, V_s = _select(lam, V, n_modes, sigma, limit)
        if lam_s.size >= n_modes or k >= 2 * ops.n - 2:
            return lam_s, V_s, sigma, min(radius, limit)
        k = min(2 * k, 2 * ops.n - 2)


def _normalise(V: np.ndarray) -> np.ndarray:
    """Modes (n_modes, n_nodes, 4) scaled so that the largest translation is 1 + 0j.

    Of translations tied to round-off the first in DOF order is taken
    (:func:`first_peak`), so that both solvers and neighbouring speeds agree.
    """
    Q = V.T.reshape(V.shape[1], -1, 4)
    trans = Q[..., :2].reshape(Q.shape[0], -1)
    ref = trans[np.arange(Q.shape[0]), first_peak(np.abs(trans))]
    return Q / ref[:, None, None]


def damped_modes(
    model: AssembledModel | ReducedModel,
    speeds: np.ndarray | float,
    n_modes: int = 12,
    *,
    method: EigenMethod = EigenMethod.AUTO,
) -> xr.Dataset:
    """Damped natural frequencies, damping, whirl and shapes of the lowest modes.

    Parameters
    ----------
    model : AssembledModel or ReducedModel
        A reduced model gives its mode shapes expanded to every node.
    speeds : array_like
        Shaft speeds, rad/s.
    n_modes : int
        Number of underdamped modes kept at each speed (lowest frequencies).
    method : EigenMethod

    Returns
    -------
    xarray.Dataset
        Dimensions ``speed`` (coordinate in rpm, with ``speed_rad_s``), ``mode``,
        ``node`` (coordinates ``body``, ``station``, ``z``) and ``direction``.
        Variables ``natural_frequency`` (Hz), ``damping_ratio``,
        ``log_decrement``, ``eigenvalue`` (complex, 1/s), ``whirl`` (+1 forward,
        -1 backward, 0 straight-line orbit), ``shape`` (label), ``stable``,
        ``mode_shape`` (complex, largest translation scaled to 1), ``n_found`` and
        ``search_radius``. Entries beyond the modes found at a speed are NaN
        (``shape`` ""). ``attrs["unstable_modes"]`` counts
        the (speed, mode) entries with ``Re(lambda) > 0``.
    """
    speeds = np.atleast_1d(np.asarray(speeds, dtype=float))
    if speeds.ndim != 1 or not np.all(np.isfinite(speeds)):
        raise ValueError("speeds must be a 1-D array of finite values in rad/s")
    if not isinstance(n_modes, int | np.integer) or n_modes < 1:
        raise ValueError(f"n_modes must be a positive integer, got {n_modes!r}")
    if method is EigenMethod.AUTO:
        method = EigenMethod.DENSE if model.n_dof < DENSE_MAX_DOF else EigenMethod.SPARSE
    ops = SpeedOperators(model)
    classifier = ModeClassifier(model)
    Kcoef, Ccoef = ops.coefficients(speeds)
    n_s, n_nodes = speeds.size, model.dof_map.n_nodes
    lam_all = np.full((n_s, n_modes), np.nan + 0j)
    shapes = np.full((n_s, n_modes, n_nodes, 4), np.nan + 0j)
    whirl = np.zeros((n_s, n_modes), dtype=int)
    labels = np.full((n_s, n_modes), "", dtype=object)
    n_found = np.zeros(n_s, dtype=int)
    shifts = np.zeros(n_s)
    radii = np.zeros(n_s)
    # a reduced model holds up to its lowest omitted mode
    limit = model.frequency_limit if isinstance(model, ReducedModel) else np.inf
    # one fixed start vector for every speed: reproducible, and each speed's roots
    # independent of the others asked for
    v0 = np.random.default_rng(0).standard_normal(2 * ops.n)
    # The per-speed kernels are small: threaded BLAS only adds synchronisation, and on
    # a loaded machine its threads wait for busy cores (ARPACK's dneupd 40x slower).
    with threadpool_limits(limits=1, user_api="blas"):
        for s, omega in enumerate(speeds):
            Kt = ops.K + ops.aligned(Kcoef[s])
            Ct = ops.aligned(Ccoef[s]) + omega * ops.G
            lam, V, shifts[s], radii[s] = _modes_at(ops, Kt, Ct, n_modes, method, v0, limit)
            m = lam.size
            n_found[s] = m
            if m == 0:
                continue
            lam_all[s, :m], shapes[s, :m] = lam, _normalise(expand_shapes(model, V))
        # labels of all speeds at once (each mode's label depends on its shape alone)
        found = np.arange(n_modes)[None, :] < n_found[:, None]
        if np.any(found):
            Q = shapes[found]
            whirl[found] = whirl_direction(Q)
            at = np.broadcast_to(speeds[:, None], found.shape)[found]
            labels[found] = classifier.shapes(
                Q.reshape(Q.shape[0], -1), whirl[found], lam_all[found], at
            )
    result = (lam_all, shapes, whirl, labels, n_found, radii)
    return _dataset(model, speeds, result, method, shifts)


def campbell(
    model: AssembledModel | ReducedModel,
    speeds: np.ndarray | float,
    n_modes: int = 12,
    *,
    method: EigenMethod = EigenMethod.AUTO,
    reduction: Reduction | None = None,
) -> xr.Dataset:
    """The Campbell diagram: :func:`damped_modes` over ``speeds`` (same Dataset).

    With ``reduction`` the model is first reduced
    (:func:`~turborotor.rotor.reduction.reduce_model`); the Dataset keeps the
    layout of the full model's, mode shapes on every node.
    """
    if reduction is not None:
        model = reduce_model(model, reduction)
    return damped_modes(model, speeds, n_modes, method=method)


def _dataset(model, speeds, result, method, shifts) -> xr.Dataset:
    lam, shapes, whirl, labels, n_found, radii = result
    omega_d = lam.imag
    with np.errstate(invalid="ignore", divide="ignore"):
        zeta = -lam.real / np.abs(lam)
        delta = -2.0 * np.pi * lam.real / omega_d
    found = np.isfinite(omega_d)
    # undamped modes have Re(lambda) at round-off level: they count as stable
    growing = found & (lam.real > _REAL_TOL * np.abs(lam))
    dims = ("speed", "mode")
    mode_attrs = {"long_name": "mode number (from 1, by frequency at each speed)", "units": "1"}
    coords = {**speed_coords(speeds), "mode": ("mode", np.arange(1, lam.shape[1] + 1), mode_attrs)}
    coords.update(node_coords(model))
    coords["direction"] = ("direction", list(DIRECTIONS))
    data = {
        "natural_frequency": (dims, omega_d / (2.0 * np.pi), {"units": "Hz"}),
        "damping_ratio": (dims, zeta, {"units": "1"}),
        "log_decrement": (dims, delta, {"units": "1"}),
        "eigenvalue": (dims, lam, {"units": "1/s"}),
        "whirl": (dims, whirl, {"units": "1", "description": _WHIRL}),
        "shape": (dims, labels.astype(str), {"units": ""}),
        "stable": (dims, found & ~growing, {"units": ""}),
        "mode_shape": ((*dims, "node", "direction"), shapes, {"units": "1"}),
        "n_found": (("speed",), n_found, {"units": "1"}),
        "search_radius": (("speed",), radii, {"units": "1/s", "description": _RADIUS}),
    }
    complete = bool(np.all(n_found == lam.shape[1]))
    attrs = {
        "analysis": "damped_modes",
        "solver": _SOLVERS[method],
        "shift": float(np.min(shifts)) if shifts.size else 0.0,
        "status": "ok" if complete else "incomplete: fewer underdamped modes found than asked",
        "unstable_modes": int(np.count_nonzero(growing)),
        "mode_tracking": "modes sorted by damped natural frequency at each speed",
        "theory": model.theory.value,
        "shear_coefficient": model.shear.value,
        "model": _model_label(model),
    }
    return xr.Dataset(data, coords=coords, attrs=attrs)


def _model_label(model: AssembledModel | ReducedModel) -> str:
    if isinstance(model, ReducedModel):
        modes = ", ".join(f"{b} {k}" for b, k in model.n_modes.items())
        return f"{model.method} reduction: {model.n_dof} coordinates (modal: {modes})"
    return f"full: {model.n_dof} DOFs"
