"""``turborotor report``: the self-contained HTML report of a results folder.

``turborotor run`` calls :func:`write_run_report` after its stages (unless
``--no-report``), so that every run leaves ``DIR/report.html`` beside its results.
"""

from __future__ import annotations

import time
from pathlib import Path

import click

__all__ = ["REPORT_FILE", "report", "write_run_report"]

#: the report's name in a results folder
REPORT_FILE = "report.html"


def write_run_report(folder: Path, out: Path | None = None, *, results=None) -> Path:
    """Write the report of ``folder`` (to ``folder/report.html`` by default) and say so
    (``results``: the folder's :class:`~turborotor.report.Results`, where opened already)."""
    from turborotor.report import write_report

    out = folder / REPORT_FILE if out is None else out
    start = time.perf_counter()
    write_report(folder, out, results=results)
    seconds = time.perf_counter() - start
    click.echo(f"  wrote {out} ({out.stat().st_size / 1e6:.1f} MB, {seconds:.1f} s)")
    return out


@click.command()
@click.argument("results", type=click.Path(file_okay=False, exists=True, path_type=Path))
@click.option(
    "--out",
    "out",
    type=click.Path(dir_okay=False, path_type=Path),
    default=None,
    help=f"The HTML file [default: RESULTS/{REPORT_FILE}].",
)
def report(results: Path, out: Path | None) -> None:
    """One self-contained HTML report of a results folder (of `run`, `study` or the others).

    Figures and data are embedded (zoomable Campbell diagram and waterfall, plotly
    inline): the file opens offline and requests nothing. Sections whose results
    are not in RESULTS say "not run".
    """
    write_run_report(results, out)
