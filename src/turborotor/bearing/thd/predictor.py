r"""A cold start converged first on the films' half grids (grid sequencing).

From the cold guess of :meth:`~.state.THDState.initial` the coupled iteration
contracts by about 3 per iterate (Case A: 26 K of change in the first iterate,
8-11 iterates to 0.02 K). The early iterates move the film temperatures by kelvins
and the cavitation boundaries by many cells, and need no fine grid to do so: on
film grids of half the cells each way a film solve costs about a tenth. A cold
solve therefore iterates there first, to :data:`HALF_GRID_TOLERANCES`, and the
settings' grids start from that state:

- film temperatures and shear rates interpolated bilinearly from the half grid's
  cell centres (periodic in theta, constant beyond the last centres in z);
- the ring, its wall temperatures, the thrust land films and the ring speed ratio
  as they are (the ring grid is the same: it is the settings' own, independent of
  the film grids, which is why a ring on the films' theta cells or sections takes
  no half-grid start);
- each film's solution: the first fine solve of every film starts from the half
  grid's state, interpolated, and a load search from its position
  (:func:`~.films._solve`); the outer film of a pinned ring is solved at rest at the
  position the search finds, as always.

The discretisation error of the half grids (of the order of that of Case A's
108 x 12 / 108 x 10 films: 5 % in K of the outer film, 1-2 K in the film
temperatures) is what the fine iterates remove; the result is that of the
settings' grids to their tolerances.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from turborotor.bearing.thd.layout import THDLayout
from turborotor.bearing.thd.state import BearingState, FilmState, THDState
from turborotor.model.grids import FilmGrid
from turborotor.model.thd_settings import THDSettings, ThermalModel

__all__ = ["HALF_GRID_TOLERANCES", "half_grid_settings", "refined_state"]

#: tolerances of the half-grid stage (temperature K, position and heat relative): at
#: about the size of the half grid's own discretisation error, below which its
#: iterates would not bring the fine start closer; its load searches to 1e-3 of
#: their force scale, a position error of order 1e-3 of the clearance at most
#: (Case A, cold 240 krpm point: 218 film solves against 255 at the fine stage's
#: 1e-6, the same iterations)
HALF_GRID_TOLERANCES = {
    "temperature_tol": 0.3,
    "position_tol": 1e-2,
    "heat_tol": 1e-2,
    "load_tol": 1e-3,
}

#: fewest theta cells of a fine grid that gets a half-grid start
MIN_THETA_CELLS = 72


def _half(grid: FilmGrid | None) -> FilmGrid | None:
    if grid is None or not grid.uniform or grid.n_theta < MIN_THETA_CELLS:
        return None
    if grid.n_theta % 2 or grid.n_z % 2:
        return None
    return FilmGrid(grid.n_theta // 2, grid.n_z // 2)


def half_grid_settings(settings: THDSettings) -> THDSettings | None:
    """The settings of the half-grid stage, or None where it does not apply (an
    isothermal solve, which converges in a few iterates, or grids it cannot halve)."""
    if not settings.half_grid_start or settings.thermal_model is not ThermalModel.THD:
        return None
    if settings.ring_theta_cells is None or settings.ring_section_cells is None:
        return None
    inner, outer = _half(settings.inner_grid), _half(settings.outer_grid)
    if inner is None or outer is None:
        return None
    loose = {k: max(v, getattr(settings, k)) for k, v in HALF_GRID_TOLERANCES.items()}
    return replace(settings, inner_grid=inner, outer_grid=outer, half_grid_start=False, **loose)


def _prolonged(field: np.ndarray) -> np.ndarray:
    """A cell field of a half grid (n, m) on the grid of twice the cells (2n, 2m).

    Bilinear in the cell centres: each fine centre lies a quarter of a coarse cell
    from its parent's centre, so it takes 3/4 of its parent and 1/4 of the
    neighbour on its side, periodic in theta and the parent's own value beyond the
    last centres in z.
    """
    f = np.asarray(field, dtype=float)
    ahead, behind = np.roll(f, -1, axis=0), np.roll(f, 1, axis=0)
    theta = np.empty((2 * f.shape[0], f.shape[1]))
    theta[0::2] = 0.75 * f + 0.25 * behind
    theta[1::2] = 0.75 * f + 0.25 * ahead
    below = np.concatenate([theta[:, :1], theta[:, :-1]], axis=1)
    above = np.concatenate([theta[:, 1:], theta[:, -1:]], axis=1)
    out = np.empty((theta.shape[0], 2 * theta.shape[1]))
    out[:, 0::2] = 0.75 * theta + 0.25 * below
    out[:, 1::2] = 0.75 * theta + 0.25 * above
    return out


def _film(state: FilmState) -> FilmState:
    return FilmState(
        temperature=_prolonged(state.temperature),
        shear_rate=_prolonged(state.shear_rate),
        solution=state.solution,
        position=state.position,
    )


def refined_state(state: THDState, layout: THDLayout) -> THDState:
    """The start on the layout's grids from a converged half-grid state (module notes)."""
    bearings = []
    for bs, b in zip(state.bearings, layout.bearings, strict=True):
        inner, outer = _film(bs.inner), _film(bs.outer)
        if inner.temperature.shape != b.inner.grid.shape or (
            outer.temperature.shape != b.outer.grid.shape
        ):
            raise ValueError("the half-grid state is not on half the layout's film grids")
        bearings.append(BearingState(inner=inner, outer=outer, thrust=bs.thrust))
    return replace(state, bearings=tuple(bearings))
