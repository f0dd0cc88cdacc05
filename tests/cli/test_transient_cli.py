"""``turborotor transient``: results, figures, table; refusals with located messages."""

from pathlib import Path

import numpy as np
import pytest
import xarray as xr
from click.testing import CliRunner

from turborotor.cli.main import main
from turborotor.cli.summaries import _transient_notes
from turborotor.io import load_model, open_dataset

ROOT = Path(__file__).parents[2]

SHORT = """
[analysis.transient]
speeds = ["60 krpm", "150 krpm"]
duration = "0.02 s"
window = "0.01 s"
workers = 1
"""


def _without_transient(text: str) -> str:
    """The shipped example less its own [analysis.transient] section (the last one)."""
    return text[: text.index("\n[analysis.transient]")]


@pytest.fixture(scope="module")
def short_files(tmp_path_factory, held_thd):
    folder = tmp_path_factory.mktemp("transient")
    model = folder / "tc.toml"
    model.write_text(_without_transient((ROOT / "examples" / "tc_sfrb.toml").read_text()) + SHORT)
    thd = folder / "thd.nc"
    held_thd(load_model(model), [30e3, 240e3]).to_netcdf(thd)
    return model, thd


def test_transient_writes_results_figures_and_a_table(short_files, tmp_path):
    model, thd = short_files
    out = tmp_path / "out"
    r = CliRunner().invoke(main, ["transient", str(model), "--out", str(out), "--thd", str(thd)])
    assert r.exit_code == 0, r.output
    for name in ("transient.nc", "spectra.nc", "transient_waterfall.png", "transient_orbits.png",
                 "transient_total_motion.png", "transient_components.png",
                 "transient_ssv_ratio.png", "transient_ssv_shapes.png"):  # fmt: skip
        assert (out / name).is_file(), name
    spectra = open_dataset(out / "spectra.nc")
    for var in ("amplitude", "total_motion", "amp_1x", "amp_ssv", "freq_ssv", "whirl_ratio",
                "min_film", "rub", "forward_mode_frequency"):  # fmt: skip
        assert var in spectra, var
    assert spectra.attrs["coefficient_source"] == "thd"
    for word in ("krpm", "steps", "h_min"):
        assert word in r.output


@pytest.mark.slow
def test_forces_option_runs_the_reynolds_films(tmp_path, held_thd):
    # a few revolutions at one speed: the Reynolds films solve at every evaluation
    model = tmp_path / "tc.toml"
    text = SHORT.replace('["60 krpm", "150 krpm"]', '["150 krpm"]')
    text = text.replace('"0.02 s"', '"0.008 s"').replace('"0.01 s"', '"0.004 s"')
    model.write_text(_without_transient((ROOT / "examples" / "tc_sfrb.toml").read_text()) + text)
    thd = tmp_path / "thd.nc"
    held_thd(load_model(model), [30e3, 240e3]).to_netcdf(thd)
    out = tmp_path / "out"
    r = CliRunner().invoke(
        main,
        ["transient", str(model), "--out", str(out), "--thd", str(thd), "--forces", "reynolds"],
    )
    assert r.exit_code == 0, r.output
    ds = open_dataset(out / "transient.nc")
    assert ds.attrs["forces"] == "reynolds"
    assert int(ds["integrator_ok"].min()) == 1
    assert int(ds["reynolds_newton_steps"].min()) > 0


def test_a_model_without_a_transient_section_is_refused(tmp_path):
    model = tmp_path / "tc.toml"
    model.write_text(_without_transient((ROOT / "examples" / "tc_sfrb.toml").read_text()))
    r = CliRunner().invoke(main, ["transient", str(model), "--out", str(tmp_path / "o")])
    assert r.exit_code == 2
    assert "analysis.transient" in r.output


def test_a_low_sample_rate_is_refused_where_it_is_written(tmp_path):
    model = tmp_path / "tc.toml"
    text = _without_transient((ROOT / "examples" / "tc_sfrb.toml").read_text())
    model.write_text(text + '\n[analysis.transient]\nsample_rate = "8 kHz"\n')
    r = CliRunner().invoke(main, ["transient", str(model), "--out", str(tmp_path / "o")])
    assert r.exit_code == 2
    assert "analysis.transient.sample_rate" in r.output
    assert "2.5 x the top shaft" in r.output


RAMP = """
[analysis.transient]
mode = "continuous"
start_speed = "60 krpm"
end_speed = "90 krpm"
duration = "0.02 s"
window = "0.005 s"
chunk = "0.01 s"
"""


def test_a_continuous_run_up_writes_its_history_spectrogram_and_a_table(
    tmp_path, held_thd, short_files
):
    _, thd = short_files
    model = tmp_path / "ramp.toml"
    model.write_text(_without_transient((ROOT / "examples" / "tc_sfrb.toml").read_text()) + RAMP)
    out = tmp_path / "out"
    r = CliRunner().invoke(main, ["transient", str(model), "--out", str(out), "--thd", str(thd)])
    assert r.exit_code == 0, r.output
    for name in ("transient.nc", "spectra.nc", "transient_waterfall.png",
                 "transient_history.png", "transient_components.png"):  # fmt: skip
        assert (out / name).is_file(), name
    history = open_dataset(out / "transient.nc")
    assert history["displacement"].dims == ("time", "node", "direction")
    assert history.sizes["time"] == round(0.02 * 20480) + 1
    spectra = open_dataset(out / "spectra.nc")
    assert spectra["amp_1x"].dims[0] == "speed"  # one entry per window, at its mean speed
    assert "window_time" in spectra.coords
    assert spectra.attrs["mode"] == "continuous"
    assert "continuous run-up" in r.output


def test_the_summary_says_why_a_speed_failed_and_where_films_were_rescued_or_fell_back():
    """The summary says why a speed failed, where Reynolds films were rescued or fell
    back, and where a force table was evaluated beyond its nodes."""
    speeds = np.array([6283.185307179586, 25132.741228718343])  # 60, 240 krpm
    ds = xr.Dataset(
        {
            "integrator_ok": ("speed", [1, 0]),
            "integrator_status": (
                "speed",
                ["ok", "film failure (Reynolds film solve did not converge: CB outer)"],
            ),
            "reynolds_rescues": (("speed", "film"), [[2, 3], [0, 0]]),
            "reynolds_fallbacks": (("speed", "film"), [[0, 5], [0, 7]]),
            "table_extrapolated": (("speed", "film"), [[4, 0], [1, 0]]),
        },
        coords={"speed_rad_s": ("speed", speeds), "film": ["CB inner", "CB outer"]},
    )
    assert _transient_notes(ds) == [
        "  240 krpm: film failure (Reynolds film solve did not converge: CB outer)",
        "  JFO solve reached by continuation where it failed, evaluations: CB inner 2, CB outer 3",
        "  Swift-Stieber film where the JFO film's solve failed, evaluations: CB outer 12",
        "  force table beyond its nodes (its edge continued linearly), evaluations: CB inner 5",
    ]
    quiet = ds.drop_vars(["reynolds_rescues", "reynolds_fallbacks"]).isel(speed=[0])
    quiet["table_extrapolated"] = quiet["table_extrapolated"] * 0
    assert _transient_notes(quiet) == []
