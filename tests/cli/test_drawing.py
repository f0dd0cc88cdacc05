"""Figures drawn in forked processes: the same files as drawn in-process; failures named."""

from pathlib import Path

import pytest

from turborotor.cli import figures as figures_module
from turborotor.cli.drawing import Drawing, FigureError
from turborotor.cli.figure_options import FigureFormat, FigureOptions
from turborotor.io import load_model
from turborotor.pipeline import stages

SIMPLE = Path(__file__).parents[2] / "examples" / "simple_rotor.toml"
PNG = b"\x89PNG\r\n\x1a\n"


@pytest.fixture(scope="module")
def free_free():
    return next(stages(load_model(SIMPLE), ["free_free"]))


@pytest.mark.parametrize("parallel", [True, False])
def test_each_figure_is_written_in_every_format_either_way(free_free, tmp_path, parallel):
    options = FigureOptions(formats=(FigureFormat.PNG, FigureFormat.SVG), dpi=40)
    with Drawing(options, parallel=parallel) as drawing:
        paths = drawing.submit(free_free, tmp_path)
    assert sorted(p.name for p in paths) == ["model.png", "model.svg", "modes.png", "modes.svg"]
    for path in paths:  # written, complete, once the block is left
        head = path.read_bytes()[:8]
        assert head == PNG if path.suffix == ".png" else head.startswith(b"<?xml")


@pytest.mark.parametrize("parallel", [True, False])
def test_a_figure_that_fails_is_named(free_free, tmp_path, monkeypatch, parallel):
    drawn = figures_module.figure_makers

    def broken(result, options=None):
        makers = drawn(result, options)
        makers["modes"] = lambda: 1 / 0
        return makers

    monkeypatch.setattr(figures_module, "figure_makers", broken)
    expected = FigureError if parallel else ZeroDivisionError
    refused = pytest.raises(expected, match="modes" if parallel else None)
    with refused, Drawing(FigureOptions(dpi=40), parallel=parallel) as drawing:
        drawing.submit(free_free, tmp_path)
    assert (tmp_path / "model.png").read_bytes()[:8] == PNG  # the others are drawn


def test_figures_are_newer_than_their_result_file(tmp_path):
    # the report takes the folder's figure of a result only when it is as new as the
    # result file: a figure drawn beside the numerical work must still come after it
    from click.testing import CliRunner

    from turborotor.cli.main import main

    done = CliRunner().invoke(main, ["campbell", str(SIMPLE), "--out", str(tmp_path)])
    assert done.exit_code == 0, done.output
    data = (tmp_path / "campbell.nc").stat().st_mtime_ns
    for stem in ("campbell", "mode_shapes"):
        assert (tmp_path / f"{stem}.png").stat().st_mtime_ns >= data
