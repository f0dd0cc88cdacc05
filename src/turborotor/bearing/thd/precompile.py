"""Compile the THD's thrust-pad kernels ahead of the THD, on one solve of the pads.

With an empty numba cache the THD compiles its kernels as its first speed reaches
them: the journal films' Reynolds solve first, then the films' energy, then the
thrust pads' film (the complementarity solve of the land film and its pressure
operator, about a third of the THD's compile time). The thrust pads need nothing
of the journal films to be solved once: :func:`precompile_thrust` solves the pads
of each face at the first speed from the THD's cold start state, which compiles
(or loads) every thrust kernel with the argument types the THD gives it, and
throws the result away. Run in a process of its own at the start of a command
(``turborotor run``, ``turborotor thd``), it fills the cache on a second core while
the THD compiles its film kernels, and the THD then loads the thrust kernels.

:func:`thrust_kernels_cached` tells whether the cache holds them already.
"""

from __future__ import annotations

import contextlib
import os

from turborotor.bearing.thd.iterate import problem, thrust_faces
from turborotor.bearing.thd.state import THDState
from turborotor.bearing.thrust import ThrustSolveError
from turborotor.model.bearing import BearingSystem, OperatingConditions
from turborotor.model.lubricant import Lubricant
from turborotor.model.thd_settings import THDSettings

__all__ = ["precompile_thrust", "thrust_kernels_cached"]


def thrust_kernels_cached() -> bool:
    """Whether numba's cache holds the thrust pads' complementarity solve."""
    from turborotor.bearing.thrust import complementarity

    # numba's cache index file of the dispatcher (private: absent, assume not cached)
    cache_file = getattr(getattr(complementarity.active_set, "_cache", None), "_cache_file", None)
    index = getattr(cache_file, "_index_path", None)
    return index is not None and os.path.exists(index)


def precompile_thrust(
    system: BearingSystem,
    oil: Lubricant,
    conditions: OperatingConditions,
    speed: float,
    settings: THDSettings,
) -> None:
    """Solve the thrust pads once at ``speed`` (rad/s) from the THD's cold start.

    Does nothing where the bearings carry no thrust load.
    """
    p = problem(system, oil, conditions, speed, settings)
    if p.thrust_load <= 0:
        return
    state = THDState.initial(p.layout, p.conditions)
    # a start far from the solution may carry no load: compiled all the same
    with contextlib.suppress(ThrustSolveError):
        thrust_faces(p, state, None, state.ring_speed_ratio)
