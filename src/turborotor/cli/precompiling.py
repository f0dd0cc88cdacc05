"""Kernels compiled in a process of their own while the THD runs.

With an empty numba cache (a fresh install, a new version) the THD and the run-up
compile their kernels as they first call them: the THD's for over a minute before
its first speed is solved, the run-up's for half a minute, and only when the
run-up starts, after the THD and the linear stages. Where the command runs the
THD, the kernels are not cached yet and the system forks cheaply (Linux),
:class:`Precompiling` forks a process at the start that compiles, on the second
core, first the THD kernels that need no solved journal film (film energy, thrust
pads: :func:`~turborotor.bearing.thd.precompile.precompile_thd`; the THD reaches
them after its films' Reynolds solve, which it compiles meanwhile) and then, where
a run-up follows, the run-up's (:func:`~turborotor.nonlinear.precompile.precompile_runup`,
a run-up of a few milliseconds). The THD loads those kernels from the cache when it
reaches them (or compiles them itself if they are not there yet);
:meth:`~Precompiling.wait` makes the run-up wait for the process, saying so if it
is still compiling. If that process fails, the stages compile what is missing
themselves (and report their own errors).
"""

from __future__ import annotations

import contextlib
import os
import signal
import sys

import click

from turborotor.model import Turbocharger

__all__ = ["Precompiling"]


class Precompiling:
    """Compile THD and run-up kernels beside the THD (a context manager).

    Parameters
    ----------
    model : Turbocharger
    stages : sequence of str
        The names of the stages the command runs, in their order.
    """

    def __init__(self, model: Turbocharger, stages) -> None:
        names = list(stages)
        forks = sys.platform.startswith("linux") and hasattr(os, "fork")
        beside = forks and "thd" in names and model.bearing is not None
        self._thd = beside
        self._runup = beside and ("transient" in names or "spectra" in names)
        self._model = model
        self._pid: int | None = None
        #: the compiling process's exit status once waited for (0: compiled); None if
        #: none was started or it was not waited for
        self.status: int | None = None

    @property
    def started(self) -> bool:
        """Whether a compiling process runs (or ran, and was not waited for yet)."""
        return self._pid is not None

    def __enter__(self) -> Precompiling:
        if self._thd:
            from turborotor.bearing.thd.precompile import thd_kernels_cached

            self._thd = not thd_kernels_cached()
        if self._runup:
            from turborotor.nonlinear.precompile import runup_kernels_cached

            self._runup = not runup_kernels_cached()
        if not (self._thd or self._runup):
            return self
        sys.stdout.flush()
        sys.stderr.flush()
        try:
            pid = os.fork()
        except OSError:
            return self
        if pid == 0:  # the compiling process: never returns
            _compile(self._model, thd=self._thd, runup=self._runup)
        self._pid = pid
        return self

    def wait(self) -> None:
        """Wait until the kernels are compiled (at the run-up's start)."""
        if self._pid is None:
            return
        done, status = os.waitpid(self._pid, os.WNOHANG)
        if done == 0:
            click.echo("  (the run-up's kernels are still compiling: a first run only)", err=True)
            _, status = os.waitpid(self._pid, 0)
        self.status = os.waitstatus_to_exitcode(status)
        self._pid = None

    def __exit__(self, *exc) -> None:
        if self._pid is not None:  # the command ended before its run-up (or has none)
            with contextlib.suppress(OSError):
                os.kill(self._pid, signal.SIGTERM)
                os.waitpid(self._pid, 0)
            self._pid = None


def _compile(model: Turbocharger, *, thd: bool, runup: bool) -> None:
    """The compiling process: the THD's kernels first (the THD reaches them after
    its films), then the run-up's; exit status 1 if either failed."""
    code = 0
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, 1)
        os.dup2(devnull, 2)
        for wanted, part in ((thd, _thd), (runup, _runup)):
            if not wanted:
                continue
            try:
                part(model)
            except Exception:  # the stages themselves report what fails
                code = 1
    except BaseException:  # anything: the process must end here, not return
        code = 1
    finally:
        os._exit(code)


def _thd(model: Turbocharger) -> None:
    from turborotor.bearing.thd import THDSettings
    from turborotor.bearing.thd.precompile import precompile_thd

    b = model.bearing
    settings = b.settings or THDSettings()
    precompile_thd(b.system, b.lubricant, b.conditions, float(b.speeds[0]), settings)


def _runup(model: Turbocharger) -> None:
    from turborotor.nonlinear.precompile import precompile_runup

    precompile_runup(model)
