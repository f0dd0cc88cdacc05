"""``turborotor report`` and the report that ``turborotor run`` writes by default."""

from pathlib import Path

import pytest
from click.testing import CliRunner

from turborotor.cli.main import main

ROOT = Path(__file__).parents[2]
SIMPLE = str(ROOT / "examples" / "simple_rotor.toml")


@pytest.fixture(scope="module")
def run_folder(tmp_path_factory) -> tuple[Path, str]:
    out = tmp_path_factory.mktemp("run")
    r = CliRunner().invoke(main, ["run", SIMPLE, "--out", str(out)])
    assert r.exit_code == 0, r.output
    return out, r.output


def test_run_writes_the_report_with_its_figures(run_folder):
    out, output = run_folder
    page = (out / "report.html").read_text()
    assert f"wrote {out / 'report.html'}" in output
    for key in ("model", "campbell", "unbalance"):
        assert f'data-section="{key}"' in page
    # the model has no [bearing] and no transient: those sections say so
    assert page.count('class="absent"') == 2
    assert "not run: thd.nc" in page
    assert "not run: spectra.nc" in page
    for stem in ("model", "modes", "campbell", "mode_shapes", "unbalance", "deflected_shapes"):
        assert f'data-figure="{stem}"' in page


def test_report_writes_where_it_is_told(run_folder, tmp_path):
    out, _ = run_folder
    target = tmp_path / "elsewhere" / "page.html"
    r = CliRunner().invoke(main, ["report", str(out), "--out", str(target)])
    assert r.exit_code == 0, r.output
    assert target.read_text().startswith("<!DOCTYPE html>")


def test_run_without_the_report(tmp_path):
    r = CliRunner().invoke(main, ["run", SIMPLE, "--out", str(tmp_path), "--no-report"])
    assert r.exit_code == 0, r.output
    assert (tmp_path / "campbell.nc").is_file()
    assert not (tmp_path / "report.html").exists()


def test_report_of_a_folder_that_is_not_there(tmp_path):
    r = CliRunner().invoke(main, ["report", str(tmp_path / "nothing")])
    assert r.exit_code == 2
    assert "does not exist" in r.output
