"""The linear system of the film energy transport: cells and grooves as a flow network.

Assembled for :func:`~turborotor.bearing.energy.solve.solve_film_energy`. Nodes are the film's cells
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

The solve of the assembled system is in :mod:`.network_solve`, the cell fields and
boundary streams of its solution in :mod:`.cells`.

References
----------
.. [1] S. V. Patankar, "Numerical Heat Transfer and Fluid Flow", Hemisphere (1980),
   sec. 5.2 (exact solution across a control volume, exponential scheme).
.. [2] P. N. Shivakumar and K. H. Chew, "A sufficient condition for nonvanishing
   of determinants", Proc. Amer. Math. Soc. 43 (1974) 63-66 (weakly chained
   diagonally dominant matrices).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numba as nb
import numpy as np
import scipy.sparse
import scipy.sparse.linalg

__all__ = ["CONTINUITY_ROUNDOFF", "Network", "assemble", "exchange_weight", "floats", "matrix"]

#: Relative continuity residual of a cell below which it is not a source or sink.
CONTINUITY_ROUNDOFF = 1e-10

#: Below this exchange number the weight is taken from its series (no cancellation).
_SERIES_BETA = 0.05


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
def _face_flows(flux_theta, flux_z, dz, r_dtheta):
    """Face flows (m^3/s) from the fluxes per unit length: theta faces (n, m), z faces
    (n, m + 1)."""
    n, m = flux_theta.shape
    f_theta = np.empty((n, m))
    f_z = np.empty((n, m + 1))
    for j in range(n):
        for k in range(m):
            f_theta[j, k] = flux_theta[j, k] * dz[k]
        for k in range(m + 1):
            f_z[j, k] = flux_z[j, k] * r_dtheta
    return f_theta, f_z


@nb.njit(cache=True, nogil=True, error_model="numpy")
def _nodes(labels, n_g):
    """The node of each cell (its groove's for groove cells) and the inflow slots of
    each node (a cell has 4 faces to take in flows by, a groove those of its cells)."""
    n, m = labels.shape
    n_cells = n * m
    node = np.empty(n_cells, np.int64)
    capacity = np.full(n_cells + n_g, 4, np.int64)
    capacity[n_cells:] = 0
    for j in range(n):
        for k in range(m):
            g = labels[j, k]
            node[j * m + k] = n_cells + g if g >= 0 else j * m + k
            if g >= 0:
                capacity[n_cells + g] += 4
    return node, capacity


@nb.njit(cache=True, nogil=True, error_model="numpy")
def _cut(labels, node, n_g, n_nodes):
    """The nodes of the theta column of fewest nodes (grooves count once)."""
    n, m = labels.shape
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
    return cut


@nb.njit(cache=True, nogil=True, error_model="numpy")
def _residuals(f_theta, f_z, labels, n_g):
    """Continuity residuals of the cells (round-off dropped) and the net supply of
    each groove."""
    n, m = f_theta.shape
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
    return residual, groove_net


@nb.njit(cache=True, nogil=True, error_model="numpy")
def _node_terms(
    f_z,
    residual,
    groove_net,
    labels,
    node,
    conductance,
    dissipated,
    wall_1,
    wall_2,
    supply,
    t_start,
    t_end,
):
    """Cell and groove terms onto their nodes: wall exchange, sources, boundary streams,
    and the value an empty node is pinned to."""
    n, m = residual.shape
    n_cells = n * m
    n_nodes = n_cells + groove_net.size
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
    for g in range(groove_net.size):
        d = n_cells + g
        supplied = max(groove_net[g], 0.0)
        leaving[d] += max(-groove_net[g], 0.0)
        entering[d] += supplied * supply[g]
        bound_in[d] += supplied
        pinned[d] = supply[g]
    return exchange, source, leaving, entering, bound_in, pinned


@nb.njit(cache=True, nogil=True, error_model="numpy")
def _links(f_theta, f_z, node, capacity):
    """Flows between nodes, by downstream node (theta faces first); faces inside a
    groove join it to itself and are dropped. Returns the rows' slots and the outflow
    of each node."""
    n, m = f_theta.shape
    n_nodes = capacity.size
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
    return begin, end, up, flow, axial, outflow


@nb.njit(cache=True, nogil=True, error_model="numpy")
def _classify(begin, end, up, bound_in, exchange, leaving, outflow):
    """Empty nodes (no flow, no wall), and the count of the others that trace back to
    no anchor (a wall or a given inflow)."""
    n_nodes = begin.size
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
    return empty, undetermined


@nb.njit(cache=True, nogil=True, error_model="numpy")
def _rows(
    begin,
    end,
    flow,
    axial,
    outflow,
    n_cells,
    exchange,
    source,
    leaving,
    entering,
    bound_in,
    pinned,
    empty,
    rho_cp,
):
    """Inflow per direction, the weights of the inflow temperatures, and the matrix."""
    n_nodes = begin.size
    inflow = np.zeros((2, n_nodes))
    weight = np.zeros((2, n_nodes))
    diagonal = np.empty(n_nodes)
    rhs = np.empty(n_nodes)
    value = np.empty(flow.size)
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
    return inflow, weight, diagonal, rhs, value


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
    f_theta, f_z = _face_flows(flux_theta, flux_z, dz, r_dtheta)
    node, capacity = _nodes(labels, n_g)
    cut = _cut(labels, node, n_g, n_cells + n_g)
    residual, groove_net = _residuals(f_theta, f_z, labels, n_g)
    exchange, source, leaving, entering, bound_in, pinned = _node_terms(
        f_z,
        residual,
        groove_net,
        labels,
        node,
        conductance,
        dissipated,
        wall_1,
        wall_2,
        supply,
        t_start,
        t_end,
    )
    begin, end, up, flow, axial, outflow = _links(f_theta, f_z, node, capacity)
    empty, undetermined = _classify(begin, end, up, bound_in, exchange, leaving, outflow)
    inflow, weight, diagonal, rhs, value = _rows(
        begin,
        end,
        flow,
        axial,
        outflow,
        n_cells,
        exchange,
        source,
        leaving,
        entering,
        bound_in,
        pinned,
        empty,
        rho_cp,
    )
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


def floats(value: np.ndarray) -> np.ndarray:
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
        floats(flux_theta),
        floats(flux_z),
        floats(dz),
        float(r_dtheta),
        np.ascontiguousarray(grooves, dtype=np.int64),
        int(n_grooves),
        floats(conductance),
        floats(dissipated),
        floats(wall_1),
        floats(wall_2),
        floats(supply),
        floats(inlet_start),
        floats(inlet_end),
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
