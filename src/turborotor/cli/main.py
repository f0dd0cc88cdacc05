"""The ``turborotor`` command line: parse arguments, run the pipeline, show progress, print.

Every command takes a model file and ``--out DIR``; it writes netCDF results and
PNG figures into DIR and prints a short table. A bad model file prints its
message (file, line, field, problem) and exits with status 2, without a
traceback.
"""

from __future__ import annotations

import contextlib
import os
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING

import click

from turborotor import __version__
from turborotor.cli.figure_options import figure_options

if TYPE_CHECKING:
    from turborotor.model import Turbocharger

__all__ = ["console", "main"]

EXIT_BAD_INPUT = 2


class _Bars:
    """tqdm bars on stderr, one per stage, shown from a stage's start (silent when
    stderr is not a terminal): the :class:`~turborotor.pipeline.Progress` of the CLI."""

    def __init__(self) -> None:
        self.bars: dict = {}

    def __call__(self, stage, done: int, total: int, note: str = "") -> None:
        from tqdm import tqdm

        bar = self.bars.get(stage)
        if bar is None:
            bar = tqdm(total=total, desc=stage.value, unit="speed", file=sys.stderr, disable=None)
            self.bars[stage] = bar
        if note:
            bar.set_postfix_str(note)
        bar.update(done - bar.n)
        if done >= total:
            bar.close()


def _load(path: str) -> Turbocharger:
    # imported here, so that --help and argument errors need none of the package; the
    # file's text is checked before numpy and the model types are imported
    from turborotor.io import ModelFileError
    from turborotor.io._extends import load_toml, read_text

    try:
        load_toml(read_text(path), path)
        from turborotor.io import load_model

        return load_model(path)
    except ModelFileError as exc:
        click.echo(f"error: {exc}", err=True)
        sys.exit(EXIT_BAD_INPUT)


def _refuse(message: str) -> None:
    click.echo(f"error: {message}", err=True)
    sys.exit(EXIT_BAD_INPUT)


def _guarded(run: Callable[[], object]) -> object:
    """Run a job; a model that lacks what the command needs exits 2 with its message."""
    from turborotor.io import ModelFileError
    from turborotor.store import StoreError

    try:
        return run()
    except (ModelFileError, StoreError) as exc:
        _refuse(str(exc))


def _writable(out: Path) -> None:
    """Create ``out`` or refuse, in one line, a folder that cannot be written."""
    try:
        out.mkdir(parents=True, exist_ok=True)
        probe = out / ".turborotor-write-test"
        probe.touch()
        probe.unlink()
    except OSError as exc:
        _refuse(f"--out {out}: cannot write results there ({exc.strerror or exc})")


def _thd_result(path: Path | None):
    """The THD result of ``--thd``, or a one-line refusal of a file that is not one."""
    if path is None:
        return None
    from turborotor.io import open_dataset

    try:
        ds = open_dataset(path)
    except (OSError, ValueError) as exc:
        _refuse(f"--thd {path}: not a netCDF result file ({type(exc).__name__})")
    if ds.attrs.get("analysis") != "thd" and "K_inner" not in ds:
        _refuse(f"--thd {path}: not a THD result (thd.nc of `turborotor thd`)")
    return ds


#: result files named otherwise than their stage
_FILES = {"free_free": "modes"}

_CHANGES = {
    "thd": "  the analyses below use the computed film coefficients",
    "calibration": "  the analyses below use the calibrated rotor",
}


def _run_stages(
    model: Turbocharger,
    out: Path,
    analyses: list[str] | None,
    thd: Path | None = None,
    *,
    allow_unconverged: bool = False,
    meanwhile: Callable[[], object] | None = None,
) -> object:
    """Run the pipeline's stages, and save, draw and print each as it finishes;
    ``meanwhile()``'s value, called after the last stage while its figures are drawn."""
    from turborotor.cli.drawing import Drawing, FigureError
    from turborotor.cli.lean import skip_duck_array_checks
    from turborotor.cli.precompiling import Precompiling
    from turborotor.cli.summaries import summary
    from turborotor.io import DirectoryStore, save_dataset
    from turborotor.pipeline import Stage, requested, stages

    skip_duck_array_checks()

    _writable(out)
    thd_result = _thd_result(thd)
    names = [s.value for s in requested(model)] if analyses is None else list(analyses)
    compiling = Precompiling(model, names if thd_result is None else [])
    bars = _Bars()

    def progress(stage, done: int, total: int, note: str = "") -> None:
        if stage is Stage.TRANSIENT:
            compiling.wait()
        bars(stage, done, total, note)

    results = stages(
        model,
        analyses,
        store=DirectoryStore(out / "thd_parts"),
        thd_result=thd_result,
        allow_unconverged=allow_unconverged,
        progress=progress,
    )
    last = None if analyses is None else analyses[-1]
    try:
        # THD and run-up kernels compiled, and each stage's figures drawn, beside the stages
        with compiling, Drawing() as drawing:
            while (result := _guarded(lambda: next(results, None))) is not None:
                stem = _FILES.get(result.stage.value, result.stage.value)
                # the figures are drawn while the result is written; the report takes
                # a figure only if it is not older than its result file, whose time is
                # therefore that of the hand-over
                handed = time.time()
                figures = drawing.submit(result, out)
                files = [save_dataset(result.dataset, out / f"{stem}.nc", model), *figures]
                os.utime(files[0], (handed, handed))
                for line in summary(result):
                    click.echo(line)
                for path in files:
                    click.echo(f"  wrote {path}")
                if result.stage.value in _CHANGES and result.stage.value != last:
                    click.echo(_CHANGES[result.stage.value])
            opened = None if meanwhile is None else meanwhile()
    except FigureError as exc:
        click.echo(f"error: {exc}", err=True)
        sys.exit(1)
    return opened


model_argument = click.argument("model", type=click.Path(dir_okay=False))
unconverged_option = click.option(
    "--allow-unconverged",
    "allow_unconverged",
    is_flag=True,
    help="Let the rotor analyses use the last iterates of THD speeds that did not converge.",
)
thd_option = click.option(
    "--thd",
    "thd",
    type=click.Path(dir_okay=False, exists=True, path_type=Path),
    default=None,
    help="A thd.nc from `turborotor thd`: use its computed film coefficients.",
)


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
@figure_options()
@model_argument
@out_option
def modes(model: str, out: Path) -> None:
    """Free-free modes of the bare rotor: DIR/modes.nc, model.png, modes.png."""
    _run_stages(_load(model), out, ["free_free"])


@main.command()
@figure_options(campbell=True)
@model_argument
@out_option
@thd_option
@unconverged_option
def campbell(model: str, out: Path, thd: Path | None, allow_unconverged: bool) -> None:
    """Damped natural frequencies versus speed: DIR/campbell.nc, campbell.png, mode_shapes.png."""
    _run_stages(_load(model), out, ["campbell"], thd, allow_unconverged=allow_unconverged)


@main.command()
@figure_options()
@model_argument
@out_option
@thd_option
@unconverged_option
def unbalance(model: str, out: Path, thd: Path | None, allow_unconverged: bool) -> None:
    """Imbalance response versus speed: DIR/unbalance.nc, unbalance.png, deflected_shapes.png."""
    _run_stages(_load(model), out, ["unbalance"], thd, allow_unconverged=allow_unconverged)


@main.command()
@figure_options()
@model_argument
@out_option
def thd(model: str, out: Path) -> None:
    """Bearing thermohydrodynamics over the [bearing] speeds: DIR/thd.nc and thd_*.png.

    Each finished speed is written to DIR/thd_parts/ at once; run again, the sweep
    resumes from what is there.
    """
    _run_stages(_load(model), out, ["thd"])


@main.command()
@figure_options()
@model_argument
@out_option
def calibrate(model: str, out: Path) -> None:
    """Tune the rotor to measured free-free frequencies: DIR/calibration.nc."""
    _run_stages(_load(model), out, ["calibration"])


@main.command()
@figure_options()
@model_argument
@out_option
@thd_option
@click.option(
    "--forces",
    "forces",
    type=click.Choice(["short", "table", "reynolds"]),
    default=None,
    help="Film force model (default: the model file's analysis.transient.forces).",
)
@click.option(
    "--workers",
    "workers",
    type=click.IntRange(min=0),
    default=None,
    help="Threads for independent speeds (0: one per core; 1: none).",
)
def transient(
    model: str, out: Path, thd: Path | None, forces: str | None, workers: int | None
) -> None:
    """Nonlinear run-up: DIR/transient.nc, DIR/spectra.nc and transient_*.png.

    Uses the film clearances and viscosities of --thd, or runs the bearing THD first
    (DIR/thd.nc). Each finished speed is kept in DIR/thd_parts/; run again, it resumes.
    """
    import dataclasses

    from turborotor.model import FilmForces

    loaded = _load(model)
    settings = loaded.analysis.transient
    if settings is None:
        _refuse(f"{model}: analysis.transient: the model asks for no transient: add it")
    changes = {}
    if forces is not None:
        changes["forces"] = FilmForces(forces)
    if workers is not None:
        changes["workers"] = workers
    if changes:
        analysis = dataclasses.replace(
            loaded.analysis, transient=dataclasses.replace(settings, **changes)
        )
        loaded = dataclasses.replace(loaded, analysis=analysis)
    analyses = ["transient", "spectra"] if thd is not None else ["thd", "transient", "spectra"]
    _run_stages(loaded, out, analyses, thd)


@main.command()
@figure_options(campbell=True)
@model_argument
@out_option
@unconverged_option
@click.option("--no-report", "no_report", is_flag=True, help="Do not write DIR/report.html.")
def run(model: str, out: Path, allow_unconverged: bool, no_report: bool) -> None:
    """Every analysis the model file asks for, in order.

    Free-free modes always; the bearing THD analysis where the file has a
    [bearing] section (its computed film coefficients replace the file's tables in
    the rotor analyses); then, where the file has their [analysis] section,
    calibration (whose tuned rotor the later analyses use), Campbell diagram,
    imbalance response and balance quality; then DIR/report.html (`turborotor report`).
    """
    loaded = _load(model)
    click.echo(f"model {loaded.name!r} from {model}")

    def open_results():
        from turborotor.report import read_results

        return read_results(out)

    # the report's modules are imported and its results opened while the last
    # figures are drawn
    opened = _run_stages(
        loaded,
        out,
        None,
        allow_unconverged=allow_unconverged,
        meanwhile=None if no_report else open_results,
    )
    if not no_report:
        from turborotor.cli.report import write_run_report

        write_run_report(out, results=opened)


def _add_report_command() -> None:
    from turborotor.cli.report import report

    main.add_command(report)


_add_report_command()


def _add_study_command() -> None:
    from turborotor.cli.study import study

    main.add_command(study)


_add_study_command()


def console() -> None:
    """The ``turborotor`` program: :func:`main`, then an exit without the
    interpreter's teardown.

    Freeing every module and object at exit (numpy, numba's dispatchers, xarray,
    matplotlib) takes about 0.3 s, a seventh of a short command, and saves nothing:
    every file is closed and every process started is waited for when a command
    returns. The streams are flushed, and the exit status is click's.
    """
    try:
        main()
    except SystemExit as exc:  # click ends every command with one
        code = exc.code
    else:
        code = 0
    if code is None:
        code = 0
    elif not isinstance(code, int):
        print(code, file=sys.stderr)
        code = 1
    for stream in (sys.stdout, sys.stderr):
        with contextlib.suppress(OSError, ValueError):  # a closed pipe or stream
            stream.flush()
    os._exit(code)


if __name__ == "__main__":
    console()
