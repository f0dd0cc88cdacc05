"""``turborotor study STUDY --out DIR``: a parametric study on a Dask cluster.

Reads and checks the study file (every case's model is built first: a bad field
stops it with its file, line, case and field, status 2), runs the cases not yet
in ``DIR`` on a local cluster (or on ``--scheduler``), and writes ``DIR/study.nc``,
the ``DIR/study_*.png`` figures and the table of changes against the base.
"""

from __future__ import annotations

import sys
from pathlib import Path

import click

__all__ = ["study"]

EXIT_BAD_INPUT = 2


def _refuse(message: str) -> None:
    click.echo(f"error: {message}", err=True)
    sys.exit(EXIT_BAD_INPUT)


def _format(value: float, unit: str) -> str:
    if unit == "m^3/s":
        return f"{value * 6e4:.3g} L/min"
    if unit == "m":
        return f"{value * 1e6:.3g} um"
    return f"{value:.4g} {unit}".rstrip()


def summary_lines(ds) -> list[str]:
    """The table of the base's metrics and every variant's change in percent."""
    if "summary_change" not in ds:
        return ["  (no metrics: the stages run give none)"]
    import numpy as np

    metrics = [str(m) for m in ds["metric"].values]
    units = [str(u) for u in ds["metric_units"].values]
    base = ds["summary_value"].sel(variant="base").values
    width = max(len(m) for m in metrics)
    lines = ["  base:"]
    for k, (m, v, u) in enumerate(zip(metrics, base, units, strict=True), start=1):
        lines.append(f"    [{k}] {m:<{width}}  {_format(v, u)}")
    lines.append("  change against base (%), columns as numbered above:")
    lines.append("    " + f"{'variant':<14}" + "".join(f"{f'[{k}]':>9}" for k in
                                                      range(1, len(metrics) + 1)))  # fmt: skip
    for name, status in zip(ds["variant"].values, ds["status"].values, strict=True):
        if name == "base":
            continue
        row = ds["summary_change"].sel(variant=name).values
        cells = "".join(f"{v:>+9.1f}" if np.isfinite(v) else f"{'-':>9}" for v in row)
        note = "" if status == "ok" else f"  ({status})"
        lines.append(f"    {name!s:<14}{cells}{note}")
    return lines


@click.command()
@click.argument("study_file", metavar="STUDY", type=click.Path(dir_okay=False))
@click.option(
    "--out",
    "out",
    type=click.Path(file_okay=False, path_type=Path),
    default=Path("out"),
    show_default=True,
    help="Folder for the cases, study.nc and the figures; a rerun resumes from it.",
)
@click.option(
    "--scheduler",
    "scheduler",
    default=None,
    metavar="ADDRESS",
    help="A running Dask scheduler (tcp://host:8786); default: a local cluster.",
)
@click.option(
    "--workers",
    "workers",
    type=click.IntRange(min=1),
    default=None,
    help="Worker processes of the local cluster (default: one per core).",
)
@click.option(
    "--allow-unconverged",
    "allow_unconverged",
    is_flag=True,
    help="Let the rotor analyses use the last iterates of THD speeds that did not converge.",
)
@click.option("--no-report", "no_report", is_flag=True, help="Do not write DIR/report.html.")
def study(
    study_file: str,
    out: Path,
    scheduler: str | None,
    workers: int | None,
    allow_unconverged: bool,
    no_report: bool,
) -> None:
    """A parametric study: every case of STUDY, saved in DIR as it finishes.

    DIR/cases/ keeps each finished case (results, the exact model it ran, the
    program version); run again, the study resumes from what is there. At the end:
    DIR/study.nc (all cases on the dim 'variant'), DIR/study_*.png, a table of
    changes against the base and DIR/report.html (`turborotor report`).
    """
    import importlib.util

    from turborotor.store import StoreError
    from turborotor.study import StudyError, load_study, run_study

    if importlib.util.find_spec("distributed") is None:
        _refuse(
            "turborotor study runs its cases on Dask, which is not installed: "
            "pip install 'turborotor[study]'"
        )

    try:
        loaded = load_study(study_file)
    except StudyError as exc:
        _refuse(str(exc))
    if scheduler is not None and workers is not None:
        _refuse("--workers sets the local cluster; an existing --scheduler has its own")
    click.echo(
        f"study {loaded.name!r}: {len(loaded.cases)} cases, stages "
        f"{', '.join(s.value for s in loaded.stages)}"
    )
    try:
        result = run_study(
            loaded, out, scheduler=scheduler, workers=workers, allow_unconverged=allow_unconverged
        )
    except StoreError as exc:
        _refuse(str(exc))
    click.echo(
        f"  ran {len(result.ran)}, found saved {len(result.found)}, failed {len(result.failed)}, "
        f"lost {len(result.lost)} in {result.wall_time:.1f} s"
    )
    for name in result.failed:
        error = str(result.dataset["error"].sel(variant=name).values).strip().splitlines()
        click.echo(f"  case {name!r} failed: {error[-1] if error else ''}")
    if result.lost:
        click.echo("  the cluster lost some cases; run again to complete them")
    from turborotor.plots.study import study_figures

    for name, figure in study_figures(result.dataset).items():
        figure.savefig(out / f"{name}.png")
        click.echo(f"  wrote {out / name}.png")
    click.echo(f"  wrote {out / 'study.nc'}")
    for line in summary_lines(result.dataset):
        click.echo(line)
    if not no_report:
        from turborotor.cli.report import write_run_report

        write_run_report(out)
    if result.lost:
        sys.exit(1)
