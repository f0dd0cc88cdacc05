"""Every result file of the command line is self-describing (CF-1.10 attributes).

Each variable and coordinate of every ``.nc`` file that ``turborotor run`` writes
has a ``long_name`` and ``units``; the files carry the station names of the model
and number modes from 1, as the calibration, the console and the figures do.
"""

from pathlib import Path

import numpy as np
import pytest
import xarray as xr
from click.testing import CliRunner

from turborotor.cli.main import main
from turborotor.io import load_model
from turborotor.io.conventions import CONVENTIONS, cf_attributes, missing_attributes
from turborotor.io.results import ENGINE

ROOT = Path(__file__).parents[2]

#: a short transient (two speeds, 20 ms), as in tests/cli/test_transient_cli.py
SHORT_TRANSIENT = """
[analysis.transient]
speeds = ["60 krpm", "150 krpm"]
duration = "0.02 s"
window = "0.01 s"
workers = 1
"""


def _check_file(path: Path) -> xr.Dataset:
    """The file, after asserting its CF attributes (read raw, not through open_dataset)."""
    with xr.open_dataset(path, engine=ENGINE) as ds:
        ds = ds.load()
    assert ds.attrs["Conventions"] == CONVENTIONS, path.name
    for key in ("title", "source", "history"):
        assert ds.attrs[key], (path.name, key)
    assert missing_attributes(ds) == [], path.name
    if "z" in ds.variables:
        assert ds["z"].attrs["units"] == "m", path.name
    return ds


def _run(args: list[str]) -> None:
    r = CliRunner().invoke(main, args)
    assert r.exit_code == 0, r.output


def test_every_file_of_a_run_has_units_and_long_names(tmp_path):
    """``turborotor run`` on the simple rotor: modes, campbell, unbalance, balance."""
    out = tmp_path / "out"
    _run(["run", str(ROOT / "examples" / "simple_rotor.toml"), "--out", str(out)])
    files = sorted(out.glob("*.nc"))
    names = {f.stem for f in files}
    assert {"modes", "campbell", "unbalance", "balance"} <= names
    results = {f.stem: _check_file(f) for f in files}
    # one mode numbering: from 1, as calibration.nc, the console and the figures
    assert results["modes"]["mode"].values[0] == 1
    assert results["campbell"]["mode"].values[0] == 1
    # station names of the model file as a coordinate beside the numbers
    model = load_model(ROOT / "examples" / "simple_rotor.toml")
    ub = results["unbalance"]
    rotor = ub.where(ub["body"] == model.system.rotor.name, drop=True)
    expected = model.system.rotor.station_labels
    assert list(rotor["station_name"].values) == list(expected)
    assert "CB" in list(ub["station_name"].values)
    assert "compressor_nose" in list(results["modes"]["station_name"].values)


def test_transient_spectra_and_calibration_files(tmp_path, held_thd):
    """``transient.nc``, ``spectra.nc`` (on a held THD result) and ``calibration.nc``."""
    model = tmp_path / "tc.toml"
    example = (ROOT / "examples" / "tc_sfrb.toml").read_text()
    # the example less its own [analysis.transient] (its last section)
    model.write_text(example[: example.index("\n[analysis.transient]")] + SHORT_TRANSIENT)
    thd = tmp_path / "thd.nc"
    held_thd(load_model(model), [30e3, 240e3]).to_netcdf(thd)
    out = tmp_path / "out"
    _run(["transient", str(model), "--out", str(out), "--thd", str(thd)])
    _run(["calibrate", str(model), "--out", str(out)])
    transient = _check_file(out / "transient.nc")
    spectra = _check_file(out / "spectra.nc")
    calibration = _check_file(out / "calibration.nc")
    assert calibration["mode"].values[0] == 1
    assert spectra["mode"].values[0] == 1
    names = set(transient["station_name"].values)
    assert {"CB", "TB"} <= names


def test_complex_parts_say_which_part_and_reopen_as_one_variable(tmp_path):
    from turborotor.io import open_dataset, save_dataset

    ds = xr.Dataset(
        {"response": ("speed", np.array([1 + 2j]), {"units": "m", "long_name": "response"})},
        coords={"speed": ("speed", [1000.0])},
    )
    path = save_dataset(ds, tmp_path / "r.nc")
    with xr.open_dataset(path, engine=ENGINE) as raw:
        assert raw["response_imag"].attrs["long_name"] == "response, imaginary part"
        assert raw["speed"].attrs == {"long_name": "shaft speed", "units": "rpm"}
    back = open_dataset(path)
    assert back["response"].attrs["long_name"] == "response"
    assert back["response"].values[0] == 1 + 2j


def test_own_attributes_win_and_unknown_units_are_not_invented():
    ds = xr.Dataset(
        {
            "a": ("x", [1.0], {"units": "N", "description": "a force"}),
            "b": ("x", [1.0]),
            "label": ("x", ["tb"]),
        }
    )
    out = cf_attributes(ds, title="t")
    assert out["a"].attrs["long_name"] == "a force"
    assert out["a"].attrs["units"] == "N"
    assert "units" not in out["b"].attrs  # a number without units is reported, not guessed
    assert out["label"].attrs["units"] == "1"
    assert missing_attributes(out) == ["b"]
    assert out.attrs["title"] == "t"


@pytest.mark.slow
def test_every_file_of_a_full_run_of_the_reference_turbocharger(tmp_path):
    """``turborotor run`` on a shortened Case B (one THD speed, a short transient)
    writes the seven result files, each with CF attributes."""
    variant = tmp_path / "tc_short.toml"
    variant.write_text(
        f'extends = "{(ROOT / "examples" / "tc_sfrb.toml").as_posix()}"\n'
        '[bearing]\nspeeds = ["120 krpm"]\n'
        '[analysis.campbell]\nspeeds = { start = "30 krpm", stop = "240 krpm", count = 3 }\n'
        '[analysis.unbalance]\nspeeds = { start = "30 krpm", stop = "240 krpm", count = 5 }\n'
        '[analysis.transient]\nspeeds = ["120 krpm"]\nduration = "0.02 s"\n'
        'window = "0.01 s"\nworkers = 1\n'
    )
    out = tmp_path / "out"
    _run(["run", str(variant), "--out", str(out)])
    expected = {"modes", "thd", "calibration", "campbell", "unbalance", "balance"}
    expected |= {"transient", "spectra"}
    assert {f.stem for f in out.glob("*.nc")} == expected
    for name in sorted(expected):
        _check_file(out / f"{name}.nc")
