"""Read a turbocharger model file (TOML with units) into frozen SI dataclasses.

The format is described field by field in ``docs/model-file.md``. Units are
parsed once, here, with :func:`turborotor.units.parse_quantity`; everything the
reader returns is SI. Bad input stops with a :class:`ModelFileError` that names
the file, the line, the field path and the problem.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from turborotor.io._analysis_section import read_analysis
from turborotor.io._bearing_section import read_bearing
from turborotor.io._disk_geometry import DISK_GEOMETRY_KEYS, read_disk_geometry
from turborotor.io._extends import load_toml, read_text
from turborotor.io._limits import MAX_BODY_ELEMENTS, MAX_SPEEDS
from turborotor.io._reader import Context, ModelFileError, Table, check_magnitude, check_speeds
from turborotor.io._stations import BodyIndex, station_index, station_ref
from turborotor.model import (
    Body,
    CoefficientTable,
    Connection,
    ConnectionKind,
    Disk,
    Imbalance,
    Material,
    ModelSource,
    RotorSystem,
    ShaftElement,
    StationRef,
    Turbocharger,
)

__all__ = ["ModelFileError", "load_model", "parse_model"]

_COMPONENTS = {"xx": (0, 0), "xy": (0, 1), "yx": (1, 0), "yy": (1, 1)}
_FILM_KINDS = {"inner": ConnectionKind.INNER_FILM, "outer": ConnectionKind.OUTER_FILM}


def load_model(path: str | Path) -> Turbocharger:
    """Read the model file at ``path``.

    Parameters
    ----------
    path : str or Path
        A TOML model file (format: ``docs/model-file.md``).

    Returns
    -------
    Turbocharger
        The model in SI units, with the file's text kept in ``source``.

    Raises
    ------
    ModelFileError
        If the file cannot be read or holds bad input; the message names the file,
        the line, the field and the problem.
    """
    return parse_model(read_text(str(path)), path=str(path))


def parse_model(text: str, *, path: str = "<string>") -> Turbocharger:
    """Read a model from the TOML ``text``; ``path`` names it in messages.

    Parameters
    ----------
    text : str
        The model file's contents.
    path : str
        Where it came from (used in error messages and stored in ``source``).

    Returns
    -------
    Turbocharger
    """
    loaded = load_toml(text, path)
    data, sources = loaded.data, loaded.sources
    ctx = Context(path, loaded.locations)
    top = Table(ctx, data, ())
    name = top.string("name", Path(path).stem)
    description = top.string("description", "")
    system, bodies = _read_system(top)
    analysis = read_analysis(top.table("analysis", None), system, bodies)
    bearing_tab = top.table("bearing", None)
    bearing = None
    if bearing_tab is not None:
        bearing = read_bearing(bearing_tab, _read_materials(top.table("materials")))
    top.finish()
    return Turbocharger(
        name=name,
        description=description,
        system=system,
        analysis=analysis,
        source=ModelSource(path=path, text=sources),
        bearing=bearing,
    )


def _read_system(top: Table) -> tuple[RotorSystem, dict[str, BodyIndex]]:
    """Materials, bodies, imbalances, coefficient tables, films and springs."""
    materials = _read_materials(top.table("materials"))

    rotor_table = top.table("rotor")
    rotor, rotor_index = _read_body(rotor_table, "rotor", materials)
    bodies = {rotor.name: rotor_index}
    ring = None
    ring_table = top.table("ring", None)
    if ring_table is not None:
        ring, ring_index = _read_body(ring_table, "ring", materials)
        if ring.name in bodies:
            ring_table.fail("name", f"the ring needs a name other than {ring.name!r}")
        bodies[ring.name] = ring_index
        ring_table.finish()
    imbalances = tuple(
        _read_imbalance(tab, rotor.name, rotor_index) for tab in rotor_table.tables("imbalances")
    )
    rotor_table.finish()

    named_tables = {}
    tables_section = top.table("coefficient_tables", None)
    if tables_section is not None:
        for key in tables_section.data:
            named_tables[key] = read_coefficients(tables_section.table(key))
        tables_section.finish()
    connections = [_read_film(tab, bodies, named_tables) for tab in top.tables("films")]
    connections += [_read_spring(tab, bodies, i) for i, tab in enumerate(top.tables("springs"))]

    system = top.sub_error(
        None,
        lambda: RotorSystem(
            rotor=rotor, ring=ring, connections=tuple(connections), imbalances=imbalances
        ),
    )
    return system, bodies


# -- materials and bodies ------------------------------------------------------
def _read_materials(section: Table) -> dict[str, Material]:
    materials = {}
    for key in section.data:
        tab = section.table(key)
        shear = tab.quantity("shear_modulus", "modulus", None, sign="positive")
        materials[key] = tab.sub_error(
            None,
            lambda tab=tab, key=key, shear=shear: Material(
                name=key,
                density=tab.quantity("density", "density", sign="positive"),
                young_modulus=tab.quantity("young_modulus", "modulus", sign="positive"),
                shear_modulus=shear,
                poisson_ratio=tab.number("poisson_ratio", 0.3),
                conductivity=tab.quantity("conductivity", "conductivity", None, sign="positive"),
                expansion=tab.quantity("expansion", "expansion", None, sign="nonnegative"),
                specific_heat=tab.quantity("specific_heat", "specific_heat", None, sign="positive"),
            ),
        )
        tab.finish()
    section.finish()
    if not materials:
        section.fail(None, "no material is defined (add a [materials.NAME] table)")
    return materials


def _material(tab: Table, key: str, name: str, materials: dict[str, Material]) -> Material:
    if name not in materials:
        tab.fail(key, f"unknown material {name!r} (defined: {', '.join(sorted(materials))})")
    return materials[name]


def _read_segment(
    seg: Table, materials: dict[str, Material], default: str | None
) -> list[ShaftElement]:
    length = seg.quantity("length", "length", sign="positive")
    count = seg.integer("n_elements", 1, minimum=1, maximum=MAX_BODY_ELEMENTS)
    outer = seg.quantity("outer_diameter", "length", sign="positive")
    inner = seg.quantity("inner_diameter", "length", 0.0, sign="nonnegative")
    if inner >= outer:
        seg.fail(
            "inner_diameter",
            f"must be smaller than outer_diameter ({outer * 1e3:g} mm), got {inner * 1e3:g} mm",
        )
    name = seg.string("material", default)
    if name is None:
        seg.fail(None, "missing required field 'material' (the body sets no default material)")
    element = seg.sub_error(
        None,
        lambda: ShaftElement(
            length=length / count,
            outer_diameter=outer,
            inner_diameter=inner,
            material=_material(seg, "material", name, materials),
            density=seg.quantity("density", "density", None, sign="nonnegative"),
            stiffness_factor=seg.number("stiffness_factor", 1.0, positive=True),
            group=seg.string("group", ""),
        ),
    )
    seg.finish()
    return [element] * count


def _station_names(tab: Table | None, n_stations: int, body: str) -> dict[str, int]:
    if tab is None:
        return {}
    everything = BodyIndex(n_stations=n_stations, names={})
    names = {}
    for key, value in tab.data.items():
        tab.raw(key)
        if isinstance(value, str):
            tab.fail(key, f"a station name must map to a station number, got {value!r}")
        names[key] = station_index(tab, key, value, everything, body)
    return names


def _read_mass(
    tab: Table, body: str, index: BodyIndex, *, inertia: bool, materials: dict[str, Material]
) -> Disk:
    name = tab.string("name", "")
    station = station_index(tab, "station", tab.raw("station"), index, body)
    if inertia and any(tab.has(key) for key in DISK_GEOMETRY_KEYS):
        return read_disk_geometry(tab, station, name, materials)
    mass = tab.quantity("mass", "mass", sign="nonnegative")
    polar = tab.quantity("polar_inertia", "inertia", 0.0, sign="nonnegative") if inertia else 0.0
    trans = tab.quantity("transverse_inertia", "inertia", 0.0, sign="nonnegative") if inertia else 0
    tab.finish()
    return tab.sub_error(
        None,
        lambda: Disk(
            station=station,
            mass=mass,
            polar_inertia=polar,
            transverse_inertia=float(trans),
            name=name,
        ),
    )


def _read_body(
    tab: Table, default_name: str, materials: dict[str, Material]
) -> tuple[Body, BodyIndex]:
    """A body and its station index; the caller reads the rest and finishes ``tab``."""
    name = tab.string("name", default_name)
    default_material = tab.string("material", None)
    if default_material is not None:
        _material(tab, "material", default_material, materials)
    z0 = tab.quantity("z0", "length", 0.0)
    elements: list[ShaftElement] = []
    for seg in tab.tables("segments", required=True):
        elements += _read_segment(seg, materials, default_material)
        if len(elements) > MAX_BODY_ELEMENTS:
            seg.fail(
                "n_elements",
                f"the body has {len(elements)} elements up to here; at most "
                f"{MAX_BODY_ELEMENTS} fit the dense eigenproblems",
            )
    names = _station_names(tab.table("stations", None), len(elements) + 1, name)
    index = BodyIndex(n_stations=len(elements) + 1, names=names)
    disks = [
        _read_mass(d, name, index, inertia=True, materials=materials) for d in tab.tables("disks")
    ]
    disks += [
        _read_mass(d, name, index, inertia=False, materials=materials)
        for d in tab.tables("point_masses")
    ]
    body = tab.sub_error(
        None,
        lambda: Body(
            name=name,
            elements=tuple(elements),
            disks=tuple(disks),
            z0=z0,
            station_names=tuple(names.items()),
        ),
    )
    if not body.mass > 0:  # a massless body has no dynamics (and no modes to find)
        tab.fail("segments", f"body {name!r} has no mass (every density and mass is zero)")
    return body, index


def _read_imbalance(tab: Table, rotor: str, index: BodyIndex) -> Imbalance:
    imbalance = Imbalance(
        name=tab.string("name", ""),
        station=station_index(tab, "station", tab.raw("station"), index, rotor),
        amount=tab.quantity("amount", "imbalance", sign="nonnegative"),
        phase=tab.quantity("phase", "angle", 0.0),
    )
    tab.finish()
    return imbalance


# -- coefficients, films, springs ------------------------------------------------
def _unit_factor(tab: Table, key: str, dimension: str) -> float:
    unit = tab.string(key)
    try:
        return tab.convert(key, f"1 {unit}", dimension, sign="positive")
    except ModelFileError:
        tab.fail(key, f"{unit!r} is not a unit of {dimension}")


def _column(tab: Table, key: str, size: int | None) -> np.ndarray | None:
    value = tab.raw(key, None)
    if value is None:
        return None
    if size is None:
        if isinstance(value, bool) or not isinstance(value, int | float):
            tab.fail(key, f"without a speed column each coefficient is one number, got {value!r}")
        return np.array([float(value)])
    if not isinstance(value, list) or len(value) != size:
        shown = value if not isinstance(value, list) or len(value) < 20 else f"{len(value)} entries"
        tab.fail(key, f"expected an array of {size} numbers (one per speed), got {shown}")
    for i, item in enumerate(value):
        if isinstance(item, bool) or not isinstance(item, int | float):
            tab.fail((key, i), f"entry {i} is {item!r}, expected a number")
        if isinstance(item, int) and abs(item) > 1e300:
            tab.fail((key, i), f"entry {i} is too large a number")
    return np.asarray(value, dtype=float)


def _check_coefficients(tab: Table, kind: str, values: np.ndarray, scale: float) -> None:
    """Every coefficient (SI, ``values[speed, i, j]``) within the physical range of its
    dimension: a 1e300 N/m stiffness would overflow the eigensolver's matrices."""
    dimension = "stiffness" if kind == "k" else "damping"
    unit = tab.data.get(f"{dimension}_unit", "")
    for suffix, (i, j) in _COMPONENTS.items():
        for value in values[:, i, j]:
            check_magnitude(
                tab, kind + suffix, float(value), dimension, f"{value / scale:g} {unit}"
            )


def read_coefficients(tab: Table) -> CoefficientTable:
    """A speed-dependent (or constant) table of the 8 linear film coefficients."""
    factors = {
        "k": _unit_factor(tab, "stiffness_unit", "stiffness"),
        "c": _unit_factor(tab, "damping_unit", "damping"),
    }
    speeds = np.array([0.0])
    size = None
    if tab.has("speed") or tab.has("speed_unit"):
        scale = _unit_factor(tab, "speed_unit", "speed")
        column = tab.array("speed")
        if not column:
            tab.fail("speed", "the speed column must hold at least one speed")
        if len(column) > MAX_SPEEDS:
            tab.fail("speed", f"{len(column)} speeds; a table may hold {MAX_SPEEDS}")
        speeds = _column(tab, "speed", len(column)) * scale
        size = speeds.size
        check_speeds(tab, "speed", speeds, column)
    values = {"k": np.zeros((speeds.size, 2, 2)), "c": np.zeros((speeds.size, 2, 2))}
    for kind, matrix in values.items():
        for suffix, (i, j) in _COMPONENTS.items():
            column = _column(tab, kind + suffix, size)
            if column is not None:
                matrix[:, i, j] = column * factors[kind]
        _check_coefficients(tab, kind, matrix, factors[kind])
    tab.finish()
    return tab.sub_error(
        None, lambda: CoefficientTable(speeds=speeds, K=values["k"], C=values["c"])
    )


def _read_film(
    tab: Table, bodies: dict[str, BodyIndex], named: dict[str, CoefficientTable]
) -> Connection:
    name = tab.string("name")
    kind_name = tab.string("kind")
    if kind_name not in _FILM_KINDS:
        tab.fail("kind", f"must be 'inner' or 'outer', got {kind_name!r}")
    coefficients = tab.raw("coefficients")
    if isinstance(coefficients, str):
        if coefficients not in named:
            known = ", ".join(named) or "none are defined"
            tab.fail("coefficients", f"unknown coefficient table {coefficients!r} ({known})")
        table = named[coefficients]
    else:
        table = read_coefficients(tab.table("coefficients"))
    a, b = _ends(tab, bodies)
    _check_film_ends(tab, kind_name, a, b, next(iter(bodies)))
    connection = Connection(
        name=name,
        kind=_FILM_KINDS[kind_name],
        a=a,
        b=b,
        coefficients=table,
        bearing=tab.string("bearing", ""),
    )
    tab.finish()
    return connection


def _check_film_ends(
    tab: Table, kind: str, a: StationRef, b: StationRef | None, rotor: str
) -> None:
    """An inner film joins the rotor (``a``) to the ring (``b``), an outer film the
    ring (``a``) to the casing (``b = "ground"``), as the bearing analysis assumes."""
    if kind == "inner":
        if a.body != rotor:
            tab.fail("a", f"an inner film joins the rotor to the ring: a must be on {rotor!r}")
        if b is None or b.body == rotor:
            tab.fail("b", "an inner film joins the rotor to the ring: b must be on the ring")
    else:
        if a.body == rotor:
            tab.fail("a", "an outer film joins the ring to the casing: a must be on the ring")
        if b is not None:
            tab.fail("b", "an outer film joins the ring to the casing: b must be 'ground'")


def _ends(tab: Table, bodies: dict[str, BodyIndex]) -> tuple[StationRef, StationRef | None]:
    a = station_ref(tab, "a", tab.raw("a"), bodies, ground=False)
    b = station_ref(tab, "b", tab.raw("b", "ground"), bodies, ground=True)
    if a == b:
        tab.fail("b", f"joins station {a.station} of {a.body!r} to itself")
    return a, b


def _read_spring(tab: Table, bodies: dict[str, BodyIndex], number: int) -> Connection:
    K = np.eye(2) * tab.quantity("k", "stiffness", 0.0)
    C = np.eye(2) * tab.quantity("c", "damping", 0.0)
    for suffix, (i, j) in _COMPONENTS.items():
        K[i, j] = tab.quantity("k" + suffix, "stiffness", K[i, j])
        C[i, j] = tab.quantity("c" + suffix, "damping", C[i, j])
    a, b = _ends(tab, bodies)
    connection = Connection(
        name=tab.string("name", f"spring {number}"),
        kind=ConnectionKind.SPRING,
        a=a,
        b=b,
        coefficients=CoefficientTable.constant(K, C),
    )
    tab.finish()
    return connection
