"""The folder store: exact round trip, checksummed entries, damaged and stale ones refused."""

from __future__ import annotations

import ast
import json
import zipfile
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

import turborotor.store
from turborotor.io import DirectoryStore
from turborotor.io.store import read_entry
from turborotor.store import (
    DamagedEntryError,
    MemoryStore,
    StaleEntryError,
    Store,
    StoreError,
    check_key,
)


def _dataset() -> xr.Dataset:
    """Every kind of variable, coordinate and attribute a result holds."""
    rng = np.random.default_rng(7)
    attrs = {
        "converged": True,
        "flag": np.bool_(False),
        "iterations": 12,
        "count": np.int64(3),
        "residual": 1.0 / 3.0,
        "scale": np.float64(2.0) / 3.0,
        "missing": float("nan"),
        "status": "converged in 12 iterations",
        "speeds": [1.5, 2.5],
        "pair": (1, "a"),
        "nested": {"a": [1, 2], "b": None},
        "table": np.arange(6.0).reshape(2, 3),
        "root": 1 + 2j,
    }
    return xr.Dataset(
        {
            "pressure": (("speed", "theta", "z"), rng.normal(size=(1, 5, 3)), {"units": "Pa"}),
            "cavitated": (("speed", "theta", "z"), rng.normal(size=(1, 5, 3)) > 0),
            "converged": (("speed",), np.array([1], dtype=np.int8)),
            "iterations": (("speed",), np.array([12])),
            "status": (("speed",), ["converged in 12 iterations"]),
            "label": (("speed",), np.array(["TB"], dtype=object)),
            "modes": (("speed", "mode"), rng.normal(size=(1, 2)) + 1j * rng.normal(size=(1, 2))),
            "scalar": ((), 2.5, {"units": "m"}),
        },
        coords={
            "speed": ("speed", [30000.0], {"units": "rpm"}),
            "theta": ("theta", np.linspace(0.0, 1.0, 5)),
            "bearing": ("bearing", ["TB", "CB"]),
            "z_ring": (("bearing", "z"), rng.normal(size=(2, 3)), {"units": "m"}),
        },
        attrs=attrs,
    )


def _same_attrs(a: dict, b: dict) -> None:
    assert list(a) == list(b)
    for key in a:
        x, y = a[key], b[key]
        assert type(x) is type(y), key
        if isinstance(x, np.ndarray):
            assert x.dtype == y.dtype, key
            assert np.array_equal(x, y), key
        elif isinstance(x, float) and np.isnan(x):
            assert np.isnan(y), key
        else:
            assert x == y, key


def test_round_trip_is_exact(tmp_path):
    """Every variable, coordinate, dim, dtype (bool, int8, strings, complex) and attribute
    (with its type) comes back as saved."""
    ds = _dataset()
    store = DirectoryStore(tmp_path / "parts")
    store.save("thd_000_30000rpm", ds, "abc")
    back = store.load("thd_000_30000rpm", "abc")
    xr.testing.assert_identical(back, ds)
    for name, var in ds.variables.items():
        assert back[name].dtype == var.dtype, name
        assert back[name].dims == var.dims, name
        np.testing.assert_array_equal(back[name].values, var.values)
        _same_attrs(var.attrs, back[name].attrs)
    assert set(back.coords) == set(ds.coords)
    _same_attrs(ds.attrs, back.attrs)
    assert store.has("thd_000_30000rpm")
    assert not store.has("thd_001_60000rpm")
    assert store.keys() == ["thd_000_30000rpm"]
    assert [p.name for p in (tmp_path / "parts").iterdir()] == ["thd_000_30000rpm.npz"]


def test_entry_opens_with_numpy(tmp_path):
    """The file is a plain .npz: its header says what each array is."""
    store = DirectoryStore(tmp_path)
    store.save("a", _dataset(), "abc")
    with np.load(store.file("a"), allow_pickle=False) as npz:
        header = json.loads(npz["header"].tobytes())
        names = [v["name"] for v in header["variables"]]
        np.testing.assert_array_equal(npz[f"v{names.index('pressure')}"], _dataset()["pressure"])
    assert header["fingerprint"] == "abc"
    assert header["key"] == "a"


def test_missing_entry_is_a_key_error(tmp_path):
    with pytest.raises(KeyError):
        DirectoryStore(tmp_path).load("thd_000_30000rpm", "abc")
    assert DirectoryStore(tmp_path / "none").keys() == []


def _rewrite(path: Path, change) -> None:
    """Rewrite the archive with ``change(members)`` applied (the checksum left as it was)."""
    with np.load(path, allow_pickle=False) as npz:
        members = {k: npz[k] for k in npz.files}
    change(members)
    with open(path, "wb") as f:
        np.savez(f, **members)


def _truncate(path: Path) -> None:
    data = path.read_bytes()
    path.write_bytes(data[: len(data) // 2])


def _flip_byte(path: Path) -> None:
    """One byte of the array data changed (inside the largest member, past its header)."""
    with zipfile.ZipFile(path) as z:
        info = max(z.infolist(), key=lambda i: i.file_size)
    data = bytearray(path.read_bytes())
    data[info.header_offset + 30 + len(info.filename) + info.file_size // 2 + 100] ^= 0x01
    path.write_bytes(bytes(data))


def _alter_value(path: Path) -> None:
    def change(members):
        members["v0"] = members["v0"] + 1.0

    _rewrite(path, change)


def _alter_attribute(path: Path) -> None:
    def change(members):
        text = members["header"].tobytes().replace(b"converged in 12", b"converged in 13")
        members["header"] = np.frombuffer(text, dtype=np.uint8)

    _rewrite(path, change)


def _garbage(path: Path) -> None:
    path.write_bytes(b"not an archive at all")


@pytest.mark.parametrize(
    "damage", [_truncate, _flip_byte, _alter_value, _alter_attribute, _garbage]
)
def test_damaged_entry_is_refused_in_one_line(tmp_path, damage):
    """A truncated, corrupted or altered file is a DamagedEntryError naming it, one line."""
    store = DirectoryStore(tmp_path)
    store.save("thd_000_30000rpm", _dataset(), "abc")
    damage(store.file("thd_000_30000rpm"))
    with pytest.raises(DamagedEntryError) as info:
        store.load("thd_000_30000rpm", "abc")
    message = str(info.value)
    assert str(store.file("thd_000_30000rpm")) in message
    assert "\n" not in message
    exc = info.value  # no chained error: a traceback would show only this line's
    assert exc.__cause__ is None
    assert exc.__context__ is None or exc.__suppress_context__


def test_altered_value_fails_the_checksum(tmp_path):
    store = DirectoryStore(tmp_path)
    store.save("a", _dataset(), "abc")
    _alter_value(store.file("a"))
    with pytest.raises(DamagedEntryError, match="SHA-256"):
        read_entry(store.file("a"))


@pytest.mark.parametrize("store_kind", ["directory", "memory"])
def test_stale_entry_is_refused(tmp_path, store_kind):
    store = DirectoryStore(tmp_path) if store_kind == "directory" else MemoryStore()
    store.save("thd_000_30000rpm", _dataset(), "abc")
    with pytest.raises(StaleEntryError, match="computed from other inputs") as info:
        store.load("thd_000_30000rpm", "other")
    assert "\n" not in str(info.value)
    assert "thd_000_30000rpm" in str(info.value)
    assert isinstance(info.value, StoreError)
    assert isinstance(info.value, ValueError)


def test_write_leaves_no_partial_file(tmp_path):
    store = DirectoryStore(tmp_path)
    store.save("a", _dataset(), "abc")
    store.save("a", _dataset().assign(scalar=3.5), "abc")  # replaced whole
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.npz"]
    assert float(store.load("a", "abc")["scalar"]) == 3.5


def test_memory_store_hands_out_copies():
    store = MemoryStore()
    ds = _dataset()
    store.save("a", ds, "abc")
    ds["pressure"].values[:] = 0.0
    back = store.load("a", "abc")
    assert np.any(back["pressure"].values != 0.0)
    back["pressure"].values[:] = 0.0
    assert np.any(store.load("a", "abc")["pressure"].values != 0.0)
    assert store.keys() == ["a"]
    assert store.saves == 1


@pytest.mark.parametrize("key", ["", "../a", "a/b", ".hidden", "a b", 3])
def test_bad_keys(tmp_path, key):
    with pytest.raises(ValueError, match="store key"):
        check_key(key)
    with pytest.raises(ValueError, match="store key"):
        DirectoryStore(tmp_path).has(key)


def test_stores_meet_the_interface(tmp_path):
    assert isinstance(DirectoryStore(tmp_path), Store)
    assert isinstance(MemoryStore(), Store)
    assert not isinstance(tmp_path, Store)


def test_store_module_is_a_leaf():
    """turborotor.store imports no other turborotor module (any layer may use it)."""
    tree = ast.parse(Path(turborotor.store.__file__).read_text())
    imported = [
        alias.name
        for node in ast.walk(tree)
        if isinstance(node, ast.Import)
        for alias in node.names
    ] + [node.module for node in ast.walk(tree) if isinstance(node, ast.ImportFrom)]
    assert imported
    assert not [m for m in imported if m and m.startswith("turborotor")]
