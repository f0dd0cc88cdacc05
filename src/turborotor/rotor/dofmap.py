"""Global node and degree-of-freedom numbering of a rotor system.

Nodes are numbered body by body in the order of :attr:`RotorSystem.bodies`
(rotor stations first, then ring stations), each body's stations left to right.
Every node has the four DOFs ``[x, y, theta_x, theta_y]`` (see
:mod:`turborotor.rotor.timoshenko` for the sign convention), so the global DOF of
``direction`` at ``node`` is ``4 * node + direction`` and each body's DOFs form one
contiguous block.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from turborotor.model import Body

__all__ = ["DIRECTIONS", "DofMap"]

#: the four DOF directions of a node, in order
DIRECTIONS: tuple[str, ...] = ("x", "y", "theta_x", "theta_y")


def direction_index(direction: str | int) -> int:
    """Index 0..3 of a direction given by name (``"x"``, ``"y"``, ...) or number."""
    if isinstance(direction, str):
        try:
            return DIRECTIONS.index(direction)
        except ValueError:
            raise ValueError(
                f"direction must be one of {', '.join(DIRECTIONS)}, got {direction!r}"
            ) from None
    if isinstance(direction, int | np.integer) and 0 <= direction < 4:
        return int(direction)
    raise ValueError(f"direction must be a name or an integer 0..3, got {direction!r}")


@dataclass(frozen=True, slots=True, kw_only=True)
class DofMap:
    """Node and DOF numbering of the bodies of a system.

    Parameters
    ----------
    bodies : tuple of str
        Body names in numbering order (rotor first).
    n_stations : tuple of int
        Stations of each body.
    node_z : ndarray, shape (n_nodes,)
        Axial position of each node in the machine frame, m.

    Attributes
    ----------
    node_body : ndarray of str, shape (n_nodes,)
    node_station : ndarray of int, shape (n_nodes,)
    """

    bodies: tuple[str, ...]
    n_stations: tuple[int, ...]
    node_z: np.ndarray = field(repr=False, compare=False)
    node_body: np.ndarray = field(init=False, repr=False, compare=False)
    node_station: np.ndarray = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        if len(self.bodies) != len(self.n_stations):
            raise ValueError("DofMap: bodies and n_stations differ in length")
        if len(set(self.bodies)) != len(self.bodies):
            raise ValueError(f"DofMap: body names must be unique, got {self.bodies}")
        z = np.asarray(self.node_z, dtype=float)
        if z.shape != (sum(self.n_stations),):
            raise ValueError(
                f"DofMap: node_z has shape {z.shape}, expected ({sum(self.n_stations)},)"
            )
        body = np.concatenate(
            [np.full(n, b) for b, n in zip(self.bodies, self.n_stations, strict=True)]
        )
        station = np.concatenate([np.arange(n) for n in self.n_stations])
        for name, arr in (("node_z", z), ("node_body", body), ("node_station", station)):
            arr.setflags(write=False)
            object.__setattr__(self, name, arr)

    @classmethod
    def from_bodies(cls, bodies: tuple[Body, ...] | list[Body]) -> DofMap:
        """Numbering for ``bodies`` in the given order."""
        return cls(
            bodies=tuple(b.name for b in bodies),
            n_stations=tuple(b.n_stations for b in bodies),
            node_z=np.concatenate([b.positions for b in bodies]),
        )

    @property
    def n_nodes(self) -> int:
        """Number of nodes of all bodies."""
        return int(self.node_z.size)

    @property
    def n_dof(self) -> int:
        """Number of DOFs, ``4 * n_nodes``."""
        return 4 * self.n_nodes

    def first_node(self, body: str) -> int:
        """Global number of station 0 of ``body``."""
        try:
            k = self.bodies.index(body)
        except ValueError:
            raise ValueError(f"unknown body {body!r} (known: {', '.join(self.bodies)})") from None
        return int(sum(self.n_stations[:k]))

    def node(self, body: str, station: int) -> int:
        """Global node number of ``station`` of ``body``."""
        first = self.first_node(body)
        n = self.n_stations[self.bodies.index(body)]
        if not isinstance(station, int | np.integer) or not 0 <= station < n:
            raise ValueError(
                f"station {station!r} is out of range for body {body!r} (stations 0 to {n - 1})"
            )
        return first + int(station)

    def dof(self, body: str, station: int, direction: str | int) -> int:
        """Global DOF of ``direction`` (name or 0..3) at ``station`` of ``body``."""
        return 4 * self.node(body, station) + direction_index(direction)

    def body_dofs(self, body: str) -> slice:
        """The contiguous slice of global DOFs that belong to ``body``."""
        first = self.first_node(body)
        n = self.n_stations[self.bodies.index(body)]
        return slice(4 * first, 4 * (first + n))

    def body_nodes(self, body: str) -> slice:
        """The contiguous slice of global nodes that belong to ``body``."""
        first = self.first_node(body)
        return slice(first, first + self.n_stations[self.bodies.index(body)])
