"""The run-up's kernels compiled in a process of their own while the THD runs.

With an empty numba cache (a fresh install, a new version) the run-up's kernels
take over a minute to compile, and they would compile only when the run-up starts,
after the THD and the linear stages. Where the run-up follows the THD in the same
command, the kernels are not cached yet and the system forks cheaply (Linux),
:class:`RunupPrecompiling` forks a process at the start that runs
:func:`~turborotor.nonlinear.precompile.precompile_runup` (a run-up of a few
milliseconds that compiles every kernel into the cache) on the second core, and
:meth:`~RunupPrecompiling.wait` makes the run-up wait for it, saying so if it is
still compiling. The run-up then loads the kernels from the cache. If that process
fails, the run-up compiles what is missing itself (and reports its own errors).
"""

from __future__ import annotations

import contextlib
import os
import signal
import sys

import click

from turborotor.model import Turbocharger

__all__ = ["RunupPrecompiling"]


class RunupPrecompiling:
    """Compile the run-up's kernels beside the stages before it (a context manager).

    Parameters
    ----------
    model : Turbocharger
    stages : sequence of str
        The names of the stages the command runs, in their order.
    """

    def __init__(self, model: Turbocharger, stages) -> None:
        names = list(stages)
        self._wanted = (
            ("transient" in names or "spectra" in names)
            and "thd" in names
            and sys.platform.startswith("linux")
            and hasattr(os, "fork")
        )
        self._model = model
        self._pid: int | None = None
        #: the compiling process's exit status once waited for (0: compiled); None if
        #: none was started or it was not waited for
        self.status: int | None = None

    @property
    def started(self) -> bool:
        """Whether a compiling process runs (or ran, and was not waited for yet)."""
        return self._pid is not None

    def __enter__(self) -> RunupPrecompiling:
        if not self._wanted:
            return self
        from turborotor.nonlinear.precompile import runup_kernels_cached

        if runup_kernels_cached():
            return self
        sys.stdout.flush()
        sys.stderr.flush()
        try:
            pid = os.fork()
        except OSError:
            return self
        if pid == 0:  # the compiling process: never returns
            _compile(self._model)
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
        if self._pid is not None:  # the command ended before its run-up
            with contextlib.suppress(OSError):
                os.kill(self._pid, signal.SIGTERM)
                os.waitpid(self._pid, 0)
            self._pid = None


def _compile(model: Turbocharger) -> None:
    code = 0
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, 1)
        os.dup2(devnull, 2)
        from turborotor.nonlinear.precompile import precompile_runup

        precompile_runup(model)
    except BaseException:  # anything: the run-up itself reports what fails
        code = 1
    finally:
        os._exit(code)
