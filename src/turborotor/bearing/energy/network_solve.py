"""The solve of the film energy network: substitution along the flow, a feedback set.

Row d of the network's matrix (:mod:`.network`) holds, besides its diagonal, only
the nodes upstream of d: were the flow graph free of cycles, ordering the nodes along
the flow would make the matrix triangular. Its cycles are few: oil circulating around the film (one
per axial row that it closes) and the recirculation through grooves. A
depth-first search against the flow, taking the upstream theta neighbour first,
puts every node after those it depends on (its finishing order) except along the
back edges that close a cycle; the nodes those edges return to form a feedback
set F whose removal leaves the graph acyclic [1]_ (on Case A's inner films 8 of
5044 nodes; the outer films have none). Eddies of cell size can make that set
large; as every cycle around the film crosses each theta column, the search is
then repeated with the nodes of the column of fewest in F from the start, and
the smaller set is kept. With R the other nodes, in finishing order,
:math:`A_{RR}` is lower triangular and

.. math::

    Y = A_{RR}^{-1} \\left[ b_R \\mid A_{RF} \\right], \\qquad
    \\left(A_{FF} - A_{FR} Y_F\\right) x_F = b_F - A_{FR} Y_b, \\qquad
    x_R = Y_b - Y_F x_F,

a forward substitution with :math:`|F| + 1` right-hand sides and a dense
Schur complement, itself a nonsingular M-matrix [2]_ (solved by LU with partial
pivoting). The cost is :math:`O(n\\,|F|)` for n nodes, against the
:math:`O(n^{1.5})` and more of a sparse LU on the grid. Where the search finds
more than :data:`MAX_FEEDBACK` nodes (strongly recirculating flows) or a pivot
vanishes, the same matrix goes to SuperLU instead.

.. [1] T. H. Cormen, C. E. Leiserson, R. L. Rivest and C. Stein, "Introduction to
   Algorithms", 3rd ed., MIT Press (2009), sec. 22.3-22.4 (depth-first search,
   back edges, topological sort).
.. [2] R. A. Horn and C. R. Johnson, "Topics in Matrix Analysis", Cambridge
   University Press (1991), sec. 2.5 (M-matrices and their Schur complements).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numba as nb
import numpy as np
import scipy.sparse.linalg

from turborotor.bearing.energy.network import Network, matrix

__all__ = ["MAX_FEEDBACK", "NodeTemperatures", "solve", "sparse_lu"]


#: Feedback nodes beyond which the solve is left to sparse LU (the dense Schur
#: complement costs |F|^3 / 3, the substitution n |F|).
MAX_FEEDBACK = 200


@nb.njit(cache=True, nogil=True, error_model="numpy")
def _feedback_order(begin, end, up, removed):
    """Finishing order of a depth-first search against the flow, and its feedback set.

    The ``removed`` nodes are feedback nodes from the start (the search does not
    enter them). Every other node finishes after the nodes upstream of it except
    along back edges; the nodes those return to join the feedback set, which then
    cuts every cycle. Returns the order of the other nodes and the set (bool).
    """
    n = begin.size
    state = np.zeros(n, np.int8)  # 0 unseen, 1 on the path, 2 finished (or removed)
    feedback = np.zeros(n, np.bool_)
    for i in removed:
        state[i] = 2
        feedback[i] = True
    order = np.empty(n, np.int64)
    path = np.empty(n, np.int64)
    cursor = np.empty(n, np.int64)
    done = 0
    for start in range(n):
        if state[start] != 0:
            continue
        top = 0
        path[0] = start
        cursor[0] = begin[start]
        state[start] = 1
        while top >= 0:
            v = path[top]
            e = cursor[top]
            if e < end[v]:
                cursor[top] = e + 1
                u = up[e]
                if state[u] == 0:
                    state[u] = 1
                    top += 1
                    path[top] = u
                    cursor[top] = begin[u]
                elif state[u] == 1:
                    feedback[u] = True
            else:
                state[v] = 2
                order[done] = v
                done += 1
                top -= 1
    return order[:done], feedback


@nb.njit(cache=True, nogil=True, error_model="numpy")
def _solve_dense(a, b):
    """Solve ``a x = b`` in place by LU with partial pivoting; False if singular."""
    n = b.size
    for c in range(n):
        p = c
        big = abs(a[c, c])
        for r in range(c + 1, n):
            if abs(a[r, c]) > big:
                big = abs(a[r, c])
                p = r
        if not big > 0.0:
            return False
        if p != c:
            for s in range(n):
                a[c, s], a[p, s] = a[p, s], a[c, s]
            b[c], b[p] = b[p], b[c]
        inv = 1.0 / a[c, c]
        for r in range(c + 1, n):
            f = a[r, c] * inv
            if f != 0.0:
                for s in range(c + 1, n):
                    a[r, s] -= f * a[c, s]
                b[r] -= f * b[c]
    for r in range(n - 1, -1, -1):
        acc = b[r]
        for s in range(r + 1, n):
            acc -= a[r, s] * b[s]
        b[r] = acc / a[r, r]
    return True


@nb.njit(cache=True, nogil=True, error_model="numpy")
def _solve_feedback(begin, end, up, value, diagonal, rhs, cut, max_feedback):
    """Node values by substitution along the flow and a Schur complement on the
    feedback set (module notes); ``ok`` False where that is not possible."""
    n = diagonal.size
    x = np.empty(n)
    order, feedback = _feedback_order(begin, end, up, cut[:0])
    n_f = np.count_nonzero(feedback)
    if n_f > 2 * cut.size:
        # many cycles: those around the film all cross the cut column
        order_cut, feedback_cut = _feedback_order(begin, end, up, cut)
        if np.count_nonzero(feedback_cut) < n_f:
            order, feedback = order_cut, feedback_cut
            n_f = np.count_nonzero(feedback)
    index = np.full(n, -1, np.int64)
    nodes = np.flatnonzero(feedback)
    if n_f > max_feedback:
        return x, False, n_f
    for f in range(n_f):
        index[nodes[f]] = f
    width = n_f + 1
    y = np.empty((n, width))  # [b | A_RF] through A_RR^-1, rows of the nodes in R
    coupled = np.zeros(n, np.bool_)  # rows of Y_F that are not zero
    for i in range(order.size):
        v = order[i]
        d = diagonal[v]
        if not (d > 0.0 or d < 0.0):
            return x, False, n_f
        for s in range(width):
            y[v, s] = 0.0
        acc = rhs[v]
        for e in range(begin[v], end[v]):
            u = up[e]
            a = value[e]
            if feedback[u]:
                y[v, 1 + index[u]] += a
                coupled[v] = True
            else:
                acc -= a * y[u, 0]
                if coupled[u]:
                    coupled[v] = True
                    for s in range(1, width):
                        y[v, s] -= a * y[u, s]
        if coupled[v]:
            inv = 1.0 / d
            for s in range(1, width):
                y[v, s] *= inv
        y[v, 0] = acc / d
    if n_f > 0:
        schur = np.zeros((n_f, n_f))
        b_f = np.empty(n_f)
        for f in range(n_f):
            v = nodes[f]
            schur[f, f] += diagonal[v]
            acc = rhs[v]
            for e in range(begin[v], end[v]):
                u = up[e]
                a = value[e]
                if feedback[u]:
                    schur[f, index[u]] += a
                else:
                    acc -= a * y[u, 0]
                    if coupled[u]:
                        for s in range(n_f):
                            schur[f, s] -= a * y[u, 1 + s]
            b_f[f] = acc
        if not _solve_dense(schur, b_f):
            return x, False, n_f
        for f in range(n_f):
            x[nodes[f]] = b_f[f]
    for v in range(n):
        if feedback[v]:
            continue
        acc = y[v, 0]
        if coupled[v]:
            for f in range(n_f):
                acc -= y[v, 1 + f] * x[nodes[f]]
        x[v] = acc
    return x, True, n_f


@nb.njit(cache=True, nogil=True, error_model="numpy")
def _means(begin, end, up, flow, axial, weight, inflow, entering, passed):
    """Mean temperature of each node from its inflow temperatures (module notes)."""
    n = passed.size
    mean = np.empty(n)
    for d in range(n):
        carried_theta = 0.0
        carried_z = 0.0
        for e in range(begin[d], end[d]):
            if axial[e]:
                carried_z += flow[e] * passed[up[e]]
            else:
                carried_theta += flow[e] * passed[up[e]]
        carried_z += entering[d]
        p = passed[d]
        t_theta = carried_theta / inflow[0, d] if inflow[0, d] > 0.0 else p
        t_z = carried_z / inflow[1, d] if inflow[1, d] > 0.0 else p
        mean[d] = p - (weight[0, d] * (p - t_theta) + weight[1, d] * (p - t_z))
    return mean


class NodeTemperatures(NamedTuple):
    """Solution of the network, degC (NaN everywhere when singular)."""

    passed: np.ndarray  # (n_nodes,) temperature of the oil each node passes on
    mean: np.ndarray  # (n_nodes,) mean temperature, on which the wall exchange acts
    solved: bool
    message: str


def solve(net: Network, *, max_feedback: int = MAX_FEEDBACK) -> NodeTemperatures:
    """Node temperatures of the upwind network (module notes, *the solve*).

    ``max_feedback = -1`` sends every solve to sparse LU (the reference path).
    """
    n = net.diagonal.size
    if net.undetermined:
        message = (
            f"{net.undetermined} cells lie on closed streamlines with no inflow and no "
            "wall exchange: their temperature has no steady state"
        )
        nan = np.full(n, math.nan)
        return NodeTemperatures(nan, nan, False, message)
    passed, ok, n_f = _solve_feedback(
        net.begin, net.end, net.up, net.value, net.diagonal, net.rhs, net.cut, max_feedback
    )
    if ok:
        message = f"substitution along the flow, {n_f} feedback nodes"
    else:
        try:
            passed = sparse_lu(net)
        except RuntimeError as exc:  # the classification rules this out: exact zero pivots
            nan = np.full(n, math.nan)
            return NodeTemperatures(nan, nan, False, f"sparse LU: {exc}")
        message = f"sparse LU solve ({n_f} feedback nodes)"
    mean = _means(
        net.begin,
        net.end,
        net.up,
        net.flow,
        net.axial,
        net.weight,
        net.inflow,
        net.entering,
        passed,
    )
    return NodeTemperatures(passed, mean, True, message)


def sparse_lu(net: Network) -> np.ndarray:
    """The node values by SuperLU (the fallback of :func:`solve`)."""
    # A nonsingular M-matrix factors without pivoting under any symmetric ordering,
    # with bounded growth (it is diagonally dominant): SuperLU may then use a
    # fill-reducing ordering of A + A^T.
    lu = scipy.sparse.linalg.splu(
        matrix(net).tocsc(),
        permc_spec="MMD_AT_PLUS_A",
        diag_pivot_thresh=0.0,
        options={"SymmetricMode": True},
    )
    return lu.solve(net.rhs)
