"""The solution of a film's energy transport: temperatures, wall heat, streams, balance."""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from turborotor.bearing.energy.flow import OilStream

__all__ = ["STREAMS", "STREAMS_IN", "STREAMS_OUT", "EnergyStatus", "FilmEnergySolution"]


class EnergyStatus(enum.Enum):
    """Outcome of the energy solve."""

    SOLVED = "solved"
    SINGULAR = "singular"


STREAMS_IN = ("inlet_start", "inlet_end", "sources", "unbalanced")


STREAMS_OUT = ("exit_start", "exit_end", "sinks")


STREAMS = (*STREAMS_IN, *STREAMS_OUT)  # the order of cells.CellResults.streams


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
        for name in (*STREAMS_IN, *STREAMS_OUT):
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
