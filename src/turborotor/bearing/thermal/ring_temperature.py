"""The solution of the ring conduction: cell and wall temperatures, heat through each face."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import xarray as xr

from turborotor.bearing.thermal.ring_grid import RingGrid, frozen_array

__all__ = ["RingTemperature"]


@dataclass(frozen=True, slots=True, kw_only=True)
class RingTemperature:
    r"""Solution of the ring conduction.

    Attributes
    ----------
    grid : RingGrid
    conductivity : float
        kappa, W/(m K).
    temperature : ndarray, shape (n_r, n_theta, n_z)
        Cell temperatures, degC.
    bore_temperature, outer_temperature : ndarray, shape (n_theta, n_z)
        Wall temperatures T_Ri, T_Ro on every bore and outside face, degC.
    face_min_temperature, face_max_temperature : ndarray, shape (n_r, n_theta)
        Wall temperatures on the end faces z = z_min and z = z_max, degC.
    bore_heat, outer_heat : ndarray, shape (n_theta, n_z)
        Heat flow into the ring through every bore and outside face, W
        (negative where heat leaves the ring, as it does to the outer film).
    face_min_heat, face_max_heat : ndarray, shape (n_r, n_theta)
        Heat flow into the ring through every end face, W.
    solver_residual : float
        :math:`\|A T - b\|_\infty / \|b\|_\infty` of the direct solve.
    """

    grid: RingGrid
    conductivity: float
    temperature: np.ndarray
    bore_temperature: np.ndarray
    outer_temperature: np.ndarray
    face_min_temperature: np.ndarray
    face_max_temperature: np.ndarray
    bore_heat: np.ndarray
    outer_heat: np.ndarray
    face_min_heat: np.ndarray
    face_max_heat: np.ndarray
    solver_residual: float

    def __post_init__(self) -> None:
        for name in RESULT_FIELDS:
            object.__setattr__(self, name, frozen_array(getattr(self, name)))

    @property
    def bore_heat_total(self) -> float:
        """Heat into the ring through the whole bore, W."""
        return float(np.sum(self.bore_heat))

    @property
    def outer_heat_total(self) -> float:
        """Heat into the ring through the whole outside surface, W."""
        return float(np.sum(self.outer_heat))

    @property
    def face_min_heat_total(self) -> float:
        """Heat into the ring through the end face z = z_min, W."""
        return float(np.sum(self.face_min_heat))

    @property
    def face_max_heat_total(self) -> float:
        """Heat into the ring through the end face z = z_max, W."""
        return float(np.sum(self.face_max_heat))

    @property
    def balance_residual(self) -> float:
        """Sum of the heat flows into the ring over all boundary faces, W (zero to round-off)."""
        return (
            self.bore_heat_total
            + self.outer_heat_total
            + self.face_min_heat_total
            + self.face_max_heat_total
        )

    def axial_heat_flow(self, z_face: float) -> float:
        """Heat flow through the plane z = ``z_face`` in the +z direction, W.

        ``z_face`` must be a cell edge. At an internal edge the flow is the sum of
        the axial face fluxes :math:`G_z (T_{k-1} - T_k)`, the same fluxes the
        solve balanced; at the ends it is the heat entering through the end face
        (z_min) or minus it (z_max). The heat balance of any axial slab
        [z_a, z_b] therefore closes exactly:

        .. math:: Q_{bore} + Q_{outer} + Q_z(z_a) - Q_z(z_b) = 0.
        """
        grid = self.grid
        k = grid.edge_index(z_face)
        if k == 0:
            return self.face_min_heat_total
        if k == grid.n_z:
            return -self.face_max_heat_total
        g_z = self.conductivity * grid.face_area / (grid.z[k] - grid.z[k - 1])
        drop = self.temperature[:, :, k - 1] - self.temperature[:, :, k]
        return float(np.sum(g_z[:, None] * drop))

    def to_dataset(self) -> xr.Dataset:
        """The fields as a labelled :class:`xarray.Dataset` (dims ``r``, ``theta``, ``z``)."""
        grid = self.grid
        dims = {"temperature": ("r", "theta", "z"), "bore": ("theta", "z"), "outer": ("theta", "z")}
        data = {
            name: xr.Variable(
                dims.get(name.rsplit("_", 1)[0], ("r", "theta")),
                np.asarray(getattr(self, name)),
                {"units": "W" if name.endswith("heat") else "degC"},
            )
            for name in RESULT_FIELDS
        }
        ds = xr.Dataset(
            data,
            coords={
                "r": ("r", grid.r, {"units": "m"}),
                "theta": ("theta", grid.theta, {"units": "rad"}),
                "z": ("z", grid.z, {"units": "m"}),
                "r_edge": ("r_edge", np.asarray(grid.r_edges), {"units": "m"}),
                "z_edge": ("z_edge", np.asarray(grid.z_edges), {"units": "m"}),
            },
        )
        ds.attrs.update(
            conductivity=self.conductivity,
            conductivity_units="W/(m K)",
            balance_residual=self.balance_residual,
            balance_residual_units="W",
            solver="scipy.sparse.linalg.splu (direct)",
            solver_residual=self.solver_residual,
            status="solved",
        )
        return ds


RESULT_FIELDS = (
    "temperature",
    "bore_temperature",
    "outer_temperature",
    "face_min_temperature",
    "face_max_temperature",
    "bore_heat",
    "outer_heat",
    "face_min_heat",
    "face_max_heat",
)
