r"""The thrust step of the THD iteration: land film for the load, then the film energy.

Each ring face carries the full thrust load :math:`W(\Omega)` of the load law
(spec page 05: the source analyses one thrust bearing per side, with the same
load); its four pads share it. The pad film is lumped (one mean temperature
:math:`T_m`, :func:`~turborotor.bearing.thrust.thrust_energy`), so the pad
viscosity is uniform, :math:`\mu(T_m, \dot\gamma)` with the Couette shear rate
:math:`\dot\gamma = \Omega R_m / \bar h`. Both walls take the convection
coefficient of the film at its mean thickness and mean speed
:math:`\Omega R_m / 2`.

The fresh oil is the inner film's outflow at the ring face, at that film's exit
temperature there; the carry-over mixes hot oil from pad to pad.

Load search. The pad load is proportional to the viscosity at a given land film
(the Reynolds equation is linear in p/mu and the Swift-Stieber set does not
change with it), so the previous solve, rescaled, gives the load at the previous
C_MIN for free; a secant search in ln C_MIN from there takes two or three pad
solves, with :func:`~turborotor.bearing.thrust.find_c_min` (bracketing) as the
cold start and the fallback.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from turborotor.bearing.thd.state import ThrustState
from turborotor.bearing.thrust import (
    ThrustPadGeometry,
    ThrustPadSolution,
    ThrustSolveError,
    find_c_min,
    solve_thrust_pad,
    thrust_energy,
)
from turborotor.model.convection import prandtl_number
from turborotor.model.lubricant import Lubricant
from turborotor.model.thd_settings import THDSettings

__all__ = ["ThrustSolveError", "face_mean", "pad_coefficient", "thrust_face"]

# relative load mismatch |ln(W / W_target)| at which the secant search stops
_LOAD_RTOL = 1e-8
_SECANT_STEPS = 12


def _secant_c_min(
    geometry: ThrustPadGeometry,
    load: float,
    mu: float,
    omega: float,
    state: ThrustState,
    settings: THDSettings,
) -> tuple[ThrustPadSolution, float] | None:
    """Secant search of ln C_MIN from the last land film; None if it does not settle.

    Returns the solution and the last slope d ln W / d ln C_MIN (the next search's
    first step).
    """

    def solve(c: float) -> ThrustPadSolution:
        return solve_thrust_pad(
            geometry, c_min=c, viscosity=mu, omega=omega, grid=settings.thrust_grid
        )

    x0 = math.log(state.c_min)
    previous = state.solution
    if previous is not None and previous.load > 0 and previous.c_min == state.c_min:
        # at a given land film the load is proportional to the (uniform) viscosity and
        # to the speed (the Reynolds equation is linear in mu omega / p): no solve
        scale = mu * omega / (previous.mean_viscosity * previous.omega)
        f0 = math.log(previous.load * scale / load)
    else:
        sol = solve(state.c_min)
        f0 = math.log(sol.load / load) if sol.load > 0 else -1e3
        if abs(f0) < _LOAD_RTOL:
            return sol, state.log_slope
    slope = state.log_slope
    x1 = x0 - f0 / slope
    for _ in range(_SECANT_STEPS):
        sol = solve(math.exp(x1))
        if not sol.converged or sol.load <= 0:
            return None
        f1 = math.log(sol.load / load)
        if f1 != f0:
            slope = (f1 - f0) / (x1 - x0)
        if abs(f1) < _LOAD_RTOL:
            return sol, slope if slope < 0 else state.log_slope
        if slope >= 0:
            return None
        x0, x1, f0 = x1, x1 - f1 / slope, f1
    return None


def _cold_guess(geometry: ThrustPadGeometry) -> float:
    return max(0.25 * abs(geometry.taper_height), 1e-6)


def pad_coefficient(
    oil: Lubricant,
    mu: float,
    omega: float,
    geometry: ThrustPadGeometry,
    film: float,
    settings: THDSettings,
) -> float:
    """Convection coefficient of both pad walls at mean film ``film`` (m), W/(m^2 K)."""
    speed = 0.5 * abs(omega) * geometry.mean_radius
    re = oil.density * speed * film / mu
    pr = prandtl_number(oil.specific_heat, mu, oil.conductivity)
    return float(settings.convection.coefficient(re, pr, film, oil.conductivity))


def _land_film(geometry, state: ThrustState, load, omega, oil, settings):
    """The pad solution carrying ``load`` at the state's temperature: (solution, slope, mu)."""
    film = (
        state.solution.mean_film
        if state.solution is not None
        else ((state.c_min or 10e-6) + 0.5 * geometry.taper_height * geometry.taper_fraction)
    )
    mu = float(oil.viscosity(state.mean_temperature, abs(omega) * geometry.mean_radius / film))
    # a cold start guesses a land film of a quarter of the taper depth
    start = state if state.c_min is not None else replace(state, c_min=_cold_guess(geometry))
    found = _secant_c_min(geometry, load, mu, omega, start, settings)
    if found is None:
        grid = settings.thrust_grid
        cold = find_c_min(geometry, load=load, viscosity=mu, omega=omega, grid=grid)
        found = (cold, state.log_slope)
    return (*found, mu)


def thrust_face(
    geometry: ThrustPadGeometry,
    state: ThrustState,
    *,
    load: float,
    omega: float,
    inlet_temperature: float,
    inlet_flow: float,
    collar_temperature: float,
    ring_temperature: float,
    carry_over: float,
    oil: Lubricant,
    settings: THDSettings,
    energy: bool = True,
    make_up_temperature: float | None = None,
) -> ThrustState:
    """Solve the pads of one face for ``load`` (N) and, if ``energy``, their film energy.

    The fresh oil is ``inlet_flow`` at ``inlet_temperature``; with a
    ``make_up_temperature`` the shortfall to what the pads draw is made up with oil
    at that temperature (mixed, :class:`~turborotor.model.thd_settings.ThrustInlet`).

    Raises
    ------
    ThrustSolveError
        If no land film carries the load.
    """
    solution, slope, mu = _land_film(geometry, state, load, omega, oil, settings)
    if not energy:
        return ThrustState(
            mean_temperature=state.mean_temperature,
            c_min=solution.c_min,
            solution=solution,
            log_slope=slope,
        )
    h = pad_coefficient(oil, mu, omega, geometry, solution.mean_film, settings)
    t_fresh = inlet_temperature
    if make_up_temperature is not None:
        flows = solution.pad_flows
        drawn = geometry.n_pads * (flows.inflow_leading - carry_over * flows.outflow_trailing)
        if 0.0 <= inlet_flow < drawn:
            made_up = (drawn - inlet_flow) * make_up_temperature
            t_fresh = (inlet_flow * inlet_temperature + made_up) / drawn
    balance = thrust_energy(
        solution,
        inlet_temperature=t_fresh,
        carry_over=carry_over,
        collar_temperature=collar_temperature,
        ring_temperature=ring_temperature,
        h_collar=h,
        h_ring=h,
        oil=oil,
        inlet_flow=max(float(inlet_flow), 0.0),
    )
    return ThrustState(
        mean_temperature=balance.mean_temperature,
        c_min=solution.c_min,
        solution=solution,
        energy=balance,
        log_slope=slope,
    )


def face_mean(values: np.ndarray, areas: np.ndarray, pads: np.ndarray) -> float:
    """Area mean of an end-face field (n_r, n_theta) over the pads.

    ``pads`` (n_theta,) is the share of each theta cell under a pad (bool or in
    [0, 1], :attr:`.layout.THDLayout.pads`): a cell counts with its area times its share.
    """
    share = np.asarray(pads, dtype=float)
    on = share > 0
    weights = areas[:, on] * share[on]
    return float(np.sum(values[:, on] * weights) / np.sum(weights))
