"""Save and reopen analysis results as netCDF files that every reader can open.

netCDF has no complex type that all readers share, and its attributes hold only
strings, numbers and arrays. :func:`save_dataset` therefore stores each complex
variable ``v`` as two real variables ``v_real`` and ``v_imag`` (marked with the
attribute ``complex_part``), turns attributes that netCDF cannot hold into
strings, and records the model file's text, its path and the program version in
the global attributes, so that every saved result can be traced to its inputs.
Every file gets the CF-style attributes of :mod:`turborotor.io.conventions`
(``Conventions``, ``title``, ``source``, ``history``; ``long_name`` and ``units``
on every variable and coordinate).
:func:`open_dataset` undoes the split.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import xarray as xr

import turborotor
from turborotor.io.conventions import cf_attributes

if TYPE_CHECKING:
    from turborotor.model import Turbocharger

__all__ = ["ENGINE", "open_dataset", "save_dataset"]

ENGINE = "h5netcdf"
_PART = "complex_part"


def _plain_attr(value: Any) -> Any:
    """An attribute value that netCDF can store (bool -> int, None -> '', dict -> JSON)."""
    if isinstance(value, bool | np.bool_):
        return int(value)
    if value is None:
        return ""
    if isinstance(value, dict):
        return json.dumps(value, default=str)
    if isinstance(value, str | int | float | np.number | np.ndarray):
        return value
    if isinstance(value, list | tuple):
        items = [_plain_attr(v) for v in value]
        if all(isinstance(v, int | float) for v in items) or all(isinstance(v, str) for v in items):
            return list(items)
        return json.dumps(items, default=str)
    return str(value)


def _plain_attrs(attrs: dict[str, Any]) -> dict[str, Any]:
    return {key: _plain_attr(value) for key, value in attrs.items()}


def split_complex(ds: xr.Dataset) -> xr.Dataset:
    """``ds`` with each complex variable or coordinate ``v`` as ``v_real`` and ``v_imag``."""
    out = ds.copy()
    for name in list(out.variables):
        var = out[name]
        if not np.iscomplexobj(var.values):
            continue
        is_coord = name in out.coords
        parts = {}
        for part, values in (("real", var.real), ("imag", var.imag)):
            part_var = values.copy()
            part_var.attrs = {**var.attrs, _PART: part}
            parts[f"{name}_{part}"] = part_var.variable
        out = out.drop_vars(name)
        out = out.assign_coords(parts) if is_coord else out.assign(parts)
    return out


def join_complex(ds: xr.Dataset) -> xr.Dataset:
    """Undo :func:`split_complex`."""
    out = ds
    for name in list(ds.variables):
        if ds[name].attrs.get(_PART) != "real" or not name.endswith("_real"):
            continue
        base = name[: -len("_real")]
        imag = f"{base}_imag"
        if imag not in ds.variables:
            continue
        joined = ds[name].variable + 1j * ds[imag].variable
        joined.attrs = {k: v for k, v in ds[name].attrs.items() if k != _PART}
        if str(joined.attrs.get("long_name", "")).endswith(", real part"):
            joined.attrs["long_name"] = joined.attrs["long_name"][: -len(", real part")]
        is_coord = name in ds.coords
        out = out.drop_vars([name, imag])
        out = out.assign_coords({base: joined}) if is_coord else out.assign({base: joined})
    return out


def save_dataset(ds: xr.Dataset, path: str | Path, model: Turbocharger | None = None) -> Path:
    """Write ``ds`` to the netCDF file ``path`` (h5netcdf engine).

    Parameters
    ----------
    ds : xarray.Dataset
        A result; complex variables are stored as real and imaginary parts.
    path : str or Path
        Target file; its folder is created if needed.
    model : Turbocharger, optional
        The model that made the result: its name, and the path and text of its
        model file, go into the global attributes ``model_name``,
        ``model_path`` and ``model_file``.

    Returns
    -------
    Path
        The file written.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    out = split_complex(ds)
    attrs = dict(ds.attrs)
    attrs["turborotor_version"] = turborotor.__version__
    if model is not None:
        attrs["model_name"] = model.name
        if model.source is not None:
            attrs["model_path"] = model.source.path
            attrs["model_file"] = model.source.text
    out.attrs = attrs
    out = cf_attributes(out)
    for name in out.variables:
        out[name].attrs = _plain_attrs(out[name].attrs)
    out.attrs = _plain_attrs(out.attrs)
    out.to_netcdf(path, engine=ENGINE)
    return path


def open_dataset(path: str | Path) -> xr.Dataset:
    """Read a file written by :func:`save_dataset` into memory, complex values rejoined.

    Parameters
    ----------
    path : str or Path

    Returns
    -------
    xarray.Dataset
        Fully loaded (the file is closed on return).
    """
    with xr.open_dataset(path, engine=ENGINE) as ds:
        loaded = ds.load()
    return join_complex(loaded)
