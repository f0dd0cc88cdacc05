"""What a command need not import: pint, asked for by xarray's duck-array checks.

On building an index or converting a variable, xarray asks whether an array is a
pint Quantity, and imports pint to find out (about 0.3 s, a fifth of a short
command). A process that has not imported pint holds no pint Quantity, and the
results of turborotor never hold one: :func:`skip_pint_check` records the answer
"no such arrays" in xarray's cache of array modules while pint is not imported,
so that no command imports it for xarray. Where xarray keeps that cache otherwise
(another version), nothing changes: the check only costs its import.
"""

from __future__ import annotations

import sys

__all__ = ["skip_pint_check"]


def skip_pint_check() -> None:
    """Tell xarray that no pint arrays exist here, unless pint is imported already."""
    if "pint" in sys.modules:
        return
    from xarray.namedarray import pycompat

    cache = getattr(pycompat, "_cached_duck_array_modules", None)
    module = getattr(pycompat, "DuckArrayModule", None)
    version = getattr(pycompat, "Version", None)
    if not isinstance(cache, dict) or module is None or version is None or "pint" in cache:
        return
    absent = module.__new__(module)
    absent.module, absent.version, absent.type, absent.available = None, version("0"), (), False
    cache["pint"] = absent
