"""Compile the run-up's kernels ahead of the run-up, on a run of a few milliseconds.

numba compiles a kernel at its first call and keeps it in its on-disk cache; with
an empty cache the stepped run-up's kernels (films, equations, integrator, static
equilibrium) take about 40 s to compile, and they would compile only when the
run-up starts, after the THD and the linear analyses. :func:`precompile_runup` runs
the same run-up code, on the same model and settings, at the first speed only, for
a few milliseconds of motion and on films held at the bearings' nominal clearances
and the oil's reference viscosity (:func:`~.held_films.held_films`): every kernel the
run-up calls is compiled (or loaded) with the argument types the real run-up gives
it, and its result is thrown away. Run in a process of its own at the start of a
command (``turborotor run``), it fills the cache on a second core while the THD
computes, and the real run-up then loads what it compiled.

:func:`runup_kernels_cached` tells whether the cache holds the integrator's step
loop already (then there is nothing to gain).
"""

from __future__ import annotations

import dataclasses

import numpy as np

from turborotor import _kernel_cached
from turborotor.model import FilmForces, Turbocharger
from turborotor.nonlinear.held_films import held_films

__all__ = ["precompile_runup", "runup_kernels_cached"]

#: output samples of the precompiling run: the least the settings accept (the spectra's)
_SAMPLES = 64


def runup_kernels_cached() -> bool:
    """Whether numba's cache holds the run-up's compiled step loop (ROS34PW2)."""
    from turborotor.nonlinear.integrate import rosenbrock

    return _kernel_cached(rosenbrock.solve)


def precompile_runup(model: Turbocharger) -> None:
    """Run ``model``'s stepped run-up at its first speed for 64 samples on held films.

    Does nothing for a model without a ``[bearing]`` section or a stepped
    ``[analysis.transient]`` (a ramp runs other kernels).
    """
    from turborotor.nonlinear.runup import run_up

    settings = model.analysis.transient
    if model.bearing is None or settings is None or settings.ramp is not None:
        return
    system = model.bearing.system
    short = _SAMPLES / settings.sample_rate
    settings = dataclasses.replace(
        settings,
        speeds=settings.speeds[:1],
        duration=short,
        window=short,
        forces=FilmForces.SHORT,
        workers=1,
    )
    viscosity = model.bearing.lubricant.reference_viscosity
    films = held_films(
        model,
        np.array([0.5, 2.0]) * settings.speeds[0],
        inner_clearance=system.inner_clearance,
        outer_clearance=system.outer_clearance,
        inner_viscosity=viscosity,
        outer_viscosity=viscosity,
    )
    run_up(model, films, settings)
