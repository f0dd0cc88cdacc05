"""What a command need not import: pint and dask, asked for by xarray's checks.

xarray asks whether an array is a pint Quantity, a dask array or a dask
collection (on building an index, on converting a variable) and imports pint
(about 0.3 s, a fifth of a short command) or dask to find out; on writing a netCDF
file it asks which dask scheduler runs and imports dask and dask.distributed (about
0.2 s more). A process that has not imported a module holds none of its arrays, and
the results of turborotor's analyses never hold one. :func:`skip_duck_array_checks`
therefore records "no such arrays" in xarray's cache of array modules for each of
the two not imported yet, and answers "not a dask collection" and "no scheduler"
while dask is not imported: the answers xarray gives where dask is not installed.
Where xarray keeps these elsewhere (another version), nothing changes: the checks
only cost their imports.

It is for the commands that run analyses; ``turborotor study`` uses dask and does
not call it.
"""

from __future__ import annotations

import sys

__all__ = ["skip_duck_array_checks"]

#: the array modules xarray imports to recognise their arrays
_MODULES = ("pint", "dask")


def skip_duck_array_checks() -> None:
    """Tell xarray that no pint or dask arrays exist here, for each not imported yet."""
    from xarray.namedarray import pycompat

    cache = getattr(pycompat, "_cached_duck_array_modules", None)
    module = getattr(pycompat, "DuckArrayModule", None)
    version = getattr(pycompat, "Version", None)
    if isinstance(cache, dict) and module is not None and version is not None:
        for name in _MODULES:
            if name in sys.modules or name in cache:
                continue
            absent = module.__new__(module)
            absent.module, absent.version, absent.type = None, version("0"), ()
            absent.available = False
            cache[name] = absent
    _skip_scheduler_check()


def _skip_scheduler_check() -> None:
    """Answer xarray's dask questions without importing dask while it is not imported:
    no dask collection (a dask array's check) and no scheduler (the netCDF writer's)."""
    try:
        from xarray.backends import locks, writers
        from xarray.namedarray import utils
    except ImportError:  # another version of xarray: it asks elsewhere
        return
    _answer_without_dask(utils, "is_dask_collection", False)
    for module in (locks, writers):  # the writer's lock asks too
        _answer_without_dask(module, "get_dask_scheduler", None)


def _answer_without_dask(module, name: str, answer) -> None:
    """Make ``module.name`` return ``answer`` while dask is not imported."""
    asked = getattr(module, name, None)
    if asked is None or getattr(asked, "_lean", False):
        return

    def lean(*args, **kwargs):
        return answer if "dask" not in sys.modules else asked(*args, **kwargs)

    lean._lean = True
    setattr(module, name, lean)
