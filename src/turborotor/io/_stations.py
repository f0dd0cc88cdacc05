"""Stations of a body, by number or by name, and references to them ("rotor:CB")."""

from __future__ import annotations

import re
from dataclasses import dataclass

from turborotor.io._reader import Table
from turborotor.model import StationRef

__all__ = ["BodyIndex", "station_index", "station_ref"]


@dataclass(frozen=True, slots=True)
class BodyIndex:
    """What station references need to know about a body: its size and station names."""

    n_stations: int
    names: dict[str, int]


def station_index(tab: Table, key, value, index: BodyIndex, body: str) -> int:
    """Resolve a station given as an integer or a station name of ``body``."""
    if isinstance(value, str):
        if value not in index.names:
            known = ", ".join(index.names) or "none are defined"
            tab.fail(key, f"unknown station name {value!r} on body {body!r} (names: {known})")
        return index.names[value]
    if isinstance(value, bool) or not isinstance(value, int):
        tab.fail(key, f"expected a station number or name, got {value!r}")
    if not 0 <= value < index.n_stations:
        tab.fail(
            key,
            f"station {value} is out of range for body {body!r} "
            f"(stations 0 to {index.n_stations - 1})",
        )
    return value


def station_ref(
    tab: Table, key, value, bodies: dict[str, BodyIndex], *, ground: bool
) -> StationRef | None:
    """Resolve ``"body:station"`` (or ``"ground"`` where allowed)."""
    if value == "ground":
        if not ground:
            tab.fail(key, "must be a station, not 'ground'")
        return None
    if not isinstance(value, str) or value.count(":") != 1:
        tab.fail(key, f"expected a station reference such as 'rotor:5' or 'ring:CB', got {value!r}")
    body, station = (part.strip() for part in value.split(":"))
    if body not in bodies:
        tab.fail(key, f"unknown body {body!r} in {value!r} (bodies: {', '.join(bodies)})")
    number: int | str = int(station) if re.fullmatch(r"-?\d+", station) else station
    return StationRef(body=body, station=station_index(tab, key, number, bodies[body], body))
