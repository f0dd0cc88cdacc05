"""Where finished results are kept between runs: a keyed store of Datasets.

A long computation (a speed sweep, later a transient or a study) saves each
finished case under a key with the *fingerprint* of the inputs that made it, and a
rerun loads what is there instead of computing it again. The computation sees only
the small :class:`Store` interface; where and how the entries are written is the
store's business (:class:`MemoryStore` here, the folder of files
:class:`~turborotor.io.store.DirectoryStore` in :mod:`turborotor.io`).

A store refuses, with a one-line :class:`StoreError` that names the entry:

- an entry made from other inputs (:class:`StaleEntryError`): the caller must not
  reuse it, nor overwrite it unasked;
- an entry that cannot be read back as it was written, truncated, corrupted or
  altered (:class:`DamagedEntryError`): the caller computes it again and saves it
  over the damaged one.

This module imports no other turborotor module.
"""

from __future__ import annotations

import re
from typing import Protocol, runtime_checkable

import xarray as xr

__all__ = [
    "DamagedEntryError",
    "MemoryStore",
    "StaleEntryError",
    "Store",
    "StoreError",
    "check_key",
]

_KEY = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.-]*")


class StoreError(ValueError):
    """An entry that a store will not hand out; the message is one line naming it."""


class DamagedEntryError(StoreError):
    """An entry that is unreadable or whose content is not what was written."""


class StaleEntryError(StoreError):
    """An entry made from other inputs than the caller's (another fingerprint)."""


def check_key(key: str) -> str:
    """``key`` if it is a valid entry name (letters, digits, ``_ . -``, not leading
    with a punctuation mark), else ValueError."""
    if not isinstance(key, str) or _KEY.fullmatch(key) is None:
        raise ValueError(
            f"a store key is letters, digits and '_', '.', '-' (not first), got {key!r}"
        )
    return key


@runtime_checkable
class Store(Protocol):
    """Datasets kept by key, each with the fingerprint of the inputs that made it."""

    def has(self, key: str) -> bool:
        """Whether an entry ``key`` exists (damaged or not)."""
        ...

    def load(self, key: str, fingerprint: str) -> xr.Dataset:
        """The Dataset saved as ``key``, exactly as it was saved.

        Raises
        ------
        KeyError
            If there is no entry ``key``.
        StaleEntryError
            If it was saved with another fingerprint.
        DamagedEntryError
            If it cannot be read or its content checksum does not match.
        """
        ...

    def save(self, key: str, dataset: xr.Dataset, fingerprint: str) -> None:
        """Keep ``dataset`` as ``key`` (replacing an entry there, at once and whole)."""
        ...

    def keys(self) -> list[str]:
        """The keys of the entries, sorted."""
        ...


class MemoryStore:
    """A :class:`Store` in a dict (deep copies in and out), for tests and short runs.

    Attributes
    ----------
    saves : int
        How many times :meth:`save` was called.
    """

    def __init__(self) -> None:
        self._entries: dict[str, tuple[str, xr.Dataset]] = {}
        self.saves = 0

    def __repr__(self) -> str:
        return f"MemoryStore({len(self._entries)} entries)"

    def has(self, key: str) -> bool:
        return check_key(key) in self._entries

    def load(self, key: str, fingerprint: str) -> xr.Dataset:
        saved, ds = self._entries[check_key(key)]
        if saved != fingerprint:
            raise StaleEntryError(
                f"store entry {key!r} was computed from other inputs (fingerprint {saved}, "
                f"these inputs {fingerprint}); use another store or remove the entry"
            )
        return ds.copy(deep=True)

    def save(self, key: str, dataset: xr.Dataset, fingerprint: str) -> None:
        self._entries[check_key(key)] = (str(fingerprint), dataset.copy(deep=True))
        self.saves += 1

    def keys(self) -> list[str]:
        return sorted(self._entries)
