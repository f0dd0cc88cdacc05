"""Figures drawn in processes of their own, beside the numerical work.

Laying out and rasterising a stage's figures takes about as long as a short
analysis, and importing matplotlib about half a second. Where the system forks
processes cheaply (Linux), :class:`Drawing` forks, before the analyses start, one
drawing process, which imports matplotlib and the plots while the analyses run.
Each finished stage's result is handed to it (pickled into a temporary file, the
file's name sent through a pipe, so that handing over never waits); it forks once
per figure, so that a stage's figures are drawn at the same time as each other, as
the results files are written and as the next stage computes. Elsewhere, or where
the drawing process cannot be started, each stage's figures are drawn in the
command's own process, one after the other.

The figures and their file names are those of :mod:`turborotor.cli.figures`; what
is drawn does not depend on where.
"""

from __future__ import annotations

import contextlib
import gc
import importlib
import os
import pickle
import sys
import tempfile
import traceback
from pathlib import Path
from typing import TYPE_CHECKING

from turborotor.cli.figure_options import FigureOptions, current_options

if TYPE_CHECKING:
    from turborotor.pipeline import StageResult

__all__ = ["Drawing", "FigureError"]

#: what the drawing process imports while the analyses run: the canvas and the plots
_PRELOADED = (
    "matplotlib.figure",
    "matplotlib.backends.backend_agg",
    "turborotor.plots",
    "turborotor.cli.figures",
)


#: how much less the drawing processes get of a busy core than the analyses
_NICENESS = 10


class FigureError(RuntimeError):
    """Figures that could not be drawn (their tracebacks went to stderr)."""


class Drawing:
    """Draws and saves each finished stage's figures, in parallel where it can.

    Use as a context manager: :meth:`submit` each result, and leaving the block
    waits until every figure is written (raising :class:`FigureError` naming the
    figures that failed).

    Parameters
    ----------
    options : FigureOptions, optional
        Formats and resolution (default: those of the running command).
    parallel : bool, optional
        Draw in a forked process (default: where ``os.fork`` exists on Linux).
    """

    def __init__(self, options: FigureOptions | None = None, *, parallel: bool | None = None):
        self.options = options or current_options()
        if parallel is None:
            parallel = sys.platform.startswith("linux") and hasattr(os, "fork")
        self._parallel = parallel
        self._pid: int | None = None
        self._jobs: int | None = None
        self._report: int | None = None

    def __enter__(self) -> Drawing:
        if self._parallel:
            self._start()
        return self

    def __exit__(self, *exc) -> None:
        failed = self._finish()
        if failed and exc[0] is None:
            raise FigureError(f"figures not drawn: {', '.join(failed)} (see the messages above)")

    def submit(self, result: StageResult, out: Path) -> list[Path]:
        """Have a stage's figures drawn into ``out``; the files they go to (the
        critical-speed table is written at once)."""
        from turborotor.cli.figures import figure_makers, figure_paths, save_figure, save_tables

        makers = figure_makers(result, self.options)
        if self._pid is None or not self._send(result, out):
            for name, make in makers.items():
                save_figure(name, make, result, out, self.options)
        paths = [p for name in makers for p in figure_paths(name, out, self.options)]
        return paths + save_tables(result, out)

    def _start(self) -> None:
        jobs_read, jobs_write = os.pipe()
        report_read, report_write = os.pipe()
        sys.stdout.flush()
        sys.stderr.flush()
        try:
            pid = os.fork()
        except OSError:
            for fd in (jobs_read, jobs_write, report_read, report_write):
                os.close(fd)
            return
        if pid == 0:  # the drawing process: never returns
            os.close(jobs_write)
            os.close(report_read)
            _serve(jobs_read, report_write)
        os.close(jobs_read)
        os.close(report_write)
        self._pid, self._jobs, self._report = pid, jobs_write, report_read

    def _send(self, result: StageResult, out: Path) -> bool:
        """Hand a result to the drawing process; False where it is gone."""
        fd, name = tempfile.mkstemp(prefix="turborotor-figures-", suffix=".pickle")
        with os.fdopen(fd, "wb") as f:
            pickle.dump((result, Path(out), self.options), f, protocol=pickle.HIGHEST_PROTOCOL)
        try:
            os.write(self._jobs, (name + "\n").encode())
        except OSError:
            os.unlink(name)
            self._finish()
            return False
        return True

    def _finish(self) -> list[str]:
        """Close the job pipe, wait for the drawing process; the figures that failed."""
        if self._pid is None:
            return []
        # the end, even if another process holds the pipe (gone: its report says what it drew)
        with contextlib.suppress(OSError):
            os.write(self._jobs, b"\n")
        os.close(self._jobs)
        with os.fdopen(self._report, "rb") as f:
            report = f.read().decode().split("\n")[:-1]
        _, status = os.waitpid(self._pid, 0)
        self._pid = None
        code = os.waitstatus_to_exitcode(status)
        if code != 0 and not report:  # killed, or failed before it could say which
            report = [f"(the drawing process ended with status {code})"]
        return report


def _serve(jobs: int, report: int) -> None:
    """The drawing process: import matplotlib, then draw each result handed over
    (one forked process per figure, at most one per core at a time); report the
    figures that failed and exit."""
    code = 0
    try:
        # the analyses go first: figures are needed only at the end, while each
        # stage's result feeds the next (and the figures' processes inherit this)
        os.nice(_NICENESS)
        # imported once here, not in each figure's process: the canvas and the plots
        for name in _PRELOADED:
            importlib.import_module(name)

        failed = _draw_all(jobs)
        os.write(report, "".join(f"{name}\n" for name in failed).encode())
    except KeyboardInterrupt:  # ^C reaches the whole process group: the command says so
        code = 130
    except BaseException:  # anything: the process must end here, not return
        traceback.print_exc()
        code = 1
    finally:
        os._exit(code)


def _warm_up() -> None:
    """Draw a small figure once, so that the fonts, the text layout and the colour
    maps are loaded here, before the figures' processes fork (which then share them),
    not once in each."""
    import io

    from matplotlib import colormaps
    from matplotlib.figure import Figure
    from matplotlib.patches import FancyArrowPatch

    fig = Figure(figsize=(2.0, 1.5), layout="constrained")
    ax = fig.add_subplot()
    ax.plot([0.0, 1.0], [0.0, 1.0], "o-", label="ζ, µm, °C")
    ax.pcolormesh([[0.0, 1.0], [1.0, 0.0]], cmap=colormaps["viridis"])
    ax.add_patch(FancyArrowPatch((0.1, 0.1), (0.5, 0.5), arrowstyle="-|>"))
    ax.set_title("warm-up")
    ax.legend()
    fig.savefig(io.BytesIO(), format="png", dpi=40)


def _shares(names: list[str], parts: int) -> list[list[str]]:
    """``names`` dealt round-robin into at most ``parts`` non-empty groups."""
    parts = max(1, min(parts, len(names)))
    return [names[k::parts] for k in range(parts)]


def _draw_all(jobs: int) -> list[str]:
    """Draw each job's figures in at most one process per core (each drawing its
    share in turn); the names of those that failed."""
    from turborotor.cli.figures import figure_makers

    running: dict[int, list[str]] = {}
    failed: list[str] = []
    limit = max(1, os.cpu_count() or 1)

    def reap() -> None:
        pid, status = os.wait()
        names = running.pop(pid)
        if os.waitstatus_to_exitcode(status) != 0:
            failed.extend(names)

    _warm_up()
    # what is loaded now stays: the collector need not scan it again, nor touch (and
    # so copy) its pages in the figures' processes
    gc.freeze()
    with os.fdopen(jobs, "rb") as lines:
        for line in lines:
            path = line.decode().strip()
            if not path:
                break
            with open(path, "rb") as f:
                result, out, options = pickle.load(f)
            os.unlink(path)
            makers = figure_makers(result, options)
            for share in _shares(list(makers), limit):
                while len(running) >= limit:
                    reap()
                pid = os.fork()
                if pid == 0:
                    _draw_share({n: makers[n] for n in share}, result, out, options)
                running[pid] = share
    while running:
        reap()
    return failed


def _draw_share(makers, result, out, options) -> None:
    """A process drawing some figures: draw and save each, exit (status 1, with the
    tracebacks on stderr, if any failed)."""
    from turborotor.cli.figures import save_figure

    # a short life: what a figure leaves in cycles goes with the process, and the
    # collector's passes over its many new artists would cost about a tenth
    gc.disable()
    code = 0
    try:
        for name, make in makers.items():
            try:
                save_figure(name, make, result, out, options)
            except Exception:
                print(f"error: figure {name}:", file=sys.stderr)
                traceback.print_exc()
                code = 1
    except KeyboardInterrupt:
        code = 130
    except BaseException:
        traceback.print_exc()
        code = 1
    finally:
        sys.stderr.flush()
        os._exit(code)
