"""The cell fields of a solved film energy network and the oil streams across its boundary.

:func:`cells` maps the node temperatures (:mod:`.network_solve`) back onto the film's
cells (a groove's cells take its mixing temperature), with the heat each wall gives
each cell and the flows and enthalpies of the streams that cross the film's
boundary; :func:`cell_velocities` gives the oil's mean velocities at the cell centres.
"""

from __future__ import annotations

from typing import NamedTuple

import numba as nb
import numpy as np

from turborotor.bearing.energy.network import Network, floats
from turborotor.bearing.energy.network_solve import NodeTemperatures

__all__ = ["CellResults", "cell_velocities", "cells"]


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
            floats(conductance),
            floats(wall_1),
            floats(wall_2),
            floats(supply),
            floats(inlet_start),
            floats(inlet_end),
        )
    )
