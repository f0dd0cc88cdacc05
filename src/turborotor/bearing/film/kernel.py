"""Film forces for time integration: a compiled kernel with a warm-started state.

The nonlinear transient (spec page 04) needs the film force, the friction torques
and often their Jacobians at the current relative position ``e`` and velocity
``de/dt`` of journal and bearing, hundreds of thousands of times per run-up.
:func:`~.force.film_force` does one such evaluation entirely in compiled code, with the
discretisation, cavitation models and perturbation coefficients of
:func:`~.solve.solve_film` (it calls the same kernels), starting Newton from the
state of the previous call, which in a time step loop is a few Newton steps away.
The squeeze term is quasi-static: the film content has no memory, the JFO
content is the one of a steady film with the current ``de/dt``.

:class:`FilmKernel` prepares the data once (validated inputs, grooves, pressure
scale) and exposes the compiled arguments for use inside other ``numba.njit``
code, plus a plain Python call for tests and small scripts.
"""

from __future__ import annotations

import numpy as np

from turborotor.bearing.film.force import NOT_CONVERGED, OUTSIDE_CLEARANCE, film_force
from turborotor.bearing.film.geometry import FilmGeometry
from turborotor.bearing.film.problem import check_viscosity
from turborotor.bearing.film.reynolds import adopt_factorisation
from turborotor.bearing.film.solution import FilmSolution
from turborotor.bearing.film.solve import _Film, solve_state
from turborotor.model.cavitation import Cavitation
from turborotor.model.grids import FilmGrid

__all__ = ["FilmKernel"]


class FilmKernel:
    """A film prepared for repeated force evaluations at changing journal states.

    Parameters
    ----------
    geometry : FilmGeometry
    viscosity : float or ndarray of shape (n_theta, n_z)
    omega_journal, omega_bearing : float
        Surface speeds, rad/s.
    cavitation : Cavitation
    grid : FilmGrid
    tol : float
        Newton tolerance of each evaluation (scaled residual).
    max_iter : int
    velocity_scale : float
        Typical journal speed ``|de/dt|``, m/s; only sets the pressure scale of a film
        without rotation or supply pressure (a pure squeeze film).

    Notes
    -----
    ``kernel.problem``, ``kernel.work`` and ``kernel.state`` are the arguments of
    :func:`~.force.film_force` in compiled code (change the surface speeds there
    with :func:`~.force.with_speeds`). The work arrays are overwritten by every
    call, so one kernel serves one thread.

    Examples
    --------
    >>> from turborotor.bearing.film import FilmGeometry, FilmKernel, Groove
    >>> feed = Groove(theta_start=3.0, theta_end=3.3, z_start=0.0, z_end=0.01, pressure=1e5)
    >>> geometry = FilmGeometry(radius=0.01, length=0.01, clearance=20e-6, grooves=(feed,))
    >>> kernel = FilmKernel(geometry, viscosity=0.01, omega_journal=1000.0)
    >>> loads = kernel.force((10e-6, 0.0), (0.0, 0.0))
    >>> bool(loads[1] > 0)  # the film pushes the journal ahead of the line of centres
    True
    """

    def __init__(
        self,
        geometry: FilmGeometry,
        *,
        viscosity: float | np.ndarray,
        omega_journal: float,
        omega_bearing: float = 0.0,
        cavitation: Cavitation = Cavitation.JFO,
        grid: FilmGrid = FilmGrid(72, 16),  # noqa: B008 - frozen, so a shared default is safe
        tol: float = 1e-8,
        max_iter: int = 100,
        velocity_scale: float = 0.0,
    ) -> None:
        self.geometry = geometry
        self.grid = grid
        self.cavitation = cavitation
        self.tol = float(tol)
        self.max_iter = int(max_iter)
        self._film = _Film(
            geometry=geometry,
            grid=grid,
            viscosity=check_viscosity(viscosity, grid),
            omega_journal=float(omega_journal),
            omega_bearing=float(omega_bearing),
            cavitation=cavitation,
            squeeze_speed=float(velocity_scale),
            tol=self.tol,
            max_iter=self.max_iter,
        )
        self.problem = self._film.problem
        self.work = self._film.work
        self.state = np.zeros(grid.shape)
        self._started = False

    def start(self, eccentricity, velocity=(0.0, 0.0)) -> None:
        """Solve from scratch at a state (coarse-to-fine), so later calls start warm."""
        e = np.asarray(eccentricity, dtype=float)
        v = np.asarray(velocity, dtype=float)
        u, _ = self._film.cold_solve(e, v)
        self.state[:] = u
        self._started = True

    def seed(self, solution: FilmSolution) -> None:
        """Start the next call from a solution of this film on the same grid (its state
        and, if it carries one, its factorisation, :func:`~.solve.solve_film`)."""
        if solution.state is None or solution.state.shape != self.grid.shape:
            raise ValueError(f"the solution to seed from is not on the {self.grid} grid")
        self.state[:] = solution.state
        if solution.factorisation is not None:
            adopt_factorisation(self.work, solution.factorisation)
        self._started = True

    def solution(
        self,
        eccentricity,
        velocity=(0.0, 0.0),
        *,
        coefficients: bool = False,
        search_stiffness: bool = False,
    ) -> FilmSolution:
        """Every output of the film at a journal state, as :func:`~.solve.solve_film`
        gives them (``coefficients``, ``search_stiffness`` as there), warm from the
        last call; the kernel's state then is this solution's.

        The solution's ``factorisation`` is the kernel's own (not a copy): it is the
        solution's until the next call changes it. A later solve warm-started from an
        earlier solution then adopts a factorisation of another state, which its
        chord steps test before they rely on it (:func:`~.reynolds.newton`).
        """
        e = np.asarray(eccentricity, dtype=float)
        v = np.asarray(velocity, dtype=float)
        u0 = self.state if self._started else None
        u, sol = solve_state(self._film, e, v, u0, coefficients, search_stiffness)
        self.state[:] = u
        self._started = True
        return sol

    def force(self, eccentricity, velocity=(0.0, 0.0), *, coefficients: bool = False):
        """``(F_x, F_y, T_j, T_b)``, or with ``coefficients`` also ``K`` and ``C``.

        Raises ``ValueError`` outside the clearance and ``RuntimeError`` when the
        Newton iteration fails.
        """
        if not self._started:
            self.start(eccentricity, velocity)
        ex, ey = (float(x) for x in eccentricity)
        vx, vy = (float(x) for x in velocity)
        out = np.empty(4)
        K, C = np.empty((2, 2)), np.empty((2, 2))
        status, _, _ = film_force(
            self.problem,
            self.work,
            self.state,
            ex,
            ey,
            vx,
            vy,
            self.tol,
            self.max_iter,
            1,
            out,
            K,
            C,
            bool(coefficients),
        )
        if status == OUTSIDE_CLEARANCE:
            raise ValueError(f"eccentricity ({ex:.4g}, {ey:.4g}) m lies outside the clearance")
        if status == NOT_CONVERGED:
            raise RuntimeError("film_force: the Newton iteration did not converge")
        return (out, K, C) if coefficients else out
