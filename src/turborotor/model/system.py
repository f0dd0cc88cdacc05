"""The structural system: rotor, optional ring, connections and imbalances."""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass

from turborotor.model.connections import CoefficientTable, Connection, ConnectionKind
from turborotor.model.rotor import Body, Imbalance

__all__ = ["RotorSystem", "replace_film_coefficients"]


@dataclass(frozen=True, slots=True, kw_only=True)
class RotorSystem:
    """Rotor plus ring (optional), joined by films and springs.

    Parameters
    ----------
    rotor : Body
        The spinning rotor (shaft, wheels, collar).
    ring : Body or None
        The (semi) floating ring as a second elastic body; ``None`` for a rotor on
        plain supports (a Jeffcott rotor on springs).
    connections : tuple of Connection
        Films and springs; each refers to stations by body name.
    imbalances : tuple of Imbalance
        On rotor stations.
    """

    rotor: Body
    ring: Body | None = None
    connections: tuple[Connection, ...] = ()
    imbalances: tuple[Imbalance, ...] = ()

    def __post_init__(self) -> None:
        object.__setattr__(self, "connections", tuple(self.connections))
        object.__setattr__(self, "imbalances", tuple(self.imbalances))
        bodies = self.bodies
        if self.ring is not None and self.ring.name == self.rotor.name:
            raise ValueError("rotor and ring must have different names")
        for conn in self.connections:
            for ref in (conn.a, conn.b):
                if ref is None:
                    continue
                if ref.body not in bodies:
                    raise ValueError(
                        f"connection {conn.name!r}: unknown body {ref.body!r} "
                        f"(known: {', '.join(bodies)})"
                    )
                bodies[ref.body].check_station(ref.station, f"connection {conn.name!r}")
        for imb in self.imbalances:
            self.rotor.check_station(imb.station, f"imbalance {imb.name!r}")

    @property
    def bodies(self) -> dict[str, Body]:
        """The bodies by name, rotor first."""
        out = {self.rotor.name: self.rotor}
        if self.ring is not None:
            out[self.ring.name] = self.ring
        return out


def replace_film_coefficients(
    system: RotorSystem, tables: Mapping[str, Mapping[str, CoefficientTable]]
) -> RotorSystem:
    """``system`` with the film coefficients of ``tables`` in place of its own.

    Parameters
    ----------
    system : RotorSystem
    tables : mapping
        ``tables[bearing]["inner" | "outer"]``, e.g. from
        :func:`turborotor.bearing.thd.coefficient_tables`. Each film connection whose
        ``bearing`` label and kind match an entry takes that table; other
        connections are kept.

    Returns
    -------
    RotorSystem

    Raises
    ------
    ValueError
        If an entry of ``tables`` matches no film connection (a misnamed bearing
        would otherwise leave placeholder coefficients in place silently).
    """
    kinds = {ConnectionKind.INNER_FILM: "inner", ConnectionKind.OUTER_FILM: "outer"}
    used: set[tuple[str, str]] = set()
    connections = []
    for conn in system.connections:
        film = kinds.get(conn.kind)
        table = tables.get(conn.bearing, {}).get(film) if film else None
        if table is not None:
            conn = dataclasses.replace(conn, coefficients=table)
            used.add((conn.bearing, film))
        connections.append(conn)
    unused = [(b, f) for b, films in tables.items() for f in films if (b, f) not in used]
    if unused:
        raise ValueError(
            "computed film coefficients match no film connection: "
            + ", ".join(f"{b} {f}" for b, f in unused)
            + " (give each [[films]] entry its bearing name and kind)"
        )
    return dataclasses.replace(system, connections=tuple(connections))
