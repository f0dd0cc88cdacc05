"""Structural inputs: shaft elements, disks, imbalances and elastic bodies (rotor, ring).

Stations are the nodes of a body's element chain, numbered from 0 at the left end
(the compressor end of a turbocharger rotor) to ``len(elements)`` at the right end.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from turborotor.model._validate import require_nonnegative, require_positive
from turborotor.model.materials import Material

__all__ = ["Body", "Disk", "Imbalance", "ShaftElement"]


@dataclass(frozen=True, slots=True, kw_only=True)
class ShaftElement:
    """A hollow circular beam element between two stations.

    Parameters
    ----------
    length, outer_diameter, inner_diameter : float
        Geometry, m (``inner_diameter = 0`` for a solid section).
    material : Material
        Elastic constants and density.
    density : float, optional
        Overrides the material density (kg/m^3), e.g. a wheel hub modelled as a
        low-density element that adds stiffness but (almost) no mass.
    stiffness_factor : float
        Multiplies E and G of this element (1 = the material's); used by the
        calibration to a test and for hubs of uncertain stiffness.
    group : str
        A label shared by elements that a calibration tunes together.
    """

    length: float
    outer_diameter: float
    inner_diameter: float = 0.0
    material: Material
    density: float | None = None
    stiffness_factor: float = 1.0
    group: str = ""

    def __post_init__(self) -> None:
        require_positive("element length", self.length)
        require_positive("element outer_diameter", self.outer_diameter)
        require_nonnegative("element inner_diameter", self.inner_diameter)
        if self.inner_diameter >= self.outer_diameter:
            raise ValueError(
                f"element inner_diameter ({self.inner_diameter:g} m) must be smaller than "
                f"outer_diameter ({self.outer_diameter:g} m)"
            )
        if self.density is not None:
            require_nonnegative("element density", self.density)
        require_positive("element stiffness_factor", self.stiffness_factor)

    @property
    def rho(self) -> float:
        """Density used for the mass matrices, kg/m^3."""
        return self.material.density if self.density is None else self.density

    @property
    def E(self) -> float:
        """Young's modulus used for the stiffness matrix, Pa."""
        return self.material.young_modulus * self.stiffness_factor

    @property
    def G(self) -> float:
        """Shear modulus used for the stiffness matrix, Pa."""
        return self.material.G * self.stiffness_factor

    @property
    def area(self) -> float:
        """Cross-section area, m^2."""
        return np.pi / 4.0 * (self.outer_diameter**2 - self.inner_diameter**2)

    @property
    def second_moment(self) -> float:
        """Second moment of area I about a diameter, m^4."""
        return np.pi / 64.0 * (self.outer_diameter**4 - self.inner_diameter**4)

    @property
    def mass(self) -> float:
        """Element mass, kg."""
        return self.rho * self.area * self.length


@dataclass(frozen=True, slots=True, kw_only=True)
class Disk:
    """A rigid disk (wheel) or point mass lumped at a station.

    Parameters
    ----------
    station : int
        Station of the body it sits on.
    mass : float
        kg.
    polar_inertia, transverse_inertia : float
        I_p and I_t about the disk's centre, kg m^2 (zero for a point mass).
    name : str
        Label for plots and results.
    """

    station: int
    mass: float
    polar_inertia: float = 0.0
    transverse_inertia: float = 0.0
    name: str = ""

    def __post_init__(self) -> None:
        if not isinstance(self.station, int) or self.station < 0:
            raise ValueError(f"disk {self.name!r}: station must be a non-negative integer")
        require_nonnegative(f"disk {self.name!r}: mass", self.mass)
        require_nonnegative(f"disk {self.name!r}: polar_inertia", self.polar_inertia)
        require_nonnegative(f"disk {self.name!r}: transverse_inertia", self.transverse_inertia)


@dataclass(frozen=True, slots=True, kw_only=True)
class Imbalance:
    """A rotating imbalance ``m e`` at a rotor station.

    The force is ``m e Omega^2 [cos(Omega t + phase), sin(Omega t + phase)]`` in
    (x, y), rotating with the shaft (positive about +z, from x to y).

    Parameters
    ----------
    station : int
        Rotor station.
    amount : float
        m e, kg m.
    phase : float
        rad, measured from +x (the horizontal plane) in the direction of rotation.
    """

    station: int
    amount: float
    phase: float = 0.0
    name: str = ""

    def __post_init__(self) -> None:
        if not isinstance(self.station, int) or self.station < 0:
            raise ValueError("imbalance station must be a non-negative integer")
        require_nonnegative("imbalance amount", self.amount)


@dataclass(frozen=True, slots=True, kw_only=True)
class Body:
    """An elastic body: a chain of shaft elements with lumped disks.

    Parameters
    ----------
    name : str
        ``"rotor"`` or ``"ring"`` (or any label).
    elements : tuple of ShaftElement
        From station 0 (left, compressor end) to the right.
    disks : tuple of Disk
        Wheels, collars and point masses at stations.
    z0 : float
        Axial position of station 0 in the machine frame, m (places the ring
        relative to the rotor in drawings).
    station_names : tuple of (str, int)
        Names of stations, e.g. ``(("CB", 25), ("TB", 37))``, as the model file
        declares them; results carry them as the coordinate ``station_name``.
    """

    name: str
    elements: tuple[ShaftElement, ...]
    disks: tuple[Disk, ...] = ()
    z0: float = 0.0
    station_names: tuple[tuple[str, int], ...] = ()
    _positions: np.ndarray = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        if len(self.elements) == 0:
            raise ValueError(f"body {self.name!r} has no elements")
        object.__setattr__(self, "elements", tuple(self.elements))
        object.__setattr__(self, "disks", tuple(self.disks))
        for disk in self.disks:
            if disk.station > len(self.elements):
                raise ValueError(
                    f"body {self.name!r}: disk {disk.name!r} at station {disk.station} is out "
                    f"of range (stations 0 to {len(self.elements)})"
                )
        object.__setattr__(self, "station_names", tuple(map(tuple, self.station_names)))
        for label, station in self.station_names:
            self.check_station(station, f"station name {label!r}")
        lengths = np.array([e.length for e in self.elements])
        positions = self.z0 + np.concatenate(([0.0], np.cumsum(lengths)))
        positions.setflags(write=False)
        object.__setattr__(self, "_positions", positions)

    @property
    def n_stations(self) -> int:
        """Number of stations (nodes), ``len(elements) + 1``."""
        return len(self.elements) + 1

    @property
    def positions(self) -> np.ndarray:
        """Axial position of each station, m, shape (n_stations,)."""
        return self._positions

    @property
    def station_labels(self) -> np.ndarray:
        """The name of each station, ``""`` where it has none (several joined by
        ``"/"``), shape (n_stations,)."""
        labels = [""] * self.n_stations
        for label, station in self.station_names:
            labels[station] = f"{labels[station]}/{label}" if labels[station] else label
        return np.array(labels, dtype=str)

    @property
    def length(self) -> float:
        """Overall length, m."""
        return float(self._positions[-1] - self._positions[0])

    @property
    def mass(self) -> float:
        """Total mass of elements and disks, kg."""
        return sum(e.mass for e in self.elements) + sum(d.mass for d in self.disks)

    @property
    def center_of_mass(self) -> float:
        """Axial position of the centre of mass, m (machine frame)."""
        z = self._positions
        moment = sum(e.mass * 0.5 * (z[i] + z[i + 1]) for i, e in enumerate(self.elements))
        moment += sum(d.mass * z[d.station] for d in self.disks)
        return moment / self.mass

    def check_station(self, station: int, what: str) -> None:
        """Raise ``ValueError`` naming ``what`` if ``station`` is not on this body."""
        if not isinstance(station, int) or not 0 <= station < self.n_stations:
            raise ValueError(
                f"{what}: station {station!r} is out of range for body {self.name!r} "
                f"(stations 0 to {self.n_stations - 1})"
            )
