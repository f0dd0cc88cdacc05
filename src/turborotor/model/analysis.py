"""What a model file asks to be computed: the analysis settings, SI units.

Each analysis has its own frozen settings object; :class:`AnalysisSettings`
gathers them, with ``None`` for an analysis the model does not ask for. Speeds
are shaft speeds in rad/s, frequencies in Hz, amplitudes 0-peak in m.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

import numpy as np

from turborotor.model._validate import require_increasing, require_positive
from turborotor.model.connections import StationRef

__all__ = [
    "AnalysisSettings",
    "BalanceSettings",
    "CalibrationParameter",
    "CalibrationQuantity",
    "CalibrationSettings",
    "CampbellSettings",
    "FreeFreeSettings",
    "UnbalanceSettings",
]


def _speed_array(name: str, speeds) -> np.ndarray:
    """A read-only, strictly increasing, non-negative array of speeds (rad/s)."""
    speeds = np.atleast_1d(np.asarray(speeds, dtype=float))
    require_increasing(name, speeds)
    if speeds[0] < 0 or not np.all(np.isfinite(speeds)):
        raise ValueError(f"{name} must be finite and non-negative")
    speeds.setflags(write=False)
    return speeds


def _require_count(name: str, value: int) -> None:
    if not isinstance(value, int) or isinstance(value, bool) or value < 1:
        raise ValueError(f"{name} must be a positive integer, got {value!r}")


@dataclass(frozen=True, slots=True, kw_only=True)
class FreeFreeSettings:
    """Free-free modes of one body alone (no bearings).

    Parameters
    ----------
    n_modes : int
        Number of elastic modes (rigid-body modes excluded).
    body : str
        Name of the body, normally the rotor.
    """

    n_modes: int = 4
    body: str = "rotor"

    def __post_init__(self) -> None:
        _require_count("free_free n_modes", self.n_modes)


@dataclass(frozen=True, slots=True, kw_only=True)
class CampbellSettings:
    """Damped eigenvalues versus speed.

    Parameters
    ----------
    speeds : ndarray
        Shaft speeds, rad/s, strictly increasing.
    n_modes : int
        Modes kept at each speed (lowest damped natural frequencies).
    mode_shape_speed : float, optional
        Speed of the mode-shape figure, rad/s; ``None`` picks the middle speed.
    """

    speeds: np.ndarray
    n_modes: int = 12
    mode_shape_speed: float | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "speeds", _speed_array("campbell speeds", self.speeds))
        _require_count("campbell n_modes", self.n_modes)
        if self.mode_shape_speed is not None and not (
            math.isfinite(self.mode_shape_speed) and self.mode_shape_speed >= 0
        ):
            raise ValueError("campbell mode_shape_speed must be finite and non-negative")

    @property
    def shape_speed(self) -> float:
        """The mode-shape speed, rad/s (the middle of ``speeds`` unless given)."""
        if self.mode_shape_speed is not None:
            return float(self.mode_shape_speed)
        return float(self.speeds[self.speeds.size // 2])


@dataclass(frozen=True, slots=True, kw_only=True)
class UnbalanceSettings:
    """Synchronous response to the model's imbalances.

    Parameters
    ----------
    speeds : ndarray
        Shaft speeds, rad/s, strictly increasing.
    output_stations : tuple of StationRef
        Stations reported in tables and figures; empty means every rotor station.
    allowed_amplitude : float, optional
        Allowed 0-peak amplitude, m.
    allowed_station : StationRef, optional
        Where the allowed amplitude applies.
    deflected_shape_speeds : tuple of float
        Speeds of the deflected-shape figure, rad/s.
    """

    speeds: np.ndarray
    output_stations: tuple[StationRef, ...] = ()
    allowed_amplitude: float | None = None
    allowed_station: StationRef | None = None
    deflected_shape_speeds: tuple[float, ...] = ()

    def __post_init__(self) -> None:
        object.__setattr__(self, "speeds", _speed_array("unbalance speeds", self.speeds))
        object.__setattr__(self, "output_stations", tuple(self.output_stations))
        shapes = tuple(float(s) for s in self.deflected_shape_speeds)
        if any(not (math.isfinite(s) and s >= 0) for s in shapes):
            raise ValueError("unbalance deflected_shape_speeds must be finite and non-negative")
        object.__setattr__(self, "deflected_shape_speeds", shapes)
        if self.allowed_amplitude is not None:
            require_positive("unbalance allowed_amplitude", self.allowed_amplitude)


@dataclass(frozen=True, slots=True, kw_only=True)
class BalanceSettings:
    """ISO 1940 balance quality inputs.

    .. math::

        e_{lim} = G / \\Omega, \\qquad U_{lim} = m\\, e_{lim}, \\qquad
        U_{lim,adj} = U_{lim} \\, \\frac{L_{bearings}}{L_{wheels}}

    Parameters
    ----------
    grade : float
        Balance quality grade G, m/s (G100 is 0.1 m/s).
    speed : float
        Maximum service speed Omega, rad/s.
    bearing_span, wheel_span : float
        Distance between the bearings and between the correction planes, m.
    rotor_mass : float, optional
        m, kg; ``None`` uses the rotor's own mass.

    References
    ----------
    .. [1] ISO 1940-1:2003, Mechanical vibration -- Balance quality requirements
       for rotors in a constant (rigid) state.
    """

    grade: float
    speed: float
    bearing_span: float
    wheel_span: float
    rotor_mass: float | None = None

    def __post_init__(self) -> None:
        for name in ("grade", "speed", "bearing_span", "wheel_span"):
            require_positive(f"balance {name}", getattr(self, name))
        if self.rotor_mass is not None:
            require_positive("balance rotor_mass", self.rotor_mass)


class CalibrationQuantity(enum.Enum):
    """What a calibration parameter changes in the elements of its group."""

    #: multiplies outer and inner diameters (relative to the body given)
    DIAMETER_SCALE = "diameter_scale"
    #: sets ``stiffness_factor`` (multiplies E and G; mass unchanged)
    STIFFNESS_FACTOR = "stiffness_factor"


@dataclass(frozen=True, slots=True, kw_only=True)
class CalibrationParameter:
    """One tunable factor of an element group, with its bounds.

    Parameters
    ----------
    group : str
        The ``group`` label of the elements it acts on.
    quantity : CalibrationQuantity
        Diameter scale or stiffness factor.
    lower, upper : float
        Bounds of the factor, ``0 < lower < upper``.
    """

    group: str
    quantity: CalibrationQuantity
    lower: float
    upper: float

    def __post_init__(self) -> None:
        if not isinstance(self.group, str) or not self.group:
            raise ValueError(
                f"calibration parameter group must be a non-empty string, got {self.group!r}"
            )
        if not isinstance(self.quantity, CalibrationQuantity):
            raise ValueError(
                f"calibration parameter {self.group!r}: quantity must be a CalibrationQuantity, "
                f"got {self.quantity!r}"
            )
        for name in ("lower", "upper"):
            value = getattr(self, name)
            if not (isinstance(value, int | float) and math.isfinite(value) and value > 0):
                raise ValueError(
                    f"calibration parameter {self.group!r}: {name} must be a positive number "
                    f"(factors are positive), got {value!r}"
                )
        if not self.lower < self.upper:
            raise ValueError(
                f"calibration parameter {self.group!r}: lower ({self.lower:g}) must be smaller "
                f"than upper ({self.upper:g})"
            )


@dataclass(frozen=True, slots=True, kw_only=True)
class CalibrationSettings:
    """Tuning of section properties to measured free-free frequencies.

    Parameters
    ----------
    targets : tuple of float
        Measured free-free elastic frequencies, Hz, lowest first.
    parameters : tuple of CalibrationParameter
        The factors that may be tuned, with their bounds
        (:class:`CalibrationParameter`).
    """

    targets: tuple[float, ...]
    parameters: tuple[CalibrationParameter, ...]

    def __post_init__(self) -> None:
        targets = tuple(float(t) for t in self.targets)
        if not targets:
            raise ValueError("calibration targets must not be empty")
        for target in targets:
            require_positive("calibration target", target)
        object.__setattr__(self, "targets", targets)
        object.__setattr__(self, "parameters", tuple(self.parameters))
        if not self.parameters:
            raise ValueError("calibration parameters must not be empty")


@dataclass(frozen=True, slots=True, kw_only=True)
class AnalysisSettings:
    """The analyses a model asks for; ``None`` where it asks for none.

    Parameters
    ----------
    free_free, campbell, unbalance, balance, calibration
        The settings of each analysis.
    """

    free_free: FreeFreeSettings | None = None
    campbell: CampbellSettings | None = None
    unbalance: UnbalanceSettings | None = None
    balance: BalanceSettings | None = None
    calibration: CalibrationSettings | None = None

    @property
    def requested(self) -> tuple[str, ...]:
        """Names of the analyses asked for, in the order ``run`` performs them."""
        order = ("free_free", "calibration", "campbell", "unbalance", "balance")
        return tuple(name for name in order if getattr(self, name) is not None)
