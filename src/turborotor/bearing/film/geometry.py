r"""Geometry of a fluid film: journal, clearance, grooves and boundary pressures.

The film thickness of a journal displaced by ``(e_x, e_y)`` from the bearing centre is

.. math::

    h(\theta, z) = c(\theta, z) - e_x \cos\theta - e_y \sin\theta,

with ``c`` the radial clearance (uniform, or a field for thermally grown clearances
that vary around and along the film), spec page 02.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from turborotor.model.grids import FilmGrid

__all__ = ["FilmGeometry", "Groove", "groove_map"]

_TWO_PI = 2.0 * math.pi
# relative slack on the "centre inside the region" test, so that a region edge that
# falls on a cell centre (a common way to place a zero-width line) selects that cell
_SLACK = 1e-9


def _require_finite(name: str, value: float) -> None:
    if not (isinstance(value, int | float) and math.isfinite(value)):
        raise ValueError(f"{name} must be a finite number, got {value!r}")


def _require_positive(name: str, value: float) -> None:
    _require_finite(name, value)
    if value <= 0:
        raise ValueError(f"{name} must be > 0, got {value!r}")


@dataclass(frozen=True, slots=True, kw_only=True)
class Groove:
    """A region of the film held at a given pressure.

    Feed holes, the axial grooves of a ring bore, a half-moon casing groove, a
    circumferential supply plane: every cell of the grid that the region covers is
    held at ``pressure``, and the flow leaving those cells into the film is the
    groove's supply flow.

    Parameters
    ----------
    theta_start, theta_end : float
        Angular extent, rad, from ``theta_start`` in the direction of rotation to
        ``theta_end`` (an extent that passes through theta = 0 may be written
        ``-0.1 .. 0.1`` or ``6.18 .. 0.1``); ``theta_end - theta_start >= 2 pi`` is the
        full circumference. A zero extent is a line.
    z_start, z_end : float
        Axial extent, m, ``0 <= z_start <= z_end <= L`` (checked against the film).
    pressure : float
        Pressure held in the region, Pa (same reference as the other pressures).

    Notes
    -----
    A cell belongs to the region when its centre lies inside it. A region too
    narrow to contain any centre in a direction (a line, a small hole) takes the
    cells it overlaps in that direction instead: one cell, or the two cells on
    either side of a face it lies on.
    """

    theta_start: float
    theta_end: float
    z_start: float
    z_end: float
    pressure: float

    def __post_init__(self) -> None:
        for name in ("theta_start", "theta_end", "z_start", "z_end", "pressure"):
            _require_finite(f"Groove.{name}", getattr(self, name))
        if self.z_end < self.z_start:
            raise ValueError(
                f"Groove.z_end ({self.z_end:g} m) must not be less than "
                f"Groove.z_start ({self.z_start:g} m)"
            )

    @property
    def width(self) -> float:
        """Angular extent in the direction of rotation, rad, in ``[0, 2 pi]``."""
        span = self.theta_end - self.theta_start
        if span >= _TWO_PI * (1.0 - _SLACK):
            return _TWO_PI
        return span % _TWO_PI

    def theta_cells(self, grid: FilmGrid) -> np.ndarray:
        """Indices ``j`` of the cells the region covers around the circumference."""
        theta = grid.theta()
        width = self.width
        offset = (theta - self.theta_start) % _TWO_PI
        slack = _SLACK * grid.d_theta
        inside = (offset <= width + slack) | (offset >= _TWO_PI - slack)
        if not inside.any():
            distance = np.minimum(offset - width, _TWO_PI - offset)
            inside = distance <= 0.5 * grid.d_theta * (1.0 + _SLACK)
        return np.flatnonzero(inside)

    def z_cells(self, grid: FilmGrid, length: float) -> np.ndarray:
        """Indices ``k`` of the cells the region covers along the axis."""
        z = grid.z(length)
        dz = grid.dz(length)
        slack = _SLACK * dz
        inside = (z >= self.z_start - slack) & (z <= self.z_end + slack)
        if not inside.any():
            distance = np.maximum(self.z_start - z, z - self.z_end)
            inside = distance <= 0.5 * dz * (1.0 + _SLACK)
        return np.flatnonzero(inside)


@dataclass(frozen=True, slots=True, kw_only=True)
class FilmGeometry:
    """Frozen geometry and boundary pressures of one fluid film.

    Parameters
    ----------
    radius : float
        Journal radius R, m.
    length : float
        Axial length L of the film, m.
    clearance : float
        Nominal radial clearance c, m (> 0); the eccentricity ratio is |e| / c.
    clearance_field : ndarray of shape (n_theta, n_z), optional
        Local radial clearance at the cell centres, m (> 0), replacing ``clearance``
        in the film thickness (thermally grown clearances that vary around and
        along); its shape must match the grid of the solve. Face values are the
        means of the adjacent cells (the end faces take the end cells' values).
    grooves : tuple of Groove
        Regions held at a pressure; they must not share cells.
    ambient_pressure : float
        Pressure at both film ends z = 0 and z = L, Pa.
    ambient_pressure_start, ambient_pressure_end : float, optional
        Override the end pressure at z = 0, z = L.
    cavitation_pressure : float
        Pressure of the cavitated film, Pa; the boundary and groove pressures must
        not be below it.

    Notes
    -----
    A film fed at a central supply plane is solved as one domain with a
    full-circumference :class:`Groove` at ``z = L / 2``; with ``n_z`` even the plane
    lies on a face and the two cells beside it are held at supply pressure, so the
    plane has the width of two cells.
    """

    radius: float
    length: float
    clearance: float
    clearance_field: np.ndarray | None = None
    grooves: tuple[Groove, ...] = ()
    ambient_pressure: float = 0.0
    ambient_pressure_start: float | None = None
    ambient_pressure_end: float | None = None
    cavitation_pressure: float = 0.0

    def __post_init__(self) -> None:
        for name in ("radius", "length", "clearance"):
            _require_positive(f"FilmGeometry.{name}", getattr(self, name))
        _require_finite("FilmGeometry.ambient_pressure", self.ambient_pressure)
        _require_finite("FilmGeometry.cavitation_pressure", self.cavitation_pressure)
        for end in ("start", "end"):
            value = getattr(self, f"ambient_pressure_{end}")
            if value is not None:
                _require_finite(f"FilmGeometry.ambient_pressure_{end}", value)
        grooves = tuple(self.grooves)
        for i, groove in enumerate(grooves):
            self._check_groove(i, groove)
        object.__setattr__(self, "grooves", grooves)
        for end, value in zip(("start", "end"), self.end_pressures, strict=True):
            if value < self.cavitation_pressure:
                raise ValueError(
                    f"FilmGeometry: the end pressure at the {end} ({value:g} Pa) is below "
                    f"cavitation_pressure ({self.cavitation_pressure:g} Pa)"
                )
        if self.clearance_field is not None:
            field = np.array(self.clearance_field, dtype=float)
            if field.ndim != 2 or field.size == 0:
                raise ValueError(
                    f"FilmGeometry.clearance_field must be a 2-D (n_theta, n_z) array, "
                    f"got shape {field.shape}"
                )
            if not np.all(np.isfinite(field)) or np.any(field <= 0):
                raise ValueError("FilmGeometry.clearance_field must be finite and > 0 everywhere")
            field.setflags(write=False)
            object.__setattr__(self, "clearance_field", field)

    def _check_groove(self, i: int, groove: Groove) -> None:
        if not isinstance(groove, Groove):
            raise ValueError(f"FilmGeometry.grooves[{i}] must be a Groove, got {groove!r}")
        if groove.z_start < 0 or groove.z_end > self.length * (1 + _SLACK):
            raise ValueError(
                f"FilmGeometry.grooves[{i}]: z range [{groove.z_start:g}, {groove.z_end:g}] m "
                f"lies outside the film [0, {self.length:g}] m"
            )
        if groove.pressure < self.cavitation_pressure:
            raise ValueError(
                f"FilmGeometry.grooves[{i}].pressure ({groove.pressure:g} Pa) is below "
                f"cavitation_pressure ({self.cavitation_pressure:g} Pa)"
            )

    @property
    def diameter(self) -> float:
        """Journal diameter D = 2 R, m."""
        return 2.0 * self.radius

    @property
    def end_pressures(self) -> tuple[float, float]:
        """Pressures at z = 0 and z = L, Pa."""
        start = self.ambient_pressure_start
        end = self.ambient_pressure_end
        return (
            self.ambient_pressure if start is None else start,
            self.ambient_pressure if end is None else end,
        )

    def clearance_cells(self, grid: FilmGrid) -> np.ndarray:
        """Radial clearance at the cell centres, shape (n_theta, n_z), m."""
        if self.clearance_field is None:
            return np.full(grid.shape, self.clearance)
        if self.clearance_field.shape != grid.shape:
            raise ValueError(
                f"FilmGeometry.clearance_field has shape {self.clearance_field.shape}, "
                f"but the grid is {grid.shape}"
            )
        return np.array(self.clearance_field)

    def min_clearance(self, grid: FilmGrid) -> float:
        """Smallest radial clearance on the grid, m."""
        return float(self.clearance_cells(grid).min())


def groove_map(geometry: FilmGeometry, grid: FilmGrid) -> np.ndarray:
    """Which groove holds each cell.

    Returns
    -------
    ndarray of int, shape (n_theta, n_z)
        Index into ``geometry.grooves``, or -1 for a film cell.

    Raises
    ------
    ValueError
        If two grooves cover the same cell.
    """
    return _groove_map(geometry.grooves, geometry.length, grid).copy()


@lru_cache(maxsize=64)
def _groove_map(grooves: tuple[Groove, ...], length: float, grid: FilmGrid) -> np.ndarray:
    """:func:`groove_map` of frozen inputs, kept: every film solve of a search asks for it."""
    owner = np.full(grid.shape, -1, dtype=np.int64)
    for i, groove in enumerate(grooves):
        jj = groove.theta_cells(grid)
        kk = groove.z_cells(grid, length)
        block = owner[np.ix_(jj, kk)]
        if np.any(block >= 0):
            other = int(block[block >= 0][0])
            raise ValueError(
                f"FilmGeometry.grooves[{other}] and grooves[{i}] cover the same cells of the "
                f"{grid.n_theta} x {grid.n_z} grid"
            )
        owner[np.ix_(jj, kk)] = i
    owner.setflags(write=False)
    return owner
