"""The report's content: what it derives (critical speeds, changes against a base), what
it shows of known inputs, and what it says where results are absent."""

from __future__ import annotations

import base64
import os
import shutil

import numpy as np
import pytest
import xarray as xr

from turborotor.report import build_report, critical_speeds, read_results, study_view
from turborotor.report.sections import STUDY_VIEWS
from turborotor.report.sections.study import scalars_table
from turborotor.units import rad_s_to_hz, rad_s_to_rpm, rpm_to_rad_s

from .conftest import SSV_RATIO, synthetic_study


def _campbell(rpm, f, zeta, whirl) -> xr.Dataset:
    return xr.Dataset(
        {
            "natural_frequency": (("speed", "mode"), f),
            "damping_ratio": (("speed", "mode"), zeta),
            "whirl": (("speed", "mode"), whirl),
        },
        coords={
            "speed": rpm,
            "speed_rad_s": ("speed", rpm_to_rad_s(rpm)),
            "mode": np.arange(1, f.shape[1] + 1),  # modes are numbered from 1
        },
    )


def test_critical_speeds_of_modes_linear_in_speed_are_exact():
    """f = f0 + k Omega meets Omega / 2 pi at Omega_c = f0 / (1/2pi - k): a linear
    interpolation of a linear function is exact (to rounding), and so is zeta."""
    rpm = np.linspace(0.0, 200e3, 9)
    omega = rpm_to_rad_s(rpm)
    f0, k = np.array([400.0, 1200.0, 5000.0]), np.array([0.05, -0.02, 0.0])
    f = f0[None, :] + k[None, :] * omega[:, None]
    zeta = 0.1 + 1e-5 * omega[:, None] * np.array([1.0, 2.0, 3.0])
    whirl = np.tile([1, -1, 1], (rpm.size, 1))
    found = critical_speeds(_campbell(rpm, f, zeta, whirl))
    expected = f0[:2] / (1.0 / (2.0 * np.pi) - k[:2])  # the third lies above 200 krpm
    np.testing.assert_allclose(found["speed_rad_s"].values, expected, rtol=1e-12)
    np.testing.assert_allclose(found["frequency"].values, rad_s_to_hz(expected), rtol=1e-12)
    np.testing.assert_allclose(found["damping_ratio"], 0.1 + 1e-5 * expected * [1.0, 2.0])
    np.testing.assert_allclose(found["amplification"], 0.5 / found["damping_ratio"])
    assert found["mode"].values.tolist() == [1, 2]
    assert found["whirl"].values.tolist() == [1, -1]


def test_the_imbalance_response_peaks_at_a_forward_critical_speed(results_folder):
    """Cross-check of two analyses of the simple rotor: the largest synchronous response
    lies within the half-power band of a forward critical speed of the Campbell
    diagram, |Omega_peak - Omega_c| < zeta Omega_c (a single mode's band is
    2 zeta Omega_c wide about its peak)."""
    results = read_results(results_folder)
    try:
        found = critical_speeds(results.get("campbell"))
        response = results.get("unbalance")
        amplitude = response["amplitude"].max("direction").load()
        node = int(np.argmax(amplitude.max("speed").values))
        peak = float(response["speed_rad_s"][int(np.argmax(amplitude.isel(node=node).values))])
    finally:
        results.close()
    forward = found.where(found["whirl"] == 1, drop=True)
    assert forward.sizes["crossing"] >= 1
    distance = np.abs(forward["speed_rad_s"].values - peak)
    c = int(np.argmin(distance))
    assert distance[c] < float(forward["damping_ratio"][c]) * float(forward["speed_rad_s"][c])


def test_the_report_shows_what_the_runup_holds(report_page):
    """The synthetic run-up has 1X 3 um and SSV 4 um at 0.42 of the shaft speed below
    150 krpm, none above: the page's run-up table says so (read by the signal code)."""
    html = report_page.read_text()
    for speed, ssv in ((60.0, 4.0), (120.0, 4.0)):
        hz = rad_s_to_hz(rpm_to_rad_s(speed * 1e3)) * SSV_RATIO
        assert f"<td>{speed:.1f}</td><td>{3.0 + ssv:,.3f}</td>" not in html  # not summed
        assert f"<td>3.000</td><td>{ssv:.3f}</td><td>{hz:,.1f}</td><td>{SSV_RATIO:.3f}</td>" in html
    assert "<td>3.000</td><td>-</td><td>-</td><td>-</td>" in html  # 180 krpm: no SSV


def test_absent_results_say_not_run(tmp_path):
    html = build_report(tmp_path)
    for key in ("model", "thd", "campbell", "unbalance", "transient"):
        assert f'id="{key}"' in html
    assert html.count("not run:") == 5  # modes, THD, Campbell, imbalance, run-up
    assert 'id="study"' not in html  # not a study
    assert "plotly" not in html.lower()  # no interactive figure: no plotly.js


def test_only_modes(results_folder, tmp_path):
    shutil.copy(results_folder / "modes.nc", tmp_path)
    html = build_report(tmp_path)
    assert "Case D simple rotor" in html
    assert html.count('class="absent"') == 4
    assert 'data-figure="model"' in html
    assert 'data-figure="modes"' in html


def test_a_current_png_of_the_folder_is_embedded_and_a_stale_one_redrawn(results_folder, tmp_path):
    shutil.copy(results_folder / "modes.nc", tmp_path)
    png = tmp_path / "modes.png"
    png.write_bytes(b"\x89PNG\r\n\x1a\n" + b"placeholder" * 10)
    data = base64.b64encode(png.read_bytes()).decode()
    assert data in build_report(tmp_path)
    stamp = (tmp_path / "modes.nc").stat().st_mtime
    os.utime(png, (stamp - 10.0, stamp - 10.0))  # drawn before the result was written
    assert data not in build_report(tmp_path)


def test_the_study_summary_gives_changes_against_the_base():
    study = synthetic_study()  # first_forward_frequency 100, 110, 120 Hz; base 110
    html = "".join(scalars_table(study))
    for value, change in ((100.0, -100 / 11), (110.0, 0.0), (120.0, 100 / 11)):
        assert f"<td>{value:,.4f}</td><td>{change:,.4f}</td>" in html


def test_a_study_view_added_shows_in_the_page(results_folder, tmp_path):
    shutil.copy(results_folder / "study.nc", tmp_path)

    @study_view
    def nominal(study: xr.Dataset) -> list[str]:
        return [f"<p>{study.sizes['variant']} variants seen by a new view</p>"]

    try:
        html = build_report(tmp_path)
    finally:
        STUDY_VIEWS.remove(nominal)
    assert "3 variants seen by a new view" in html
    assert 'data-table="variants"' in html
    assert "inner clearance 7.5 um" in html


def test_a_study_file_without_variants_is_noted(tmp_path):
    synthetic_study().rename({"variant": "case"}).to_netcdf(tmp_path / "study.nc")
    html = build_report(tmp_path)
    assert "study.nc has no &#x27;variant&#x27; dimension" in html


@pytest.mark.parametrize("speed_krpm", [60.0, 240.0])
def test_the_thd_table_holds_the_thd_result(results_folder, report_page, speed_krpm):
    """Each cell of the THD table is the result's value in the table's unit."""
    html = report_page.read_text()
    results = read_results(results_folder)
    try:
        thd = results.get("thd")
        s = int(np.argmin(np.abs(rad_s_to_rpm(thd["speed_rad_s"].values) / 1e3 - speed_krpm)))
        tb = thd.isel(speed=s, bearing=0)
        flow = float(tb["flow_inner"]) * 6e4
        h_min = float(tb["inner_film_thickness_map"].min()) * 1e6
    finally:
        results.close()
    assert f'<td>{speed_krpm:.1f}</td><td class="text">TB</td>' in html
    assert f"<td>{flow:,.4f}</td>" in html
    assert f"<td>{h_min:,.3f}</td>" in html
