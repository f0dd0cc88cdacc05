"""Inputs of the (semi) floating ring bearing system and its operating conditions.

The geometry follows spec page 02: one ring carries a turbine-side (TB) and a
compressor-side (CB) radial bearing joined by the ring's main body (MB); each
bearing has an inner film (shaft to ring bore, fed through four axial grooves)
and an outer film (ring outside to casing bore, fed by a half-moon casing
groove); the ring's end faces carry tapered-land thrust pads.

Axial layout used by the thermal model (machine frame, z from the CB end face of
the ring towards the TB end face)::

    z = 0                                                        z = L_ring
    | CB inner film |          bore of the main body          | TB inner film |
    | CB outer film  |       outside of the main body    |   TB outer film    |

Both films of a bearing start at the ring's end face and extend inwards by
their lengths; what lies between is the main body, bathed in supply oil.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

import numpy as np

from turborotor.model._validate import (
    require_increasing,
    require_nonnegative,
    require_positive,
)
from turborotor.model.lubricant import Lubricant
from turborotor.model.materials import Material
from turborotor.model.thd_settings import THDSettings

__all__ = [
    "BearingGeometry",
    "BearingModel",
    "BearingSystem",
    "OperatingConditions",
    "RingKind",
    "RingSupport",
    "ThrustGeometry",
]


class RingKind(enum.Enum):
    """Whether the ring is pinned (SFRB) or free to spin (FRB)."""

    SEMI_FLOATING = "semi_floating"
    FLOATING = "floating"


class RingSupport(enum.Enum):
    """How the static position of a pinned ring is fixed (spec page 02).

    A pinned ring's outer film is a pure squeeze film with no static load capacity,
    so the ring's position is a modelling choice, never a solver accident.
    ``EQUIVALENT_SPIN`` gives the outer film a small spin ratio that stands for the
    pin's restraint (the source uses 0.01); ``ECCENTRICITY`` fixes the ring's
    eccentricity ratio and direction as inputs.
    """

    EQUIVALENT_SPIN = "equivalent_spin"
    ECCENTRICITY = "eccentricity"


@dataclass(frozen=True, slots=True, kw_only=True)
class BearingGeometry:
    """One radial bearing (TB or CB) of the ring.

    Parameters
    ----------
    name : str
        ``"TB"`` or ``"CB"``.
    inner_length, outer_length : float
        Axial lengths of the inner and outer films, m.
    specific_load : float
        Static radial load per projected inner-film area, W / (L_i D_S), Pa.
    inner_grooves : int
        Number of equally spaced axial grooves in the ring bore.
    inner_groove_width : float
        Angular width of each bore groove, rad.
    inner_groove_offset : float
        Angle of the first groove's centre from +x, rad.
    outer_groove_extent, outer_groove_center : float
        The half-moon casing groove: angular extent and centre, rad.
    inner_groove_length, outer_groove_length : float
        Axial extent of the bore grooves and of the casing groove as a fraction of
        their film's length, centred on the film (0 < f <= 1). Not published for
        Case A: the defaults (0.75 and 0.5) are assumptions. A groove shorter than
        its film leaves lands at both ends, so that the supply does not discharge
        straight into the ambient end planes.
    shaft_temperature : float or None
        Shaft surface temperature, degC; ``None`` uses the empirical relation
        T_S = T_SUP + theta_S (T_turbine - T_SUP) with ``shaft_theta``.
    shaft_theta : float
        theta_S of the empirical relation (0.16 TB, 0.13 CB in Case A).
    """

    name: str
    inner_length: float
    outer_length: float
    specific_load: float
    inner_grooves: int = 4
    inner_groove_width: float = math.radians(20.0)
    inner_groove_offset: float = math.radians(45.0)
    outer_groove_extent: float = math.radians(140.0)
    outer_groove_center: float = math.radians(270.0)
    inner_groove_length: float = 0.75
    outer_groove_length: float = 0.5
    shaft_temperature: float | None = None
    shaft_theta: float = 0.0

    def __post_init__(self) -> None:
        require_positive(f"bearing {self.name}: inner_length", self.inner_length)
        require_positive(f"bearing {self.name}: outer_length", self.outer_length)
        require_nonnegative(f"bearing {self.name}: specific_load", self.specific_load)
        if self.inner_grooves < 0:
            raise ValueError(f"bearing {self.name}: inner_grooves must be >= 0")
        if (
            self.inner_grooves
            and not 0 < self.inner_groove_width * self.inner_grooves < 2 * math.pi
        ):
            raise ValueError(f"bearing {self.name}: inner grooves cover more than the bore")
        if not 0 <= self.outer_groove_extent < 2 * math.pi:
            raise ValueError(f"bearing {self.name}: outer_groove_extent must lie in [0, 360) deg")
        for attr in ("inner_groove_length", "outer_groove_length"):
            value = getattr(self, attr)
            if not (isinstance(value, int | float) and 0 < value <= 1):
                raise ValueError(
                    f"bearing {self.name}: {attr} is a fraction of the film length and must "
                    f"lie in (0, 1], got {value!r}"
                )
        if self.shaft_temperature is None and self.shaft_theta <= 0:
            raise ValueError(
                f"bearing {self.name}: give shaft_temperature or a positive shaft_theta"
            )


@dataclass(frozen=True, slots=True, kw_only=True)
class ThrustGeometry:
    """Tapered-land thrust pads on each ring face (spec 02, data of page 05).

    The pads span the ring face from the bore to the outside radius. ``taper_height``
    (delta) is the input; the circumferential taper angle follows as
    alpha = delta / (R_m beta_T).
    """

    n_pads: int = 4
    pad_arc: float = math.radians(70.0)
    taper_fraction: float = 0.78
    taper_height: float = 40e-6
    carry_over: float = 0.8

    def __post_init__(self) -> None:
        if self.n_pads < 1:
            raise ValueError("thrust: n_pads must be >= 1")
        if not 0 < self.n_pads * self.pad_arc <= 2 * math.pi:
            raise ValueError("thrust: pads overlap (n_pads * pad_arc > 360 deg)")
        if not 0 < self.taper_fraction <= 1:
            raise ValueError("thrust: taper_fraction must lie in (0, 1]")
        require_nonnegative("thrust: taper_height", self.taper_height)
        if not 0 <= self.carry_over < 1:
            raise ValueError("thrust: carry_over must lie in [0, 1)")


@dataclass(frozen=True, slots=True, kw_only=True)
class BearingSystem:
    """The ring, its two radial bearings, thrust faces and the adjoining parts.

    Parameters
    ----------
    shaft_diameter, ring_bore, ring_outer_diameter, casing_bore : float
        Diameters at the reference temperature, m; the cold radial clearances
        are ``(ring_bore - shaft_diameter) / 2`` and ``(casing_bore - ring_outer_diameter) / 2``.
    ring_length : float
        Axial length of the ring between its thrust faces, m.
    bearings : tuple of BearingGeometry
        ``(TB, CB)``.
    shaft, ring, casing : Material
        With conductivity, expansion and specific heat.
    thrust : ThrustGeometry
    ring_kind : RingKind
    ring_support : RingSupport
    ring_spin_ratio : float
        Equivalent spin ratio Omega_R/Omega_S for ``RingSupport.EQUIVALENT_SPIN``.
    ring_eccentricity_ratio, ring_attitude : float
        For ``RingSupport.ECCENTRICITY``: eps_R and the angle of the ring centre
        from +x, rad.
    main_body_htc : float
        Convection coefficient H_MB from the main body to the supply oil, W/(m^2 K).
    reference_temperature : float
        Temperature of the cold dimensions, degC.
    """

    shaft_diameter: float
    ring_bore: float
    ring_outer_diameter: float
    casing_bore: float
    ring_length: float
    bearings: tuple[BearingGeometry, ...]
    shaft: Material
    ring: Material
    casing: Material
    thrust: ThrustGeometry = ThrustGeometry()
    ring_kind: RingKind = RingKind.SEMI_FLOATING
    ring_support: RingSupport = RingSupport.EQUIVALENT_SPIN
    ring_spin_ratio: float = 0.01
    ring_eccentricity_ratio: float = 0.0
    ring_attitude: float = -math.pi / 2
    main_body_htc: float = 2000.0
    reference_temperature: float = 20.0

    def __post_init__(self) -> None:
        for name in (
            "shaft_diameter",
            "ring_bore",
            "ring_outer_diameter",
            "casing_bore",
            "ring_length",
        ):
            require_positive(name, getattr(self, name))
        if self.inner_clearance <= 0:
            raise ValueError(
                f"ring_bore ({self.ring_bore:g} m) must exceed shaft_diameter "
                f"({self.shaft_diameter:g} m): the inner clearance is not positive"
            )
        if self.outer_clearance <= 0:
            raise ValueError(
                f"casing_bore ({self.casing_bore:g} m) must exceed ring_outer_diameter "
                f"({self.ring_outer_diameter:g} m): the outer clearance is not positive"
            )
        object.__setattr__(self, "bearings", tuple(self.bearings))
        names = [b.name for b in self.bearings]
        if len(set(names)) != len(names) or not names:
            raise ValueError(f"bearings must have distinct names, got {names}")
        for attr in ("inner_length", "outer_length"):
            total = sum(getattr(b, attr) for b in self.bearings)
            if total > self.ring_length:
                raise ValueError(
                    f"the {attr.replace('_', ' ')}s of the bearings add up to {total:g} m, more "
                    f"than ring_length {self.ring_length:g} m: the films would overlap"
                )
        for mat, what in ((self.shaft, "shaft"), (self.ring, "ring"), (self.casing, "casing")):
            for prop in ("conductivity", "expansion", "specific_heat"):
                if getattr(mat, prop) is None:
                    raise ValueError(f"{what} material {mat.name!r} needs a {prop}")
        if not 0 <= self.ring_eccentricity_ratio < 1:
            raise ValueError("ring_eccentricity_ratio must lie in [0, 1)")
        require_nonnegative("ring_spin_ratio", self.ring_spin_ratio)
        require_nonnegative("main_body_htc", self.main_body_htc)

    @property
    def inner_clearance(self) -> float:
        """Cold inner radial clearance c_i, m."""
        return 0.5 * (self.ring_bore - self.shaft_diameter)

    @property
    def outer_clearance(self) -> float:
        """Cold outer radial clearance c_o, m."""
        return 0.5 * (self.casing_bore - self.ring_outer_diameter)

    def bearing(self, name: str) -> BearingGeometry:
        """The bearing called ``name``."""
        for b in self.bearings:
            if b.name == name:
                return b
        raise KeyError(f"no bearing {name!r}; have {[b.name for b in self.bearings]}")


@dataclass(frozen=True, slots=True, kw_only=True)
class OperatingConditions:
    """Supply, temperatures and loads that do not depend on the bearing design.

    Parameters
    ----------
    supply_pressure : float
        Oil supply pressure above ambient, Pa.
    supply_temperature, casing_temperature : float
        degC.
    turbine_temperature : float
        For the empirical shaft temperature relation, degC.
    thrust_specific_load : float
        Thrust load per total pad area at ``thrust_reference_speed``, Pa; the load
        scales with speed to the power ``thrust_exponent``.
    thrust_reference_speed : float
        rad/s.
    ambient_pressure : float
        Pressure at the film exits (gauge), Pa.
    """

    supply_pressure: float
    supply_temperature: float
    casing_temperature: float
    turbine_temperature: float = 700.0
    thrust_specific_load: float = 0.0
    thrust_reference_speed: float = 1.0
    thrust_exponent: float = 2.0
    ambient_pressure: float = 0.0

    def __post_init__(self) -> None:
        require_nonnegative("supply_pressure", self.supply_pressure)
        require_nonnegative("thrust_specific_load", self.thrust_specific_load)
        require_positive("thrust_reference_speed", self.thrust_reference_speed)

    def shaft_temperature(self, bearing: BearingGeometry) -> float:
        """Shaft surface temperature at ``bearing``, degC (input or empirical relation)."""
        if bearing.shaft_temperature is not None:
            return bearing.shaft_temperature
        t_sup = self.supply_temperature
        return t_sup + bearing.shaft_theta * (self.turbine_temperature - t_sup)


@dataclass(frozen=True, slots=True, kw_only=True)
class BearingModel:
    """Everything the THD analysis of a model file needs.

    Parameters
    ----------
    system : BearingSystem
    lubricant : Lubricant
    conditions : OperatingConditions
    speeds : ndarray
        Shaft speeds of the THD sweep, rad/s, increasing.
    settings : THDSettings or None
        Grids and tolerances; ``None`` takes the defaults.
    """

    system: BearingSystem
    lubricant: Lubricant
    conditions: OperatingConditions
    speeds: np.ndarray
    settings: THDSettings | None = None

    def __post_init__(self) -> None:
        speeds = np.atleast_1d(np.asarray(self.speeds, dtype=float))
        require_increasing("bearing speeds", speeds)
        if speeds[0] <= 0:
            raise ValueError("bearing speeds must be positive")
        speeds.setflags(write=False)
        object.__setattr__(self, "speeds", speeds)
