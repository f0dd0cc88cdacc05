"""The linear system of the film energy transport: cells and grooves as a flow network.

Private to :mod:`turborotor.bearing.film_energy`. Nodes are the film's cells
(numbered ``j * n_z + k``) followed by one node per groove. A groove is one
well-mixed volume: its cells have no temperature of their own, every flow into
them enters the groove node and every flow out of them leaves at the groove's
(mixing) temperature; the cells' own rows only copy it.

A node's unknown :math:`T_k` is the temperature of the oil it passes on: every
oil flow F >= 0 from node u to node d carries :math:`T_u` (upwinding). The wall
exchange of a cell acts on its mean temperature. Along a streamline through the
cell the temperature relaxes from the inflow value towards the wall equilibrium;
taken direction by direction (theta faces, z faces),

.. math::

    \\bar T_k = T_k - \\sum_{d \\in \\{\\theta, z\\}} w(\\beta_{k,d})\\,
                 \\left(T_k - T^{in}_{k,d}\\right),
    \\qquad
    w(\\beta) = \\frac{(1 - e^{-\\beta})/\\beta - e^{-\\beta}}{1 - e^{-\\beta}},
    \\qquad
    \\beta_{k,d} = \\frac{G_k}{\\rho c_p F^{in}_{k,d}},

with :math:`T^{in}_{k,d}` the mixed temperature of the oil entering through the
faces normal to d, :math:`F^{in}_{k,d}` its flow and G the cell's wall conductance.
The weight makes the cell balance exact for oil relaxing exponentially towards the
walls with uniform dissipation (the exact solution across the cell [1]_): the
scheme is exact for a field that varies along one grid direction, whatever flows
along the other, on any grid; for weak exchange it is the trapezoidal rule
(:math:`w \\to 1/2 - \\beta/12`, second order), for strong exchange
:math:`w \\to 1/\\beta` and the cell approaches its wall equilibrium. Plain
upwinding (:math:`\\bar T = T`) holds every cell at its outflow temperature and
converges at first order. Grooves, being stirred, have :math:`w = 0`. Each flow
through a d-face adds

.. math::

    \\rho c_p F \\text{ to } A_{uu}, \\qquad
    -\\left(\\rho c_p - w_{d} G_d / F^{in}_{d}\\right) F \\text{ to } A_{du},

and :math:`(1 - w_\\theta - w_z) G_k` adds to :math:`A_{kk}`. Since
:math:`w \\le \\min(1/2, 1/\\beta)` the off-diagonal terms stay non-positive and
the diagonal at least G: the matrix is a weakly diagonally dominant M-matrix; it is
nonsingular exactly when every node traces back, against the flow, to a node that
exchanges heat with a wall or receives oil at a given temperature [2]_. Flows that
cross the film's boundary (through z-faces) add to the diagonal (leaving, at the
node's temperature) or to the right-hand side (entering at a given temperature).

*The solve.* Row d holds, besides its diagonal, only the nodes upstream of d:
were the flow graph free of cycles, ordering the nodes along the flow would make
the matrix triangular. Its cycles are few: oil circulating around the film (one
per axial row that it closes) and the recirculation through grooves. A
depth-first search against the flow, taking the upstream theta neighbour first,
puts every node after those it depends on (its finishing order) except along the
back edges that close a cycle; the nodes those edges return to form a feedback
set F whose removal leaves the graph acyclic [3]_ (on Case A's inner films 8 of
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
Schur complement, itself a nonsingular M-matrix [4]_ (solved by LU with partial
pivoting). The cost is :math:`O(n\\,|F|)` for n nodes, against the
:math:`O(n^{1.5})` and more of a sparse LU on the grid. Where the search finds
more than :data:`MAX_FEEDBACK` nodes (strongly recirculating flows) or a pivot
vanishes, the same matrix goes to SuperLU instead.

References
----------
.. [1] S. V. Patankar, "Numerical Heat Transfer and Fluid Flow", Hemisphere (1980),
   sec. 5.2 (exact solution across a control volume, exponential scheme).
.. [2] P. N. Shivakumar and K. H. Chew, "A sufficient condition for nonvanishing
   of determinants", Proc. Amer. Math. Soc. 43 (1974) 63-66 (weakly chained
   diagonally dominant matrices).
.. [3] T. H. Cormen, C. E. Leiserson, R. L. Rivest and C. Stein, "Introduction to
   Algorithms", 3rd ed., MIT Press (2009), sec. 22.3-22.4 (depth-first search,
   back edges, topological sort).
.. [4] R. A. Horn and C. R. Johnson, "Topics in Matrix Analysis", Cambridge
   University Press (1991), sec. 2.5 (M-matrices and their Schur complements).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numba as nb
import numpy as np
import scipy.sparse
import scipy.sparse.linalg

#: Relative continuity residual of a cell below which it is not a source or sink.
CONTINUITY_ROUNDOFF = 1e-10

#: Below this exchange number the weight is taken from its series (no cancellation).
_SERIES_BETA = 0.05

#: Feedback nodes beyond which the solve is left to sparse LU (the dense Schur
#: complement costs |F|^3 / 3, the substitution n |F|).
MAX_FEEDBACK = 200


def exchange_weight(beta: np.ndarray) -> np.ndarray:
    """Weight w(beta) of the inflow temperature in a cell's mean (module notes).

    ``w = 1/beta - 1/(e^beta - 1)``, the form above divided through by
    :math:`1 - e^{-\\beta}`; below ``beta = 0.05``, where the difference loses
    digits, its series ``1/2 - beta/12 + beta^3/720 - beta^5/30240`` (Bernoulli
    numbers; the next term is below 1e-15 relative there).
    """
    beta = np.asarray(beta, dtype=float)
    small = beta < _SERIES_BETA
    b = np.where(small, 1.0, beta)
    with np.errstate(over="ignore"):  # e^beta = inf beyond beta = 709: w = 1/beta
        exact = 1.0 / b - 1.0 / np.expm1(b)
    series = 0.5 - beta / 12.0 + beta**3 / 720.0 - beta**5 / 30240.0
    return np.where(small, series, exact)


@nb.njit(cache=True, nogil=True, error_model="numpy")
def _weight(beta):
    """:func:`exchange_weight` of one exchange number."""
    if beta < _SERIES_BETA:
        b2 = beta * beta
        return 0.5 - beta / 12.0 + beta * b2 / 720.0 - beta * b2 * b2 / 30240.0
    if beta > 50.0:  # 1 / (e^beta - 1) < 1e-20 / beta: below the rounding of 1 / beta
        return 1.0 / beta
    return 1.0 / beta - 1.0 / math.expm1(beta)


class Network(NamedTuple):
    """The assembled system, rows by node (cells then grooves).

    Row d of the matrix is ``diagonal[d]`` on the diagonal and ``value[e]`` in
    column ``up[e]`` for ``e`` in ``begin[d]:end[d]``, one entry per flow into d
    (theta faces first); ``flow`` and ``axial`` are that flow and its face. The
    slots between ``end[d]`` and ``begin[d + 1]`` are unused.
    """

    f_theta: np.ndarray  # (n_theta, n_z) flow through theta-face j-1/2, m^3/s
    f_z: np.ndarray  # (n_theta, n_z + 1) flow through the z-faces, m^3/s
    residual: np.ndarray  # (n_theta, n_z) continuity residual of each cell, m^3/s
    groove_net: np.ndarray  # (n_g,) net supply of each groove, m^3/s
    begin: np.ndarray  # (n_nodes,)
    end: np.ndarray  # (n_nodes,)
    up: np.ndarray  # (slots,) upstream node of each inflow
    flow: np.ndarray  # (slots,) m^3/s
    axial: np.ndarray  # (slots,) bool: through a z-face
    value: np.ndarray  # (slots,) matrix entry, W/K
    diagonal: np.ndarray  # (n_nodes,) W/K
    rhs: np.ndarray  # (n_nodes,) W
    weight: np.ndarray  # (2, n_nodes) w of the theta and z inflow
    inflow: np.ndarray  # (2, n_nodes) theta and z inflow (z: with the boundary), m^3/s
    entering: np.ndarray  # (n_nodes,) boundary enthalpy entering / (rho c_p)
    empty: np.ndarray  # (n_nodes,) bool: no flow, no wall (pinned)
    cut: np.ndarray  # nodes of the theta column with the fewest, every cycle around crosses it
    undetermined: int  # nodes on closed streamlines without inflow or wall exchange


@nb.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _pair(f, a, b):
    """Upstream node, downstream node and flow of the face flow ``f`` from a to b;
    ``-1`` where nothing crosses between two nodes (no flow, or inside a groove)."""
    if f == 0.0 or a == b:
        return -1, -1, 0.0
    if f > 0.0:
        return a, b, f
    return b, a, -f


@nb.njit(cache=True, nogil=True, error_model="numpy")
def _determined(begin, end, up, anchored, empty):
    """Nodes that an anchor reaches along the flow (or empty ones); breadth-first."""
    n = begin.size
    # the flows out of each node (the rows hold the flows in)
    out_count = np.zeros(n + 1, np.int64)
    for d in range(n):
        for e in range(begin[d], end[d]):
            out_count[up[e] + 1] += 1
    out_ptr = np.cumsum(out_count)
    cursor = out_ptr[:-1].copy()
    down_of = np.empty(out_ptr[n], np.int64)
    for d in range(n):
        for e in range(begin[d], end[d]):
            down_of[cursor[up[e]]] = d
            cursor[up[e]] += 1
    reached = anchored | empty
    queue = np.empty(n, np.int64)
    tail = 0
    for i in range(n):
        if anchored[i]:
            queue[tail] = i
            tail += 1
    head = 0
    while head < tail:
        u = queue[head]
        head += 1
        for e in range(out_ptr[u], out_ptr[u + 1]):
            d = down_of[e]
            if not reached[d]:
                reached[d] = True
                queue[tail] = d
                tail += 1
    return reached


@nb.njit(cache=True, nogil=True, error_model="numpy")
def _assemble(
    flux_theta,
    flux_z,
    dz,
    r_dtheta,
    labels,
    n_g,
    conductance,
    dissipated,
    wall_1,
    wall_2,
    supply,
    t_start,
    t_end,
    rho_cp,
):
    n, m = flux_theta.shape
    n_cells = n * m
    n_nodes = n_cells + n_g
    f_theta = np.empty((n, m))
    f_z = np.empty((n, m + 1))
    for j in range(n):
        for k in range(m):
            f_theta[j, k] = flux_theta[j, k] * dz[k]
        for k in range(m + 1):
            f_z[j, k] = flux_z[j, k] * r_dtheta
    node = np.empty(n_cells, np.int64)
    capacity = np.full(n_nodes, 4, np.int64)  # a cell has 4 faces to take in flows by
    capacity[n_cells:] = 0
    for j in range(n):
        for k in range(m):
            g = labels[j, k]
            node[j * m + k] = n_cells + g if g >= 0 else j * m + k
            if g >= 0:
                capacity[n_cells + g] += 4
    # the theta column of fewest nodes (grooves count once)
    seen = np.full(max(n_g, 1), -1, np.int64)
    best, best_count = 0, n_nodes + 1
    for j in range(n):
        count = 0
        for k in range(m):
            g = labels[j, k]
            if g < 0:
                count += 1
            elif seen[g] != j:
                seen[g] = j
                count += 1
        if count < best_count:
            best, best_count = j, count
    cut = np.empty(best_count, np.int64)
    seen[:] = -1
    count = 0
    for k in range(m):
        g = labels[best, k]
        if g < 0 or seen[g] != best:
            cut[count] = node[best * m + k]
            count += 1
            if g >= 0:
                seen[g] = best
    # continuity residuals (round-off dropped) and the net supply of each groove
    residual = np.empty((n, m))
    groove_net = np.zeros(n_g)
    for j in range(n):
        jn = j + 1 if j + 1 < n else 0
        for k in range(m):
            f_next = f_theta[jn, k]
            r = f_next - f_theta[j, k] + f_z[j, k + 1] - f_z[j, k]
            through = abs(f_theta[j, k]) + abs(f_next) + abs(f_z[j, k + 1]) + abs(f_z[j, k])
            if abs(r) <= CONTINUITY_ROUNDOFF * through:
                r = 0.0
            residual[j, k] = r
            if labels[j, k] >= 0:
                groove_net[labels[j, k]] += r
    # cell terms onto their nodes: wall, sources, boundary streams
    exchange = np.zeros(n_nodes)
    source = np.zeros(n_nodes)
    leaving = np.zeros(n_nodes)
    entering = np.zeros(n_nodes)
    bound_in = np.zeros(n_nodes)
    pinned = np.empty(n_nodes)
    for j in range(n):
        for k in range(m):
            c = j * m + k
            d = node[c]
            g_wall = conductance[j, k]
            pinned[c] = 0.5 * (wall_1[j, k] + wall_2[j, k])
            exchange[d] += 2.0 * g_wall
            source[d] += dissipated[j, k] + g_wall * (wall_1[j, k] + wall_2[j, k])
            r = residual[j, k]
            out = 0.0 if labels[j, k] >= 0 else max(-r, 0.0) - max(r, 0.0)
            into = 0.0
            enthalpy = 0.0
            if k == 0:
                out += max(-f_z[j, 0], 0.0)
                into += max(f_z[j, 0], 0.0)
                enthalpy += max(f_z[j, 0], 0.0) * t_start[j]
            if k == m - 1:
                out += max(f_z[j, m], 0.0)
                into += max(-f_z[j, m], 0.0)
                enthalpy += max(-f_z[j, m], 0.0) * t_end[j]
            leaving[d] += out
            bound_in[d] += into
            entering[d] += enthalpy
    for g in range(n_g):
        d = n_cells + g
        supplied = max(groove_net[g], 0.0)
        leaving[d] += max(-groove_net[g], 0.0)
        entering[d] += supplied * supply[g]
        bound_in[d] += supplied
        pinned[d] = supply[g]
    # flows between nodes, by downstream node (theta faces first); faces inside a
    # groove join it to itself and are dropped
    begin = np.empty(n_nodes, np.int64)
    total = 0
    for i in range(n_nodes):
        begin[i] = total
        total += capacity[i]
    end = begin.copy()
    up = np.empty(total, np.int64)
    flow = np.empty(total)
    axial = np.zeros(total, np.bool_)
    outflow = np.zeros(n_nodes)
    for s in range(2):
        for j in range(n):
            jb = j - 1 if j > 0 else n - 1
            for k in range(m if s == 0 else m - 1):
                if s == 0:
                    u, d, f = _pair(f_theta[j, k], node[jb * m + k], node[j * m + k])
                else:
                    u, d, f = _pair(f_z[j, k + 1], node[j * m + k], node[j * m + k + 1])
                if u >= 0:
                    e = end[d]
                    up[e] = u
                    flow[e] = f
                    axial[e] = s == 1
                    end[d] = e + 1
                    outflow[u] += f
    # empty nodes; the others must trace back to an anchor (wall or given inflow)
    anchored = np.empty(n_nodes, np.bool_)
    empty = np.empty(n_nodes, np.bool_)
    loose = 0
    for i in range(n_nodes):
        anchored[i] = bound_in[i] > 0.0 or exchange[i] > 0.0
        touched = end[i] > begin[i] or outflow[i] > 0.0
        empty[i] = not anchored[i] and not touched and leaving[i] == 0.0
        if not (anchored[i] or empty[i]):
            loose += 1
    undetermined = 0
    if loose:
        reached = _determined(begin, end, up, anchored, empty)
        for i in range(n_nodes):
            if not reached[i]:
                undetermined += 1
    # inflow per direction, weights of the inflow temperatures, the matrix
    inflow = np.zeros((2, n_nodes))
    weight = np.zeros((2, n_nodes))
    diagonal = np.empty(n_nodes)
    rhs = np.empty(n_nodes)
    value = np.empty(total)
    for d in range(n_nodes):
        in_theta = 0.0
        in_z = 0.0
        for e in range(begin[d], end[d]):
            if axial[e]:
                in_z += flow[e]
            else:
                in_theta += flow[e]
        in_z += bound_in[d]
        inflow[0, d] = in_theta
        inflow[1, d] = in_z
        g_wall = exchange[d]
        carry_theta = rho_cp
        carry_z = rho_cp
        if d < n_cells:  # grooves are stirred: w = 0
            if in_theta > 0.0:
                weight[0, d] = _weight(g_wall / (rho_cp * in_theta))
                carry_theta = rho_cp - weight[0, d] * g_wall / in_theta
            if in_z > 0.0:
                weight[1, d] = _weight(g_wall / (rho_cp * in_z))
                carry_z = rho_cp - weight[1, d] * g_wall / in_z
        for e in range(begin[d], end[d]):
            value[e] = -(carry_z if axial[e] else carry_theta) * flow[e]
        if empty[d]:
            diagonal[d] = 1.0
            rhs[d] = pinned[d]
        else:
            within = (1.0 - (weight[0, d] + weight[1, d])) * g_wall
            diagonal[d] = rho_cp * outflow[d] + rho_cp * leaving[d] + within
            rhs[d] = source[d] + carry_z * entering[d]
    return (
        f_theta,
        f_z,
        residual,
        groove_net,
        begin,
        end,
        up,
        flow,
        axial,
        value,
        diagonal,
        rhs,
        weight,
        inflow,
        entering,
        empty,
        cut,
        undetermined,
    )


def _floats(value: np.ndarray) -> np.ndarray:
    return np.ascontiguousarray(value, dtype=float)


def assemble(
    flux_theta: np.ndarray,
    flux_z: np.ndarray,
    *,
    dz: np.ndarray,
    r_dtheta: float,
    grooves: np.ndarray,
    n_grooves: int,
    conductance: np.ndarray,
    dissipated: np.ndarray,
    wall_1: np.ndarray,
    wall_2: np.ndarray,
    supply: np.ndarray,
    inlet_start: np.ndarray,
    inlet_end: np.ndarray,
    rho_cp: float,
) -> Network:
    """The network of a film's cells and grooves.

    Parameters
    ----------
    flux_theta : ndarray (n_theta, n_z)
        Flow per unit axial length through theta-face j-1/2 of each cell, m^2/s.
    flux_z : ndarray (n_theta, n_z + 1)
        Flow per unit circumferential length through the z-faces, m^2/s.
    dz : ndarray (n_z,)
        Axial length of the cells, m.
    r_dtheta : float
        Circumferential length of the cells, m.
    grooves : ndarray of int (n_theta, n_z)
        Groove label of each cell, -1 outside grooves.
    n_grooves : int
        Number of grooves (labels ``0 .. n_grooves - 1``).
    conductance : ndarray (n_theta, n_z)
        Wall conductance H A of each cell towards each wall, W/K.
    dissipated : ndarray (n_theta, n_z)
        Heat dissipated in each cell, W.
    wall_1, wall_2 : ndarray (n_theta, n_z)
        Wall temperatures, degC (their mean is given to cells that neither hold
        moving oil nor touch a wall).
    supply : ndarray (n_grooves,)
        Supply temperature of each groove (its pinned value too).
    inlet_start, inlet_end : ndarray (n_theta,)
        Temperature of the oil entering through z = 0 and z = L.
    rho_cp : float
        Volumetric heat capacity of the oil, J/(m^3 K).
    """
    out = _assemble(
        _floats(flux_theta),
        _floats(flux_z),
        _floats(dz),
        float(r_dtheta),
        np.ascontiguousarray(grooves, dtype=np.int64),
        int(n_grooves),
        _floats(conductance),
        _floats(dissipated),
        _floats(wall_1),
        _floats(wall_2),
        _floats(supply),
        _floats(inlet_start),
        _floats(inlet_end),
        float(rho_cp),
    )
    return Network(*out[:-1], undetermined=int(out[-1]))


def matrix(net: Network) -> scipy.sparse.csr_matrix:
    """The network's matrix as a sparse CSR matrix (duplicate entries summed)."""
    n = net.diagonal.size
    counts = net.end - net.begin
    rows = np.repeat(np.arange(n), counts)
    slots = np.arange(rows.size) - np.repeat(np.cumsum(counts) - counts, counts)
    slots += net.begin[rows]
    off = scipy.sparse.coo_matrix((net.value[slots], (rows, net.up[slots])), shape=(n, n))
    return (off + scipy.sparse.diags(net.diagonal)).tocsr()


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


@nb.njit(cache=True, nogil=True, error_model="numpy")
def cell_velocities(flux_theta, flux_z, fraction, thickness):
    """Mean velocities (U, W) of the oil at the cell centres, m/s: the face fluxes
    (m^2/s) averaged to the centre over the oil height ``fraction * h`` (0 without oil)."""
    n, m = thickness.shape
    u = np.zeros((n, m))
    w = np.zeros((n, m))
    for j in range(n):
        jn = j + 1 if j + 1 < n else 0
        for k in range(m):
            oil = fraction[j, k] * thickness[j, k]
            if oil > 0.0:
                u[j, k] = 0.5 * (flux_theta[j, k] + flux_theta[jn, k]) / oil
                w[j, k] = 0.5 * (flux_z[j, k] + flux_z[j, k + 1]) / oil
    return u, w


@nb.njit(cache=True, nogil=True, error_model="numpy")
def _cells(
    f_z,
    residual,
    labels,
    groove_net,
    passed,
    mean,
    conductance,
    wall_1,
    wall_2,
    supply,
    t_start,
    t_end,
):
    n, m = residual.shape
    n_cells = n * m
    temperature = np.empty((n, m))
    outflow = np.empty((n, m))
    heat_1 = np.empty((n, m))
    heat_2 = np.empty((n, m))
    for j in range(n):
        for k in range(m):
            g = labels[j, k]
            d = n_cells + g if g >= 0 else j * m + k
            temperature[j, k] = mean[d]
            outflow[j, k] = passed[d]
            heat_1[j, k] = conductance[j, k] * (wall_1[j, k] - mean[d])
            heat_2[j, k] = conductance[j, k] * (wall_2[j, k] - mean[d])
    sums = np.zeros((7, 2))  # (flow, flow x temperature) of each stream
    for j in range(n):
        q = f_z[j, 0]
        sums[0, 0] += max(q, 0.0)
        sums[0, 1] += max(q, 0.0) * t_start[j]
        sums[4, 0] += max(-q, 0.0)
        sums[4, 1] += max(-q, 0.0) * outflow[j, 0]
        q = f_z[j, m]
        sums[1, 0] += max(-q, 0.0)
        sums[1, 1] += max(-q, 0.0) * t_end[j]
        sums[5, 0] += max(q, 0.0)
        sums[5, 1] += max(q, 0.0) * outflow[j, m - 1]
        for k in range(m):
            r = 0.0 if labels[j, k] >= 0 else residual[j, k]
            sums[3, 0] += max(r, 0.0)
            sums[3, 1] += max(r, 0.0) * outflow[j, k]
            sums[6, 0] += max(-r, 0.0)
            sums[6, 1] += max(-r, 0.0) * outflow[j, k]
    for g in range(groove_net.size):
        sums[2, 0] += max(groove_net[g], 0.0)
        sums[2, 1] += max(groove_net[g], 0.0) * supply[g]
        sums[6, 0] += max(-groove_net[g], 0.0)
        sums[6, 1] += max(-groove_net[g], 0.0) * passed[n_cells + g]
    for s in range(7):
        if not sums[s, 0] > 0.0:
            sums[s, 1] = 0.0
    return temperature, outflow, heat_1, heat_2, sums


class CellResults(NamedTuple):
    """The node solution on the cells, and the oil streams crossing the film's boundary."""

    temperature: np.ndarray  # (n_theta, n_z) mean temperature of each cell (its groove's)
    outflow: np.ndarray  # (n_theta, n_z) temperature each cell passes on
    heat_1: np.ndarray  # (n_theta, n_z) heat from wall 1 into each cell, W
    heat_2: np.ndarray  # (n_theta, n_z) heat from wall 2, W
    #: (7, 2): flow (m^3/s) and flow x temperature of the inlet at z = 0, the inlet
    #: at z = L, the groove supply, the unbalanced flow (net outflow of cells outside
    #: grooves), the exits at z = 0 and z = L and the sinks (net inflow of cells
    #: outside grooves, oil that grooves take back); the product 0 where none flows
    streams: np.ndarray


def cells(
    net: Network,
    nodes: NodeTemperatures,
    grooves: np.ndarray,
    *,
    conductance: np.ndarray,
    wall_1: np.ndarray,
    wall_2: np.ndarray,
    supply: np.ndarray,
    inlet_start: np.ndarray,
    inlet_end: np.ndarray,
) -> CellResults:
    """Cell fields and boundary streams of a network solution (arguments as in
    :func:`assemble`)."""
    return CellResults(
        *_cells(
            net.f_z,
            net.residual,
            np.ascontiguousarray(grooves, dtype=np.int64),
            net.groove_net,
            nodes.passed,
            nodes.mean,
            _floats(conductance),
            _floats(wall_1),
            _floats(wall_2),
            _floats(supply),
            _floats(inlet_start),
            _floats(inlet_end),
        )
    )
