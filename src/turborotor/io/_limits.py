"""What a model file may hold: sizes that fit in memory and magnitudes that are physical.

A file is refused, with its line, before anything is allocated for it: a count of
elements or speeds that no computer holds would otherwise end in a
``MemoryError``, a length of 1e300 m in overflowing matrices, and a NaN in results
that look computed. The bounds are generous (a turbocharger model needs a few
dozen elements and lengths between a micrometre and a metre); they catch typing
slips and corrupted files, not unusual designs.
"""

from __future__ import annotations

__all__ = [
    "MAX_BODY_ELEMENTS",
    "MAX_EXTENDS_DEPTH",
    "MAX_FILE_BYTES",
    "MAX_GRID_CELLS",
    "MAX_INTEGER",
    "MAX_NESTING",
    "MAX_SPEEDS",
    "MAX_WORKERS",
    "PLAUSIBLE",
    "TEMPERATURE_MIN_C",
]

#: largest model file read, bytes (the shipped Case B file is 19 kB)
MAX_FILE_BYTES = 4 * 1024 * 1024
#: deepest table or array nesting in a file (the format itself needs 4)
MAX_NESTING = 32
#: longest chain of ``extends`` files
MAX_EXTENDS_DEPTH = 16
#: beam elements of one body: dense eigenproblems of 4 DOF per station stay below
#: 1 GB (8000^2 doubles) and a few minutes
MAX_BODY_ELEMENTS = 2000
#: speeds of one sweep or one coefficient table
MAX_SPEEDS = 100_000
#: any integer field (counts, grid sizes, numbers of modes)
MAX_INTEGER = 1_000_000
#: integers of the THD solver settings (grid cells, iterations, workers); the
#: defaults are 4 to 180
MAX_GRID_CELLS = 10_000
#: processes of a parallel sweep
MAX_WORKERS = 1024

#: absolute zero in the degrees Celsius that temperatures are kept in
TEMPERATURE_MIN_C = -273.15

#: dimension -> (smallest, largest) magnitude of a non-zero value, SI (velocity in
#: mm/s, as :func:`turborotor.units.parse_quantity` returns it)
PLAUSIBLE: dict[str, tuple[float, float]] = {
    "length": (1e-10, 1e3),
    "mass": (1e-12, 1e6),
    "time": (1e-12, 1e7),
    "angle": (1e-12, 1e4),
    "speed": (1e-6, 1e8),
    "frequency": (1e-6, 1e9),
    "pressure": (1e-6, 1e12),
    "modulus": (1e3, 1e13),
    "density": (1e-6, 1e5),
    "inertia": (1e-18, 1e6),
    "imbalance": (1e-15, 1e3),
    "stiffness": (1e-6, 1e15),
    "damping": (1e-9, 1e12),
    "force": (1e-9, 1e9),
    "viscosity": (1e-9, 1e6),
    "conductivity": (1e-6, 1e5),
    "specific_heat": (1e-3, 1e6),
    "expansion": (1e-12, 1e-1),
    "heat_transfer": (1e-6, 1e9),
    "power": (1e-9, 1e12),
    "velocity": (1e-9, 1e9),
    "acceleration": (1e-9, 1e6),
    "shear_rate": (1e-9, 1e12),
    "flow": (1e-15, 1e3),
    "temperature_difference": (1e-9, 1e4),
}
