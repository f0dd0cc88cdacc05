"""Force elements that join bodies to each other or to ground.

In the linear model every film (and every plain spring/damper) is a 2x2 stiffness
matrix K and a 2x2 damping matrix C in the (x, y) translations of its two
stations, tabulated versus shaft speed and interpolated linearly. The force on
station ``a`` is ``-K (q_a - q_b) - C (q_a' - q_b')`` and station ``b`` (or
ground) gets the opposite.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass

import numpy as np

from turborotor.model._validate import require_increasing

__all__ = ["CoefficientTable", "Connection", "ConnectionKind", "StationRef"]


class ConnectionKind(enum.Enum):
    """What a connection represents physically."""

    INNER_FILM = "inner_film"
    OUTER_FILM = "outer_film"
    SPRING = "spring"


@dataclass(frozen=True, slots=True, kw_only=True)
class StationRef:
    """A station of a named body."""

    body: str
    station: int


@dataclass(frozen=True, slots=True, kw_only=True)
class CoefficientTable:
    """Speed-dependent 2x2 stiffness and damping coefficients.

    Parameters
    ----------
    speeds : ndarray, shape (n,)
        Shaft speeds, rad/s, strictly increasing (one entry for constant values).
    K, C : ndarray, shape (n, 2, 2)
        ``K[k, i, j]`` is the force in direction i per displacement in direction j
        (x = 0, y = 1), N/m; C likewise in N s/m.

    Notes
    -----
    Outside the tabulated range the end values are held (no extrapolation);
    :meth:`covers` tells whether a speed lies inside the table.
    """

    speeds: np.ndarray
    K: np.ndarray
    C: np.ndarray

    def __post_init__(self) -> None:
        speeds = np.atleast_1d(np.asarray(self.speeds, dtype=float))
        K = np.asarray(self.K, dtype=float).reshape(-1, 2, 2)
        C = np.asarray(self.C, dtype=float).reshape(-1, 2, 2)
        require_increasing("coefficient table speeds", speeds)
        if K.shape[0] != speeds.size or C.shape[0] != speeds.size:
            raise ValueError(
                f"coefficient table: {speeds.size} speeds but {K.shape[0]} K and "
                f"{C.shape[0]} C entries"
            )
        if not (np.all(np.isfinite(K)) and np.all(np.isfinite(C))):
            raise ValueError("coefficient table holds non-finite values")
        for name, arr in (("speeds", speeds), ("K", K), ("C", C)):
            arr.setflags(write=False)
            object.__setattr__(self, name, arr)

    @classmethod
    def constant(cls, K, C) -> CoefficientTable:
        """A speed-independent table."""
        return cls(
            speeds=np.array([0.0]), K=np.asarray(K, float)[None], C=np.asarray(C, float)[None]
        )

    @classmethod
    def isotropic(cls, k: float, c: float = 0.0) -> CoefficientTable:
        """A constant isotropic spring ``k`` and damper ``c``."""
        return cls.constant(np.eye(2) * k, np.eye(2) * c)

    def covers(self, speed: float) -> bool:
        """True if ``speed`` lies within the tabulated speeds (or the table is constant)."""
        return self.speeds.size == 1 or bool(self.speeds[0] <= speed <= self.speeds[-1])

    def at(self, speed: float) -> tuple[np.ndarray, np.ndarray]:
        """K and C (each 2x2) at ``speed`` (rad/s), linearly interpolated."""
        if self.speeds.size == 1:
            return self.K[0].copy(), self.C[0].copy()
        K = np.empty((2, 2))
        C = np.empty((2, 2))
        for i in range(2):
            for j in range(2):
                K[i, j] = np.interp(speed, self.speeds, self.K[:, i, j])
                C[i, j] = np.interp(speed, self.speeds, self.C[:, i, j])
        return K, C


@dataclass(frozen=True, slots=True, kw_only=True)
class Connection:
    """A linear film or spring between station ``a`` and station ``b`` (or ground).

    Parameters
    ----------
    name : str
        Label, e.g. ``"TB inner"``.
    kind : ConnectionKind
    a : StationRef
        First station (the journal for an inner film, the ring for an outer film).
    b : StationRef or None
        Second station (the ring for an inner film); ``None`` is ground.
    coefficients : CoefficientTable
    bearing : str
        The bearing this film belongs to (``"TB"``, ``"CB"``) or ``""``.
    """

    name: str
    kind: ConnectionKind
    a: StationRef
    b: StationRef | None
    coefficients: CoefficientTable
    bearing: str = ""
