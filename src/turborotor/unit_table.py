"""The units of a model file, without a unit library: a table and a small parser.

Reading a model file must not wait for pint's registry (about a second to import
and build); this table holds the units an engineer writes in a turbocharger model
(SI with prefixes, rpm, bar, cP, degC, inch, ...) and parses products, quotients,
powers and parentheses of them (``"g*cm^2"``, ``"W/(m^2*K)"``, ``"N s/m"``).
:func:`turborotor.units.parse_quantity` asks it first and falls back to pint for
any spelling it does not know, so pint still decides every other unit.

Unlike pint, the table keeps the angle as a dimension of its own: a revolution is
2 pi rad, and a shaft speed (angle per time) is told apart from a frequency (per
time). That is what lets ``"60000 rpm"`` as a frequency become 1000 Hz, not
2 pi x 1000.

Dimensions are exponent vectors over (m, kg, s, K, rad).
"""

from __future__ import annotations

import difflib
import math
import re

__all__ = ["DIMENSIONS", "close_spellings", "parse_unit", "unknown_symbols"]

Dims = tuple[float, float, float, float, float]

_ONE: Dims = (0, 0, 0, 0, 0)
_M: Dims = (1, 0, 0, 0, 0)
_KG: Dims = (0, 1, 0, 0, 0)
_S: Dims = (0, 0, 1, 0, 0)
_K: Dims = (0, 0, 0, 1, 0)
_RAD: Dims = (0, 0, 0, 0, 1)


def _mul(a: Dims, b: Dims, power: float = 1.0) -> Dims:
    return tuple(x + power * y for x, y in zip(a, b, strict=True))  # type: ignore[return-value]


_N = _mul(_mul(_KG, _M), _S, -2)
_PA = _mul(_N, _M, -2)
_J = _mul(_N, _M)
_W = _mul(_J, _S, -1)
_PER_S = _mul(_ONE, _S, -1)
_TURN = 2.0 * math.pi

#: name -> (factor to SI, dimension); ``True`` in the third place: prefixes allowed
_UNITS: dict[str, tuple[float, Dims, bool]] = {
    "m": (1.0, _M, True),
    "meter": (1.0, _M, True),
    "metre": (1.0, _M, True),
    "g": (1e-3, _KG, True),
    "gram": (1e-3, _KG, True),
    "s": (1.0, _S, True),
    "sec": (1.0, _S, False),
    "second": (1.0, _S, True),
    "min": (60.0, _S, False),
    "minute": (60.0, _S, False),
    "h": (3600.0, _S, False),
    "hr": (3600.0, _S, False),
    "hour": (3600.0, _S, False),
    "K": (1.0, _K, True),
    "kelvin": (1.0, _K, True),
    # inside a compound unit (1/degC, W/(m*degC)) a degree is a temperature step
    "degC": (1.0, _K, False),
    "°C": (1.0, _K, False),
    "celsius": (1.0, _K, False),
    "delta_degC": (1.0, _K, False),
    "degF": (5.0 / 9.0, _K, False),
    "°F": (5.0 / 9.0, _K, False),
    "delta_degF": (5.0 / 9.0, _K, False),
    "rad": (1.0, _RAD, True),
    "radian": (1.0, _RAD, True),
    "deg": (math.pi / 180.0, _RAD, False),
    "degree": (math.pi / 180.0, _RAD, False),
    "°": (math.pi / 180.0, _RAD, False),
    "rev": (_TURN, _RAD, False),
    "revolution": (_TURN, _RAD, False),
    "turn": (_TURN, _RAD, False),
    "cycle": (_TURN, _RAD, False),
    "rpm": (_TURN / 60.0, _mul(_RAD, _S, -1), False),
    "krpm": (1e3 * _TURN / 60.0, _mul(_RAD, _S, -1), False),
    "rps": (_TURN, _mul(_RAD, _S, -1), False),
    "Hz": (1.0, _PER_S, True),
    "hertz": (1.0, _PER_S, True),
    "N": (1.0, _N, True),
    "newton": (1.0, _N, True),
    "Pa": (1.0, _PA, True),
    "pascal": (1.0, _PA, True),
    "bar": (1e5, _PA, True),
    "atm": (101325.0, _PA, False),
    "psi": (6894.757293168361, _PA, False),
    "J": (1.0, _J, True),
    "joule": (1.0, _J, True),
    "W": (1.0, _W, True),
    "watt": (1.0, _W, True),
    "P": (0.1, _mul(_PA, _S), True),
    "poise": (0.1, _mul(_PA, _S), True),
    "l": (1e-3, _mul(_ONE, _M, 3), True),
    "L": (1e-3, _mul(_ONE, _M, 3), True),
    "liter": (1e-3, _mul(_ONE, _M, 3), True),
    "litre": (1e-3, _mul(_ONE, _M, 3), True),
    "in": (0.0254, _M, False),
    "inch": (0.0254, _M, False),
    "ft": (0.3048, _M, False),
    "foot": (0.3048, _M, False),
    "lb": (0.45359237, _KG, False),
    "lbf": (4.4482216152605, _N, False),
}

_PREFIXES = {
    "T": 1e12,
    "G": 1e9,
    "M": 1e6,
    "k": 1e3,
    "h": 1e2,
    "da": 1e1,
    "d": 1e-1,
    "c": 1e-2,
    "m": 1e-3,
    "u": 1e-6,
    "µ": 1e-6,
    "μ": 1e-6,
    "n": 1e-9,
    "p": 1e-12,
    "tera": 1e12,
    "giga": 1e9,
    "mega": 1e6,
    "kilo": 1e3,
    "centi": 1e-2,
    "milli": 1e-3,
    "micro": 1e-6,
    "nano": 1e-9,
}

#: SI unit of each dimension name of :data:`turborotor.units.SI_UNITS`, as
#: (factor, dimension): ``velocity`` is returned in mm/s
DIMENSIONS: dict[str, tuple[float, Dims]] = {
    "length": (1.0, _M),
    "mass": (1.0, _KG),
    "time": (1.0, _S),
    "angle": (1.0, _RAD),
    "speed": (1.0, _mul(_RAD, _S, -1)),
    "frequency": (1.0, _PER_S),
    "pressure": (1.0, _PA),
    "modulus": (1.0, _PA),
    "density": (1.0, _mul(_KG, _M, -3)),
    "inertia": (1.0, _mul(_KG, _M, 2)),
    "imbalance": (1.0, _mul(_KG, _M)),
    "stiffness": (1.0, _mul(_N, _M, -1)),
    "damping": (1.0, _mul(_mul(_N, _S), _M, -1)),
    "force": (1.0, _N),
    "viscosity": (1.0, _mul(_PA, _S)),
    "conductivity": (1.0, _mul(_mul(_W, _M, -1), _K, -1)),
    "specific_heat": (1.0, _mul(_mul(_J, _KG, -1), _K, -1)),
    "expansion": (1.0, _mul(_ONE, _K, -1)),
    "heat_transfer": (1.0, _mul(_mul(_W, _M, -2), _K, -1)),
    "power": (1.0, _W),
    "velocity": (1e-3, _mul(_M, _S, -1)),
    "acceleration": (1.0, _mul(_M, _S, -2)),
    "shear_rate": (1.0, _PER_S),
    "flow": (1.0, _mul(_mul(_ONE, _M, 3), _S, -1)),
}

_TOKEN = re.compile(
    r"\s*(?:(?P<number>\d+(?:\.\d*)?(?:[eE][-+]?\d+)?)|(?P<name>[A-Za-z_°µμ][A-Za-z_°µμ]*)"
    r"|(?P<op>\*\*|[*/^()·⋅-]))"
)


#: a factor as numerator and denominator, so that "7.5 um" is 7.5 / 1e6 (the float
#: nearest 7.5e-6), not 7.5 * 1e-6 (one unit in the last place off)
Factor = tuple[float, float]


def _fraction(value: float) -> Factor:
    return (
        (1.0, round(1.0 / value))
        if value < 1.0 and round(1.0 / value) * value == 1
        else (
            value,
            1.0,
        )
    )


def _times(a: Factor, b: Factor, power: float = 1.0) -> Factor:
    if power < 0:
        b, power = (b[1], b[0]), -power
    return a[0] * b[0] ** power, a[1] * b[1] ** power


def _symbol(name: str) -> tuple[Factor, Dims] | None:
    if name in _UNITS:
        factor, dims, _ = _UNITS[name]
        return _fraction(factor), dims
    for prefix, scale in _PREFIXES.items():
        rest = name[len(prefix) :]
        if name.startswith(prefix) and rest in _UNITS and _UNITS[rest][2]:
            return _times(_fraction(scale), _fraction(_UNITS[rest][0])), _UNITS[rest][1]
    return None


def _tokens(unit: str) -> list[tuple[str, str]] | None:
    out, pos = [], 0
    while pos < len(unit):
        match = _TOKEN.match(unit, pos)
        if match is None or match.end() == pos:
            if unit[pos:].strip() == "":
                break
            return None
        kind = match.lastgroup or ""
        out.append((kind, match.group(kind)))
        pos = match.end()
    return out


class _Parser:
    """Recursive descent over ``expr := term ((* | / | space) term)*``,
    ``term := atom ((^ | **) [-]number)?``, ``atom := name | number | ( expr )``."""

    def __init__(self, tokens: list[tuple[str, str]]) -> None:
        self.tokens = tokens
        self.pos = 0

    def peek(self) -> tuple[str, str] | None:
        return self.tokens[self.pos] if self.pos < len(self.tokens) else None

    def take(self) -> tuple[str, str]:
        self.pos += 1
        return self.tokens[self.pos - 1]

    def expr(self) -> tuple[Factor, Dims] | None:
        left = self.term()
        while left is not None and (token := self.peek()) is not None and token[1] != ")":
            divide = token[1] == "/"
            if token[1] in ("*", "/", "·", "⋅"):
                self.take()
            elif token[0] == "number":
                # "m3", "cm2": not a product with a number; the caller decides
                return None
            right = self.term()
            if right is None:
                return None
            sign = -1.0 if divide else 1.0
            left = (_times(left[0], right[0], sign), _mul(left[1], right[1], sign))
        return left

    def term(self) -> tuple[Factor, Dims] | None:
        atom = self.atom()
        token = self.peek()
        if atom is None or token is None or token[1] not in ("^", "**"):
            return atom
        self.take()
        sign = 1.0
        if (token := self.peek()) is not None and token[1] == "-":
            self.take()
            sign = -1.0
        if (token := self.peek()) is None or token[0] != "number":
            return None
        power = sign * float(self.take()[1])
        return _times((1.0, 1.0), atom[0], power), _mul(_ONE, atom[1], power)

    def atom(self) -> tuple[Factor, Dims] | None:
        if self.peek() is None:
            return None
        kind, text = self.take()
        if kind == "name":
            return _symbol(text)
        if kind == "number":
            return (float(text), 1.0), _ONE
        if text == "(":
            inner = self.expr()
            if inner is None or (close := self.peek()) is None or close[1] != ")":
                return None
            self.take()
            return inner
        return None


def parse_unit(unit: str) -> tuple[Factor, Dims] | None:
    """The SI factor and dimension of ``unit``, or ``None`` if the table cannot read it.

    Parameters
    ----------
    unit : str
        A unit expression, e.g. ``"g*cm^2"``, ``"W/(m^2*K)"``, ``"1/K"``.

    Returns
    -------
    tuple or None
        ``((num, den), dims)``: one ``unit`` is ``num / den`` SI units of dimension
        ``dims`` (exponents of m, kg, s, K, rad); ``None`` for a symbol or syntax the
        table does not know (the caller then asks pint).

    Examples
    --------
    >>> parse_unit("N*s/mm")
    ((1000.0, 1.0), (0.0, 1.0, -1.0, 0.0, 0.0))
    >>> parse_unit("furlong") is None
    True
    """
    tokens = _tokens(unit)
    if not tokens:
        return None
    parser = _Parser(tokens)
    try:
        result = parser.expr()
    except (OverflowError, ZeroDivisionError):
        return None
    if result is None or parser.pos != len(tokens):
        return None
    factor, dims = result
    if not all(math.isfinite(f) and f > 0 for f in factor):
        return None
    return factor, tuple(float(d) for d in dims)  # type: ignore[return-value]


def unknown_symbols(unit: str) -> list[str]:
    """The unit symbols in ``unit`` that the table does not know (with or without a
    prefix), in order; empty where every symbol is known.

    Examples
    --------
    >>> unknown_symbols("mmm"), unknown_symbols("N*s/mm"), unknown_symbols("kg/furlong^3")
    (['mmm'], [], ['furlong'])
    """
    tokens = _tokens(unit) or []
    return [text for kind, text in tokens if kind == "name" and _symbol(text) is None]


#: the prefixes offered in a did-you-mean (the others are rare in a model file)
_SUGGESTED_PREFIXES = ("k", "M", "G", "m", "u", "µ", "n", "c")


def close_spellings(symbol: str, n: int = 3) -> list[str]:
    """Spellings the table knows that are close to ``symbol`` (a did-you-mean), best first.

    Examples
    --------
    >>> close_spellings("mmm")[0]
    'mm'
    """
    known = list(_UNITS)
    known += [p + name for name, (_, _, prefixed) in _UNITS.items() if prefixed
              for p in _SUGGESTED_PREFIXES]  # fmt: skip
    exact_case = difflib.get_close_matches(symbol, known, n=n, cutoff=0.6)
    folded = {k.lower(): k for k in known}
    other_case = [folded[k] for k in difflib.get_close_matches(symbol.lower(), folded, n=n)]
    return list(dict.fromkeys(exact_case + other_case))[:n]
