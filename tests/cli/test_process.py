"""The ``turborotor`` program as a whole process: its exit, and what it imports."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def _program(*args: str, cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "turborotor.cli.main", *args],
        cwd=cwd,
        capture_output=True,
        text=True,
        check=False,
        timeout=600,
    )


def test_the_program_ends_with_click_status_and_its_output_flushed(tmp_path):
    """``console`` skips the interpreter's teardown: the exit status and every line
    printed must still come out (0 with the results, 2 for a bad file)."""
    done = _program("modes", str(EXAMPLES / "simple_rotor.toml"), "--out", "o", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert done.stdout.rstrip().endswith(f"wrote {Path('o') / 'modes.png'}")
    assert (tmp_path / "o" / "modes.png").stat().st_size > 0
    bad = tmp_path / "bad.toml"
    bad.write_text((EXAMPLES / "simple_rotor.toml").read_text() + "\n[analysis.campbel]\n")
    done = _program("modes", str(bad), "--out", "o", cwd=tmp_path)
    assert done.returncode == 2
    assert "campbel" in done.stderr
    done = _program("modes", "--no-such-option", cwd=tmp_path)
    assert done.returncode == 2
    assert "No such option" in done.stderr


def test_writing_a_result_imports_neither_dask_nor_pint(tmp_path):
    """After ``skip_duck_array_checks`` a result is built and written without xarray
    importing dask (and dask.distributed) or pint to recognise arrays none of which exist."""
    pytest.importorskip("dask")
    script = f"""
import sys
import numpy as np
import xarray as xr
from turborotor.cli.lean import skip_duck_array_checks
from turborotor.io import save_dataset
skip_duck_array_checks()
ds = xr.Dataset({{"f": ("speed", np.arange(3.0))}}, coords={{"speed": [1.0, 2.0, 3.0]}})
save_dataset(ds, {str(tmp_path / "r.nc")!r})
back = xr.open_dataset({str(tmp_path / "r.nc")!r}, engine="h5netcdf").load()
assert np.array_equal(back["f"].values, ds["f"].values)
print(sorted(m for m in ("dask", "pint", "distributed") if m in sys.modules))
"""
    done = subprocess.run(
        [sys.executable, "-c", script], capture_output=True, text=True, check=True
    )
    assert done.stdout.strip() == "[]"
