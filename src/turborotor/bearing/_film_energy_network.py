"""The linear system of the film energy transport: cells and grooves as a flow network.

Private to :mod:`turborotor.bearing.film_energy`. Nodes are the film's cells
(numbered ``j * n_z + k``) followed by one node per groove (a well-mixed volume
under its cells). Every oil flow F >= 0 from node u to node d, through a cell
face or between a groove and one of its cells, carries the temperature of u
(upwinding) and adds

.. math::

    \\rho c_p F \\text{ to } A_{uu}, \\qquad -\\rho c_p F \\text{ to } A_{du}.

Flows that cross the film's boundary add to the diagonal (leaving, at the
node's temperature) or to the right-hand side (entering at a given
temperature). The matrix is then a weakly diagonally dominant M-matrix; it is
nonsingular exactly when every node traces back, against the flow, to a node
that exchanges heat with a wall or receives oil at a given temperature [1]_.

References
----------
.. [1] P. N. Shivakumar and K. H. Chew, "A sufficient condition for nonvanishing
   of determinants", Proc. Amer. Math. Soc. 43 (1974) 63-66 (weakly chained
   diagonally dominant matrices).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
import scipy.sparse
import scipy.sparse.csgraph
import scipy.sparse.linalg

#: Relative continuity residual of a cell below which it is not a source or sink.
CONTINUITY_ROUNDOFF = 1e-10


class CellFlows(NamedTuple):
    """Volumetric flows of the film, m^3/s (cells ``(n_theta, n_z)``, grooves ``(n_g,)``)."""

    theta: np.ndarray  # (n_theta, n_z) through theta-face j-1/2, +theta
    z: np.ndarray  # (n_theta, n_z + 1) through z-faces, +z
    residual: np.ndarray  # (n_theta, n_z) net outflow of each cell over its faces
    grooves: np.ndarray  # (n_theta, n_z) groove label of each cell, -1 outside
    groove_net: np.ndarray  # (n_g,) oil supplied by each groove (< 0: returned)

    @property
    def in_groove(self) -> np.ndarray:
        """Cells that belong to a groove."""
        return self.grooves >= 0

    @property
    def appearing(self) -> np.ndarray:
        """Net outflow of cells outside grooves (oil appearing at the cell temperature)."""
        return np.where(self.in_groove, 0.0, np.maximum(self.residual, 0.0))

    @property
    def vanishing(self) -> np.ndarray:
        """Net inflow of cells outside grooves (oil leaving at the cell temperature)."""
        return np.where(self.in_groove, 0.0, np.maximum(-self.residual, 0.0))

    @property
    def in_start(self) -> np.ndarray:
        """Flow entering through z = 0, (n_theta,)."""
        return np.maximum(self.z[:, 0], 0.0)

    @property
    def in_end(self) -> np.ndarray:
        """Flow entering through z = L, (n_theta,)."""
        return np.maximum(-self.z[:, -1], 0.0)

    @property
    def out_start(self) -> np.ndarray:
        """Flow leaving through z = 0, (n_theta,)."""
        return np.maximum(-self.z[:, 0], 0.0)

    @property
    def out_end(self) -> np.ndarray:
        """Flow leaving through z = L, (n_theta,)."""
        return np.maximum(self.z[:, -1], 0.0)


def cell_flows(
    f_theta: np.ndarray, f_z: np.ndarray, grooves: np.ndarray, n_grooves: int
) -> CellFlows:
    """Continuity residuals and groove flows of face flows (m^3/s) on labelled cells."""
    f_next = np.roll(f_theta, -1, axis=0)
    residual = f_next - f_theta + f_z[:, 1:] - f_z[:, :-1]
    # A residual at round-off level of the cell's throughflow is no source: dropping
    # it keeps noise out of the reported streams.
    through = np.abs(f_theta) + np.abs(f_next) + np.abs(f_z[:, 1:]) + np.abs(f_z[:, :-1])
    residual[np.abs(residual) <= CONTINUITY_ROUNDOFF * through] = 0.0
    inside = grooves >= 0
    net = np.bincount(grooves[inside], weights=residual[inside], minlength=n_grooves)
    return CellFlows(f_theta, f_z, residual, grooves, net)


def network_edges(flows: CellFlows) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Upstream node, downstream node and flow (m^3/s) of every internal flow."""
    f_theta, f_int = flows.theta, flows.z[:, 1:-1]
    n = f_theta.size
    index = np.arange(n).reshape(f_theta.shape)
    before = np.roll(index, 1, axis=0)  # cell j-1 across theta-face j
    left, right = index[:, :-1], index[:, 1:]
    cells = index[flows.in_groove]
    node = n + flows.grooves[flows.in_groove]
    exchange = flows.residual[flows.in_groove]  # > 0: groove -> cell
    up = np.concatenate(
        [
            np.where(f_theta > 0, before, index).ravel(),
            np.where(f_int > 0, left, right).ravel(),
            np.where(exchange > 0, node, cells),
        ]
    )
    down = np.concatenate(
        [
            np.where(f_theta > 0, index, before).ravel(),
            np.where(f_int > 0, right, left).ravel(),
            np.where(exchange > 0, cells, node),
        ]
    )
    flow = np.concatenate([np.abs(f_theta).ravel(), np.abs(f_int).ravel(), np.abs(exchange)])
    keep = (flow > 0) & (up != down)
    return up[keep], down[keep], flow[keep]


class Boundary(NamedTuple):
    """What crosses the film's boundary at each node (cells then grooves)."""

    leaving: np.ndarray  # (n_nodes,) flow leaving at the node temperature, less appearing
    entering: np.ndarray  # (n_nodes,) enthalpy entering at given temperatures / (rho c_p)
    anchored: np.ndarray  # (n_nodes,) bool: receives oil at a given temperature


def boundary_terms(
    flows: CellFlows, inlet_start: np.ndarray, inlet_end: np.ndarray, supply: np.ndarray
) -> Boundary:
    """Boundary flows of each node; ``supply`` is each groove's supply temperature."""
    leaving = flows.vanishing - flows.appearing
    leaving[:, 0] += flows.out_start
    leaving[:, -1] += flows.out_end
    entering = np.zeros(flows.residual.shape)
    entering[:, 0] += flows.in_start * inlet_start
    entering[:, -1] += flows.in_end * inlet_end
    anchored = np.zeros(flows.residual.shape, dtype=bool)
    anchored[:, 0] |= flows.in_start > 0
    anchored[:, -1] |= flows.in_end > 0
    supplied = np.maximum(flows.groove_net, 0.0)
    return Boundary(
        leaving=np.concatenate([leaving.ravel(), np.maximum(-flows.groove_net, 0.0)]),
        entering=np.concatenate([entering.ravel(), supplied * supply]),
        anchored=np.concatenate([anchored.ravel(), supplied > 0]),
    )


def _classify(
    edges: tuple[np.ndarray, ...], boundary: Boundary, exchange: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Empty nodes (no flow, no wall) and undetermined ones (no anchor upstream).

    An anchor touches a wall or receives oil at a given temperature; a node's
    temperature is fixed when a breadth-first search from a virtual source that
    feeds every anchor reaches it along the flow.
    """
    up, down, _ = edges
    n = exchange.size
    anchored = boundary.anchored | (exchange > 0)
    touched = np.zeros(n, dtype=bool)
    touched[up] = touched[down] = True
    empty = ~anchored & ~touched & (boundary.leaving == 0)
    anchors = np.flatnonzero(anchored)
    tails = np.concatenate([up, np.full(anchors.size, n)])
    heads = np.concatenate([down, anchors])
    graph = scipy.sparse.coo_matrix(
        (np.ones(tails.size), (tails, heads)), shape=(n + 1, n + 1)
    ).tocsr()
    reached = scipy.sparse.csgraph.breadth_first_order(graph, n, return_predecessors=False)
    determined = np.zeros(n + 1, dtype=bool)
    determined[reached] = True
    return empty, ~(determined[:n] | empty)


def solve_network(
    edges: tuple[np.ndarray, np.ndarray, np.ndarray],
    boundary: Boundary,
    rho_cp: float,
    exchange: np.ndarray,
    source: np.ndarray,
    pinned_value: np.ndarray,
) -> tuple[np.ndarray, bool, str]:
    """Node temperatures of the upwind network.

    Parameters
    ----------
    edges, boundary
        From :func:`network_edges` and :func:`boundary_terms`.
    rho_cp : float
        Volumetric heat capacity of the oil, J/(m^3 K).
    exchange : ndarray (n_nodes,)
        Wall conductance (H_1 + H_2) A of each node, W/K.
    source : ndarray (n_nodes,)
        Dissipation plus wall terms A (H_1 T_1 + H_2 T_2), W.
    pinned_value : ndarray (n_nodes,)
        Temperature given to nodes that neither hold moving oil nor touch a wall.

    Returns
    -------
    temperature : ndarray (n_nodes,)
        degC; NaN everywhere when the system is singular.
    solved : bool
    message : str
    """
    up, down, flow = edges
    n = exchange.size
    empty, undetermined = _classify(edges, boundary, exchange)
    note = (
        f"; {int(empty.sum())} cells or grooves without flow or wall contact" if empty.any() else ""
    )
    if np.any(undetermined):
        message = (
            f"{int(undetermined.sum())} cells lie on closed streamlines with no inflow and no "
            f"wall exchange: their temperature has no steady state{note}"
        )
        return np.full(n, math.nan), False, message
    diagonal = np.where(empty, 1.0, rho_cp * boundary.leaving + exchange)
    rhs = np.where(empty, pinned_value, source + rho_cp * boundary.entering)
    a = rho_cp * flow
    rows = np.concatenate([up, down, np.arange(n)])
    cols = np.concatenate([up, up, np.arange(n)])
    matrix = scipy.sparse.coo_matrix(
        (np.concatenate([a, -a, diagonal]), (rows, cols)), shape=(n, n)
    ).tocsc()
    try:
        # A nonsingular M-matrix factors without pivoting under any symmetric
        # ordering, with bounded growth (it is diagonally dominant): that lets
        # SuperLU use a fill-reducing ordering of A + A^T, about twice as fast
        # here as its default column ordering with partial pivoting.
        lu = scipy.sparse.linalg.splu(
            matrix,
            permc_spec="MMD_AT_PLUS_A",
            diag_pivot_thresh=0.0,
            options={"SymmetricMode": True},
        )
        temperature = lu.solve(rhs)
    except RuntimeError as exc:  # _classify rules this out; kept for exact zero pivots
        return np.full(n, math.nan), False, f"sparse LU: {exc}{note}"
    return temperature, True, f"sparse LU solve{note}"
