"""The stations a reduction keeps physical: those of the connections and the outputs."""

from __future__ import annotations

from turborotor.model import RotorSystem, StationRef

__all__ = ["boundary_stations"]


def boundary_stations(
    system: RotorSystem, output_stations: tuple[StationRef, ...] = ()
) -> dict[str, tuple[int, ...]]:
    """Stations of each body that films, springs or ``output_stations`` refer to.

    Parameters
    ----------
    system : RotorSystem
    output_stations : tuple of StationRef
        Further stations to keep (response outputs, load stations).

    Returns
    -------
    dict
        ``body -> stations``, ascending, for every body of ``system`` (empty for a
        body that nothing refers to).
    """
    bodies = system.bodies
    found: dict[str, set[int]] = {name: set() for name in bodies}
    refs = [r for c in system.connections for r in (c.a, c.b) if r is not None]
    for ref in list(output_stations):
        if not isinstance(ref, StationRef):
            raise TypeError(f"output stations must be StationRef, got {ref!r}")
        if ref.body not in bodies:
            raise ValueError(
                f"output station: unknown body {ref.body!r} (known: {', '.join(bodies)})"
            )
        bodies[ref.body].check_station(ref.station, "output station")
        refs.append(ref)
    for ref in refs:
        found[ref.body].add(int(ref.station))
    return {name: tuple(sorted(s)) for name, s in found.items()}
