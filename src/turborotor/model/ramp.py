"""The continuous run-up of the transient: a ramp of shaft speed at constant acceleration.

``Omega(t) = Omega_0 + alpha t`` from ``start_speed`` to ``end_speed`` (spec page 04:
"optionally as a continuous acceleration", as on a test stand). SI inside: speeds in
rad/s, the acceleration in rad/s^2, times in s.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

from turborotor.model._validate import require_positive

__all__ = ["TransientMode", "TransientRamp"]


class TransientMode(enum.Enum):
    """How the transient runs through its speeds."""

    #: constant-speed steps (one integration per speed)
    STEPPED = "stepped"
    #: one integration over a speed ramp of constant acceleration
    CONTINUOUS = "continuous"


@dataclass(frozen=True, slots=True, kw_only=True)
class TransientRamp:
    """A run-up at constant acceleration.

    Parameters
    ----------
    start_speed, end_speed : float
        Shaft speeds at the start and the end, rad/s; ``0 < start < end``.
    acceleration : float
        ``alpha``, rad/s^2, positive.
    overlap : float
        Fraction of a spectrogram window shared with the next, in [0, 1).
    chunk : float
        Time integrated between two saves to the store, s; the films' operating
        state (the THD's clearances, viscosities and held ring speed ratio) and the
        linear connections are taken at each chunk's mean speed (one chunk where it
        exceeds the ramp).
    """

    start_speed: float
    end_speed: float
    acceleration: float
    overlap: float = 0.5
    chunk: float = 0.1

    def __post_init__(self) -> None:
        for name in ("start_speed", "end_speed", "acceleration", "chunk"):
            require_positive(f"transient {name}", getattr(self, name))
        if not self.end_speed > self.start_speed:
            raise ValueError(
                f"transient end_speed ({self.end_speed:.6g} rad/s) must exceed start_speed "
                f"({self.start_speed:.6g} rad/s): a run-up accelerates"
            )
        if not (math.isfinite(self.overlap) and 0.0 <= self.overlap < 1.0):
            raise ValueError(f"transient overlap must lie in [0, 1), got {self.overlap!r}")

    @property
    def duration(self) -> float:
        """Time of the ramp, s."""
        return (self.end_speed - self.start_speed) / self.acceleration

    def speed(self, t):
        """``Omega(t)``, rad/s (float or array)."""
        return self.start_speed + self.acceleration * t
