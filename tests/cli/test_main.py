"""The command line end to end: results files, figures, tables, friendly errors."""

import re
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

from turborotor.cli.main import main
from turborotor.io import open_dataset

ROOT = Path(__file__).parents[2]
SIMPLE = ROOT / "examples" / "simple_rotor.toml"

# A Jeffcott rotor: a (nearly) massless shaft with a 5 kg disk at mid-span on two
# springs; disk without inertia, so its lowest mode is the disk's bounce.
E, NU, D, L, K_SPRING, MASS = 210e9, 0.3, 0.010, 0.5, 1e7, 5.0
JEFFCOTT = f"""
name = "Jeffcott"
[materials.steel]
density = "1 kg/m^3"
young_modulus = "{E / 1e9:g} GPa"
poisson_ratio = {NU}
[rotor]
material = "steel"
[[rotor.segments]]
length = "{L * 1e3:g} mm"
n_elements = 4
outer_diameter = "{D * 1e3:g} mm"
[[rotor.disks]]
station = 2
mass = "{MASS:g} kg"
[[rotor.imbalances]]
station = 2
amount = "1 g*mm"
[[springs]]
a = "rotor:0"
k = "{K_SPRING / 1e6:g} MN/m"
[[springs]]
a = "rotor:4"
k = "{K_SPRING / 1e6:g} MN/m"
[analysis.campbell]
speeds = ["0 rpm"]
n_modes = 2
[analysis.unbalance]
speeds = ["300 rpm", "600 rpm", "1200 rpm", "3000 rpm"]
output_stations = ["rotor:2"]
"""


def jeffcott_stiffness() -> float:
    """Disk-station stiffness: springs, bending and shear in series.

    .. math:: 1/k = 1/(2 k_s) + L^3/(48 E I) + L/(4 \\kappa G A)

    with Cowper's shear coefficient of a solid circle, kappa = 6 (1 + nu) / (7 + 6 nu).
    """
    area, inertia = np.pi * D**2 / 4, np.pi * D**4 / 64
    kappa = 6 * (1 + NU) / (7 + 6 * NU)
    shear = E / (2 * (1 + NU))
    compliance = 1 / (2 * K_SPRING) + L**3 / (48 * E * inertia) + L / (4 * kappa * shear * area)
    return 1.0 / compliance


def invoke(*args: str):
    return CliRunner().invoke(main, [str(a) for a in args], catch_exceptions=False)


@pytest.fixture(scope="module")
def run_out(tmp_path_factory):
    out = tmp_path_factory.mktemp("run")
    result = invoke("run", SIMPLE, "--out", out)
    assert result.exit_code == 0, result.output
    return out, result.output


def test_run_writes_the_results_contract(run_out):
    out, _ = run_out
    modes = open_dataset(out / "modes.nc")
    assert modes["freefree_frequency"].dims == ("mode",)
    assert modes.attrs["model_file"] == SIMPLE.read_text()
    assert modes.attrs["turborotor_version"]
    campbell = open_dataset(out / "campbell.nc")
    for name in ("natural_frequency", "damping_ratio", "whirl"):
        assert campbell[name].dims == ("speed", "mode")
    assert campbell.sizes["speed"] == 21  # the file's 21 default speeds
    assert np.iscomplexobj(campbell["mode_shape"])  # rejoined from real/imag parts
    unbalance = open_dataset(out / "unbalance.nc")
    assert np.iscomplexobj(unbalance["response"])
    assert unbalance["response"].dims == ("speed", "node", "direction")
    assert unbalance.sizes["speed"] == 101
    assert "within_allowed" in unbalance.attrs


def test_netcdf_files_open_with_a_plain_reader(run_out):
    xr = pytest.importorskip("xarray")
    out, _ = run_out
    with xr.open_dataset(out / "unbalance.nc", engine="h5netcdf") as raw:
        assert "response_real" in raw
        assert "response_imag" in raw
        assert not any(np.iscomplexobj(raw[v]) for v in raw.data_vars)


def test_run_writes_the_figures(run_out):
    out, _ = run_out
    names = ["model", "modes", "campbell", "mode_shapes", "unbalance", "deflected_shapes"]
    for name in names:
        assert (out / f"{name}.png").read_bytes()[:4] == b"\x89PNG"


def test_run_prints_the_key_results(run_out):
    _, output = run_out
    assert "free-free modes of rotor (616.0 g, 20 elements)" in output
    assert "damped modes at 21 speeds" in output
    assert re.search(
        r"compressor_nose \(rotor 0\): max [\d.]+ um 0-pk (within|EXCEEDS) the allowed 175.0 um",
        output,
    )
    assert "balance quality G100 at 220 krpm" in output


def test_jeffcott_campbell_and_unbalance_match_the_closed_form(tmp_path):
    model = tmp_path / "jeffcott.toml"
    model.write_text(JEFFCOTT)
    assert invoke("campbell", model, "--out", tmp_path).exit_code == 0
    assert invoke("unbalance", model, "--out", tmp_path).exit_code == 0
    k = jeffcott_stiffness()
    campbell = open_dataset(tmp_path / "campbell.nc")
    # rtol 1e-5: the shaft's 39 mg against the 5 kg disk shifts the frequency by ~4e-6
    expected_hz = np.sqrt(k / MASS) / (2 * np.pi)
    np.testing.assert_allclose(campbell["natural_frequency"].isel(speed=0), expected_hz, rtol=1e-5)
    response = open_dataset(tmp_path / "unbalance.nc")
    disk = response["response"].isel(node=2).sel(direction="x")
    omega = response["speed_rad_s"].values
    # undamped single-mass response to m e = 1e-6 kg m: X = m e W^2 / (k - m W^2)
    expected = 1e-6 * omega**2 / (k - MASS * omega**2)
    np.testing.assert_allclose(disk.values.real, expected, rtol=1e-5)
    np.testing.assert_allclose(disk.values.imag, 0.0, atol=1e-12 * np.abs(expected).max())


def test_bad_model_file_exits_2_with_its_message(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text(SIMPLE.read_text().replace('length = "15 mm"', 'length = "15 kg"'))
    line = SIMPLE.read_text().split('length = "15 mm"')[0].count("\n") + 1
    result = CliRunner().invoke(main, ["modes", str(bad), "--out", str(tmp_path)])
    assert result.exit_code == 2
    assert f"{bad}:{line}: rotor.segments[0].length: '15 kg' is not a length" in result.output
    assert "Traceback" not in result.output
    assert not (tmp_path / "modes.nc").exists()


def test_command_whose_analysis_the_model_lacks_exits_2(tmp_path):
    model = tmp_path / "no_campbell.toml"
    text = SIMPLE.read_text()
    model.write_text(text.replace("[analysis.campbell]", "[analysis.free_free_unused]", 1))
    # the replaced header is now an unknown field: a model file error, exit 2
    result = CliRunner().invoke(main, ["campbell", str(model), "--out", str(tmp_path)])
    assert result.exit_code == 2
    assert "unknown field 'free_free_unused'" in result.output
    jeffcott = tmp_path / "j.toml"
    jeffcott.write_text(JEFFCOTT.split("[analysis.campbell]")[0])
    result = CliRunner().invoke(main, ["campbell", str(jeffcott), "--out", str(tmp_path)])
    assert result.exit_code == 2
    assert "analysis.campbell: the model asks for no Campbell diagram" in result.output


def test_calibrate_recovers_a_known_stiffness_factor(tmp_path):
    from turborotor.io import parse_model
    from turborotor.linear import free_free_modes

    text = SIMPLE.read_text()
    stiff = text.replace('group = "shaft"', 'group = "shaft"\nstiffness_factor = 1.2')
    target = free_free_modes(parse_model(stiff).system.rotor, 1)["freefree_frequency"].values
    model = tmp_path / "calibrate.toml"
    model.write_text(
        text
        + f"""
[analysis.calibration]
targets = ["{target[0]:.6f} Hz"]

[[analysis.calibration.parameters]]
group = "shaft"
quantity = "stiffness_factor"
lower = 0.5
upper = 2.0
"""
    )
    result = invoke("calibrate", model, "--out", tmp_path)
    assert result.exit_code == 0, result.output
    fit = open_dataset(tmp_path / "calibration.nc")
    # 1 %: calibrate stops at 0.5 % frequency error, and f ~ sqrt(stiffness) here
    assert float(fit["value"].isel(parameter=0)) == pytest.approx(1.2, rel=0.01)
    assert "calibration of rotor: converged" in result.output
    assert (tmp_path / "calibrated_modes.png").exists()
