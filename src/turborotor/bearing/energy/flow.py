"""Inputs of the film energy solve: the film's flow and the temperatures around it.

:class:`FilmFlow` is what the energy transport needs of a solved film (thickness,
face fluxes, film fraction, grooves, viscosity, wall speeds), on the film solver's
cell-centred grid; :class:`FilmThermalConditions` the wall, supply and inlet
temperatures; :class:`OilStream` a flow crossing the film's boundary with its mixing
temperature. The equations are in :mod:`turborotor.bearing.energy.solve`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np

from turborotor.model._validate import require_positive

__all__ = ["FilmFlow", "FilmThermalConditions", "OilStream", "checked_field"]


#: Film content below which a cell counts as cavitated by default.
_FULL_FILM = 1.0 - 1e-9


def checked_field(name: str, value: Any, shape: tuple[int, ...]) -> np.ndarray:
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
            object.__setattr__(self, name, checked_field(what, getattr(self, name), where))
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
            land = checked_field("film land share", self.land, shape)
            if not _within_unit(land):
                raise ValueError("film land share must lie in [0, 1] in every cell")
            object.__setattr__(self, "land", land)
        if self.dz is not None:
            dz = checked_field("film cell lengths dz", self.dz, shape[1:])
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
            checked_field(name, getattr(self, name), np.shape(getattr(self, name)))
        for name in ("inlet_temperature_start", "inlet_temperature_end"):
            value = getattr(self, name)
            if value is not None:
                checked_field(name, value, np.shape(value))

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
            inlets[end] = checked_field(
                f"inlet_temperature_{end}", supply if value is None else value, shape[:1]
            )
        return _Temperatures(
            wall_1=checked_field("wall_temperature_1", self.wall_temperature_1, shape),
            wall_2=checked_field("wall_temperature_2", self.wall_temperature_2, shape),
            supply=checked_field("supply_temperature", supply, (n_grooves,)),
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
