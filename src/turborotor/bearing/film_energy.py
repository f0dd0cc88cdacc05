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
:mod:`turborotor.bearing._film_energy_network`). Plain first-order upwinding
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
(see :mod:`turborotor.bearing._film_energy_network`). Summing the cell equations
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

import enum
import math
from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np

from turborotor.bearing import _film_energy_network as network
from turborotor.model._validate import require_positive
from turborotor.model.cavitation import CavitationExchange
from turborotor.model.convection import ConvectionModel, prandtl_number
from turborotor.model.lubricant import Lubricant

__all__ = [
    "EnergyStatus",
    "FilmEnergySolution",
    "FilmFlow",
    "FilmThermalConditions",
    "OilStream",
    "dissipation_function",
    "solve_film_energy",
]

#: Film content below which a cell counts as cavitated by default.
_FULL_FILM = 1.0 - 1e-9


class EnergyStatus(enum.Enum):
    """Outcome of the energy solve."""

    SOLVED = "solved"
    SINGULAR = "singular"


def _field(name: str, value: Any, shape: tuple[int, ...]) -> np.ndarray:
    """``value`` broadcast to ``shape`` as a read-only float array (a copy), or a ValueError."""
    try:
        if isinstance(value, np.ndarray) and value.shape == shape:
            arr = np.array(value, dtype=float)
        elif isinstance(value, int | float):
            arr = np.full(shape, float(value))
        else:
            arr = np.broadcast_to(np.asarray(value, dtype=float), shape).copy()
    except (ValueError, TypeError):
        raise ValueError(
            f"{name} must be a number or an array of shape {shape}, got shape {np.shape(value)}"
        ) from None
    # a NaN or an infinity makes the sum non-finite; only then is each value looked at
    # (a sum of finite values may still overflow)
    if not math.isfinite(arr.sum()) and not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} holds non-finite values")
    arr.setflags(write=False)
    return arr


def _within_unit(arr: np.ndarray) -> bool:
    """Whether every value of the (finite) array lies in [0, 1]."""
    return bool(arr.min() >= 0.0 and arr.max() <= 1.0)


@dataclass(frozen=True, slots=True, kw_only=True)
class FilmFlow:
    """The film solver's fields that the energy transport needs, SI units.

    Parameters
    ----------
    radius, length : float
        Film radius R and axial length L, m; cells are ``R dtheta x dz_k``.
    thickness : array_like, shape (n_theta, n_z)
        Film thickness h at cell centres, m.
    flux_theta : array_like, shape (n_theta, n_z)
        Volumetric flow per unit axial length through the theta-face j-1/2 of cell
        j (periodic: face 0 lies between cells n_theta-1 and 0), m^2/s, +theta.
    flux_z : array_like, shape (n_theta, n_z + 1)
        Volumetric flow per unit circumferential length through the z-faces
        (face k lies between cells k - 1 and k), m^2/s, +z.
    viscosity : float or array_like, shape (n_theta, n_z)
        mu, Pa s.
    speed_1, speed_2 : float
        Surface speeds of wall 1 (the radially inner wall: shaft, or ring for an
        outer film) and wall 2 (ring bore, or casing) in +theta, m/s.
    fraction : float or array_like, shape (n_theta, n_z)
        Film content (1 in the full film, < 1 where cavitated).
    cavitated : array_like of bool, shape (n_theta, n_z), optional
        Cells at the cavitation pressure; default ``fraction < 1 - 1e-9`` (give it
        for cavitation models without a film content, e.g. Swift-Stieber).
    grooves : array_like of int, shape (n_theta, n_z), optional
        Groove of each cell (0, 1, ...; -1 outside grooves), as the film solver's
        ``groove_map``; default no grooves.
    land : array_like, shape (n_theta, n_z), optional
        Share of each cell's wall area that is land, in [0, 1]: the share that
        exchanges heat with the walls. Default 1 outside grooves and 0 in groove
        cells; a groove whose edges cut cells gives them their land share.
    dz : array_like, shape (n_z,), optional
        Axial length of each cell, m (> 0, summing to ``length``); default uniform
        cells ``length / n_z``. A graded film grid gives its
        :meth:`~turborotor.bearing.film.FilmGrid.dz`.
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
    cavitated: np.ndarray | None = None
    grooves: np.ndarray | None = None
    land: np.ndarray | None = None
    dz: np.ndarray | None = None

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
        # the fields are finite now: their extremes decide the ranges
        if not self.thickness.min() > 0:
            raise ValueError("film thickness must be positive in every cell")
        if not self.viscosity.min() > 0:
            raise ValueError("film viscosity must be positive in every cell")
        if not _within_unit(self.fraction):
            raise ValueError("film fraction must lie in [0, 1] in every cell")
        for name in ("speed_1", "speed_2"):
            if not math.isfinite(getattr(self, name)):
                raise ValueError(f"film {name} must be a finite number (m/s)")
        for name, dtype in (("cavitated", bool), ("grooves", np.int64)):
            given = getattr(self, name)
            if given is not None:
                if np.shape(given) != shape:
                    raise ValueError(f"film {name} must have shape {shape}, got {np.shape(given)}")
                mask = np.array(given, dtype=dtype)
                mask.setflags(write=False)
                object.__setattr__(self, name, mask)
        if self.grooves is not None and self.grooves.min() < -1:
            raise ValueError("film grooves must be -1 (no groove) or a groove number >= 0")
        if self.land is not None:
            land = _field("film land share", self.land, shape)
            if not _within_unit(land):
                raise ValueError("film land share must lie in [0, 1] in every cell")
            object.__setattr__(self, "land", land)
        if self.dz is not None:
            dz = _field("film cell lengths dz", self.dz, shape[1:])
            if not dz.min() > 0:
                raise ValueError("film cell lengths dz must be positive")
            # the cells must tile the film: 1e-9 allows the round-off of summed faces
            if abs(float(dz.sum()) - self.length) > 1e-9 * self.length:
                raise ValueError(
                    f"film cell lengths dz sum to {float(dz.sum()):g} m, not the film "
                    f"length {self.length:g} m"
                )
            object.__setattr__(self, "dz", dz)

    @property
    def shape(self) -> tuple[int, int]:
        """(n_theta, n_z)."""
        return self.thickness.shape

    @property
    def cavitated_cells(self) -> np.ndarray:
        """``cavitated``, or where the film content is below 1 (bool, (n_theta, n_z))."""
        return self.fraction < _FULL_FILM if self.cavitated is None else self.cavitated

    @property
    def groove_labels(self) -> np.ndarray:
        """``grooves``, or -1 everywhere (int, (n_theta, n_z))."""
        return np.full(self.shape, -1) if self.grooves is None else self.grooves

    @property
    def land_share(self) -> np.ndarray:
        """``land``, or 1 outside grooves and 0 in them, shape (n_theta, n_z)."""
        return np.where(self.groove_labels >= 0, 0.0, 1.0) if self.land is None else self.land

    @property
    def n_grooves(self) -> int:
        """Number of grooves (largest label + 1)."""
        return int(self.groove_labels.max()) + 1

    @property
    def cell_lengths(self) -> np.ndarray:
        """Axial length of each cell, ``dz``, or ``length / n_z``; shape (n_z,), m."""
        if self.dz is not None:
            return self.dz
        return np.full(self.shape[1], self.length / self.shape[1])

    @property
    def cell_area(self) -> np.ndarray:
        """Wall area of the cells of each axial row, R dtheta dz_k, shape (n_z,), m^2
        (it broadcasts against the (n_theta, n_z) fields)."""
        n_theta = self.shape[0]
        return self.radius * (2.0 * math.pi / n_theta) * self.cell_lengths

    @classmethod
    def from_solution(
        cls,
        solution: Any,
        geometry: Any,
        *,
        viscosity: Any,
        speed_1: float,
        speed_2: float,
        land: Any = None,
    ) -> FilmFlow:
        """The flow of a film solver's ``FilmSolution`` on its ``FilmGeometry``.

        Reads ``h``, ``fraction``, ``cavitated``, ``flux_theta``, ``flux_z`` and
        ``grid`` (its cell lengths, uniform or graded) of the solution, ``radius``,
        ``length`` and the grooves of the geometry. Viscosity, wall speeds and the
        land share are given here because the energy solve is one step of the THD
        iteration.
        """
        from turborotor.bearing.film.geometry import groove_map

        return cls(
            radius=geometry.radius,
            length=geometry.length,
            thickness=solution.h,
            flux_theta=solution.flux_theta,
            flux_z=solution.flux_z,
            fraction=solution.fraction,
            cavitated=solution.cavitated,
            grooves=groove_map(geometry, solution.grid),
            viscosity=viscosity,
            speed_1=speed_1,
            speed_2=speed_2,
            land=land,
            dz=None if solution.grid.uniform else solution.grid.dz(geometry.length),
        )


class _Temperatures(NamedTuple):
    wall_1: np.ndarray  # (n_theta, n_z)
    wall_2: np.ndarray  # (n_theta, n_z)
    supply: np.ndarray  # (n_grooves,)
    start: np.ndarray  # (n_theta,) inflow at z = 0
    end: np.ndarray  # (n_theta,) inflow at z = L


@dataclass(frozen=True, slots=True, kw_only=True)
class FilmThermalConditions:
    """Temperatures around a film, degC.

    Parameters
    ----------
    wall_temperature_1, wall_temperature_2 : float or array_like (n_theta, n_z)
        Surface temperatures of wall 1 and wall 2.
    supply_temperature : float or array_like (n_grooves,)
        Temperature of the oil each groove is supplied with.
    inlet_temperature_start, inlet_temperature_end : float, array_like (n_theta,) or None
        Temperature of oil flowing in through the face z = 0 and z = L; ``None``
        takes ``supply_temperature`` (which must then be one number).
    """

    wall_temperature_1: Any
    wall_temperature_2: Any
    supply_temperature: Any
    inlet_temperature_start: Any = None
    inlet_temperature_end: Any = None

    def __post_init__(self) -> None:
        # Shapes depend on the grid and are checked by resolved(); values here.
        for name in ("wall_temperature_1", "wall_temperature_2", "supply_temperature"):
            _field(name, getattr(self, name), np.shape(getattr(self, name)))
        for name in ("inlet_temperature_start", "inlet_temperature_end"):
            value = getattr(self, name)
            if value is not None:
                _field(name, value, np.shape(value))

    def resolved(self, shape: tuple[int, int], n_grooves: int) -> _Temperatures:
        """The temperatures as validated arrays for a grid of ``shape``."""
        supply = self.supply_temperature
        inlets = {}
        for end in ("start", "end"):
            value = getattr(self, f"inlet_temperature_{end}")
            if value is None and np.ndim(supply) != 0:
                raise ValueError(
                    f"inlet_temperature_{end} is needed when supply_temperature is given per groove"
                )
            inlets[end] = _field(
                f"inlet_temperature_{end}", supply if value is None else value, shape[:1]
            )
        return _Temperatures(
            wall_1=_field("wall_temperature_1", self.wall_temperature_1, shape),
            wall_2=_field("wall_temperature_2", self.wall_temperature_2, shape),
            supply=_field("supply_temperature", supply, (n_grooves,)),
            **inlets,
        )


@dataclass(frozen=True, slots=True, kw_only=True)
class OilStream:
    """Oil crossing the film's boundary: total flow (m^3/s) and its mixing
    (flow-weighted) temperature (degC; NaN when nothing flows)."""

    flow: float
    temperature: float

    @classmethod
    def mixed(cls, flows: np.ndarray, temperatures: np.ndarray) -> OilStream:
        """The stream of parallel flows (>= 0) at their temperatures."""
        total = float(flows.sum())
        carried = float((flows * temperatures).sum()) if total > 0 else 0.0
        return cls(flow=total, temperature=carried / total if total > 0 else math.nan)

    @property
    def enthalpy(self) -> float:
        """flow x temperature, m^3 degC / s (0 without flow); times rho c_p gives W."""
        return self.flow * self.temperature if self.flow > 0 else 0.0


_STREAMS_IN = ("inlet_start", "inlet_end", "sources", "unbalanced")
_STREAMS_OUT = ("exit_start", "exit_end", "sinks")
_STREAMS = (*_STREAMS_IN, *_STREAMS_OUT)  # the order of network.stream_sums


@dataclass(frozen=True, slots=True, kw_only=True)
class FilmEnergySolution:
    """Temperature field and energy flows of a film (heat flows in W, into the film > 0).

    Attributes
    ----------
    temperature : ndarray (n_theta, n_z)
        Bulk film temperature (the cell mean, on which the wall exchange acts),
        degC; a groove's cells hold its mixing temperature.
    outflow_temperature : ndarray (n_theta, n_z)
        Temperature of the oil each cell passes on (the upwinded face value), degC.
    heat_wall_1, heat_wall_2 : ndarray (n_theta, n_z)
        Heat from wall 1 / wall 2 into each cell, H A (T_wall - T), W.
    dissipation : ndarray (n_theta, n_z)
        Heat dissipated in each cell, Phi A, W.
    heat_transfer_coefficient : ndarray (n_theta, n_z)
        H of both walls per unit cell area (times the land share in groove cells,
        zero in insulating cavitated cells), W/(m^2 K).
    groove_temperature : ndarray (n_grooves,)
        Mixing temperature of each groove, degC.
    groove_flow : ndarray (n_grooves,)
        Net oil each groove supplies to the film (< 0: takes back), m^3/s.
    energy_carried : float
        E: enthalpy flow of the oil leaving minus that of the oil entering, W.
    inlet_start, inlet_end, sources, unbalanced : OilStream
        Oil entering through z = 0, through z = L, as groove supply, and as net
        outflow of cells outside grooves (flows that do not conserve mass).
    exit_start, exit_end, sinks : OilStream
        Oil leaving through z = 0, through z = L (exit temperatures) and into
        sinks (grooves that take oil back, cells outside grooves with a net inflow).
    balance_residual : float
        E + Q_out - P - Q_in, W (round-off when solved).
    status : EnergyStatus
    message : str
    length : float
        Film length, m (for the z coordinate of the dataset).
    dz : ndarray (n_z,) or None
        Axial cell lengths, m (None: uniform cells, ``length / n_z``).
    """

    temperature: np.ndarray
    outflow_temperature: np.ndarray
    heat_wall_1: np.ndarray
    heat_wall_2: np.ndarray
    dissipation: np.ndarray
    heat_transfer_coefficient: np.ndarray
    groove_temperature: np.ndarray
    groove_flow: np.ndarray
    energy_carried: float
    inlet_start: OilStream
    inlet_end: OilStream
    sources: OilStream
    unbalanced: OilStream
    exit_start: OilStream
    exit_end: OilStream
    sinks: OilStream
    balance_residual: float
    status: EnergyStatus
    message: str
    length: float
    dz: np.ndarray | None = None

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
        """The solution as an ``xarray.Dataset`` with dims ``theta`` (rad), ``z`` (m)."""
        import xarray as xr

        n_theta, n_z = self.temperature.shape
        units = {"temperature": "degC", "heat_transfer_coefficient": "W/(m^2*K)"}
        units["outflow_temperature"] = "degC"
        fields = ("temperature", "outflow_temperature", "heat_wall_1", "heat_wall_2")
        data = {
            name: (("theta", "z"), getattr(self, name), {"units": units.get(name, "W")})
            for name in (*fields, "dissipation", "heat_transfer_coefficient")
        }
        data["groove_temperature"] = ("groove", self.groove_temperature, {"units": "degC"})
        data["groove_flow"] = ("groove", self.groove_flow, {"units": "m^3/s"})
        for name in ("drag_power", "total_heat_wall_1", "total_heat_wall_2", "energy_carried"):
            data[name] = ((), getattr(self, name), {"units": "W"})
        for name in (*_STREAMS_IN, *_STREAMS_OUT):
            stream = getattr(self, name)
            data[f"{name}_flow"] = ((), stream.flow, {"units": "m^3/s"})
            data[f"{name}_temperature"] = ((), stream.temperature, {"units": "degC"})
        theta = (np.arange(n_theta) + 0.5) * 2.0 * math.pi / n_theta
        if self.dz is None:
            z = (np.arange(n_z) + 0.5) * self.length / n_z
        else:
            z = np.cumsum(self.dz) - 0.5 * np.asarray(self.dz)
        attrs = {"status": self.status.value, "message": self.message}
        attrs |= {"balance_residual_W": self.balance_residual}
        attrs |= {"relative_balance_residual": self.relative_balance_residual}
        coords = {"theta": ("theta", theta, {"units": "rad"}), "z": ("z", z, {"units": "m"})}
        return xr.Dataset(data, coords=coords, attrs=attrs)


def _cell_velocities(flow: FilmFlow) -> tuple[np.ndarray, np.ndarray]:
    """Mean velocities (U, W) of the oil at the cell centres, m/s.

    The face fluxes are averaged to the centre and divided by the oil height
    fraction * h (in a cavitated cell the streamers fill the gap over a share
    ``fraction`` of the width and move at the Couette speed).
    """
    return network.cell_velocities(flow.flux_theta, flow.flux_z, flow.fraction, flow.thickness)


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
    dissipated = _field("dissipation", phi, flow.shape) * area
    h_wall = _wall_coefficient(flow, lubricant, convection, cavitation, labels)
    n_theta = flow.shape[0]
    conductance = h_wall * area
    walls = {"wall_1": temps.wall_1, "wall_2": temps.wall_2, "supply": temps.supply}
    walls |= {"inlet_start": temps.start, "inlet_end": temps.end}
    net = network.assemble(
        flow.flux_theta,
        flow.flux_z,
        dz=flow.cell_lengths,
        r_dtheta=flow.radius * 2.0 * math.pi / n_theta,
        grooves=labels,
        n_grooves=n_grooves,
        conductance=conductance,
        dissipated=dissipated,
        rho_cp=rho_cp,
        **walls,
    )
    solution = network.solve(net)
    message = solution.message
    n_cells = flow.thickness.size
    # groove cells are aliases of their groove node, not cells without flow
    empty = np.count_nonzero(net.empty[n_cells:])
    empty += np.count_nonzero(net.empty[:n_cells] & (labels.ravel() < 0))
    if empty:
        message += f"; {empty} cells or grooves without flow or wall contact"
    cells = network.cells(net, solution, labels, conductance=conductance, **walls)
    temperature, passed, heat_1, heat_2, _ = cells
    groove_temperature = solution.passed[n_cells:]
    streams = {
        name: OilStream(flow=total, temperature=carried / total if total > 0 else math.nan)
        for name, (total, carried) in zip(_STREAMS, cells.streams.tolist(), strict=True)
    }
    out = sum(streams[name].enthalpy for name in _STREAMS_OUT)
    into = sum(streams[name].enthalpy for name in _STREAMS_IN)
    carried = rho_cp * (out - into)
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
