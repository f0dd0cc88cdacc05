"""The ``turborotor`` command line: parse arguments, call a job, show progress, print.

Every command takes a model file and ``--out DIR``; it writes netCDF results and
PNG figures into DIR and prints a short table. A bad model file prints its
message (file, line, field, problem) and exits with status 2, without a
traceback.
"""

from __future__ import annotations

import math
import sys
from collections.abc import Callable, Iterator
from pathlib import Path

import click

from turborotor import __version__
from turborotor.io import ModelFileError, load_model
from turborotor.model import Turbocharger

__all__ = ["main"]

EXIT_BAD_INPUT = 2


def _progress(label: str) -> Callable[[int], Iterator[int]]:
    """A tqdm bar on stderr over the chunks of a sweep (silent when not a terminal)."""

    def bar(n: int) -> Iterator[int]:
        from tqdm import tqdm

        return iter(tqdm(range(n), desc=label, unit="chunk", file=sys.stderr, disable=None))

    return bar


class _SpeedBar:
    """A tqdm bar on stderr advanced once per finished speed (``callable(i, n, speed)``)."""

    def __init__(self, label: str) -> None:
        self.label = label
        self.bar = None

    def __call__(self, index: int, total: int, speed: float) -> None:
        from tqdm import tqdm

        if self.bar is None:
            self.bar = tqdm(
                total=total, desc=self.label, unit="speed", file=sys.stderr, disable=None
            )
        self.bar.set_postfix_str(f"{speed * 30 / math.pi / 1e3:.0f} krpm")
        self.bar.update(1)
        if index + 1 >= total:
            self.bar.close()


def _load(path: str) -> Turbocharger:
    try:
        return load_model(path)
    except ModelFileError as exc:
        click.echo(f"error: {exc}", err=True)
        sys.exit(EXIT_BAD_INPUT)


def _report(job) -> None:
    for line in job.lines:
        click.echo(line)
    for path in job.files:
        click.echo(f"  wrote {path}")


def _guarded(run: Callable[[], object]) -> object:
    """Run a job; a model that lacks what the command needs exits 2 with its message."""
    try:
        return run()
    except ModelFileError as exc:
        click.echo(f"error: {exc}", err=True)
        sys.exit(EXIT_BAD_INPUT)


model_argument = click.argument("model", type=click.Path(dir_okay=False))
thd_option = click.option(
    "--thd",
    "thd",
    type=click.Path(dir_okay=False, exists=True, path_type=Path),
    default=None,
    help="A thd.nc from `turborotor thd`: use its computed film coefficients.",
)


def _with_thd(model: Turbocharger, thd: Path | None) -> Turbocharger:
    if thd is None:
        return model
    from turborotor.cli.thd_jobs import with_thd_coefficients
    from turborotor.io import open_dataset

    return _guarded(lambda: with_thd_coefficients(model, open_dataset(thd)))


out_option = click.option(
    "--out",
    "out",
    type=click.Path(file_okay=False, path_type=Path),
    default=Path("out"),
    show_default=True,
    help="Folder for the results (.nc) and figures (.png); created if needed.",
)


@click.group(context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(__version__, prog_name="turborotor")
def main() -> None:
    """Rotordynamics of turbocharger rotors on (semi) floating ring bearings.

    Each command reads a model file (TOML with units, see docs/model-file.md),
    writes netCDF results and PNG figures into --out, and prints a short table.
    """


@main.command()
@model_argument
@out_option
def modes(model: str, out: Path) -> None:
    """Free-free modes of the bare rotor: DIR/modes.nc, model.png, modes.png."""
    from turborotor.cli.jobs import run_free_free

    _report(_guarded(lambda: run_free_free(_load(model), out)))


@main.command()
@model_argument
@out_option
@thd_option
def campbell(model: str, out: Path, thd: Path | None) -> None:
    """Damped natural frequencies versus speed: DIR/campbell.nc, campbell.png, mode_shapes.png."""
    from turborotor.cli.jobs import run_campbell

    loaded = _with_thd(_load(model), thd)
    _report(_guarded(lambda: run_campbell(loaded, out, _progress("campbell"))))


@main.command()
@model_argument
@out_option
@thd_option
def unbalance(model: str, out: Path, thd: Path | None) -> None:
    """Imbalance response versus speed: DIR/unbalance.nc, unbalance.png, deflected_shapes.png."""
    from turborotor.cli.jobs import run_unbalance

    loaded = _with_thd(_load(model), thd)
    _report(_guarded(lambda: run_unbalance(loaded, out, _progress("unbalance"))))


@main.command()
@model_argument
@out_option
def thd(model: str, out: Path) -> None:
    """Bearing thermohydrodynamics over the [bearing] speeds: DIR/thd.nc and thd_*.png.

    Each finished speed is written to DIR/thd_parts/ at once; run again, the sweep
    resumes from what is there.
    """
    from turborotor.cli.thd_jobs import run_thd

    _report(_guarded(lambda: run_thd(_load(model), out, _SpeedBar("thd"))))


@main.command()
@model_argument
@out_option
def calibrate(model: str, out: Path) -> None:
    """Tune the rotor to measured free-free frequencies: DIR/calibration.nc."""
    from turborotor.cli.jobs import run_calibration

    _report(_guarded(lambda: run_calibration(_load(model), out)))


@main.command()
@model_argument
@out_option
def run(model: str, out: Path) -> None:
    """Every analysis the model file asks for, in order.

    Free-free modes always; the bearing THD analysis where the file has a
    [bearing] section (its computed film coefficients replace the file's tables in
    the rotor analyses); then, where the file has their [analysis] section,
    calibration (whose tuned rotor the later analyses use), Campbell diagram,
    imbalance response and balance quality.
    """
    from turborotor.cli import jobs
    from turborotor.cli.thd_jobs import run_thd

    loaded = _load(model)
    steps = {
        "calibration": jobs.run_calibration,
        "campbell": lambda m, o: jobs.run_campbell(m, o, _progress("campbell")),
        "unbalance": lambda m, o: jobs.run_unbalance(m, o, _progress("unbalance")),
        "balance": jobs.run_balance,
    }
    click.echo(f"model {loaded.name!r} from {model}")
    _report(_guarded(lambda: jobs.run_free_free(loaded, out)))
    if loaded.bearing is not None:
        job = _guarded(lambda current=loaded: run_thd(current, out, _SpeedBar("thd")))
        _report(job)
        loaded = job.model
        click.echo("  the analyses below use the computed film coefficients")
    for name in loaded.analysis.requested:
        if name not in steps:
            continue
        job = _guarded(lambda name=name, current=loaded: steps[name](current, out))
        _report(job)
        if job.model is not None:
            loaded = job.model
            click.echo("  the analyses below use the calibrated rotor")


if __name__ == "__main__":
    main()
