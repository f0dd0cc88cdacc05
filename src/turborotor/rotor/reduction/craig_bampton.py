"""Craig-Bampton reduction: static constraint modes plus fixed-interface normal modes.

Each body is reduced on its own (the bodies are coupled only by connections).
Its DOFs are split into boundary DOFs ``b`` (every DOF of the stations that a
connection attaches to, and of the output stations asked for) and interior DOFs
``i``. The interior motion is the static response to the boundary motion plus a
sum of the lowest normal modes of the body with its boundary clamped [1]_:

.. math::

    \\begin{bmatrix} q_b \\\\ q_i \\end{bmatrix}
    = \\begin{bmatrix} I & 0 \\\\ \\Psi & \\Phi \\end{bmatrix}
      \\begin{bmatrix} q_b \\\\ \\eta \\end{bmatrix}, \\qquad
    \\Psi = -K_{ii}^{-1} K_{ib}, \\qquad
    K_{ii} \\Phi = M_{ii} \\Phi\\, \\Omega_\\Phi^2 .

The boundary DOFs stay physical, so films and springs (whose coefficients change
with speed) act on them as in the full model, and a load at a boundary station
gives exactly the full model's static deflection (the constraint modes are the
exact static solutions). M, K and the body's own G are projected once; the
reduced model holds at every speed. The error of a frequency falls with the
frequency of the highest fixed-interface mode kept; the modes of an
axisymmetric body come in degenerate pairs (x-z and y-z planes), so they are
counted per plane and kept in pairs.

A body needs at least one boundary station: clamping all four DOFs of one
station removes its rigid-body motion, so ``K_ii`` is positive definite.

With ``boundary_rotations=False`` a body with two or more boundary stations keeps
only their translations ``x, y`` physical (and any rotation a connection acts on):
clamping the translations of two stations still removes the rigid-body motion,
and the rotations become interior DOFs, carried by the constraint and
fixed-interface modes. Films and outputs act on translations only, so nothing is
lost that the analysis reads, and the reduced model drops the stiff local modes of
the clamped-free rotations at the boundary (their small inertias against the
element stiffness): in the transient those modes hold the error-controlled step
short (docs/design/reduction.md).

References
----------
.. [1] R. R. Craig, M. C. C. Bampton, "Coupling of substructures for dynamic
   analyses", AIAA Journal 6 (1968) 1313-1319.
.. [2] R. R. Craig, A. J. Kurdila, Fundamentals of Structural Dynamics, 2nd ed.,
   Wiley (2006), Section 17.6.
"""

from __future__ import annotations

from collections.abc import Mapping
from types import MappingProxyType

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp
from threadpoolctl import threadpool_limits

from turborotor.model import StationRef
from turborotor.rotor.assembly import AssembledModel
from turborotor.rotor.dofmap import DIRECTIONS
from turborotor.rotor.reduction.boundary import boundary_stations
from turborotor.rotor.reduction.reduced_model import ReducedModel

__all__ = ["DEFAULT_MODES", "TRANSLATION_MODES", "craig_bampton", "fixed_interface_modes"]

#: fixed-interface modes kept per bending plane by default, for the rotor and for
#: any other body (the ring). On Case B (boundary: the film stations) the damped
#: natural frequencies below 8 kHz (twice the top speed) at 30, 120 and 240 krpm
#: then agree with the full model's within 1.6e-4; 6 rotor modes give 4.6e-3 and
#: 2 ring modes 6.7e-4 (tests/rotor/test_reduction.py)
DEFAULT_MODES = MappingProxyType({"rotor": 8, "ring": 4})

#: the defaults without the boundary stations' rotations: these join the interior,
#: and two more rotor modes per plane hold the same frequencies within 7.7e-4 on
#: Case D (simple_rotor.toml, its film stations; 1.6e-3 with 8) and 5.4e-4 on
#: Case B (its floor, the ring's 4 modes: 2.0e-4 with 6) (tests/rotor/test_reduction.py)
TRANSLATION_MODES = MappingProxyType({"rotor": 10, "ring": 4})


#: the x-z and y-z planes count as uncoupled when M and K couple them by less
#: than this share of their largest entry (exactly zero for beams and disks)
_PLANE_TOL = 1e-12

#: the DOF directions of each bending plane: (x, theta_y) and (y, theta_x)
_PLANES = ((0, 3), (1, 2))


def fixed_interface_modes(
    M_ii: np.ndarray, K_ii: np.ndarray, n_modes: int, *, directions: np.ndarray
) -> tuple[np.ndarray, np.ndarray, float]:
    """The lowest normal modes of a body with its boundary clamped.

    Parameters
    ----------
    M_ii, K_ii : ndarray, shape (n_i, n_i)
        Interior blocks of the body's M and K (K_ii positive definite).
    n_modes : int
        Modes per bending plane (both planes, ``2 n_modes`` modes in all, when M
        and K do not couple the planes; otherwise the ``2 n_modes`` lowest).
    directions : ndarray of int, shape (n_i,)
        Direction 0..3 of each interior DOF.

    Returns
    -------
    omega2 : ndarray, shape (m,)
        Squared natural frequencies, ascending, (rad/s)^2.
    Phi : ndarray, shape (n_i, m)
        Mass-normalised modes (``Phi^T M_ii Phi = I``).
    omega2_next : float
        Squared frequency of the lowest mode left out (inf if none).
    """
    n_i = M_ii.shape[0]
    planes = [np.flatnonzero(np.isin(directions, p)) for p in _PLANES]
    coupled = any(
        np.abs(mat[np.ix_(planes[0], planes[1])]).max(initial=0.0)
        > _PLANE_TOL * np.abs(mat).max(initial=0.0)
        for mat in (M_ii, K_ii)
    )
    if coupled or min(p.size for p in planes) == 0:
        planes = [np.arange(n_i)]
        n_modes = 2 * n_modes
    omega2, columns, left_out = [], [], [np.inf]
    for idx in planes:
        k = min(n_modes + 1, idx.size)
        if k == 0:
            continue
        lam, V = sla.eigh(
            K_ii[np.ix_(idx, idx)], M_ii[np.ix_(idx, idx)], subset_by_index=[0, k - 1]
        )
        kept = min(n_modes, k)
        full = np.zeros((n_i, kept))
        full[idx] = V[:, :kept]
        omega2.append(lam[:kept])
        columns.append(full)
        left_out.extend(lam[kept:])
    omega2_all = np.concatenate(omega2) if omega2 else np.zeros(0)
    Phi = np.concatenate(columns, axis=1) if columns else np.zeros((n_i, 0))
    order = np.argsort(omega2_all, kind="stable")
    return omega2_all[order], Phi[:, order], float(min(left_out))


def _body_transformation(M: np.ndarray, K: np.ndarray, boundary: np.ndarray, n_modes: int):
    """T of one body, columns ``[boundary DOFs, fixed-interface modes]``."""
    n = M.shape[0]
    interior = np.setdiff1d(np.arange(n), boundary)
    K_ii = K[np.ix_(interior, interior)]
    try:
        factor = sla.cho_factor(K_ii)
    except np.linalg.LinAlgError:
        raise ValueError(
            "the body's stiffness with its boundary stations clamped is not positive "
            "definite; check its elements' materials and sections"
        ) from None
    Psi = -sla.cho_solve(factor, K[np.ix_(interior, boundary)])
    _, Phi, omega2_next = fixed_interface_modes(
        M[np.ix_(interior, interior)], K_ii, n_modes, directions=interior % 4
    )
    T = np.zeros((n, boundary.size + Phi.shape[1]))
    T[boundary, np.arange(boundary.size)] = 1.0
    T[np.ix_(interior, np.arange(boundary.size))] = Psi
    T[np.ix_(interior, boundary.size + np.arange(Phi.shape[1]))] = Phi
    return T, float(np.sqrt(omega2_next))


def _modes_per_body(
    n_modes: int | Mapping[str, int] | None, model: AssembledModel, defaults: Mapping[str, int]
) -> dict[str, int]:
    bodies = model.dof_map.bodies
    rotor = model.system.rotor.name
    default = {b: defaults["rotor" if b == rotor else "ring"] for b in bodies}
    if n_modes is None:
        out = default
    elif isinstance(n_modes, Mapping):
        unknown = set(n_modes) - set(bodies)
        if unknown:
            raise ValueError(f"n_modes names unknown bodies {sorted(unknown)} (known: {bodies})")
        out = {b: n_modes.get(b, default[b]) for b in bodies}
    else:
        out = dict.fromkeys(bodies, n_modes)
    for body, k in out.items():
        if isinstance(k, bool) or not isinstance(k, int | np.integer) or k < 0:
            raise ValueError(f"n_modes of body {body!r} must be an integer >= 0, got {k!r}")
    return {b: int(k) for b, k in out.items()}


def craig_bampton(
    model: AssembledModel,
    n_modes: int | Mapping[str, int] | None = None,
    *,
    output_stations: tuple[StationRef, ...] = (),
    boundary_rotations: bool = True,
) -> ReducedModel:
    """Reduce ``model`` body by body with fixed-interface modes and constraint modes.

    Parameters
    ----------
    model : AssembledModel
    n_modes : int, mapping or None
        Fixed-interface modes kept per bending plane, for every body or by body
        name; None, and bodies not named, take :data:`DEFAULT_MODES` (by role:
        the rotor, or another body), or :data:`TRANSLATION_MODES` without the
        boundary rotations.
    output_stations : tuple of StationRef
        Stations to keep physical besides those of the connections.
    boundary_rotations : bool
        Keep the rotations of every boundary station physical (True), or, on bodies
        with two or more boundary stations, only those a connection acts on
        (module notes).

    Returns
    -------
    ReducedModel
    """
    dm = model.dof_map
    defaults = DEFAULT_MODES if boundary_rotations else TRANSLATION_MODES
    per_body = _modes_per_body(n_modes, model, defaults)
    stations = boundary_stations(model.system, output_stations)
    blocks, physical, index, coords, kept, limits = [], [], {}, {}, {}, {}
    offset = 0
    for body in dm.bodies:
        if not stations[body]:
            raise ValueError(
                f"body {body!r} has no connection and no output station: a Craig-Bampton "
                f"reduction needs at least one boundary station per body"
            )
        sl = dm.body_dofs(body)
        M_b = model.M[sl, sl].toarray()
        K_b = model.K[sl, sl].toarray()
        boundary = (4 * np.asarray(stations[body])[:, None] + np.arange(4)).ravel()
        if not boundary_rotations and len(stations[body]) >= 2:
            acted = set(model.pattern.rows.tolist()) | set(model.pattern.cols.tolist())
            keep = [d % 4 < 2 or sl.start + d in acted for d in boundary.tolist()]
            boundary = boundary[np.asarray(keep)]
        # small dense blocks: threaded BLAS would only wait for busy cores
        with threadpool_limits(limits=1, user_api="blas"):
            T_b, limits[body] = _body_transformation(M_b, K_b, boundary, per_body[body])
        for k, dof in enumerate(boundary):
            index[(body, int(dof // 4), DIRECTIONS[dof % 4])] = offset + k
            physical.append((sl.start + int(dof), offset + k))
        coords[body] = slice(offset, offset + T_b.shape[1])
        kept[body] = T_b.shape[1] - boundary.size
        offset += T_b.shape[1]
        blocks.append(T_b)
    parts = (blocks, physical, index, coords, kept, min(limits.values()))
    return assemble_reduced(model, parts, "craig_bampton")


def assemble_reduced(model: AssembledModel, parts: tuple, method: str) -> ReducedModel:
    """The ReducedModel of per-body transformations (body order of the DofMap).

    ``parts`` = (blocks, physical, index, coords, kept, limit): each body's T,
    (full DOF, reduced index) pairs of the physical DOFs, the
    ``(body, station, direction)`` map, each body's slice of coordinates, its
    number of modal coordinates and the frequency limit (rad/s).
    """
    blocks, physical, index, coords, kept, limit = parts
    T = sp.block_diag([sp.csr_matrix(b) for b in blocks], format="csr")
    T.eliminate_zeros()

    def project(mat: sp.csr_matrix) -> np.ndarray:
        return np.asarray((T.T @ (mat @ T)).todense())

    M, K, G = project(model.M), project(model.K), project(model.G)
    physical = np.array(sorted(physical), dtype=int).reshape(-1, 2)
    full_to_reduced = np.full(model.n_dof, -1)
    full_to_reduced[physical[:, 0]] = physical[:, 1]
    pat = model.pattern
    rows, cols = full_to_reduced[pat.rows], full_to_reduced[pat.cols]
    if np.any(rows < 0) or np.any(cols < 0):
        raise RuntimeError("a connection acts on a DOF that the reduction does not keep")
    pattern = type(pat)(
        system=pat.system,
        n_dof=T.shape[1],
        rows=rows,
        cols=cols,
        conn=pat.conn,
        i=pat.i,
        j=pat.j,
        sign=pat.sign,
    )
    return ReducedModel(
        full=model,
        method=method,
        M=0.5 * (M + M.T),
        K=0.5 * (K + K.T),
        G=0.5 * (G - G.T),
        T=T,
        physical_dofs=physical[:, 0],
        physical_index=physical[:, 1],
        dof_index=index,
        body_coordinates=coords,
        n_modes=kept,
        frequency_limit=float(limit),
        pattern=pattern,
    )
