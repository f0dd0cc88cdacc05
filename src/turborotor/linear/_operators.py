"""Per-speed system matrices on one fixed sparsity pattern.

The linear analyses need, at every shaft speed Omega, combinations such as

.. math::

    Z(\\Omega) = K + K_c(\\Omega) - \\Omega^2 M + i \\Omega \\left(C_c(\\Omega) + \\Omega G\\right)

(the dynamic stiffness of the synchronous response) or
``K_t = K + K_c`` and ``C_t = C_c + Omega G`` (the eigenproblem). Adding sparse
matrices speed by speed would rebuild index arrays every time; instead every
matrix is stored as a data vector aligned with the union pattern of M, K, G and
the connections, so that a combination at one speed is a few vector operations
and one CSC constructor.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from turborotor.rotor import AssembledModel
from turborotor.rotor.reduction import ReducedModel
from turborotor.units import rad_s_to_rpm

__all__ = ["SpeedOperators", "first_peak", "node_coords", "speed_coords"]


def first_peak(mags: np.ndarray) -> np.ndarray:
    """Index along the last axis of the largest entry, the first of any tied to 1e-6.

    Mode shapes are scaled by such an entry; taking the first of entries equal to
    round-off (a circular orbit has ``|X| = |Y|``, a symmetric body mirror
    stations) makes the scaling independent of the solver's round-off.
    """
    return np.argmax(mags >= (1.0 - 1e-6) * mags.max(axis=-1, keepdims=True), axis=-1)


def node_coords(model: AssembledModel) -> dict[str, tuple]:
    """Coordinates ``body``, ``station``, ``station_name`` and ``z`` on the dimension ``node``."""
    dm = model.dof_map
    bodies = model.system.bodies
    names = np.concatenate([bodies[b].station_labels for b in dm.bodies])
    return {
        "node": ("node", np.arange(dm.n_nodes)),
        "body": ("node", dm.node_body.astype(str)),
        "station": ("node", dm.node_station.astype(int)),
        "station_name": ("node", names.astype(str)),
        "z": ("node", dm.node_z.astype(float), {"units": "m"}),
    }


def speed_coords(speeds: np.ndarray) -> dict[str, tuple]:
    """Coordinates ``speed`` (rpm) and ``speed_rad_s`` on the dimension ``speed``.

    The rpm are those a model file wrote (see :func:`turborotor.units.rad_s_to_rpm`),
    so that ``ds.sel(speed=30000)`` finds the speed read from ``"30 krpm"``.
    """
    return {
        "speed": ("speed", rad_s_to_rpm(speeds), {"units": "rpm"}),
        "speed_rad_s": ("speed", speeds, {"units": "rad/s"}),
    }


class SpeedOperators:
    """Aligned data of M, K, G and the connection entries of a model.

    Parameters
    ----------
    model : AssembledModel or ReducedModel
        (a reduced model's dense matrices are stored in the same sparse form)
    """

    def __init__(self, model: AssembledModel | ReducedModel) -> None:
        n = model.n_dof
        pat = model.pattern
        M, K, G = (sp.csr_matrix(mat) for mat in (model.M, model.K, model.G))
        ones = sp.csr_matrix((np.ones(pat.rows.size), (pat.rows, pat.cols)), shape=(n, n))
        union = (abs(M) + abs(K) + abs(G) + ones).tocsc()
        union.sort_indices()
        self.n = n
        self.indices = union.indices.copy()
        self.indptr = union.indptr.copy()
        cols = np.repeat(np.arange(n), np.diff(self.indptr))
        self._cols = cols
        self._keys = cols.astype(np.int64) * n + self.indices
        self.M = self._align(M)
        self.K = self._align(K)
        self.G = self._align(G)
        self._conn_pos = self._positions(pat.rows, pat.cols)
        self._pattern = pat
        self._M_csr = M

    def _positions(self, rows: np.ndarray, cols: np.ndarray) -> np.ndarray:
        keys = cols.astype(np.int64) * self.n + rows
        pos = np.searchsorted(self._keys, keys)
        if pos.size and not np.array_equal(self._keys[np.minimum(pos, self._keys.size - 1)], keys):
            raise RuntimeError("matrix entry outside the union pattern")
        return pos

    def _align(self, mat: sp.spmatrix) -> np.ndarray:
        coo = mat.tocoo()
        out = np.zeros(self._keys.size)
        np.add.at(out, self._positions(coo.row, coo.col), coo.data)
        return out

    def coefficients(self, speeds: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Connection coefficients K and C at each speed, shape (n_speeds, n_conn, 2, 2)."""
        return self._pattern.coefficients(speeds)

    def aligned(self, coefficients: np.ndarray) -> np.ndarray:
        """Aligned data of ``sum B K B^T`` for coefficients of shape (n_conn, 2, 2)."""
        vals = self._pattern.values(coefficients)
        return np.bincount(self._conn_pos, weights=vals, minlength=self._keys.size)

    def csc(self, data: np.ndarray) -> sp.csc_matrix:
        """A CSC matrix of the union pattern holding ``data``."""
        return sp.csc_matrix((data, self.indices, self.indptr), shape=(self.n, self.n))

    def dense(self, data: np.ndarray) -> np.ndarray:
        """A dense (n, n) array holding ``data`` of the union pattern."""
        out = np.zeros((self.n, self.n), dtype=data.dtype)
        out[self.indices, self._cols] = data
        return out

    def mass_matvec(self, x: np.ndarray) -> np.ndarray:
        """``M @ x``."""
        return self._M_csr @ x
