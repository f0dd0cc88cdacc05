"""Energy transport in a thin film: temperature field, heat to the walls, drag power.

The bulk film temperature T(theta, z) is solved on the film solver's cell-centred
finite-volume grid (periodic in theta, ``n_theta x n_z`` cells over
``[0, 2 pi) x [0, L]``, arrays ``[j, k]``). In each control volume the oil carries
out what flows in plus the heat dissipated in it and received from both walls
(spec page 02), the oil crossing a face at the temperature of the upstream cell
(upwinding [1]_):

.. math::

    \\rho c_p \\sum_{faces} F_f\\,T_f
      = \\Phi\\,A + H_1 A (T_1 - \\bar T) + H_2 A (T_2 - \\bar T),
    \\qquad A = R\\,\\Delta\\theta\\,\\Delta z_k,

with face flows :math:`F_f` (m^3/s, positive outwards: the theta-face flux per
unit length times :math:`\\Delta z_k`, the z-face flux times :math:`R\\,\\Delta\\theta`;
the axial cell lengths :math:`\\Delta z_k` may differ, as on the film solver's graded
grids) and the dissipation
function of a film between wall 1 (speed :math:`U_1`) and wall 2 (:math:`U_2`) [2]_

.. math::

    \\Phi = \\phi\\,\\frac{12 \\mu}{h}\\left[ W^2 + \\frac{(U_1 - U_2)^2}{12}
            + (U - U_m)^2 \\right], \\qquad U_m = \\frac{U_1 + U_2}{2},

U, W the mean velocities of the oil, :math:`\\phi` the film fraction. With wall 1
the shaft and wall 2 the ring bore this is the spec's :math:`\\Phi_i`; with wall 1
the ring and wall 2 the casing it is :math:`\\Phi_o`, whose Couette term is
present only when the ring spins.

The temperature a cell passes on, :math:`T`, is that of the oil leaving it; the
walls see the cell's mean :math:`\\bar T`, a weighted mean of the inflow and
outflow temperatures whose weight makes the balance exact for a streamline
relaxing towards the walls across the cell (an exponential scheme, see
:mod:`turborotor.bearing.energy.network`). Plain first-order upwinding
(:math:`\\bar T = T`) puts every cell at its outflow temperature, half a cell's
rise too high, and converges at first order; with the weight the scheme is exact
for one-dimensional throughflow on any grid. :attr:`FilmEnergySolution.temperature`
is the mean, :attr:`FilmEnergySolution.outflow_temperature` the passed-on value.

Grooves (feed holes, axial grooves, supply planes) are regions of supply pressure
and mixing temperature (spec page 02): each groove is one well-mixed volume. Every
flow into its cells, through the film's faces, enters the mixture, and every flow
out of them leaves at the groove mixing temperature

.. math::

    T_{mix} = \\frac{\\sum Q_{in} T + Q_{sup} T_{sup}}{\\sum Q_{in} + Q_{sup}},

the supply :math:`Q_{sup}` making up the groove's net outflow [2]_ (the hot oil
that the shaft drags into a groove is carried over into the mixture in full).
Groove cells exchange heat with the walls over their land share only
(:attr:`FilmFlow.land`; the groove itself is deep). Oil also enters through
inflow faces of the axial boundaries at given inlet temperatures. Outside grooves
a cell's net outflow can only come from a cavitation model that does not conserve
mass; it enters at the cell's own temperature (the advective form), and is
reported. Cavitated cells carry only the film fraction (the fluxes do) and, by
default, insulate the walls, as the spec's ring conduction assumes.

The system is linear in T for fixed viscosity and is solved directly: its rows
refer only to upstream nodes, so a substitution along the flow solves it, with a
small dense Schur complement for the nodes that close cycles (oil circulating
around the film, recirculation through grooves); sparse LU where there are many
(see :mod:`turborotor.bearing.energy.network_solve`). Summing the cell equations
every interior flow cancels, so the solution closes
:math:`E + Q_{out} = P + Q_{in}` to round-off;
:attr:`FilmEnergySolution.balance_residual` reports it, computed from the
boundary streams.

References
----------
.. [1] S. V. Patankar, "Numerical Heat Transfer and Fluid Flow", Hemisphere (1980),
   ch. 5 (control volumes, upwind and exponential schemes).
.. [2] O. Pinkus, "Thermal Aspects of Fluid Film Tribology", ASME Press (1990)
   (film energy equation, dissipation function, groove mixing).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from turborotor.bearing.energy import cells as cell_fields
from turborotor.bearing.energy import network, network_solve
from turborotor.bearing.energy.flow import FilmFlow, FilmThermalConditions, OilStream, checked_field
from turborotor.bearing.energy.solution import (
    STREAMS,
    STREAMS_IN,
    STREAMS_OUT,
    EnergyStatus,
    FilmEnergySolution,
)
from turborotor.model.cavitation import CavitationExchange
from turborotor.model.convection import ConvectionModel, prandtl_number
from turborotor.model.lubricant import Lubricant

__all__ = ["dissipation_function", "solve_film_energy"]


def _cell_velocities(flow: FilmFlow) -> tuple[np.ndarray, np.ndarray]:
    """Mean velocities (U, W) of the oil at the cell centres, m/s.

    The face fluxes are averaged to the centre and divided by the oil height
    fraction * h (in a cavitated cell the streamers fill the gap over a share
    ``fraction`` of the width and move at the Couette speed).
    """
    return cell_fields.cell_velocities(flow.flux_theta, flow.flux_z, flow.fraction, flow.thickness)


def dissipation_function(flow: FilmFlow) -> np.ndarray:
    """Dissipation per unit wall area Phi, W/m^2, shape (n_theta, n_z).

    .. math::

        \\Phi = \\phi\\,\\frac{12 \\mu}{h}\\left[ W^2 + \\frac{(U_1 - U_2)^2}{12}
                + (U - U_m)^2 \\right]

    (spec page 02, the module docstring); cavitated cells keep only the Couette
    term (no pressure flow at the cavitation pressure), grooves none (deep,
    hardly sheared). Its integral is the mechanical drag power: wall shear times wall
    speed plus flow times pressure drop.
    """
    u, w = _cell_velocities(flow)
    u_mean = 0.5 * (flow.speed_1 + flow.speed_2)
    couette = (flow.speed_1 - flow.speed_2) ** 2 / 12.0
    # At the cavitation pressure there is no pressure flow: the streamers only shear.
    poiseuille = np.where(flow.cavitated_cells, 0.0, w**2 + (u - u_mean) ** 2)
    # Over a groove the gap is deep: its shear, and so its dissipation, is negligible.
    shear = np.where(flow.groove_labels >= 0, 0.0, 12.0 * flow.viscosity / flow.thickness)
    return flow.fraction * shear * (couette + poiseuille)


def _wall_coefficient(
    flow: FilmFlow,
    lubricant: Lubricant,
    convection: ConvectionModel,
    cavitation: CavitationExchange,
    labels: np.ndarray,
) -> np.ndarray:
    """H per cell from the local Re = rho |U| h / mu and Pr, land share and cavitation applied."""
    u, w = _cell_velocities(flow)
    re = lubricant.density * np.hypot(u, w) * flow.thickness / flow.viscosity
    pr = prandtl_number(lubricant.specific_heat, flow.viscosity, lubricant.conductivity)
    h_wall = convection.coefficient(re, pr, flow.thickness, lubricant.conductivity)
    h_wall *= np.where(labels >= 0, 0.0, 1.0) if flow.land is None else flow.land
    cavitated = flow.cavitated_cells
    if cavitation is CavitationExchange.INSULATED:
        h_wall[cavitated] = 0.0
    else:
        h_wall *= np.where(cavitated, flow.fraction, 1.0)
    return h_wall


def _network(flow: FilmFlow, labels, n_grooves: int, conductance, dissipated, rho_cp, walls):
    """The assembled energy network of ``flow`` (:func:`.network.assemble`)."""
    return network.assemble(
        flow.flux_theta,
        flow.flux_z,
        dz=flow.cell_lengths,
        r_dtheta=flow.radius * 2.0 * math.pi / flow.shape[0],
        grooves=labels,
        n_grooves=n_grooves,
        conductance=conductance,
        dissipated=dissipated,
        rho_cp=rho_cp,
        **walls,
    )


def _empty_note(net: network.Network, labels: np.ndarray) -> str:
    """The note on cells and grooves without flow or wall contact, if any."""
    n_cells = labels.size
    # groove cells are aliases of their groove node, not cells without flow
    empty = np.count_nonzero(net.empty[n_cells:])
    empty += np.count_nonzero(net.empty[:n_cells] & (labels.ravel() < 0))
    return f"; {empty} cells or grooves without flow or wall contact" if empty else ""


def _boundary_streams(cells: cell_fields.CellResults, rho_cp: float):
    """The streams crossing the film's boundary and the heat they carry out, W."""
    streams = {
        name: OilStream(flow=total, temperature=carried / total if total > 0 else math.nan)
        for name, (total, carried) in zip(STREAMS, cells.streams.tolist(), strict=True)
    }
    out = sum(streams[name].enthalpy for name in STREAMS_OUT)
    into = sum(streams[name].enthalpy for name in STREAMS_IN)
    return streams, rho_cp * (out - into)


def solve_film_energy(
    flow: FilmFlow,
    conditions: FilmThermalConditions,
    lubricant: Lubricant,
    *,
    convection: ConvectionModel | None = None,
    cavitation: CavitationExchange = CavitationExchange.INSULATED,
    dissipation: Any = None,
) -> FilmEnergySolution:
    """Solve the upwinded energy balance of a film for its temperature field.

    Parameters
    ----------
    flow : FilmFlow
        Geometry, fluxes, fraction, grooves, viscosity and wall speeds (fixed: the
        energy equation is then linear in T).
    conditions : FilmThermalConditions
        Wall, supply and inlet temperatures, degC.
    lubricant : Lubricant
        Density, specific heat and conductivity of the oil.
    convection : ConvectionModel, optional
        Film-wall coefficients; default :class:`ConvectionModel` (laminar plane
        channel, Gnielinski above the transition).
    cavitation : CavitationExchange
        Wall exchange of the cells ``flow.cavitated_cells``.
    dissipation : array_like (n_theta, n_z), optional
        Dissipation per unit area, W/m^2, replacing :func:`dissipation_function`
        (e.g. the film solver's own ``dissipation`` field).

    Returns
    -------
    FilmEnergySolution
        ``status`` is ``SINGULAR`` (temperatures NaN) when a region of closed
        streamlines neither exchanges heat nor receives inflow.
    """
    convection = ConvectionModel() if convection is None else convection
    labels = flow.groove_labels
    n_grooves = int(labels.max()) + 1
    temps = conditions.resolved(flow.shape, n_grooves)
    rho_cp = lubricant.density * lubricant.specific_heat
    area = flow.cell_area
    phi = dissipation_function(flow) if dissipation is None else dissipation
    dissipated = checked_field("dissipation", phi, flow.shape) * area
    h_wall = _wall_coefficient(flow, lubricant, convection, cavitation, labels)
    conductance = h_wall * area
    walls = {"wall_1": temps.wall_1, "wall_2": temps.wall_2, "supply": temps.supply}
    walls |= {"inlet_start": temps.start, "inlet_end": temps.end}
    net = _network(flow, labels, n_grooves, conductance, dissipated, rho_cp, walls)
    solution = network_solve.solve(net)
    message = solution.message + _empty_note(net, labels)
    n_cells = flow.thickness.size
    cells = cell_fields.cells(net, solution, labels, conductance=conductance, **walls)
    temperature, passed, heat_1, heat_2, _ = cells
    groove_temperature = solution.passed[n_cells:]
    streams, carried = _boundary_streams(cells, rho_cp)
    residual = carried - float(dissipated.sum()) - float(heat_1.sum()) - float(heat_2.sum())
    groove_flow = net.groove_net
    for arr in (temperature, passed, groove_temperature, heat_1, heat_2, dissipated, h_wall):
        arr.setflags(write=False)
    groove_flow.setflags(write=False)
    return FilmEnergySolution(
        temperature=temperature,
        outflow_temperature=passed,
        heat_wall_1=heat_1,
        heat_wall_2=heat_2,
        dissipation=dissipated,
        heat_transfer_coefficient=h_wall,
        groove_temperature=groove_temperature,
        groove_flow=groove_flow,
        energy_carried=carried,
        balance_residual=residual,
        status=EnergyStatus.SOLVED if solution.solved else EnergyStatus.SINGULAR,
        message=message,
        length=flow.length,
        dz=flow.dz,
        **streams,
    )
