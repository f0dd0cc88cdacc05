"""Finite-volume grids: of a fluid film (:class:`FilmGrid`) and of a thrust pad
(:class:`ThrustGrid`)."""

from __future__ import annotations

import itertools
import math
import operator
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Protocol

import numpy as np

__all__ = ["FilmGrid", "PadExtent", "ThrustGrid"]


class PadExtent(Protocol):
    """What a thrust grid needs of a pad: its radii (m) and arc (rad), as
    :class:`~turborotor.bearing.thrust.ThrustPadGeometry` gives them."""

    @property
    def inner_radius(self) -> float: ...

    @property
    def outer_radius(self) -> float: ...

    @property
    def pad_arc(self) -> float: ...


def _count(name: str, value: object, low: int) -> int:
    try:
        value = operator.index(value)
    except TypeError:
        raise ValueError(f"FilmGrid.{name} must be an integer, got {value!r}") from None
    if value < low:
        raise ValueError(f"FilmGrid.{name} must be >= {low}, got {value}")
    return value


def _fractions(values: object, n_z: int) -> tuple[float, ...]:
    """``values`` as a validated tuple of n_z + 1 increasing floats from 0 to 1."""
    try:
        fractions = tuple(float(v) for v in values)  # type: ignore[union-attr]
    except (TypeError, ValueError):
        raise ValueError(
            f"FilmGrid.z_fractions must be a sequence of numbers, got {values!r}"
        ) from None
    if len(fractions) != n_z + 1:
        raise ValueError(
            f"FilmGrid.z_fractions must hold n_z + 1 = {n_z + 1} face positions, "
            f"got {len(fractions)}"
        )
    if not all(math.isfinite(f) for f in fractions):
        raise ValueError(f"FilmGrid.z_fractions must be finite, got {fractions}")
    if fractions[0] != 0.0 or fractions[-1] != 1.0:
        raise ValueError(
            f"FilmGrid.z_fractions must start at 0 and end at 1 (the film ends), got "
            f"{fractions[0]!r} and {fractions[-1]!r}"
        )
    widths = np.diff(fractions)
    if np.any(widths <= 0.0):
        k = int(np.argmax(widths <= 0.0))
        raise ValueError(
            f"FilmGrid.z_fractions must increase strictly: face {k + 1} "
            f"({fractions[k + 1]!r}) does not lie beyond face {k} ({fractions[k]!r})"
        )
    return fractions


@dataclass(frozen=True, slots=True)
class FilmGrid:
    r"""Cell-centred grid over the unwrapped film, periodic in theta, uniform or graded in z.

    Cell ``[j, k]`` spans ``j dtheta <= theta <= (j + 1) dtheta`` with
    ``dtheta = 2 pi / n_theta``, and ``z_k^- <= z <= z_k^+`` between its z-faces; its
    centre lies midway between its faces,

    .. math::

        \theta_j = (j + 1/2) \frac{2\pi}{n_\theta}, \qquad
        z_k = \frac{z_k^- + z_k^+}{2}, \qquad \Delta z_k = z_k^+ - z_k^-,

    theta measured from +x in the direction of rotation. The z-faces are uniform,
    ``z_k^- = k L / n_z``, unless ``z_fractions`` places them at
    ``z_k^- = f_k L``: a graded grid (e.g. fine cells in a land, coarse ones over a
    groove; :meth:`segments` builds piecewise-uniform ones). Every field of the film
    is an array of shape ``(n_theta, n_z)`` indexed ``[j, k]``. Theta-face ``j`` of
    the grid is the face ``j - 1/2`` on the trailing side of cell ``j`` (at
    ``theta = j dtheta``); z-face ``k`` (``0 <= k <= n_z``) is the face ``k - 1/2``
    of cell ``k``, at ``z_k^-``.

    The two sizes may be given by position, ``FilmGrid(72, 16)``.

    Parameters
    ----------
    n_theta : int
        Number of cells around the circumference, >= 3.
    n_z : int
        Number of cells along the axis, >= 1.
    z_fractions : sequence of float, optional
        Axial positions of the ``n_z + 1`` z-faces as fractions of the film length:
        strictly increasing from exactly 0 to exactly 1. ``None`` (default): uniform
        cells. Stored as a tuple, so the grid stays hashable.
    """

    n_theta: int = 72
    n_z: int = 16
    z_fractions: tuple[float, ...] | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "n_theta", _count("n_theta", self.n_theta, 3))
        object.__setattr__(self, "n_z", _count("n_z", self.n_z, 1))
        if self.z_fractions is not None:
            object.__setattr__(self, "z_fractions", _fractions(self.z_fractions, self.n_z))

    @classmethod
    def segments(cls, n_theta: int, breaks: Sequence[float], cells: Sequence[int]) -> FilmGrid:
        """A grid uniform within each axial segment between 0, the ``breaks`` and 1.

        Parameters
        ----------
        n_theta : int
            Cells around the circumference.
        breaks : sequence of float
            Segment ends inside the film, as fractions of its length, strictly
            increasing in (0, 1) (e.g. the groove edges ``(0.125, 0.875)``).
        cells : sequence of int
            Cells of each segment (``len(breaks) + 1`` of them, each >= 1).

        Examples
        --------
        >>> FilmGrid.segments(180, breaks=(0.125, 0.875), cells=(6, 6, 6)).n_z
        18
        """
        try:
            ends = [0.0, *(float(b) for b in breaks), 1.0]
        except (TypeError, ValueError):
            raise ValueError(
                f"FilmGrid.segments: breaks must be a sequence of numbers, got {breaks!r}"
            ) from None
        counts = tuple(cells) if isinstance(cells, Sequence) else cells
        if not isinstance(counts, tuple) or len(counts) != len(ends) - 1:
            raise ValueError(
                f"FilmGrid.segments: cells must give one count per segment, "
                f"len(breaks) + 1 = {len(ends) - 1}, got {cells!r}"
            )
        counts = tuple(_count("segments cells", n, 1) for n in counts)
        if not all(math.isfinite(b) for b in ends) or not all(
            a < b for a, b in itertools.pairwise(ends)
        ):
            raise ValueError(
                f"FilmGrid.segments: breaks must increase strictly inside (0, 1), "
                f"got {tuple(breaks)!r}"
            )
        faces = [
            a + (b - a) * i / n
            for a, b, n in zip(ends[:-1], ends[1:], counts, strict=True)
            for i in range(n)
        ]
        return cls(n_theta, len(faces), (*faces, 1.0))

    @property
    def shape(self) -> tuple[int, int]:
        """``(n_theta, n_z)``."""
        return (self.n_theta, self.n_z)

    @property
    def uniform(self) -> bool:
        """Whether the axial cells are uniform (``z_fractions`` is None)."""
        return self.z_fractions is None

    @property
    def d_theta(self) -> float:
        """Angular width of a cell, rad."""
        return 2.0 * math.pi / self.n_theta

    def theta(self) -> np.ndarray:
        """Cell-centre angles, shape (n_theta,), rad."""
        return (np.arange(self.n_theta) + 0.5) * self.d_theta

    def theta_faces(self) -> np.ndarray:
        """Angles of the trailing faces ``j - 1/2`` of the cells, shape (n_theta,), rad."""
        return np.arange(self.n_theta) * self.d_theta

    def d_z(self, length: float) -> float:
        """Axial length of every cell of a uniform grid, m.

        Raises
        ------
        ValueError
            For a graded grid, whose cells differ: use :meth:`dz`.
        """
        if self.z_fractions is not None:
            raise ValueError(
                "FilmGrid.d_z is the cell length of a uniform grid; this grid is graded "
                "(z_fractions): use dz(length), the length of each cell"
            )
        return length / self.n_z

    def dz(self, length: float) -> np.ndarray:
        """Axial length of each cell, shape (n_z,), m."""
        if self.z_fractions is None:
            return np.full(self.n_z, length / self.n_z)
        return np.diff(self.z_faces(length))

    def z(self, length: float) -> np.ndarray:
        """Cell-centre axial positions over ``[0, length]``, shape (n_z,), m."""
        if self.z_fractions is None:
            return (np.arange(self.n_z) + 0.5) * (length / self.n_z)
        faces = self.z_faces(length)
        return 0.5 * (faces[:-1] + faces[1:])

    def z_faces(self, length: float) -> np.ndarray:
        """Axial positions of the z-faces, shape (n_z + 1,), m."""
        if self.z_fractions is None:
            return np.arange(self.n_z + 1) * (length / self.n_z)
        return np.array(self.z_fractions) * length

    def z_face_distances(self, length: float) -> np.ndarray:
        """Distance across each z-face between the centres beside it, shape (n_z + 1,), m.

        Interior face ``k``: ``z_k - z_{k-1} = (dz_{k-1} + dz_k) / 2``; the end faces
        take the half cell ``dz_0 / 2``, ``dz_{n_z-1} / 2`` from the end centre to the
        film end (the distance of the end pressure's gradient).
        """
        dz = self.dz(length)
        out = np.empty(self.n_z + 1)
        out[0] = 0.5 * dz[0]
        out[-1] = 0.5 * dz[-1]
        out[1:-1] = 0.5 * (dz[:-1] + dz[1:])
        return out


@dataclass(frozen=True, slots=True, kw_only=True)
class ThrustGrid:
    """Vertex-centred finite-volume grid of one pad.

    ``n_r`` nodes from ``R_i`` to ``R_o`` and ``n_theta`` nodes from 0 to ``beta``,
    edges included; the control volume of a node reaches halfway to its
    neighbours (half volumes on the edges). The film kink at ``beta_T`` falls on
    a node when ``(n_theta - 1) beta_T/beta`` is an integer (e.g. 51, 101, 201
    nodes for ``beta_T/beta = 0.78``); this is not required, since the film
    integrals are exact across the kink.
    """

    n_r: int = 21
    n_theta: int = 101

    def __post_init__(self) -> None:
        for name in ("n_r", "n_theta"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int) or value < 3:
                raise ValueError(f"grid {name} must be an integer >= 3, got {value!r}")

    def nodes(self, geometry: PadExtent) -> tuple[np.ndarray, np.ndarray]:
        """Radii (n_r,) in m and angles (n_theta,) in rad of the grid nodes."""
        r = np.linspace(geometry.inner_radius, geometry.outer_radius, self.n_r)
        theta = np.linspace(0.0, geometry.pad_arc, self.n_theta)
        return r, theta
