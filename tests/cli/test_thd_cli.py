"""``turborotor thd`` and ``run`` on the reference turbocharger with its [bearing] section."""

from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

from turborotor.cli.main import main
from turborotor.io import open_dataset

ROOT = Path(__file__).parents[2]
CONTRACT = [
    "inner_clearance",
    "outer_clearance",
    "inner_viscosity",
    "outer_viscosity",
    "drag_power_inner",
    "drag_power_thrust",
    "flow_inner",
    "flow_outer",
    "heat_shaft_to_inner",
    "heat_inner_to_ring",
    "heat_ring_to_outer",
    "heat_outer_to_casing",
    "heat_thrust_to_ring",
    "heat_ring_to_main_body",
    "energy_balance_residual",
]


@pytest.fixture(scope="module")
def two_speed_model(tmp_path_factory) -> Path:
    """The shipped example with its THD, Campbell and run-up sweeps cut to a few speeds
    (the THD and the run-up share their speeds line) and short run-up histories."""
    text = (ROOT / "examples" / "tc_sfrb.toml").read_text()
    text = text.replace(
        'speeds = { start = "30 krpm", stop = "240 krpm", count = 15 }',
        'speeds = { start = "60 krpm", stop = "240 krpm", count = 2 }',
    )
    text = text.replace('duration = "0.5 s"', 'duration = "0.03 s"')
    text = text.replace('window = "0.2 s"', 'window = "0.01 s"')
    text = text.replace(
        'speeds = { start = "30 krpm", stop = "240 krpm", count = 43 }',
        'speeds = { start = "60 krpm", stop = "240 krpm", count = 4 }',
    )
    path = tmp_path_factory.mktemp("model") / "tc.toml"
    path.write_text(text)
    return path


def test_thd_command_writes_the_results_contract(two_speed_model, tmp_path):
    result = CliRunner().invoke(main, ["thd", str(two_speed_model), "--out", str(tmp_path)])
    assert result.exit_code == 0, result.output
    ds = open_dataset(tmp_path / "thd.nc")
    for name in CONTRACT:
        assert ds[name].dims == ("speed", "bearing"), name
    assert list(ds["bearing"].values) == ["TB", "CB"]
    for name in ("K_inner", "C_inner", "K_outer", "C_outer"):
        assert ds[name].dims == ("speed", "bearing", "row", "col")
    assert ds["ring_speed_ratio"].dims == ("speed",)
    assert ds.attrs["model_file"] == two_speed_model.read_text()
    assert len(list((tmp_path / "thd_parts").glob("*.npz"))) == 2  # one file per finished speed
    assert (tmp_path / "thd_energy_flow.png").exists()
    assert "bearing THD at 2 speeds" in result.output


def test_run_uses_the_computed_film_coefficients(two_speed_model, tmp_path):
    result = CliRunner().invoke(main, ["run", str(two_speed_model), "--out", str(tmp_path)])
    assert result.exit_code == 0, result.output
    assert "use the computed film coefficients" in result.output
    # the model file asks for the run-up: `run` runs it on the THD's films
    assert open_dataset(tmp_path / "spectra.nc").attrs["coefficient_source"] == "thd"
    computed = open_dataset(tmp_path / "campbell.nc")
    placeholder_out = tmp_path / "placeholder"
    result = CliRunner().invoke(
        main, ["campbell", str(two_speed_model), "--out", str(placeholder_out)]
    )
    assert result.exit_code == 0, result.output
    placeholder = open_dataset(placeholder_out / "campbell.nc")
    # the THD coefficients are not the placeholders: the damped modes must move (each
    # speed's 12 lowest, as modes are tracked along speed and may be numbered otherwise)
    assert not np.allclose(_lowest(computed), _lowest(placeholder), rtol=1e-3)
    # and `campbell --thd thd.nc` reproduces what `run` computed; `run` re-calibrates
    # the rotor first (the file holds the calibrated values to 4 digits), which moves
    # the frequencies by ~5e-5: hence 2e-4, far below the THD-vs-placeholder change.
    again = tmp_path / "again"
    result = CliRunner().invoke(
        main,
        ["campbell", str(two_speed_model), "--out", str(again), "--thd", str(tmp_path / "thd.nc")],
    )
    assert result.exit_code == 0, result.output
    np.testing.assert_allclose(
        _lowest(open_dataset(again / "campbell.nc")), _lowest(computed), rtol=2e-4
    )


def _lowest(campbell, n: int = 12):
    """The n lowest damped natural frequencies at each speed, sorted."""
    return np.sort(campbell["natural_frequency"].values, axis=1)[:, :n]


def test_thd_without_bearing_section_exits_2(tmp_path):
    model = ROOT / "examples" / "simple_rotor.toml"
    result = CliRunner().invoke(main, ["thd", str(model), "--out", str(tmp_path)])
    assert result.exit_code == 2
    assert "no [bearing] section" in result.output


def test_placeholder_tables_are_named_and_a_foreign_thd_result_is_refused(
    two_speed_model, tmp_path
):
    runner = CliRunner()
    result = runner.invoke(main, ["thd", str(two_speed_model), "--out", str(tmp_path)])
    assert result.exit_code == 0, result.output
    placeholder = runner.invoke(
        main, ["campbell", str(two_speed_model), "--out", str(tmp_path / "p")]
    )
    assert placeholder.exit_code == 0, placeholder.output
    assert "use the model file's film coefficient tables" in placeholder.output
    assert open_dataset(tmp_path / "p" / "campbell.nc").attrs["coefficient_source"] == "model_file"
    # the same bearing with another supply temperature: the THD result is not its own
    other = tmp_path / "other.toml"
    text = two_speed_model.read_text()
    assert 'supply_temperature = "120 degC"' in text
    other.write_text(
        text.replace('supply_temperature = "120 degC"', 'supply_temperature = "90 degC"')
    )
    refused = runner.invoke(
        main,
        ["campbell", str(other), "--out", str(tmp_path / "o"), "--thd", str(tmp_path / "thd.nc")],
    )
    assert refused.exit_code == 2
    assert "computed from other bearing inputs" in refused.output
    assert "Traceback" not in refused.output


def test_a_stale_part_is_refused_in_one_line(two_speed_model, tmp_path):
    runner = CliRunner()
    assert runner.invoke(main, ["thd", str(two_speed_model), "--out", str(tmp_path)]).exit_code == 0
    other = tmp_path / "other.toml"
    text = two_speed_model.read_text()
    other.write_text(
        text.replace('supply_temperature = "120 degC"', 'supply_temperature = "90 degC"')
    )
    result = runner.invoke(main, ["thd", str(other), "--out", str(tmp_path)])
    assert result.exit_code == 2
    assert "thd_parts" in result.output
    assert "Traceback" not in result.output
    assert len(result.output.strip().splitlines()) <= 2  # the message, not a stack
