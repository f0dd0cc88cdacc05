"""A folder of entries: the :class:`~turborotor.store.Store` that survives the process.

Each entry ``KEY`` is one file ``KEY.npz``, an uncompressed numpy zip archive that
``numpy.load`` opens: its arrays ``v0``, ``v1``, ... are the Dataset's variables and
coordinates, its ``header`` a JSON text (as bytes) with what the arrays do not say
(names, dims, which are coordinates, every attribute with its type, the key and the
fingerprint), and its ``sha256`` the SHA-256 of the header and of every array's
bytes, dtype and shape. It writes in milliseconds where netCDF through h5netcdf
takes seconds for the ~110 variables of a THD speed, and reads back every
variable, coordinate, dim, dtype (bool, integers, strings included) and attribute
exactly. A file is written under a temporary name and renamed, so an interrupted
write leaves no entry; a file that is nevertheless truncated, corrupted or
altered fails its checksum or cannot be read, and is reported as a
:class:`~turborotor.store.DamagedEntryError` naming it, never reused.
"""

from __future__ import annotations

import hashlib
import json
import os
import struct
import zipfile
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr

from turborotor.store import DamagedEntryError, StaleEntryError, check_key

__all__ = ["FORMAT", "DirectoryStore", "read_entry", "write_entry"]

#: the format name in every header; another one is refused as damaged
FORMAT = "turborotor-store-1"
_SUFFIX = ".npz"


def _encoded(value: Any) -> Any:
    """An attribute value as JSON that :func:`_decoded` turns back into the same type."""
    if value is None or type(value) in (bool, int, float, str):
        return value
    if isinstance(value, complex | np.complexfloating):
        inner = {"type": "complex", "value": [float(value.real), float(value.imag)]}
        return inner if type(value) is complex else {**inner, "dtype": value.dtype.str}
    if isinstance(value, np.generic):
        if value.dtype.kind not in "biufU":
            raise TypeError(f"cannot store an attribute of dtype {value.dtype}")
        return {"type": "numpy", "dtype": value.dtype.str, "value": value.item()}
    if isinstance(value, np.ndarray):
        if value.dtype.kind not in "biufcU":
            raise TypeError(f"cannot store an attribute array of dtype {value.dtype}")
        return {
            "type": "ndarray",
            "dtype": value.dtype.str,
            "shape": list(value.shape),
            "value": _encoded(value.ravel().tolist()),
        }
    if isinstance(value, list | tuple):
        return {"type": type(value).__name__, "value": [_encoded(v) for v in value]}
    if isinstance(value, dict) and all(isinstance(k, str) for k in value):
        return {"type": "dict", "value": {k: _encoded(v) for k, v in value.items()}}
    raise TypeError(f"cannot store an attribute of type {type(value).__name__}")


def _decoded(value: Any) -> Any:
    if not isinstance(value, dict):
        return value
    kind, inner = value["type"], value["value"]
    if kind == "complex":
        number = complex(*inner)
        return np.dtype(value["dtype"]).type(number) if "dtype" in value else number
    if kind == "numpy":
        return np.dtype(value["dtype"]).type(inner)
    if kind == "ndarray":
        return np.array(_decoded(inner), dtype=value["dtype"]).reshape(value["shape"])
    if kind in ("list", "tuple"):
        items = [_decoded(v) for v in inner]
        return items if kind == "list" else tuple(items)
    if kind == "dict":
        return {k: _decoded(v) for k, v in inner.items()}
    raise ValueError(f"unknown attribute type {kind!r}")


def _stored_values(name: str, var: xr.Variable) -> tuple[np.ndarray, str | None]:
    """The array to write for a variable, and the dtype to restore (object strings)."""
    values = np.asarray(var.values)
    if values.dtype.kind == "O":
        if not all(isinstance(x, str) for x in values.ravel()):
            raise TypeError(f"variable {name!r}: only strings are stored from object arrays")
        return np.asarray(values.tolist(), dtype=str).reshape(values.shape), "object"
    if values.dtype.kind not in "biufcUS":
        raise TypeError(f"variable {name!r}: cannot store dtype {values.dtype}")
    return (values if values.flags.c_contiguous else values.copy(order="C")), None


def _digest(header: bytes, arrays: list[np.ndarray]) -> str:
    """SHA-256 of the header and of every array's dtype, shape and bytes."""
    h = hashlib.sha256(header)
    for a in arrays:
        h.update(f"{a.dtype.str}{a.shape}".encode())
        h.update(np.ascontiguousarray(a).reshape(-1).view(np.uint8).data)
    return h.hexdigest()


def _text(data: bytes) -> np.ndarray:
    return np.frombuffer(data, dtype=np.uint8)


def write_entry(path: str | Path, dataset: xr.Dataset, *, key: str, fingerprint: str) -> Path:
    """Write ``dataset`` to the entry file ``path`` (module notes), via a temporary name."""
    path = Path(path)
    arrays, variables = [], []
    for name, var in dataset.variables.items():
        values, restore = _stored_values(str(name), var)
        arrays.append(values)
        variables.append(
            {
                "name": name,
                "coord": name in dataset.coords,
                "dims": list(var.dims),
                "restore": restore,
                "attrs": _encoded(dict(var.attrs)),
            }
        )
    header = json.dumps(
        {
            "format": FORMAT,
            "key": key,
            "fingerprint": fingerprint,
            "attrs": _encoded(dict(dataset.attrs)),
            "variables": variables,
        },
        allow_nan=True,
    ).encode()
    members = {f"v{i}": a for i, a in enumerate(arrays)}
    members["header"] = _text(header)
    members["sha256"] = _text(_digest(header, arrays).encode())
    partial = path.with_name(path.name + ".partial")
    with open(partial, "wb") as f:
        np.savez(f, **members)
    os.replace(partial, path)
    return path


def _variables(header: dict, arrays: list[np.ndarray]) -> tuple[dict, dict]:
    data, coords = {}, {}
    for spec, values in zip(header["variables"], arrays, strict=True):
        if spec["restore"] == "object":
            values = values.astype(object)
        var = xr.Variable(tuple(spec["dims"]), values, _decoded(spec["attrs"]))
        (coords if spec["coord"] else data)[spec["name"]] = var
    return data, coords


#: what reading a truncated, corrupted or foreign file can raise
_UNREADABLE = (OSError, EOFError, KeyError, TypeError, ValueError, zipfile.BadZipFile, struct.error)


def _one_line(exc: BaseException) -> str:
    return " ".join(str(exc).split()) or type(exc).__name__


def _parsed(path: Path) -> tuple[xr.Dataset, str, str]:
    with open(path, "rb") as f, np.load(f, allow_pickle=False) as npz:
        header_bytes = npz["header"].tobytes()
        digest = npz["sha256"].tobytes().decode()
        header = json.loads(header_bytes)
        if not isinstance(header, dict) or header.get("format") != FORMAT:
            raise DamagedEntryError(f"{path}: not a {FORMAT} entry")
        arrays = [npz[f"v{i}"] for i in range(len(header["variables"]))]
    if _digest(header_bytes, arrays) != digest:
        raise DamagedEntryError(f"{path}: content does not match its SHA-256 checksum")
    data, coords = _variables(header, arrays)
    ds = xr.Dataset(data, coords=coords, attrs=_decoded(header["attrs"]))
    return ds, str(header["key"]), str(header["fingerprint"])


def read_entry(path: str | Path) -> tuple[xr.Dataset, str, str]:
    """The Dataset, key and fingerprint of the entry file ``path``.

    Raises
    ------
    DamagedEntryError
        If the file cannot be read as an entry or fails its checksum (one line, naming it).
    """
    path = Path(path)
    try:
        return _parsed(path)
    except DamagedEntryError:
        raise
    except _UNREADABLE as exc:
        raise DamagedEntryError(f"{path}: unreadable store entry ({_one_line(exc)})") from None


class DirectoryStore:
    """A :class:`~turborotor.store.Store` of one ``KEY.npz`` file per entry in ``path``.

    Parameters
    ----------
    path : str or Path
        The folder; created on the first save.
    """

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)

    def __repr__(self) -> str:
        return f"DirectoryStore({str(self.path)!r})"

    def file(self, key: str) -> Path:
        """The file of the entry ``key``."""
        return self.path / f"{check_key(key)}{_SUFFIX}"

    def has(self, key: str) -> bool:
        return self.file(key).is_file()

    def load(self, key: str, fingerprint: str) -> xr.Dataset:
        path = self.file(key)
        if not path.is_file():
            raise KeyError(f"no store entry {key!r} in {self.path}")
        ds, saved_key, saved = read_entry(path)
        if saved_key != key:
            raise DamagedEntryError(f"{path}: holds the entry {saved_key!r}, not {key!r}")
        if saved != fingerprint:
            raise StaleEntryError(
                f"{path} was computed from other inputs (fingerprint {saved}, these inputs "
                f"{fingerprint}); use another store folder or remove the file"
            )
        return ds

    def save(self, key: str, dataset: xr.Dataset, fingerprint: str) -> None:
        self.path.mkdir(parents=True, exist_ok=True)
        write_entry(self.file(key), dataset, key=key, fingerprint=fingerprint)

    def keys(self) -> list[str]:
        if not self.path.is_dir():
            return []
        return sorted(p.name[: -len(_SUFFIX)] for p in self.path.glob(f"*{_SUFFIX}"))
