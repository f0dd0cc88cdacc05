r"""Load equilibrium of a film where the clearance varies and the journal sits near the wall.

:func:`~turborotor.bearing.film.solve_film` finds the position at which a film
carries a load by Newton steps kept inside the circle of the smallest clearance.
A ring pressed by its supply groove towards the casing, with a clearance that
varies around it (thermal growth), may sit beyond that circle, where the force
also varies steeply. This module searches such equilibria in a map of the whole
region where the film is positive:

.. math::

    e(q) = (1 - 10^{-6})\,\rho(\varphi)\,\frac{q}{\sqrt{1 + |q|^2}},

:math:`\varphi` the direction of q and :math:`\rho(\varphi)` the distance from the
centre to the wall in that direction (:class:`DiskMap`). Every q is a position
with a positive film, so no trial step reaches the wall. The residual is the
force imbalance :math:`(F(e) + W) / F_s` and its Jacobian the film stiffness times
:math:`de/dq`, with the force scale :math:`F_s` of solve_film's own search
(:func:`~turborotor.bearing.film.solve.force_scale`): the larger of the load and
the supply grooves' push :math:`(p_g - p_a)\,2 R L` (the Case A casing groove
pushes the ring with 16-23 N against a load of 0.1-1 N). A warm start (the
previous iterate's position) is refined by Newton steps with backtracking; a cold
one, or a Newton search that stalls, by Powell's dogleg method (MINPACK ``hybr``).
"""

from __future__ import annotations

import contextlib
import math
from dataclasses import replace

import numpy as np
import scipy.optimize as so

from turborotor.bearing.film import FilmConvergenceError, FilmKernel, FilmSolution
from turborotor.bearing.film.solve import force_scale

__all__ = ["DiskMap", "find_equilibrium"]

_MARGIN = 1.0 - 1e-6
#: accepted Newton steps of one search: near the wall the secant-updated steps
#: converge about 5x per step (Case A's ring at 45 krpm: 0.38 -> 2e-6 of F_s in 8)
_NEWTON_STEPS = 12
#: largest share of the reach at which a search starts from a given position
WARM_PULL = 0.999


class _DoneError(Exception):
    """The search has met its tolerance (MINPACK has no residual tolerance of its own)."""


class DiskMap:
    r"""The map q -> e onto the positions with a positive film (module docstring).

    The journal centre may move to ``e`` while :math:`c(\theta, z) - e \cdot
    n(\theta) > 0` at every cell centre and theta-face of the grid; in the direction
    :math:`\varphi` that allows :math:`|e| < \rho(\varphi) = \min c / \cos(\theta -
    \varphi)` over the points with :math:`\cos(\theta - \varphi) > 0`, and no more
    than the geometry's nominal clearance (the film solver's bound).
    """

    def __init__(self, geometry, grid) -> None:
        c = geometry.clearance_cells(grid)
        c_faces = 0.5 * (c + np.roll(c, 1, axis=0))
        self.theta = np.concatenate([grid.theta(), grid.theta_faces()])
        self.c = np.concatenate([c.min(axis=1), c_faces.min(axis=1)])
        # solve_film accepts positions within the nominal clearance only
        self.nominal = (1.0 - 1e-9) * geometry.clearance

    def reach(self, phi: float) -> float:
        """Distance to the wall in direction ``phi`` (at most the nominal clearance), m."""
        cos = np.cos(self.theta - phi)
        ahead = cos > 1e-12
        return min(float(np.min(self.c[ahead] / cos[ahead])), self.nominal)

    def position(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """e(q) (m) and de/dq (2 x 2)."""
        n = math.sqrt(1.0 + float(q @ q))
        g, dg = q / n, np.eye(2) / n - np.outer(q, q) / n**3
        size = float(np.hypot(*q))
        phi = math.atan2(q[1], q[0]) if size > 0 else 0.0
        rho = _MARGIN * self.reach(phi)
        de = rho * dg
        if size > 1e-12:
            d_rho = _MARGIN * (self.reach(phi + 1e-7) - self.reach(phi - 1e-7)) / 2e-7
            de += np.outer(g, d_rho * np.array([-q[1], q[0]]) / size**2)
        return rho * g, de

    def parameter(self, e: np.ndarray, pull: float = 0.9) -> np.ndarray:
        """q of the position ``e``, pulled to at most ``pull`` of the reach."""
        size = float(np.hypot(*e))
        if size == 0:
            return np.zeros(2)
        ratio = min(size / (_MARGIN * self.reach(math.atan2(e[1], e[0]))), pull)
        return np.asarray(e, dtype=float) / size * ratio / math.sqrt(1.0 - ratio * ratio)


class _Search:
    """Film solves along the search, each warm from the last (one prepared film)."""

    def __init__(self, geometry, mu, settings, load, grid, speeds, start) -> None:
        self.map = DiskMap(geometry, grid)
        self.w = np.asarray(load, dtype=float)
        self.tol = settings.load_tol
        self.kernel = FilmKernel(
            geometry,
            viscosity=mu,
            cavitation=settings.cavitation,
            grid=grid,
            tol=settings.film_tol,
            max_iter=200,
            **speeds,
        )
        self.scale = force_scale(geometry, self.w, self.kernel.problem.p_scale)
        self.restart(start)

    def restart(self, start: FilmSolution) -> None:
        """Warm the next solve from ``start`` again."""
        self.kernel.seed(start)
        self.solution = start

    def evaluate(
        self, q: np.ndarray, stiffness: str | None = "search"
    ) -> tuple[np.ndarray, np.ndarray | None, FilmSolution]:
        """Imbalance, its Jacobian and the solution at q.

        The Jacobian comes from the search stiffness (``"search"``: approximate, the
        ``search_stiffness`` of :func:`~turborotor.bearing.film.solve_film`), the
        exact one (``"exact"``) or not at all (None).
        """
        e, de_dq = self.map.position(q)
        sol = self.kernel.solution(
            e, coefficients=stiffness == "exact", search_stiffness=stiffness == "search"
        )
        self.solution = sol
        jac = None if sol.K is None else -sol.K @ de_dq / self.scale
        return (sol.force + self.w) / self.scale, jac, sol

    def met(self, miss: np.ndarray, sol: FilmSolution) -> bool:
        return sol.converged and float(np.hypot(*miss)) <= self.tol

    def newton(self, q: np.ndarray) -> FilmSolution | None:
        """Newton steps with backtracking from q; None if they stall.

        The Jacobian is the search stiffness's at q, then Broyden's secant update
        with each accepted step (as in :func:`~turborotor.bearing.film.solve_film`'s
        search); a step that does not reduce the imbalance is taken again with the
        exact Jacobian before it is shortened. At most ``_NEWTON_STEPS`` steps are
        accepted.
        """
        miss, jac, sol = self.evaluate(q)
        exact, steps = False, 0
        while steps < _NEWTON_STEPS:
            if self.met(miss, sol):
                return sol
            try:
                dq = -np.linalg.solve(jac, miss)
            except np.linalg.LinAlgError:
                return None
            size = float(np.hypot(*miss))
            for _ in range(8 if exact else 1):
                miss_t, _, sol_t = self.evaluate(q + dq, None)
                if sol_t.converged and float(np.hypot(*miss_t)) < size:
                    break
                dq *= 0.5
            else:
                if exact:
                    return None
                miss, jac, sol = self.evaluate(q, "exact")
                exact = True
                continue
            if float(dq @ dq) > 0.0:
                jac = jac + np.outer(miss_t - miss - jac @ dq, dq) / float(dq @ dq)
            q, miss, sol, exact, steps = q + dq, miss_t, sol_t, False, steps + 1
        return sol if self.met(miss, sol) else None

    def dogleg(self, q: np.ndarray, factor: float) -> FilmSolution:
        def residual(x):
            miss, jac, sol = self.evaluate(x, "exact")
            if self.met(miss, sol):  # the criterion the search is judged by
                raise _DoneError
            return miss, jac

        with contextlib.suppress(_DoneError):
            so.root(
                residual,
                q,
                jac=True,
                method="hybr",
                options={"xtol": 1e-14, "maxfev": 200, "factor": factor},
            )
        return self.solution


def find_equilibrium(
    geometry,
    *,
    viscosity,
    settings,
    load,
    grid,
    start: FilmSolution,
    failure: FilmConvergenceError | None = None,
    coefficients: bool = False,
    **speeds,
) -> FilmSolution:
    """The film solution carrying ``load`` (N), searched from ``start`` (module docstring).

    ``start`` is a solution on the same grid (its state warm-starts the solves, its
    position the search); ``failure`` the error of an earlier search, if any (then
    Newton steps from where that search stopped, and the dogleg method if they
    stall, not a second Newton search from the centre side). The steps search with
    the stiffness of the factorisation in hand (``search_stiffness``); with
    ``coefficients`` the film is solved once more at the equilibrium for its exact
    K and C.

    Raises
    ------
    FilmConvergenceError
        If neither search meets ``settings.load_tol``.
    """
    search = _Search(geometry, viscosity, settings, load, grid, speeds, start)
    e0 = np.asarray(start.eccentricity, dtype=float)
    q0 = search.map.parameter(e0)
    # a warm start (the last iterate's position, usually within a few 1e-3 of the
    # reach; or where solve_film's own search stopped) is tried where it is first;
    # pulled back to 0.9 of the reach it would cost four or five more steps
    sol = search.newton(search.map.parameter(e0, WARM_PULL))
    if sol is None and failure is None:
        search.restart(start)
        sol = search.newton(q0)
    if sol is None:
        search.restart(start)
        sol = search.dogleg(q0, 100.0)
    miss = (sol.force + search.w) / search.scale
    if not search.met(miss, sol):
        first = "" if failure is None else f"{failure}; "
        raise FilmConvergenceError(
            f"{first}the equilibrium search in the film region stopped at |e| = "
            f"{np.hypot(*sol.eccentricity):.4g} m with a force imbalance of "
            f"{float(np.hypot(*miss)):.2g} of its force scale {search.scale:.3g} N "
            f"(load {search.w} N)",
            sol,
        ) from failure
    if coefficients:
        # the kernel's state is that of sol, the last solve
        return search.kernel.solution(sol.eccentricity, coefficients=True)
    return replace(sol, K=None, C=None)
