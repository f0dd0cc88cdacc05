"""Nonlinear transient of the rotor-ring system on fluid films (spec page 04).

==============  ==================================================================
module          contents
==============  ==================================================================
``films``       :class:`FilmTier` and the compiled film-force dispatcher
                :func:`film_loads` (tier codes; tier (i) the short bearing)
``system``      :class:`TransientSystem` (reduced M, C, K, G, loads, films, ring
                spin states), :class:`FilmElement`, :class:`SystemArrays`
``equations``   compiled :func:`derivative` and analytic :func:`jacobian` of the
                first-order equations of motion
``integrate/``  integrators (Dormand-Prince 5(4), Rosenbrock-W ROS34PW2) and the
                driver :func:`integrate`
==============  ==================================================================
"""

from turborotor.nonlinear.equations import derivative, jacobian
from turborotor.nonlinear.films import FilmTier, film_loads
from turborotor.nonlinear.integrate import STAT_NAMES, Method, integrate
from turborotor.nonlinear.system import FilmElement, SystemArrays, TransientSystem

__all__ = [
    "STAT_NAMES",
    "FilmElement",
    "FilmTier",
    "Method",
    "SystemArrays",
    "TransientSystem",
    "derivative",
    "film_loads",
    "integrate",
    "jacobian",
]
