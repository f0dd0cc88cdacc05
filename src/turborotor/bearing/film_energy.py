"""Energy transport in a thin film: temperature field, heat to the walls, drag power.

The bulk film temperature T(theta, z) is solved on the film solver's cell-centred
finite-volume grid (periodic in theta, ``n_theta x n_z`` cells over
``[0, 2 pi) x [0, L]``, arrays ``[j, k]``). In each control volume the oil carries
out what flows in plus the heat dissipated in it and received from both walls
(spec page 02), the face temperature being that of the upstream cell
(first-order upwinding [1]_):

.. math::

    \\rho c_p \\sum_{faces} F_f\\,T_f
      = \\Phi\\,A + H_1 A (T_1 - T) + H_2 A (T_2 - T),
    \\qquad A = R\\,\\Delta\\theta\\,\\Delta z,

with face flows :math:`F_f` (m^3/s, positive outwards) and the dissipation
function of a film between wall 1 (speed :math:`U_1`) and wall 2 (:math:`U_2`) [2]_

.. math::

    \\Phi = \\phi\\,\\frac{12 \\mu}{h}\\left[ W^2 + \\frac{(U_1 - U_2)^2}{12}
            + (U - U_m)^2 \\right], \\qquad U_m = \\frac{U_1 + U_2}{2},

U, W the mean velocities of the oil, :math:`\\phi` the film fraction. With wall 1
the shaft and wall 2 the ring bore this is the spec's :math:`\\Phi_i`; with wall 1
the ring and wall 2 the casing it is :math:`\\Phi_o`, whose Couette term is
present only when the ring spins.

Oil enters through inflow faces of the axial boundaries (inlet temperatures) and
wherever the flow has a net outflow from a cell, i.e. at the film solver's
sources (grooves, feed holes), at the supply temperature; there it mixes with the
oil arriving from upstream, which is the groove mixing temperature. A net inflow
(oil taken back by a groove) leaves at the cell temperature. Cavitated cells
(fraction < 1) carry only the film fraction (the fluxes do) and, by default,
insulate the walls, as the spec's ring conduction assumes.

The system is linear in T for fixed viscosity and is solved directly (sparse LU).
Summing the cell equations every interior face cancels, so the solution closes
:math:`E + Q_{out} = P + Q_{in}` to round-off;
:attr:`FilmEnergySolution.balance_residual` reports it, computed from the
boundary streams.

References
----------
.. [1] S. V. Patankar, "Numerical Heat Transfer and Fluid Flow", Hemisphere (1980),
   ch. 5 (control volumes, upwind scheme).
.. [2] O. Pinkus, "Thermal Aspects of Fluid Film Tribology", ASME Press (1990)
   (film energy equation, dissipation function, groove mixing).
.. [3] P. N. Shivakumar and K. H. Chew, "A sufficient condition for nonvanishing
   of determinants", Proc. Amer. Math. Soc. 43 (1974) 63-66.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np
import scipy.sparse
import scipy.sparse.csgraph
import scipy.sparse.linalg

from turborotor.bearing.convection import ConvectionModel, prandtl_number
from turborotor.bearing.lubricant import Lubricant
from turborotor.model._validate import require_positive

__all__ = [
    "CavitationExchange",
    "EnergyStatus",
    "FilmEnergySolution",
    "FilmFlow",
    "FilmThermalConditions",
    "OilStream",
    "dissipation_function",
    "solve_film_energy",
]

#: Relative continuity residual of a cell below which it is not a source or sink.
_CONTINUITY_ROUNDOFF = 1e-10


class CavitationExchange(enum.Enum):
    """Heat exchange of cavitated cells (fraction < 1) with the walls.

    ``INSULATED`` (default): none, as spec page 02 states for the ring bore under a
    cavitated film. ``SCALED``: the coefficient times the film fraction (the oil
    streamers touch the walls over that share of the area).
    """

    INSULATED = "insulated"
    SCALED = "scaled"


class EnergyStatus(enum.Enum):
    """Outcome of the energy solve."""

    SOLVED = "solved"
    SINGULAR = "singular"


def _field(name: str, value: Any, shape: tuple[int, ...]) -> np.ndarray:
    """``value`` broadcast to ``shape`` as a read-only float array, or a ValueError."""
    try:
        arr = np.broadcast_to(np.asarray(value, dtype=float), shape).copy()
    except (ValueError, TypeError):
        raise ValueError(
            f"{name} must be a number or an array of shape {shape}, got shape {np.shape(value)}"
        ) from None
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} holds non-finite values")
    arr.setflags(write=False)
    return arr


@dataclass(frozen=True, slots=True, kw_only=True)
class FilmFlow:
    """The film solver's fields that the energy transport needs, SI units.

    Parameters
    ----------
    radius, length : float
        Film radius R and axial length L, m; cells are ``R dtheta x dz``.
    thickness : array_like, shape (n_theta, n_z)
        Film thickness h at cell centres, m.
    flux_theta : array_like, shape (n_theta, n_z)
        Volumetric flow per unit axial length through the theta-face j-1/2 of cell
        j (periodic: face 0 lies between cells n_theta-1 and 0), m^2/s, positive
        in +theta.
    flux_z : array_like, shape (n_theta, n_z + 1)
        Volumetric flow per unit circumferential length through the z-faces
        (face k lies at z = k dz), m^2/s, positive in +z.
    viscosity : float or array_like, shape (n_theta, n_z)
        mu, Pa s.
    speed_1, speed_2 : float
        Surface speeds of wall 1 (the radially inner wall: shaft, or ring for an
        outer film) and wall 2 (ring bore, or casing) in +theta, m/s.
    fraction : float or array_like, shape (n_theta, n_z)
        Film content (1 in the full film, < 1 where cavitated).
    """

    radius: float
    length: float
    thickness: np.ndarray
    flux_theta: np.ndarray
    flux_z: np.ndarray
    viscosity: np.ndarray
    speed_1: float
    speed_2: float
    fraction: np.ndarray = 1.0

    def __post_init__(self) -> None:
        require_positive("film radius", self.radius)
        require_positive("film length", self.length)
        shape = np.shape(self.thickness)
        if len(shape) != 2 or 0 in shape:
            raise ValueError(f"film thickness must be a 2-D array (n_theta, n_z), got {shape}")
        z_faces = (shape[0], shape[1] + 1)
        if np.shape(self.flux_z) != z_faces:
            raise ValueError(
                f"flux_z must have shape (n_theta, n_z + 1) = {z_faces}, got "
                f"{np.shape(self.flux_z)}"
            )
        for name, what, where in (
            ("thickness", "film thickness", shape),
            ("flux_theta", "flux_theta", shape),
            ("flux_z", "flux_z", z_faces),
            ("viscosity", "film viscosity", shape),
            ("fraction", "film fraction", shape),
        ):
            object.__setattr__(self, name, _field(what, getattr(self, name), where))
        if np.any(self.thickness <= 0):
            raise ValueError("film thickness must be positive in every cell")
        if np.any(self.viscosity <= 0):
            raise ValueError("film viscosity must be positive in every cell")
        if np.any((self.fraction < 0) | (self.fraction > 1)):
            raise ValueError("film fraction must lie in [0, 1] in every cell")
        for name in ("speed_1", "speed_2"):
            if not math.isfinite(getattr(self, name)):
                raise ValueError(f"film {name} must be a finite number (m/s)")

    @property
    def shape(self) -> tuple[int, int]:
        """(n_theta, n_z)."""
        return self.thickness.shape

    @property
    def cell_area(self) -> float:
        """Wall area of one cell, R dtheta dz, m^2."""
        n_theta, n_z = self.shape
        return self.radius * (2.0 * math.pi / n_theta) * (self.length / n_z)

    @classmethod
    def from_solution(
        cls, solution: Any, *, viscosity: Any, speed_1: float, speed_2: float
    ) -> FilmFlow:
        """The flow of a film solver's ``FilmSolution`` (duck-typed).

        Reads ``h``, ``fraction``, ``flux_theta``, ``flux_z`` and
        ``geometry.radius`` / ``geometry.length``; viscosity and wall speeds are
        given here because the energy solve is one step of the THD iteration.
        """
        return cls(
            radius=solution.geometry.radius,
            length=solution.geometry.length,
            thickness=solution.h,
            flux_theta=solution.flux_theta,
            flux_z=solution.flux_z,
            fraction=solution.fraction,
            viscosity=viscosity,
            speed_1=speed_1,
            speed_2=speed_2,
        )


class _Temperatures(NamedTuple):
    wall_1: np.ndarray  # (n_theta, n_z)
    wall_2: np.ndarray  # (n_theta, n_z)
    supply: np.ndarray  # (n_theta, n_z)
    start: np.ndarray  # (n_theta,) inflow at z = 0
    end: np.ndarray  # (n_theta,) inflow at z = L


@dataclass(frozen=True, slots=True, kw_only=True)
class FilmThermalConditions:
    """Temperatures around a film, degC.

    Parameters
    ----------
    wall_temperature_1, wall_temperature_2 : float or array_like (n_theta, n_z)
        Surface temperatures of wall 1 and wall 2 (scalars or fields).
    supply_temperature : float or array_like (n_theta, n_z)
        Temperature of oil entering at sources of the flow field (grooves, feed
        holes).
    inlet_temperature_start, inlet_temperature_end : float, array_like (n_theta,) or None
        Temperature of oil flowing in through the face z = 0 and z = L;
        ``None`` takes ``supply_temperature`` (its boundary row when a field).
    """

    wall_temperature_1: Any
    wall_temperature_2: Any
    supply_temperature: Any
    inlet_temperature_start: Any = None
    inlet_temperature_end: Any = None

    def resolved(self, shape: tuple[int, int]) -> _Temperatures:
        """The temperatures as validated arrays on a grid of ``shape``."""
        supply = _field("supply_temperature", self.supply_temperature, shape)
        start, end = self.inlet_temperature_start, self.inlet_temperature_end
        return _Temperatures(
            wall_1=_field("wall_temperature_1", self.wall_temperature_1, shape),
            wall_2=_field("wall_temperature_2", self.wall_temperature_2, shape),
            supply=supply,
            start=_field(
                "inlet_temperature_start", supply[:, 0] if start is None else start, shape[:1]
            ),
            end=_field("inlet_temperature_end", supply[:, -1] if end is None else end, shape[:1]),
        )


@dataclass(frozen=True, slots=True, kw_only=True)
class OilStream:
    """Oil crossing a boundary of the film: total flow (m^3/s) and its mixing
    (flow-weighted) temperature (degC; NaN when nothing flows)."""

    flow: float
    temperature: float

    @classmethod
    def mixed(cls, flows: np.ndarray, temperatures: np.ndarray) -> OilStream:
        """The stream of parallel flows (>= 0) at their temperatures."""
        total = float(flows.sum())
        carried = float((flows * temperatures).sum())
        return cls(flow=total, temperature=carried / total if total > 0 else math.nan)

    @property
    def enthalpy(self) -> float:
        """flow x temperature, m^3 degC / s (0 without flow); times rho c_p gives W."""
        return self.flow * self.temperature if self.flow > 0 else 0.0


@dataclass(frozen=True, slots=True, kw_only=True)
class FilmEnergySolution:
    """Temperature field and energy flows of a film (heat flows in W, into the film > 0).

    Attributes
    ----------
    temperature : ndarray (n_theta, n_z)
        Bulk film temperature, degC.
    heat_wall_1, heat_wall_2 : ndarray (n_theta, n_z)
        Heat from wall 1 / wall 2 into each cell, H A (T_wall - T), W.
    dissipation : ndarray (n_theta, n_z)
        Heat dissipated in each cell, Phi A, W.
    heat_transfer_coefficient : ndarray (n_theta, n_z)
        H used for both walls (zero in insulating cavitated cells), W/(m^2 K).
    energy_carried : float
        E: enthalpy flow of the oil leaving minus that of the oil entering, W.
    inlet_start, inlet_end, sources : OilStream
        Oil entering through z = 0, through z = L and at the sources.
    exit_start, exit_end, sinks : OilStream
        Oil leaving through z = 0, through z = L and into the sinks; their
        temperatures are the exit (mixing) temperatures.
    balance_residual : float
        E + Q_out - P - Q_in, W (round-off when solved).
    status : EnergyStatus
    message : str
    radius, length : float
        Grid of the film, m.
    """

    temperature: np.ndarray
    heat_wall_1: np.ndarray
    heat_wall_2: np.ndarray
    dissipation: np.ndarray
    heat_transfer_coefficient: np.ndarray
    energy_carried: float
    inlet_start: OilStream
    inlet_end: OilStream
    sources: OilStream
    exit_start: OilStream
    exit_end: OilStream
    sinks: OilStream
    balance_residual: float
    status: EnergyStatus
    message: str
    radius: float
    length: float

    @property
    def drag_power(self) -> float:
        """P: total dissipated (drag) power, W."""
        return float(self.dissipation.sum())

    @property
    def total_heat_wall_1(self) -> float:
        """Net heat from wall 1 into the film, W."""
        return float(self.heat_wall_1.sum())

    @property
    def total_heat_wall_2(self) -> float:
        """Net heat from wall 2 into the film, W."""
        return float(self.heat_wall_2.sum())

    @property
    def relative_balance_residual(self) -> float:
        """|balance_residual| over the sum of the magnitudes of the balance's terms."""
        scale = abs(self.energy_carried) + self.drag_power
        scale += float(np.abs(self.heat_wall_1).sum() + np.abs(self.heat_wall_2).sum())
        return abs(self.balance_residual) / scale if scale > 0 else 0.0

    def to_dataset(self) -> Any:
        """The solution as an ``xarray.Dataset`` with dims ``theta`` (rad) and ``z`` (m)."""
        import xarray as xr

        n_theta, n_z = self.temperature.shape
        units = {"temperature": "degC", "heat_transfer_coefficient": "W/(m^2*K)"}
        fields = ("temperature", "heat_wall_1", "heat_wall_2", "dissipation")
        data = {
            name: (("theta", "z"), getattr(self, name), {"units": units.get(name, "W")})
            for name in (*fields, "heat_transfer_coefficient")
        }
        for name in ("drag_power", "total_heat_wall_1", "total_heat_wall_2", "energy_carried"):
            data[name] = ((), getattr(self, name), {"units": "W"})
        for name in ("inlet_start", "inlet_end", "sources", "exit_start", "exit_end", "sinks"):
            stream = getattr(self, name)
            data[f"{name}_flow"] = ((), stream.flow, {"units": "m^3/s"})
            data[f"{name}_temperature"] = ((), stream.temperature, {"units": "degC"})
        theta = (np.arange(n_theta) + 0.5) * 2.0 * math.pi / n_theta
        z = (np.arange(n_z) + 0.5) * self.length / n_z
        attrs = {"status": self.status.value, "message": self.message}
        attrs |= {"balance_residual_W": self.balance_residual, "radius_m": self.radius}
        attrs |= {"relative_balance_residual": self.relative_balance_residual}
        coords = {"theta": ("theta", theta, {"units": "rad"}), "z": ("z", z, {"units": "m"})}
        return xr.Dataset(data, coords=coords, attrs=attrs)


def _cell_velocities(flow: FilmFlow) -> tuple[np.ndarray, np.ndarray]:
    """Mean velocities (U, W) of the oil at the cell centres, m/s.

    The face fluxes are averaged to the centre and divided by the oil height
    fraction * h (in a cavitated cell the streamers fill the gap over a share
    ``fraction`` of the width and move at the Couette speed).
    """
    q_theta = 0.5 * (flow.flux_theta + np.roll(flow.flux_theta, -1, axis=0))
    q_z = 0.5 * (flow.flux_z[:, :-1] + flow.flux_z[:, 1:])
    oil = flow.fraction * flow.thickness
    u = np.divide(q_theta, oil, out=np.zeros_like(oil), where=oil > 0)
    w = np.divide(q_z, oil, out=np.zeros_like(oil), where=oil > 0)
    return u, w


def dissipation_function(flow: FilmFlow) -> np.ndarray:
    """Dissipation per unit wall area Phi, W/m^2, shape (n_theta, n_z).

    .. math::

        \\Phi = \\phi\\,\\frac{12 \\mu}{h}\\left[ W^2 + \\frac{(U_1 - U_2)^2}{12}
                + (U - U_m)^2 \\right]

    (spec page 02, the module docstring). Its integral is the mechanical drag
    power: wall shear times wall speed plus flow times pressure drop.
    """
    u, w = _cell_velocities(flow)
    u_mean = 0.5 * (flow.speed_1 + flow.speed_2)
    couette = (flow.speed_1 - flow.speed_2) ** 2 / 12.0
    shear = 12.0 * flow.viscosity / flow.thickness
    return flow.fraction * shear * (w**2 + couette + (u - u_mean) ** 2)


class _Flows(NamedTuple):
    """Volumetric flows, m^3/s, of the faces and of what crosses the film's boundary."""

    theta: np.ndarray  # (n_theta, n_z) through theta-face j-1/2, +theta
    z: np.ndarray  # (n_theta, n_z + 1) through z-faces, +z
    supplied: np.ndarray  # (n_theta, n_z) entering at sources
    sunk: np.ndarray  # (n_theta, n_z) leaving into sinks
    in_start: np.ndarray  # (n_theta,) entering through z = 0
    in_end: np.ndarray  # (n_theta,) entering through z = L

    @property
    def leaving(self) -> np.ndarray:
        """Flow leaving each cell across the film's boundary (sinks, z = 0, z = L)."""
        out = self.sunk.copy()
        out[:, 0] += np.maximum(-self.z[:, 0], 0.0)
        out[:, -1] += np.maximum(self.z[:, -1], 0.0)
        return out


def _face_flows(flow: FilmFlow) -> _Flows:
    """Face flows and sources: a cell's net outflow is oil supplied to it (< 0: sunk)."""
    n_theta, n_z = flow.shape
    f_theta = flow.flux_theta * (flow.length / n_z)
    f_z = flow.flux_z * (flow.radius * 2.0 * math.pi / n_theta)
    f_next = np.roll(f_theta, -1, axis=0)
    source = f_next - f_theta + f_z[:, 1:] - f_z[:, :-1]
    # A continuity residual at round-off level of the cell's throughflow is no
    # groove: dropping it keeps noise out of the sink and source flows.
    through = np.abs(f_theta) + np.abs(f_next) + np.abs(f_z[:, 1:]) + np.abs(f_z[:, :-1])
    source[np.abs(source) <= _CONTINUITY_ROUNDOFF * through] = 0.0
    return _Flows(
        theta=f_theta,
        z=f_z,
        supplied=np.maximum(source, 0.0),
        sunk=np.maximum(-source, 0.0),
        in_start=np.maximum(f_z[:, 0], 0.0),
        in_end=np.maximum(-f_z[:, -1], 0.0),
    )


def _interior_faces(flows: _Flows) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Upstream cell, downstream cell and |flow| (m^3/s) of every interior face.

    Cells are numbered ``j * n_z + k``; the theta-faces include the periodic one.
    """
    f_theta, f_int = flows.theta, flows.z[:, 1:-1]
    index = np.arange(f_theta.size).reshape(f_theta.shape)
    before = np.roll(index, 1, axis=0)  # cell j-1 across theta-face j
    left, right = index[:, :-1], index[:, 1:]
    up = np.concatenate(
        [np.where(f_theta > 0, before, index).ravel(), np.where(f_int > 0, left, right).ravel()]
    )
    down = np.concatenate(
        [np.where(f_theta > 0, index, before).ravel(), np.where(f_int > 0, right, left).ravel()]
    )
    flow = np.concatenate([np.abs(f_theta).ravel(), np.abs(f_int).ravel()])
    keep = (flow > 0) & (up != down)
    return up[keep], down[keep], flow[keep]


def _assemble(
    faces: tuple[np.ndarray, np.ndarray, np.ndarray], diagonal: np.ndarray
) -> scipy.sparse.csc_matrix:
    """Upwind matrix of the cell balances, W/K.

    ``faces`` from :func:`_interior_faces` with the flows times rho c_p;
    ``diagonal`` holds rho c_p times the flow leaving each cell across the film's
    boundary plus (H_1 + H_2) A. A face with flow F from cell u to cell d adds
    rho c_p F to (u, u) and -rho c_p F to (d, u): the oil leaves u and enters d at
    the temperature of u.
    """
    up, down, flow = faces
    n = diagonal.size
    rows = np.concatenate([up, down, np.arange(n)])
    cols = np.concatenate([up, up, np.arange(n)])
    vals = np.concatenate([flow, -flow, diagonal.ravel()])
    return scipy.sparse.coo_matrix((vals, (rows, cols)), shape=(n, n)).tocsc()


def _determined(
    faces: tuple[np.ndarray, np.ndarray, np.ndarray], anchored: np.ndarray
) -> np.ndarray:
    """Cells whose temperature the system fixes: those downstream of an anchor.

    An anchored cell exchanges heat with a wall or receives oil from outside (its
    matrix row is strictly diagonally dominant); every other row is weakly
    dominant. The matrix is nonsingular exactly when each cell's upstream chain
    reaches an anchor (a weakly chained diagonally dominant M-matrix, [3]_);
    a region of closed streamlines that is insulated and fed by nothing fails it.
    """
    up, down, _ = faces
    n = anchored.size
    anchors = np.flatnonzero(anchored)
    tails = np.concatenate([up, np.full(anchors.size, n)])  # node n feeds every anchor
    heads = np.concatenate([down, anchors])
    graph = scipy.sparse.coo_matrix(
        (np.ones(tails.size), (tails, heads)), shape=(n + 1, n + 1)
    ).tocsr()
    reached = scipy.sparse.csgraph.breadth_first_order(graph, n, return_predecessors=False)
    determined = np.zeros(n + 1, dtype=bool)
    determined[reached] = True
    return determined[:n].reshape(anchored.shape)


def solve_film_energy(
    flow: FilmFlow,
    conditions: FilmThermalConditions,
    lubricant: Lubricant,
    *,
    convection: ConvectionModel | None = None,
    cavitation: CavitationExchange = CavitationExchange.INSULATED,
    dissipation: Any = None,
    full_film: float = 1.0 - 1e-9,
) -> FilmEnergySolution:
    """Solve the upwinded energy balance of a film for its temperature field.

    Parameters
    ----------
    flow : FilmFlow
        Geometry, fluxes, fraction, viscosity and wall speeds (fixed: the energy
        equation is then linear in T).
    conditions : FilmThermalConditions
        Wall, supply and inlet temperatures, degC.
    lubricant : Lubricant
        Density, specific heat and conductivity of the oil.
    convection : ConvectionModel, optional
        Film-wall coefficients; default :class:`ConvectionModel` (laminar plane
        channel, Gnielinski above the transition).
    cavitation : CavitationExchange
        Wall exchange of cavitated cells (fraction below ``full_film``).
    dissipation : array_like (n_theta, n_z), optional
        Dissipation per unit area, W/m^2, replacing :func:`dissipation_function`.
    full_film : float
        Cells with fraction below this count as cavitated.

    Returns
    -------
    FilmEnergySolution
        ``status`` is ``SINGULAR`` (temperatures NaN) when a region of closed
        streamlines neither exchanges heat nor receives inflow.
    """
    convection = ConvectionModel() if convection is None else convection
    temps = conditions.resolved(flow.shape)
    area = flow.cell_area
    rho_cp = lubricant.density * lubricant.specific_heat
    phi = dissipation_function(flow) if dissipation is None else dissipation
    phi = _field("dissipation", phi, flow.shape)
    h_wall = _wall_coefficient(flow, lubricant, convection, cavitation, full_film)
    flows = _face_flows(flow)
    rhs = phi * area + h_wall * area * (temps.wall_1 + temps.wall_2)
    rhs += rho_cp * flows.supplied * temps.supply
    rhs[:, 0] += rho_cp * flows.in_start * temps.start
    rhs[:, -1] += rho_cp * flows.in_end * temps.end
    temperature, status, message = _linear_solve(
        flows, rho_cp, 2.0 * h_wall * area, rhs, 0.5 * (temps.wall_1 + temps.wall_2)
    )
    return _collect(flow, temperature, status, message, temps, h_wall, phi * area, rho_cp, flows)


def _linear_solve(
    flows: _Flows, rho_cp: float, exchange: np.ndarray, rhs: np.ndarray, wall_mean: np.ndarray
) -> tuple[np.ndarray, EnergyStatus, str]:
    """Temperature from the cell balances; cells that touch nothing are pinned."""
    up, down, face_flow = _interior_faces(flows)
    faces = (up, down, rho_cp * face_flow)
    anchored = (exchange > 0) | (flows.supplied > 0)
    anchored[:, 0] |= flows.in_start > 0
    anchored[:, -1] |= flows.in_end > 0
    leaving = flows.leaving
    # A cell without flow or wall contact holds no oil that moves and touches no
    # other cell: pin it to the wall mean (it drops out of the balance).
    empty = ~anchored & (leaving == 0)
    empty.flat[np.concatenate([up, down])] = False
    undetermined = ~(_determined(faces, anchored) | empty)
    note = f"; {int(empty.sum())} cells without flow or wall contact" if empty.any() else ""
    if np.any(undetermined):
        message = (
            f"{int(undetermined.sum())} cells lie on closed streamlines with no inflow and no "
            f"wall exchange: their temperature has no steady state{note}"
        )
        return np.full(rhs.shape, math.nan), EnergyStatus.SINGULAR, message
    diagonal = np.where(empty, 1.0, rho_cp * leaving + exchange)
    rhs = np.where(empty, wall_mean, rhs)
    try:
        temperature = scipy.sparse.linalg.splu(_assemble(faces, diagonal)).solve(rhs.ravel())
    except RuntimeError as exc:  # guarded by _determined; kept for exact zero pivots
        return np.full(rhs.shape, math.nan), EnergyStatus.SINGULAR, f"sparse LU: {exc}{note}"
    return temperature.reshape(rhs.shape), EnergyStatus.SOLVED, f"sparse LU solve{note}"


def _wall_coefficient(
    flow: FilmFlow,
    lubricant: Lubricant,
    convection: ConvectionModel,
    cavitation: CavitationExchange,
    full_film: float,
) -> np.ndarray:
    """H per cell from the local Re = rho |U| h / mu and Pr, cavitation applied."""
    u, w = _cell_velocities(flow)
    re = lubricant.density * np.hypot(u, w) * flow.thickness / flow.viscosity
    pr = prandtl_number(lubricant.specific_heat, flow.viscosity, lubricant.conductivity)
    h_wall = convection.coefficient(re, pr, flow.thickness, lubricant.conductivity)
    cavitated = flow.fraction < full_film
    if cavitation is CavitationExchange.INSULATED:
        h_wall[cavitated] = 0.0
    else:
        h_wall[cavitated] *= flow.fraction[cavitated]
    return h_wall


def _collect(
    flow: FilmFlow,
    temperature: np.ndarray,
    status: EnergyStatus,
    message: str,
    temps: _Temperatures,
    h_wall: np.ndarray,
    dissipated: np.ndarray,
    rho_cp: float,
    flows: _Flows,
) -> FilmEnergySolution:
    """Heat flows, boundary streams and the global balance residual."""
    area = flow.cell_area
    heat_1 = h_wall * area * (temps.wall_1 - temperature)
    heat_2 = h_wall * area * (temps.wall_2 - temperature)
    streams = {
        "inlet_start": OilStream.mixed(flows.in_start, temps.start),
        "inlet_end": OilStream.mixed(flows.in_end, temps.end),
        "sources": OilStream.mixed(flows.supplied, temps.supply),
        "exit_start": OilStream.mixed(np.maximum(-flows.z[:, 0], 0.0), temperature[:, 0]),
        "exit_end": OilStream.mixed(np.maximum(flows.z[:, -1], 0.0), temperature[:, -1]),
        "sinks": OilStream.mixed(flows.sunk, temperature),
    }
    out = sum(streams[name].enthalpy for name in ("exit_start", "exit_end", "sinks"))
    into = sum(streams[name].enthalpy for name in ("inlet_start", "inlet_end", "sources"))
    carried = rho_cp * (out - into)
    residual = carried - float(dissipated.sum()) - float(heat_1.sum()) - float(heat_2.sum())
    for arr in (temperature, heat_1, heat_2, dissipated, h_wall):
        arr.setflags(write=False)
    return FilmEnergySolution(
        temperature=temperature,
        heat_wall_1=heat_1,
        heat_wall_2=heat_2,
        dissipation=dissipated,
        heat_transfer_coefficient=h_wall,
        energy_carried=carried,
        balance_residual=residual,
        status=status,
        message=message,
        radius=flow.radius,
        length=flow.length,
        **streams,
    )
