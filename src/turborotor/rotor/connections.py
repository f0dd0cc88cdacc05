"""Stiffness and damping matrices of the connections (films, springs) of a system.

A connection between station a and station b (or ground) with 2x2 coefficients
K and C in (x, y) exerts the force ``f_a = -K (q_a - q_b) - C (q_a' - q_b')`` on a
and ``-f_a`` on b. Moved to the left of ``M q'' + C_c q' + K_c q = F`` this is

.. math::

    K_c = \\sum_{\\text{connections}} B\\, K\\, B^T, \\qquad
    C_c = \\sum_{\\text{connections}} B\\, C\\, B^T,

with the incidence ``B = e_a - e_b`` (n_dof x 2) on the x, y DOFs of a and b
(``e_b = 0`` for ground). The sparsity pattern is fixed; only the coefficient
values change with speed, so :class:`ConnectionPattern` stores the pattern once
and fills values for any number of speeds.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp

from turborotor.model import CoefficientTable, RotorSystem
from turborotor.rotor.dofmap import DofMap

__all__ = ["ConnectionPattern", "table_at"]


def table_at(table: CoefficientTable, speeds: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """K and C of ``table`` at many speeds (rad/s), as :meth:`CoefficientTable.at`.

    Linear interpolation, end values held outside the table.

    Returns
    -------
    K, C : ndarray, shape (n_speeds, 2, 2)
    """
    speeds = np.atleast_1d(np.asarray(speeds, dtype=float))
    if table.speeds.size == 1:
        shape = (speeds.size, 2, 2)
        return np.broadcast_to(table.K[0], shape).copy(), np.broadcast_to(table.C[0], shape).copy()
    out = []
    for arr in (table.K, table.C):
        flat = arr.reshape(-1, 4)
        vals = np.stack([np.interp(speeds, table.speeds, flat[:, k]) for k in range(4)], axis=-1)
        out.append(vals.reshape(-1, 2, 2))
    return out[0], out[1]


@dataclass(frozen=True, slots=True, kw_only=True)
class ConnectionPattern:
    """Where each connection's 2x2 coefficients land in the global matrices.

    Attributes
    ----------
    rows, cols : ndarray of int, shape (n_entries,)
        Global DOF indices of each entry.
    conn, i, j : ndarray of int, shape (n_entries,)
        Connection index and the coefficient ``K[conn, i, j]`` an entry takes.
    sign : ndarray, shape (n_entries,)
        +1 on the a-a and b-b blocks, -1 on the a-b and b-a blocks.
    """

    system: RotorSystem = field(repr=False)
    n_dof: int
    rows: np.ndarray = field(repr=False, compare=False)
    cols: np.ndarray = field(repr=False, compare=False)
    conn: np.ndarray = field(repr=False, compare=False)
    i: np.ndarray = field(repr=False, compare=False)
    j: np.ndarray = field(repr=False, compare=False)
    sign: np.ndarray = field(repr=False, compare=False)

    @classmethod
    def from_system(cls, system: RotorSystem, dof_map: DofMap) -> ConnectionPattern:
        """The pattern of all ``system.connections`` in the numbering ``dof_map``."""
        rows, cols, conn, ii, jj, sign = [], [], [], [], [], []
        for c, connection in enumerate(system.connections):
            ends = [(dof_map.dof(connection.a.body, connection.a.station, 0), 1.0)]
            if connection.b is not None:
                ends.append((dof_map.dof(connection.b.body, connection.b.station, 0), -1.0))
            for row0, s_row in ends:
                for col0, s_col in ends:
                    for i in range(2):
                        for j in range(2):
                            rows.append(row0 + i)
                            cols.append(col0 + j)
                            conn.append(c)
                            ii.append(i)
                            jj.append(j)
                            sign.append(s_row * s_col)
        arrays = [np.asarray(a, dtype=int) for a in (rows, cols, conn, ii, jj)]
        return cls(
            system=system,
            n_dof=dof_map.n_dof,
            rows=arrays[0],
            cols=arrays[1],
            conn=arrays[2],
            i=arrays[3],
            j=arrays[4],
            sign=np.asarray(sign, dtype=float),
        )

    @property
    def n_connections(self) -> int:
        """Number of connections."""
        return len(self.system.connections)

    def coefficients(self, speeds: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """K and C of every connection at every speed.

        Returns
        -------
        K, C : ndarray, shape (n_speeds, n_connections, 2, 2)
        """
        speeds = np.atleast_1d(np.asarray(speeds, dtype=float))
        K = np.zeros((speeds.size, self.n_connections, 2, 2))
        C = np.zeros_like(K)
        for c, connection in enumerate(self.system.connections):
            K[:, c], C[:, c] = table_at(connection.coefficients, speeds)
        return K, C

    def values(self, coefficients: np.ndarray) -> np.ndarray:
        """Entry values for coefficients of shape (..., n_connections, 2, 2)."""
        return self.sign * coefficients[..., self.conn, self.i, self.j]

    def matrix(self, coefficients: np.ndarray) -> sp.csr_matrix:
        """The global sparse matrix ``sum B K B^T`` for coefficients (n_connections, 2, 2)."""
        n = self.n_dof
        return sp.csr_matrix((self.values(coefficients), (self.rows, self.cols)), shape=(n, n))
