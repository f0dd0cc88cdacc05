"""The result of a film solve."""

from __future__ import annotations

from dataclasses import dataclass, field, fields

import numpy as np
import xarray as xr

from turborotor.model.cavitation import Cavitation
from turborotor.model.grids import FilmGrid

__all__ = ["FilmConvergenceError", "FilmSolution"]

_UNITS = {
    "pressure": "Pa",
    "fraction": "1",
    "cavitated": "1",
    "h": "m",
    "flux_theta": "m^2/s",
    "flux_z": "m^2/s",
    "dissipation": "W/m^2",
    "shear_rate": "1/s",
    "force": "N",
    "load": "N",
    "eccentricity": "m",
    "squeeze_velocity": "m/s",
    "side_flow": "m^3/s",
    "groove_flow": "m^3/s",
    "K": "N/m",
    "C": "N*s/m",
}


@dataclass(frozen=True, slots=True, kw_only=True)
class FilmSolution:
    """Pressure, flows, force, losses (and coefficients) of one solved film, SI.

    Fields have shape ``(n_theta, n_z)`` on the cell centres unless noted.

    Attributes
    ----------
    grid : FilmGrid
    theta, z : ndarray
        Cell centres, rad and m.
    cavitation : Cavitation
    pressure : ndarray
        Pa (absolute in the units of the geometry's pressures).
    fraction : ndarray
        Film content: 1 in the full film, < 1 where cavitated (JFO); the other
        models have no content and report 1 everywhere (see ``cavitated``).
    cavitated : ndarray of bool
        Cells at the cavitation pressure (for every model).
    h : ndarray
        Film thickness, m.
    flux_theta : ndarray
        Flow per unit axial length through the theta-face ``j - 1/2`` of cell ``j``
        (in the direction of rotation), m^2/s.
    flux_z : ndarray, shape (n_theta, n_z + 1)
        Flow per unit circumferential length through the z-faces (towards +z), m^2/s.
    side_flow : ndarray, shape (2,)
        Flow out of the film at z = 0 and at z = L, m^3/s.
    groove_flow : ndarray, shape (n_grooves,)
        Flow from each groove into the film, m^3/s.
    squeeze_flow : float
        Rate of growth of the oil volume in the film, ``sum vartheta hdot A``, m^3/s; the
        balance ``sum(groove_flow) = sum(side_flow) + squeeze_flow`` holds to the
        solver tolerance for the mass-conserving models.
    force : ndarray, shape (2,)
        Film force on the journal ``(F_x, F_y)``, N.
    load : ndarray, shape (2,)
        External static load the film carries, ``-force``, N.
    eccentricity, squeeze_velocity : ndarray, shape (2,)
        Journal centre relative to the bearing centre, m, and its velocity, m/s.
    eccentricity_ratio : float
        ``|e| / c`` with the nominal clearance.
    attitude_angle : float
        Angle from the load line to the line of centres, rad, positive in the
        direction of rotation (NaN for a centred journal).
    friction_torque_journal, friction_torque_bearing : float
        Torques of the film on the journal and on the bearing about their axes,
        positive in the direction of rotation, N m (the journal's is negative when
        the journal drives the film).
    drag_power : float
        ``-(T_j omega_j + T_b omega_b)``, W: the power the surfaces put into the film.
    power_loss : float
        Viscous dissipation integrated over the film, W.
    dissipation, shear_rate : ndarray
        Dissipation per unit area, W/m^2, and the dissipation-equivalent shear rate,
        1/s (for shear-thinning viscosity laws).
    converged : bool
        Whether the film equations (and, for a load, the equilibrium) converged.
    iterations : int
        Newton steps of the film equations on the solve's grid, summed over the
        equilibrium search (the coarse levels of a cold start are not counted).
    residual : float
        Largest scaled mass-balance residual of the last solve (dimensionless,
        relative to the pressure scale).
    K, C : ndarray, shape (2, 2), or None
        Stiffness and damping, ``K_ij = -dF_i/dx_j``, ``C_ij = -dF_i/dv_j``, N/m and
        N s/m (x = 0, y = 1), when requested.
    state : ndarray
        The universal variable of the solve, for a warm start of the next one.
    factorisation : tuple of ndarray, or None
        The last Newton factorisation of the film Jacobian (opaque; not part of the
        result): a solve warm-started from this solution takes chord steps with it
        while they contract (:func:`~.reynolds.newton`) instead of factoring anew.
    """

    grid: FilmGrid
    theta: np.ndarray
    z: np.ndarray
    cavitation: Cavitation
    pressure: np.ndarray
    fraction: np.ndarray
    cavitated: np.ndarray
    h: np.ndarray
    flux_theta: np.ndarray
    flux_z: np.ndarray
    side_flow: np.ndarray
    groove_flow: np.ndarray
    squeeze_flow: float
    force: np.ndarray
    load: np.ndarray
    eccentricity: np.ndarray
    squeeze_velocity: np.ndarray
    eccentricity_ratio: float
    attitude_angle: float
    friction_torque_journal: float
    friction_torque_bearing: float
    drag_power: float
    power_loss: float
    dissipation: np.ndarray
    shear_rate: np.ndarray
    converged: bool
    iterations: int
    residual: float
    K: np.ndarray | None = None
    C: np.ndarray | None = None
    state: np.ndarray | None = None
    factorisation: tuple | None = field(default=None, repr=False, compare=False)

    def __post_init__(self) -> None:
        for f in fields(self):
            value = getattr(self, f.name)
            if isinstance(value, np.ndarray):
                value.setflags(write=False)

    def to_dataset(self) -> xr.Dataset:
        """The solution as a labelled :class:`xarray.Dataset` (units in ``attrs``)."""
        dims_cell = ("theta", "z")
        if self.grid.uniform:
            d_z = self.z[1] - self.z[0] if self.z.size > 1 else 2 * self.z[0]
            z_face = np.arange(self.z.size + 1) * d_z
        else:  # the film length from the first centre, at its known fraction
            z_face = self.grid.z_faces(self.z[0] / self.grid.z(1.0)[0])
        coords = {
            "theta": ("theta", self.theta, {"units": "rad"}),
            "z": ("z", self.z, {"units": "m"}),
            "theta_face": ("theta_face", self.theta - 0.5 * self.grid.d_theta, {"units": "rad"}),
            "z_face": ("z_face", z_face, {"units": "m"}),
            "direction": ("direction", ["x", "y"]),
            "end": ("end", ["z0", "zL"]),
            "groove": ("groove", np.arange(self.groove_flow.size)),
        }
        data = {
            "pressure": (dims_cell, self.pressure),
            "fraction": (dims_cell, self.fraction),
            "cavitated": (dims_cell, self.cavitated),
            "h": (dims_cell, self.h),
            "flux_theta": (("theta_face", "z"), self.flux_theta),
            "flux_z": (("theta", "z_face"), self.flux_z),
            "dissipation": (dims_cell, self.dissipation),
            "shear_rate": (dims_cell, self.shear_rate),
            "force": (("direction",), self.force),
            "load": (("direction",), self.load),
            "eccentricity": (("direction",), self.eccentricity),
            "squeeze_velocity": (("direction",), self.squeeze_velocity),
            "side_flow": (("end",), self.side_flow),
            "groove_flow": (("groove",), self.groove_flow),
        }
        if self.K is not None:
            data["K"] = (("direction", "direction_to"), self.K)
            data["C"] = (("direction", "direction_to"), self.C)
            coords["direction_to"] = ("direction_to", ["x", "y"])
        ds = xr.Dataset(data, coords=coords)
        for name, units in _UNITS.items():
            if name in ds:
                ds[name].attrs["units"] = units
        ds.attrs.update(
            cavitation=self.cavitation.name,
            converged=int(self.converged),
            iterations=self.iterations,
            residual=self.residual,
            eccentricity_ratio=self.eccentricity_ratio,
            attitude_angle=self.attitude_angle,
            attitude_angle_units="rad",
            friction_torque_journal=self.friction_torque_journal,
            friction_torque_bearing=self.friction_torque_bearing,
            torque_units="N*m",
            power_loss=self.power_loss,
            drag_power=self.drag_power,
            power_units="W",
            squeeze_flow=self.squeeze_flow,
            squeeze_flow_units="m^3/s",
        )
        return ds


class FilmConvergenceError(RuntimeError):
    """The equilibrium search failed; ``solution`` holds the last state reached."""

    def __init__(self, message: str, solution: FilmSolution | None = None) -> None:
        super().__init__(message)
        self.solution = solution
