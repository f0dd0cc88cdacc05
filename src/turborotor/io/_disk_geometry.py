"""A ``[[rotor.disks]]`` entry given by its geometry instead of its mass and inertias.

``width``, ``outer_diameter``, ``inner_diameter`` (default 0) and either ``density``
or ``material`` (a ``[materials.NAME]``) make a hollow cylinder whose mass and
inertias :func:`turborotor.model.cylinder_disk` computes. Giving ``mass`` or an
inertia beside the geometry is an error: one description per disk.
"""

from __future__ import annotations

from turborotor.io._reader import Table
from turborotor.model import Disk, Material, cylinder_disk

__all__ = ["DISK_GEOMETRY_KEYS", "read_disk_geometry"]

#: the keys that mark a disk given by its geometry
DISK_GEOMETRY_KEYS = ("width", "outer_diameter", "inner_diameter", "density", "material")

_MASS_KEYS = ("mass", "polar_inertia", "transverse_inertia")


def read_disk_geometry(tab: Table, station: int, name: str, materials: dict[str, Material]) -> Disk:
    """The disk of a table holding ``width``, diameters and a density or material."""
    for key in _MASS_KEYS:
        if tab.has(key):
            tab.fail(
                key,
                "a disk is given either by mass and inertias or by its geometry (width, "
                "outer_diameter, inner_diameter, density or material), not both",
            )
    width = tab.quantity("width", "length", sign="positive")
    outer = tab.quantity("outer_diameter", "length", sign="positive")
    inner = tab.quantity("inner_diameter", "length", 0.0, sign="nonnegative")
    if inner >= outer:
        tab.fail(
            "inner_diameter",
            f"must be smaller than outer_diameter ({outer * 1e3:g} mm), got {inner * 1e3:g} mm",
        )
    if tab.has("density") == tab.has("material"):
        tab.fail(None, "a disk given by its geometry needs exactly one of density or material")
    if tab.has("density"):
        density = tab.quantity("density", "density", sign="nonnegative")
    else:
        material = tab.string("material")
        if material not in materials:
            known = ", ".join(sorted(materials))
            tab.fail("material", f"unknown material {material!r} (defined: {known})")
        density = materials[material].density
    tab.finish()
    return tab.sub_error(
        None,
        lambda: cylinder_disk(
            station=station,
            width=width,
            outer_diameter=outer,
            inner_diameter=inner,
            density=density,
            name=name,
        ),
    )
