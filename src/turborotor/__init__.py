"""turborotor: THD and rotordynamics of turbocharger rotors on floating ring bearings."""

from __future__ import annotations

import hashlib
import os
import shutil
from pathlib import Path

__version__ = "0.1.0"

#: compiled-code folders of other source versions (other checkouts, earlier
#: versions) kept beside the current one: the most recently used ones, and only
#: those used within the last ``_KEEP_DAYS`` days
_KEEP_OTHER_CACHES = 12
_KEEP_DAYS = 14


def _source_digest(package: Path) -> str:
    """A short hash of every source file of the package (name, size, modification time:
    what numba itself checks per file, here over all of them)."""
    digest = hashlib.sha256(__version__.encode())
    for path in sorted(package.rglob("*.py")):
        stat = path.stat()
        digest.update(f"{path.relative_to(package)}:{stat.st_size}:{stat.st_mtime_ns};".encode())
    return digest.hexdigest()[:16]


def _numba_cache_folder() -> None:
    """Point numba's cache at a user folder of this exact source (unless set).

    numba checks a cached function against its own source file only: a change in a
    kernel it calls from another file would load stale machine code. Keying the
    folder by a hash of every source file rules that out, and a user folder works
    where the package folder is read-only (a system install). The folders of other
    sources are pruned: those unused for two weeks, and all but the newest few.
    """
    if "NUMBA_CACHE_DIR" in os.environ:
        return
    package = Path(__file__).resolve().parent
    home = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    root = Path(home) / "turborotor" / "numba"
    folder = root / _source_digest(package)
    try:
        folder.mkdir(parents=True, exist_ok=True)
        folder.touch()
        others = sorted(
            (p for p in root.iterdir() if p.is_dir() and p != folder),
            key=lambda p: p.stat().st_mtime,
            reverse=True,
        )
        oldest = folder.stat().st_mtime - _KEEP_DAYS * 86400.0
        for rank, other in enumerate(others):
            if rank >= _KEEP_OTHER_CACHES or other.stat().st_mtime < oldest:
                shutil.rmtree(other, ignore_errors=True)
    except OSError:
        return  # no writable cache folder: numba compiles in memory
    os.environ["NUMBA_CACHE_DIR"] = str(folder)


def _kernel_cached(dispatcher) -> bool:
    """Whether numba's on-disk cache holds ``dispatcher`` (an ``njit(cache=True)``
    function) compiled: its cache index file exists. numba's attributes for it are
    private; where they are absent, False (as if not cached)."""
    cache_file = getattr(getattr(dispatcher, "_cache", None), "_cache_file", None)
    index = getattr(cache_file, "_index_path", None)
    return index is not None and os.path.exists(index)


_numba_cache_folder()
