"""Units at the boundary: parse engineering strings ("7.5 um", "240 krpm") into SI floats.

Only the model-file reader and the command line call this module; everything inside
the program works in SI floats (m, kg, s, Pa, W, rad/s). Temperatures are the one
exception: they are kept in degrees Celsius inside, because every correlation of the
source (viscosity law, thermal growth from 20 degC) is written in degC and only
differences enter the heat balances.

The units a model file is written in are read from the program's own table
(:mod:`turborotor.unit_table`), which needs neither pint nor numpy; pint is imported
lazily, for the spellings the table does not know, so that ``import turborotor``
and the refusal of a bad model file stay fast.
"""

from __future__ import annotations

import math
import re
from functools import lru_cache
from typing import TYPE_CHECKING

from turborotor.unit_table import DIMENSIONS, close_spellings, parse_unit, unknown_symbols

if TYPE_CHECKING:
    import numpy as np

__all__ = [
    "RAD_S_PER_RPM",
    "UNIT_ALIASES",
    "UnitError",
    "normalise_unit",
    "parse_quantity",
    "rad_s_to_hz",
    "rad_s_to_rpm",
    "registry",
    "rpm_to_rad_s",
]

#: one revolution per minute in rad/s
RAD_S_PER_RPM = 2.0 * math.pi / 60.0

#: significant digits kept when a speed in rad/s is written back in rpm
_RPM_DIGITS = 12

_ROTATIONAL = re.compile(r"rad|rev|rpm|rps|deg|cycle|turn")
_NUMBER = re.compile(r"^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(.*?)\s*$")

#: target dimension name -> SI unit string understood by pint
SI_UNITS: dict[str, str] = {
    "length": "m",
    "mass": "kg",
    "time": "s",
    "angle": "rad",
    "speed": "rad/s",
    "angular_acceleration": "rad/s^2",
    "frequency": "Hz",
    "pressure": "Pa",
    "modulus": "Pa",
    "density": "kg/m^3",
    "inertia": "kg*m^2",
    "imbalance": "kg*m",
    "stiffness": "N/m",
    "damping": "N*s/m",
    "force": "N",
    "viscosity": "Pa*s",
    "conductivity": "W/(m*K)",
    "specific_heat": "J/(kg*K)",
    "expansion": "1/K",
    "heat_transfer": "W/(m^2*K)",
    "power": "W",
    "velocity": "mm/s",
    "acceleration": "m/s^2",
    "shear_rate": "1/s",
    "flow": "m^3/s",
    "dimensionless": "",
}


#: common spellings of units (compared without case and spaces) -> pint's spelling.
#: Only whole unit strings are listed whose meaning does not depend on case; SI
#: prefixes stay case-sensitive elsewhere ("MPa" is not "mPa", "Mg" is not "mg").
UNIT_ALIASES: dict[str, str] = {
    **dict.fromkeys(("rpm", "r/min", "rev/min", "revs/min", "revolutions/min", "u/min"), "rpm"),
    **dict.fromkeys(("krpm", "krev/min", "1000rpm"), "krpm"),
    **dict.fromkeys(("rps", "r/s", "rev/s", "revs/s", "rev/sec", "revolutions/s"), "rps"),
    **dict.fromkeys(("rad/s", "rad/sec", "rad*s^-1", "rads^-1"), "rad/s"),
    "hz": "Hz",
    "khz": "kHz",
    **dict.fromkeys(("kg/m3", "kg/m^3", "kg/m**3", "kg*m^-3", "kgm^-3", "kgm-3"), "kg/m^3"),
    **dict.fromkeys(("g/cm3", "g/cm^3", "g/cc", "g/cm**3"), "g/cm^3"),
    **dict.fromkeys(("degc", "°c", "degreesc", "degreec", "celsius", "deg_c", "ºc"), "degC"),
    **dict.fromkeys(("degf", "°f", "degreesf", "fahrenheit", "ºf"), "degF"),
    **dict.fromkeys(("kelvin", "degk"), "K"),
    **dict.fromkeys(("deg", "degree", "degrees", "°", "º"), "deg"),
    **dict.fromkeys(("kpa",), "kPa"),
    **dict.fromkeys(("gpa",), "GPa"),
    **dict.fromkeys(("bar", "bars"), "bar"),
    **dict.fromkeys(("n*s/m", "ns/m", "n.s/m", "n-s/m"), "N*s/m"),
    **dict.fromkeys(("pa*s", "pas", "pa.s", "pa-s"), "Pa*s"),
    **dict.fromkeys(("mpa*s", "mpas", "mpa.s"), "mPa*s"),
    **dict.fromkeys(("micron", "microns", "µm", "μm"), "um"),
}  # fmt: skip

#: a unit symbol followed directly by an exponent 2 or 3 ("m3", "cm2")
_BARE_EXPONENT = re.compile(r"(?<=[A-Za-zµμ])([23])(?![\d.])")


def normalise_unit(unit: str) -> str:
    """The spelling pint reads for a common way of writing ``unit``.

    :data:`UNIT_ALIASES` is looked up without case and spaces (``"RPM"``,
    ``"rev/min"``, ``"kg/m3"``, ``"deg C"``, ``"°C"``); otherwise a bare exponent
    after a unit symbol gets its caret (``"g*cm2"`` -> ``"g*cm^2"``) and the rest is
    left to pint, case-sensitive.

    Examples
    --------
    >>> normalise_unit("RPM"), normalise_unit("kg/m3"), normalise_unit("deg C")
    ('rpm', 'kg/m^3', 'degC')
    >>> normalise_unit("g*cm2")
    'g*cm^2'
    """
    key = "".join(unit.split()).lower()
    if key in UNIT_ALIASES:
        return UNIT_ALIASES[key]
    return _BARE_EXPONENT.sub(r"^\1", unit)


class UnitError(ValueError):
    """A value whose unit is missing, unknown or of the wrong dimension."""


@lru_cache(maxsize=1)
def registry():
    """The shared pint registry, with the units turbocharger engineers use."""
    import pint

    ureg = pint.UnitRegistry(autoconvert_offset_to_baseunit=True)
    ureg.define("krpm = 1000 * revolution / minute")
    ureg.define("um_ = micrometer")
    return ureg


def _like(values: np.ndarray, template):
    """``values`` as a float where ``template`` was a scalar, else as an array."""
    import numpy as np

    return float(values) if np.ndim(template) == 0 else values


def rpm_to_rad_s(rpm):
    """Shaft speed in rad/s of ``rpm`` (float or array) revolutions per minute."""
    import numpy as np

    return _like(np.asarray(rpm, dtype=float) * RAD_S_PER_RPM, rpm)


def rad_s_to_rpm(speed):
    """Shaft speed in rpm of ``speed`` rad/s (float or array), as a model file wrote it.

    The quotient is rounded to 12 significant digits (through its decimal form), which
    undoes the rounding of the rpm -> rad/s conversion: a file's ``"30 krpm"`` comes
    back as exactly ``30000.0``, not 29999.999999999996, so that
    ``ds.sel(speed=30000)`` finds it. Twelve digits lie far below any speed's meaning
    and above the round trip's noise in the 16th.

    Examples
    --------
    >>> rad_s_to_rpm(rpm_to_rad_s(30000.0))
    30000.0
    >>> rad_s_to_rpm(rpm_to_rad_s(1234.56789))
    1234.56789
    """
    import numpy as np

    rpm = np.asarray(speed, dtype=float) / RAD_S_PER_RPM
    rounded = np.array([float(f"{v:.{_RPM_DIGITS}g}") for v in rpm.ravel()]).reshape(rpm.shape)
    return _like(rounded, speed)


def rad_s_to_hz(speed):
    """Rotation frequency in Hz (revolutions per second) of ``speed`` rad/s."""
    import numpy as np

    return _like(np.asarray(speed, dtype=float) / (2.0 * math.pi), speed)


def parse_quantity(text: str | float | int, dimension: str) -> float:
    """Parse ``text`` and return its value in the SI unit of ``dimension``.

    Parameters
    ----------
    text : str or float
        A number followed by its unit, as engineers write it: ``"6 mm"``,
        ``"28 g*cm^2"``, ``"240 krpm"``, ``"120 degC"``. A bare number is accepted
        only for ``dimension="dimensionless"``.
    dimension : str
        A key of :data:`SI_UNITS`, or ``"temperature"`` (returned in degC) or
        ``"temperature_difference"`` (returned in K).

    Returns
    -------
    float
        The value in SI (temperatures in degC).

    Raises
    ------
    UnitError
        If the unit is missing, unknown or of another dimension.

    Examples
    --------
    >>> parse_quantity("7.5 um", "length")
    7.5e-06
    >>> round(parse_quantity("240 krpm", "speed"), 3)
    25132.741
    >>> round(parse_quantity("4 kHz", "speed"), 3)
    25132.741
    """
    if isinstance(text, bool):
        raise UnitError(f"expected a quantity with a unit, got {text!r}")
    if isinstance(text, int | float):
        if dimension == "dimensionless":
            return float(text)
        raise UnitError(
            f"{text!r} has no unit; write it with a unit, e.g. '{text} {_example(dimension)}'"
        )
    if not isinstance(text, str):
        raise UnitError(f"expected a string such as '6 mm', got {type(text).__name__} {text!r}")
    match = _NUMBER.match(text)
    if match is None:
        raise UnitError(f"cannot read a number at the start of {text!r}")
    value, unit = float(match.group(1)), normalise_unit(match.group(2).strip())
    if dimension == "dimensionless":
        if unit in ("", "-", "1"):
            return value
        if unit == "%":
            return value / 100.0
    if not unit:
        raise UnitError(
            f"{text!r} has no unit; write it with a unit, e.g. '{value:g} {_example(dimension)}'"
        )
    known = _from_table(value, unit, dimension, text)
    if known is not None:
        return known
    _refuse_unknown_to_both(unit, text)
    ureg = registry()
    import pint

    try:
        if dimension in ("temperature", "temperature_difference"):
            target = "degC" if dimension == "temperature" else "kelvin"
            unit = {"C": "degC", "°C": "degC", "F": "degF", "°F": "degF"}.get(unit, unit)
            if dimension == "temperature_difference" and unit in ("degC", "delta_degC"):
                return value
            return float(ureg.Quantity(value, unit).to(target).magnitude)
        quantity = ureg.Quantity(value, unit)
        if dimension == "frequency" and _ROTATIONAL.search(unit):
            # a rotation rate asked for as a frequency: revolutions per second
            return float(quantity.to("rad/s").magnitude) / (2.0 * math.pi)
        if dimension == "speed" and not _ROTATIONAL.search(unit):
            # pint holds the radian dimensionless, so "4 kHz" would become 4,000 rad/s;
            # a shaft speed in Hz means revolutions per second.
            return float(quantity.to("Hz").magnitude) * 2.0 * math.pi
        if dimension == "angular_acceleration" and not _ROTATIONAL.search(unit):
            return float(quantity.to("Hz/s").magnitude) * 2.0 * math.pi  # "200 Hz/s" likewise
        return float(quantity.to(SI_UNITS[dimension]).magnitude)
    except KeyError:
        raise ValueError(f"unknown dimension {dimension!r}") from None
    except pint.errors.UndefinedUnitError:
        raise UnitError(f"unknown unit {unit!r} in {text!r}") from None
    except pint.errors.DimensionalityError:
        raise UnitError(
            f"{text!r} is not a {dimension.replace('_', ' ')} (expected a unit like "
            f"'{_example(dimension)}')"
        ) from None
    except (pint.errors.PintError, AttributeError, TypeError, ValueError) as exc:
        raise UnitError(f"cannot read {text!r}: {exc}") from None


#: unit prefixes pint reads before a unit's name (its symbols and names)
_PINT_PREFIXES = (
    "Y", "Z", "E", "P", "T", "G", "M", "k", "h", "da", "d", "c", "m", "u", "µ", "μ", "n",
    "p", "f", "a", "z", "y", "Ki", "Mi", "Gi", "yotta", "zetta", "exa", "peta", "tera",
    "giga", "mega", "kilo", "hecto", "deca", "deka", "deci", "centi", "milli", "micro",
    "nano", "pico", "femto", "atto",
)  # fmt: skip


@lru_cache(maxsize=1)
def _pint_words() -> frozenset[str] | None:
    """Every word of pint's unit definition files (names, symbols, aliases, and more),
    read as text without importing pint; None where they cannot be found."""
    import importlib.util
    from pathlib import Path

    try:
        spec = importlib.util.find_spec("pint")
    except (ImportError, ValueError):
        return None
    if spec is None or spec.origin is None:
        return None
    words: set[str] = set()
    for name in ("default_en.txt", "constants_en.txt"):
        try:
            text = (Path(spec.origin).parent / name).read_text(encoding="utf-8")
        except OSError:
            return None
        words.update(re.findall(r"[^\W\d][\w°µμΩ]*", text))
    return frozenset(words)


def _pint_may_know(symbol: str) -> bool:
    """Whether pint could read ``symbol``: it, or it without a prefix or a plural
    ``s``, is a word of pint's definitions (True where those cannot be read)."""
    words = _pint_words()
    if words is None:
        return True
    stems = {symbol, symbol[:-1] if symbol.endswith("s") else symbol}
    for stem in list(stems):
        stems.update(stem[len(p) :] for p in _PINT_PREFIXES if stem.startswith(p))
    return any(stem in words for stem in stems if stem)


def _refuse_unknown_to_both(unit: str, text: str) -> None:
    """Refuse, without importing pint, a unit with a symbol that neither the own table
    nor pint's definitions hold (a misspelling such as ``"mmm"``), with the table's
    closest spellings as a did-you-mean."""
    unknown = [s for s in unknown_symbols(unit) if not _pint_may_know(s)]
    if not unknown:
        return
    close = close_spellings(unknown[0])
    hint = f"; did you mean {' or '.join(repr(c) for c in close)}?" if close else ""
    raise UnitError(f"unknown unit {unit!r} in {text!r}{hint}")


_TEMPERATURES = {
    "degC": (1.0, 0.0),
    "°C": (1.0, 0.0),
    "C": (1.0, 0.0),
    "K": (1.0, -273.15),
    "kelvin": (1.0, -273.15),
}
_TEMPERATURE_STEPS = {"degC": 1.0, "delta_degC": 1.0, "K": 1.0, "kelvin": 1.0}


def _from_table(value: float, unit: str, dimension: str, text: str) -> float | None:
    """``value`` of ``unit`` in the SI unit of ``dimension`` by the own unit table
    (:mod:`turborotor.unit_table`); ``None`` where the table cannot tell (pint decides).

    A shaft speed in Hz (or any per-time unit) is revolutions per second; a frequency
    in rpm (or any angle per time) is its revolutions per second. A unit that differs
    from the dimension only in the angle is left to pint, which holds the radian
    dimensionless, so that what pint accepted stays accepted.
    """
    if dimension == "temperature":
        if unit not in _TEMPERATURES:
            return None
        scale, offset = _TEMPERATURES[unit]
        return value * scale + offset
    if dimension == "temperature_difference":
        return value * _TEMPERATURE_STEPS[unit] if unit in _TEMPERATURE_STEPS else None
    parsed = parse_unit(unit)
    if parsed is None or dimension not in DIMENSIONS:
        return None
    (num, den), dims = parsed
    target, want = DIMENSIONS[dimension]
    turns = dims[4] - want[4]
    if dimension == "speed" and turns == -1:
        num, turns = num * 2.0 * math.pi, 0
    elif dimension == "frequency" and turns == 1:
        den, turns = den * 2.0 * math.pi, 0
    if dims[:4] != want[:4]:
        raise UnitError(
            f"{text!r} is not a {dimension.replace('_', ' ')} (expected a unit like "
            f"'{_example(dimension)}')"
        )
    return value * num / (den * target) if turns == 0 else None


_EXAMPLES = {
    "length": "mm",
    "mass": "g",
    "speed": "krpm",
    "angular_acceleration": "rpm/s",
    "pressure": "bar",
    "modulus": "GPa",
    "density": "kg/m^3",
    "inertia": "g*cm^2",
    "imbalance": "g*mm",
    "stiffness": "N/m",
    "damping": "N*s/m",
    "viscosity": "cP",
    "temperature": "degC",
    "temperature_difference": "K",
    "angle": "deg",
    "force": "N",
    "conductivity": "W/(m*K)",
    "specific_heat": "J/(kg*K)",
    "expansion": "1/K",
    "heat_transfer": "W/(m^2*K)",
    "velocity": "mm/s",
    "shear_rate": "1/s",
}


def _example(dimension: str) -> str:
    return _EXAMPLES.get(dimension, SI_UNITS.get(dimension, ""))
