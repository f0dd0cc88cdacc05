"""Figures as the command line writes them: formats, resolution, model name, tables."""

import struct
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

from turborotor.cli.main import main
from turborotor.io import load_model, open_dataset

ROOT = Path(__file__).parents[2]
SIMPLE = ROOT / "examples" / "simple_rotor.toml"
MAGIC = {"png": b"\x89PNG\r\n\x1a\n", "pdf": b"%PDF", "svg": b"<?xml"}


def invoke(*args):
    return CliRunner().invoke(main, [str(a) for a in args], catch_exceptions=False)


@pytest.fixture(scope="module")
def campbell_out(tmp_path_factory):
    out = tmp_path_factory.mktemp("campbell")
    result = invoke(
        "campbell", SIMPLE, "--out", out, "--format", "png,pdf,svg", "--dpi", "80",
        "--orders", "0.5,1",
    )  # fmt: skip
    assert result.exit_code == 0, result.output
    return out, result.output


def test_every_figure_in_every_format_asked_for(campbell_out):
    out, output = campbell_out
    for stem in ("campbell", "mode_shapes"):
        for fmt, magic in MAGIC.items():
            path = out / f"{stem}.{fmt}"
            assert path.read_bytes()[: len(magic)] == magic, path
            assert f"wrote {path}" in output


def test_dpi_sets_the_raster_size(campbell_out):
    out, _ = campbell_out
    width, height = struct.unpack(">II", (out / "campbell.png").read_bytes()[16:24])
    # the Campbell figure is 7.5 x 7.5 in: 600 x 600 pixels at 80 dpi
    assert (width, height) == (600, 600)


def test_the_model_name_is_on_every_figure(campbell_out):
    out, _ = campbell_out
    name = load_model(SIMPLE).name
    for stem in ("campbell", "mode_shapes"):
        assert name in (out / f"{stem}.svg").read_text(), stem


def test_critical_speed_table_in_the_file_the_csv_and_the_console(campbell_out):
    out, output = campbell_out
    ds = open_dataset(out / "campbell.nc")
    assert "tracking_mac" in ds
    assert "MAC" in ds.attrs["mode_tracking"]
    n = ds.sizes["critical"]
    assert n >= 1
    rows = (out / "critical_speeds.csv").read_text().strip().splitlines()
    assert rows[0].startswith("speed_rpm,frequency_Hz,mode,whirl,shape,damping_ratio,")
    assert len(rows) == n + 1
    first = rows[1].split(",")
    assert float(first[0]) == pytest.approx(float(ds["critical_speed_rpm"][0]), abs=0.05)
    assert float(first[6]) == pytest.approx(
        1 / (2 * float(ds["critical_damping_ratio"][0])), rel=1e-3
    )
    assert "1X critical speeds" in output
    assert "C1" in output
    # every crossing lies on the 1X line: f = N / 60
    np.testing.assert_allclose(
        ds["critical_frequency"].values, ds["critical_speed_rpm"].values / 60, rtol=1e-9
    )


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--format", "bmp"], "use one or more of png, pdf, svg"),
        (["--dpi", "5"], "5 is not in the range"),
        (["--orders", "one"], "give multiples of the shaft speed"),
        (["--max-frequency", "-1"], "-1"),
    ],
)
def test_bad_figure_options_are_refused(tmp_path, args, message):
    result = CliRunner().invoke(main, ["campbell", str(SIMPLE), "--out", str(tmp_path), *args])
    assert result.exit_code == 2
    assert message in result.output


def test_every_drawing_command_takes_format_and_dpi():
    for command in ("modes", "campbell", "unbalance", "thd", "calibrate", "transient", "run"):
        text = CliRunner().invoke(main, [command, "--help"]).output
        assert "--format" in text, command
        assert "--dpi" in text, command


def test_station_names_come_from_the_model_file_and_its_base(tmp_path):
    from turborotor.cli.figures import station_names

    base = tmp_path / "base.toml"
    base.write_text(SIMPLE.read_text())
    variant = tmp_path / "variant.toml"
    variant.write_text('extends = "base.toml"\nname = "variant"\n')
    names = station_names(load_model(variant))
    assert names[("rotor", 0)] == "compressor_nose"
    assert names[("rotor", 20)] == "turbine_nose"
    assert all(label.startswith("ring ") for (body, _), label in names.items() if body == "ring")
