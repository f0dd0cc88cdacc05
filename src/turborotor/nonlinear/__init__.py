"""Nonlinear transient of the rotor-ring system on fluid films (spec page 04).

===================  ===========================================================================
module               contents
===================  ===========================================================================
``films``            :class:`FilmTier` and the compiled film-force dispatcher :func:`film_loads`
                     (short bearing, force table, Reynolds film), :class:`FilmTierData`,
                     :func:`commit_films` (a Reynolds film's state follows accepted steps)
``tiers``            the run-up's films as finite-length Reynolds films (:class:`TierFilm`),
                     their force tables built once and kept in the store (not imported
                     here: it reads the THD layout)
``system``           :class:`TransientSystem` (reduced M, C, K, G, loads, films, ring spin
                     states), :class:`FilmElement`, :class:`SystemArrays`
``equations``        compiled :func:`derivative` and analytic :func:`jacobian` of the first-
                     order equations of motion
``static_estimate``  :func:`static_estimate`: the short-bearing estimate of the static
                     equilibrium (spec page 04), Newton's start
``equilibrium``      :func:`static_equilibrium` (Newton on the compiled forces) and the
                     linearised :func:`state_matrix`
``integrate/``       integrators (Dormand-Prince 5(4), Rosenbrock-W ROS34PW2) and the driver
                     :func:`integrate`
``continuous``       :func:`~.continuous.continuous_run_up`: one integration over a speed ramp
                     of constant acceleration, in chunks kept in a store (resumable)
``spectrogram``      :func:`~.spectrogram.continuous_spectra`: the spectra of a continuous
                     run-up from sliding Hann windows, each at its mean speed
``held_films``       :func:`~.held_films.held_films`: a film state held at given clearances
                     and viscosities (in a THD result's layout); the Petroff ring ratio
``precompile``       :func:`~.precompile.precompile_runup`: the run-up's kernels compiled
                     on a run of 64 samples (a command does it beside the THD)
===================  ===========================================================================
"""

from turborotor.nonlinear.equations import derivative, jacobian
from turborotor.nonlinear.equilibrium import (
    EquilibriumError,
    state_matrix,
    static_equilibrium,
)
from turborotor.nonlinear.films import FilmTier, FilmTierData, commit_films, film_loads
from turborotor.nonlinear.integrate import STAT_NAMES, Method, integrate
from turborotor.nonlinear.static_estimate import ShortFilm, StaticEstimate, static_estimate
from turborotor.nonlinear.system import FilmElement, SystemArrays, TransientSystem

__all__ = [
    "STAT_NAMES",
    "EquilibriumError",
    "FilmElement",
    "FilmTier",
    "FilmTierData",
    "Method",
    "ShortFilm",
    "StaticEstimate",
    "SystemArrays",
    "TransientSystem",
    "commit_films",
    "derivative",
    "film_loads",
    "integrate",
    "jacobian",
    "state_matrix",
    "static_equilibrium",
    "static_estimate",
]
