"""numba's cache goes to a user folder keyed by every source file of the package."""

import os
import subprocess
import sys
from pathlib import Path

import turborotor


def _cache_dir(env: dict) -> str:
    code = "import os, turborotor; print(os.environ.get('NUMBA_CACHE_DIR', ''))"
    out = subprocess.run(
        [sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True
    )
    return out.stdout.strip()


def test_the_cache_folder_is_a_user_folder_of_this_source(tmp_path):
    env = {k: v for k, v in os.environ.items() if k != "NUMBA_CACHE_DIR"}
    env["XDG_CACHE_HOME"] = str(tmp_path)
    folder = Path(_cache_dir(env))
    assert folder.parent == tmp_path / "turborotor" / "numba"
    assert folder.is_dir()
    package = Path(turborotor.__file__).parent
    assert folder.name == turborotor._source_digest(package)
    assert _cache_dir(env) == str(folder)  # the same sources, the same folder


def test_a_folder_set_by_the_user_is_kept(tmp_path):
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path / "mine"))
    assert _cache_dir(env) == str(tmp_path / "mine")


def test_any_source_change_gives_another_folder(tmp_path):
    package = tmp_path / "pkg"
    (package / "sub").mkdir(parents=True)
    (package / "a.py").write_text("x = 1\n")
    (package / "sub" / "b.py").write_text("y = 2\n")
    before = turborotor._source_digest(package)
    (package / "sub" / "b.py").write_text("y = 3\n")  # same size, other content and time
    os.utime(package / "sub" / "b.py", ns=(1, 1))
    assert turborotor._source_digest(package) != before
