"""Misuse of the command line: one-line errors with exit status 2, never a traceback."""

from pathlib import Path

import numpy as np
from click.testing import CliRunner

from turborotor.cli.main import main
from turborotor.io import open_dataset

ROOT = Path(__file__).parents[2]
SIMPLE = ROOT / "examples" / "simple_rotor.toml"


def invoke(*args):
    return CliRunner().invoke(main, [str(a) for a in args])


def test_an_out_folder_that_is_a_file_is_refused(tmp_path):
    blocked = tmp_path / "blocked"
    blocked.write_text("a file where the results folder should go")
    result = invoke("modes", SIMPLE, "--out", blocked)
    assert result.exit_code == 2
    assert "Invalid value for '--out'" in result.output
    # a folder below a file cannot be made either
    result = invoke("modes", SIMPLE, "--out", blocked / "results")
    assert result.exit_code == 2
    assert f"--out {blocked / 'results'}: cannot write results there" in result.output
    assert "Traceback" not in result.output


def test_a_thd_file_that_is_not_netcdf_is_refused(tmp_path):
    junk = tmp_path / "thd.nc"
    junk.write_text("not netCDF")
    result = invoke("campbell", SIMPLE, "--out", tmp_path, "--thd", junk)
    assert result.exit_code == 2
    assert f"--thd {junk}: not a netCDF result file" in result.output
    assert "Traceback" not in result.output


def test_a_result_that_is_not_a_thd_result_is_refused(tmp_path):
    assert invoke("modes", SIMPLE, "--out", tmp_path).exit_code == 0
    result = invoke("campbell", SIMPLE, "--out", tmp_path, "--thd", tmp_path / "modes.nc")
    assert result.exit_code == 2
    assert "not a THD result" in result.output


def test_console_flags_modes_by_the_datasets_stability_criterion(tmp_path):
    result = invoke("campbell", SIMPLE, "--out", tmp_path)
    assert result.exit_code == 0, result.output
    ds = open_dataset(tmp_path / "campbell.nc")
    ends = ds.isel(speed=[0, -1])
    found = np.isfinite(ends["natural_frequency"].values)
    flagged = result.output.count("UNSTABLE") - ("points UNSTABLE" in result.output)
    assert flagged == int(np.count_nonzero(~ends["stable"].values & found))
    unstable = ds.attrs["unstable_modes"]
    header = "every mode stable" if unstable == 0 else f"{unstable} (speed, mode) points UNSTABLE"
    assert header in result.output
