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
from turborotor.model.ramp import TransientMode, TransientRamp
from turborotor.units import rad_s_to_hz

__all__ = [
    "AnalysisSettings",
    "BalanceSettings",
    "CalibrationParameter",
    "CalibrationQuantity",
    "CalibrationSettings",
    "CampbellSettings",
    "FilmForces",
    "FreeFreeSettings",
    "TransientMethod",
    "TransientSettings",
    "TransientStart",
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
    transient: TransientSettings | None = None

    @property
    def requested(self) -> tuple[str, ...]:
        """Names of the analyses asked for, in the order ``run`` performs them."""
        order = ("free_free", "calibration", "campbell", "unbalance", "balance", "transient")
        return tuple(name for name in order if getattr(self, name) is not None)


class TransientMethod(enum.Enum):
    """Time integrator of the nonlinear transient."""

    #: linearly implicit Rosenbrock-W ROS34PW2 (stiff films)
    ROSENBROCK = "rosenbrock"
    #: explicit Dormand-Prince 5(4)
    DOPRI5 = "dopri5"


class FilmForces(enum.Enum):
    """Film force model of the transient (the tiers of ``turborotor.nonlinear.films``)."""

    #: short-bearing (Ocvirk) pi-film closed form
    SHORT = "short"
    #: precomputed finite-length Reynolds force tables
    TABLE = "table"
    #: the full Reynolds film at every evaluation
    REYNOLDS = "reynolds"


class TransientStart(enum.Enum):
    """Initial state of each speed of a stepped run-up."""

    #: from its own static equilibrium: the speeds are independent (and run in parallel)
    EQUILIBRIUM = "equilibrium"
    #: from the end state of the speed before (the first from its equilibrium)
    PREVIOUS = "previous"


#: a shaft frequency must be resolved by more than this many samples per revolution
MIN_SAMPLES_PER_REVOLUTION = 2.5


@dataclass(frozen=True, slots=True, kw_only=True)
class TransientSettings:
    """The nonlinear transient: a run-up in constant-speed steps, or a ramp (spec page 04).

    Parameters
    ----------
    speeds : ndarray
        Shaft speeds, rad/s, strictly increasing and positive; with a ``ramp``, its
        start and end speeds (given or not).
    duration : float
        Time integrated at each speed, s; with a ``ramp``, its duration.
    sample_rate : float
        Output samples per second, Hz; more than 2.5 samples per revolution of the
        top speed (the source's 0.1 ms at 240 krpm is 2.5, barely above Nyquist).
    window : float
        The last part of each history kept for the spectra, s (at most ``duration``);
        with a ``ramp``, the length of the spectrogram's windows.
    method : TransientMethod
    rtol, atol : float
        Relative tolerance and absolute tolerance of the displacements, m (the
        velocities get ``atol`` times the shaft speed). The defaults, 3e-5 and
        2.5e-10 m (about 3e-5 of a 7.5 um clearance), change the total motion of
        Case B (the held films of the tests) by at most 9e-5 at 60 krpm and 3.5e-5 at
        240 krpm when halved (SSV amplitude at 60 krpm: 1.3e-4), by 2.3e-4 and 7e-5
        against a tenth of them (tests/nonlinear/test_runup_accuracy.py). With the
        THD's films the weakest component, the 0.74 um SSV at 30 krpm, moves by 3e-3
        when halved (5e-3 from a sixth of them).
    forces : FilmForces
    start : TransientStart
    output_stations : tuple of StationRef
        Stations whose histories are kept (the film stations are always kept).
    reduction_modes : int, optional
        Fixed-interface modes kept per body and plane (``None``: the reduction's
        defaults).
    reduction_rotations : bool
        Keep the rotations of the reduction's boundary stations physical; False
        (the default): only their translations, which the films and outputs act on
        (:func:`~turborotor.rotor.reduction.craig_bampton.craig_bampton`).
    gravity : float
        Along -y, m/s^2.
    rub_fraction : float
        A film rubs where its minimum thickness falls below this fraction of its
        clearance.
    allowed_amplitude : float, optional
        Allowed total motion, 0-pk, m.
    allowed_station : StationRef, optional
        Where the allowed amplitude applies.
    workers : int
        Threads for independent speeds; 0 picks ``min(cores, speeds)``. It does
        not change the results.
    ramp : TransientRamp, optional
        A continuous run-up at constant acceleration instead of speed steps.
    """

    speeds: np.ndarray | None = None
    duration: float = 0.5
    sample_rate: float = 20480.0
    window: float = 0.2
    method: TransientMethod = TransientMethod.ROSENBROCK
    rtol: float = 3e-5
    atol: float = 2.5e-10
    forces: FilmForces = FilmForces.SHORT
    start: TransientStart = TransientStart.EQUILIBRIUM
    output_stations: tuple[StationRef, ...] = ()
    reduction_modes: int | None = None
    reduction_rotations: bool = False
    gravity: float = 9.80665
    rub_fraction: float = 0.05
    allowed_amplitude: float | None = None
    allowed_station: StationRef | None = None
    workers: int = 0
    ramp: TransientRamp | None = None

    def __post_init__(self) -> None:
        self._follow_ramp()
        speeds = _speed_array("transient speeds", self.speeds)
        if speeds[0] <= 0:
            raise ValueError("transient speeds must be positive")
        object.__setattr__(self, "speeds", speeds)
        object.__setattr__(self, "output_stations", tuple(self.output_stations))
        for name in ("duration", "sample_rate", "window", "atol"):
            require_positive(f"transient {name}", getattr(self, name))
        if self.window > self.duration:
            raise ValueError(
                f"transient window ({self.window:g} s) must not exceed the duration "
                f"({self.duration:g} s)"
            )
        if self.samples_kept < 64:
            raise ValueError(
                f"transient window keeps {self.samples_kept} samples; the spectra need at least 64"
            )
        if not 0 < self.rtol < 1:
            raise ValueError(f"transient rtol must lie in (0, 1), got {self.rtol!r}")
        if not 0 < self.rub_fraction < 1:
            raise ValueError(f"transient rub_fraction must lie in (0, 1), got {self.rub_fraction}")
        if self.sample_rate <= self.min_sample_rate:
            raise ValueError(self.sample_rate_problem)
        for name, kind in (("method", TransientMethod), ("forces", FilmForces),
                           ("start", TransientStart)):  # fmt: skip
            if not isinstance(getattr(self, name), kind):
                raise TypeError(f"transient {name} must be a {kind.__name__}")
        if self.reduction_modes is not None and (
            isinstance(self.reduction_modes, bool)
            or not isinstance(self.reduction_modes, int)
            or self.reduction_modes < 0
        ):
            raise ValueError("transient reduction_modes must be an integer >= 0")
        if not isinstance(self.reduction_rotations, bool):
            raise TypeError("transient reduction_rotations must be a bool")
        if not (math.isfinite(self.gravity) and self.gravity >= 0):
            raise ValueError(f"transient gravity must be finite and >= 0, got {self.gravity!r}")
        if self.allowed_amplitude is not None:
            require_positive("transient allowed_amplitude", self.allowed_amplitude)
        if isinstance(self.workers, bool) or not isinstance(self.workers, int) or self.workers < 0:
            raise ValueError(f"transient workers must be an integer >= 0, got {self.workers!r}")

    def _follow_ramp(self) -> None:
        """Speeds and duration of a ramp; refuse a stepped run-up without speeds."""
        if self.ramp is None:
            if self.speeds is None:
                raise ValueError("transient speeds are required for a stepped run-up")
            return
        if not isinstance(self.ramp, TransientRamp):
            raise TypeError("transient ramp must be a TransientRamp")
        object.__setattr__(self, "speeds", [self.ramp.start_speed, self.ramp.end_speed])
        object.__setattr__(self, "duration", self.ramp.duration)

    @property
    def mode(self) -> TransientMode:
        """Stepped or continuous (a ramp)."""
        return TransientMode.STEPPED if self.ramp is None else TransientMode.CONTINUOUS

    @property
    def min_sample_rate(self) -> float:
        """2.5 samples per revolution of the top speed, Hz."""
        return MIN_SAMPLES_PER_REVOLUTION * float(rad_s_to_hz(self.speeds[-1]))

    @property
    def sample_rate_problem(self) -> str:
        """Why ``sample_rate`` is too low (the message of the refusal)."""
        top = float(rad_s_to_hz(self.speeds[-1]))
        return (
            f"sample rate {self.sample_rate:g} Hz must exceed 2.5 x the top shaft frequency "
            f"({top:.6g} Hz): more than {self.min_sample_rate:.6g} Hz"
        )

    @property
    def samples_kept(self) -> int:
        """Samples of the retained window."""
        return round(self.window * self.sample_rate)
