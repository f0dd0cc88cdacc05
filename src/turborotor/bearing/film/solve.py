"""Steady (and quasi-static) solution of one fluid film: ``solve_film``.

Given the journal position (or the load it carries) and velocity, solve the
Reynolds equation with the chosen cavitation model on a finite-volume grid and
return pressure, content, flows, force, friction and, on request, the linearised
stiffness and damping (see :mod:`.reynolds`, :mod:`turborotor.model.cavitation`,
:mod:`.linearise`).

A cold solve starts from a hierarchy of coarser grids (each about half the size
of the next): the full-film solution on the coarsest grid, then the
Swift-Stieber and JFO problems, each level starting from the interpolated
solution of the one below. The semismooth Newton method moves a cavitation
boundary by about one cell per step from a poor start, so the nesting keeps the
number of steps on the fine grid small and nearly independent of its size. A warm
start (``initial=`` a previous solution) skips it. The grids and the interpolation
between them are in :mod:`.regrid`.
"""

from __future__ import annotations

import contextlib
import dataclasses
import math

import numpy as np

from turborotor.bearing.film.closed_form import (
    long_bearing_force,
    short_bearing_attitude,
    short_bearing_load,
)
from turborotor.bearing.film.force import OUTSIDE_CLEARANCE, film_force
from turborotor.bearing.film.geometry import FilmGeometry
from turborotor.bearing.film.problem import build_problem, check_viscosity
from turborotor.bearing.film.regrid import COARSEST, coarser_grid, regrid
from turborotor.bearing.film.reynolds import (
    adopt_factorisation,
    content_guess,
    factorisation_of,
    make_work,
)
from turborotor.bearing.film.solution import FilmConvergenceError, FilmSolution
from turborotor.bearing.film.surface import film_flows, surface_fields
from turborotor.model.cavitation import Cavitation
from turborotor.model.grids import FilmGrid

__all__ = ["FilmConvergenceError", "force_scale", "solve_film"]


@dataclasses.dataclass(slots=True)
class _Film:
    """A film prepared for repeated solves (problem data, work arrays, settings)."""

    geometry: FilmGeometry
    grid: FilmGrid
    viscosity: np.ndarray
    omega_journal: float
    omega_bearing: float
    cavitation: Cavitation
    squeeze_speed: float
    tol: float
    max_iter: int
    problem: object = None
    owner: np.ndarray = None
    work: object = None

    def __post_init__(self) -> None:
        self.problem, self.owner = build_problem(
            self.geometry,
            self.grid,
            viscosity=self.viscosity,
            omega_journal=self.omega_journal,
            omega_bearing=self.omega_bearing,
            cavitation=self.cavitation,
            squeeze_speed=self.squeeze_speed,
        )
        self.work = make_work(*self.grid.shape)

    def coarser(self) -> _Film | None:
        """The same film on a grid of about half the size, or None at the coarsest level."""
        if self.grid.n_theta < 2 * COARSEST:
            return None
        grid = coarser_grid(self.grid)
        geometry = self.geometry
        if geometry.clearance_field is not None:
            geometry = dataclasses.replace(
                geometry, clearance_field=regrid(geometry.clearance_field, self.grid, grid)
            )
        return dataclasses.replace(
            self, geometry=geometry, grid=grid, viscosity=regrid(self.viscosity, self.grid, grid)
        )

    def run(
        self,
        e: np.ndarray,
        v: np.ndarray,
        u: np.ndarray,
        *,
        model: Cavitation | None = None,
        min_iter: int = 0,
        jacobian: bool = False,
        reuse: bool = False,
        patience: int = -1,
    ) -> _Run:
        """One :func:`~.force.film_force` call; ``u`` is updated in place.

        ``reuse`` lets Newton start from the stored, possibly stale, factorisation;
        ``run.K`` is then a search direction's approximation and ``run.C`` NaN.
        ``patience`` as for :func:`~.reynolds.newton`.
        """
        problem = self.problem if model is None else self.problem._replace(model=model.value)
        run = _Run()
        status, run.iterations, run.residual = film_force(
            problem,
            self.work,
            u,
            float(e[0]),
            float(e[1]),
            float(v[0]),
            float(v[1]),
            self.tol,
            self.max_iter,
            min_iter,
            run.loads,
            run.K,
            run.C,
            jacobian,
            reuse,
            patience,
        )
        if status == OUTSIDE_CLEARANCE:
            raise ValueError(
                f"eccentricity ({e[0]:.4g}, {e[1]:.4g}) m lies at or outside the clearance: "
                f"the film thickness reaches {self.work.kin[4]:.3g} m"
            )
        run.converged = status == 0
        return run

    def cold_solve(self, e: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, int]:
        """Solve from no previous state (nested grids); returns ``(u, fine-grid steps)``."""
        coarse = self.coarser()
        if coarse is not None:
            u_coarse, _ = coarse.cold_solve(e, v)
            u = regrid(u_coarse, coarse.grid, self.grid)
        else:
            u = np.zeros(self.grid.shape)
            self.run(e, v, u, model=Cavitation.NONE)
            if self.cavitation is Cavitation.JFO:
                self.run(e, v, u, model=Cavitation.SWIFT_STIEBER)
                content_guess(self.problem, self.work, u)
        return u, self.run(e, v, u).iterations


@dataclasses.dataclass(slots=True)
class _Run:
    """Outputs of one film evaluation."""

    converged: bool = False
    iterations: int = 0
    residual: float = math.inf
    loads: np.ndarray = dataclasses.field(default_factory=lambda: np.zeros(4))
    K: np.ndarray = dataclasses.field(default_factory=lambda: np.zeros((2, 2)))
    C: np.ndarray = dataclasses.field(default_factory=lambda: np.zeros((2, 2)))

    @property
    def force(self) -> np.ndarray:
        return self.loads[:2].copy()


def _attitude(e: np.ndarray, load: np.ndarray, rotation: float) -> float:
    """Angle from the load line to the line of centres, positive with rotation, rad."""
    if not (np.any(e) and np.any(load)):
        return math.nan
    angle = math.atan2(e[1], e[0]) - math.atan2(load[1], load[0])
    angle = (angle + math.pi) % (2 * math.pi) - math.pi
    return -angle if rotation < 0 else angle


def _flows(film: _Film) -> tuple[np.ndarray, np.ndarray, float]:
    """Side flows, groove flows and squeeze storage from the face flows of the state."""
    side, grooves, storage = film_flows(film.problem, film.work, len(film.geometry.grooves))
    return side, grooves, float(storage)


def _assemble(film: _Film, e, v, u, run: _Run, steps: int, coefficients: bool) -> FilmSolution:
    """Every output of the solved state ``u``; the work arrays hold its output state."""
    prob, work = film.problem, film.work
    film_cells = film.owner < 0
    cavitated = (u < 0) & film_cells
    if film.cavitation is Cavitation.NONE:
        cavitated[:] = False
    fields = [np.empty(film.grid.shape) for _ in range(4)]
    surface_fields(prob, work, *fields)
    side, grooves, storage = _flows(film)
    force = run.force
    t_j, t_b = float(run.loads[2]), float(run.loads[3])
    area = prob.radius * prob.d_theta * prob.dz[None, :]
    return FilmSolution(
        grid=film.grid,
        theta=film.grid.theta(),
        z=film.grid.z(film.geometry.length),
        cavitation=film.cavitation,
        pressure=work.p + prob.p_cav,
        fraction=work.theta.copy(),
        cavitated=cavitated,
        h=work.h.copy(),
        flux_theta=work.q_theta.copy(),
        flux_z=work.q_z.copy(),
        side_flow=side,
        groove_flow=grooves,
        squeeze_flow=storage,
        force=force,
        load=-force,
        eccentricity=np.array(e, dtype=float),
        squeeze_velocity=np.array(v, dtype=float),
        eccentricity_ratio=float(np.hypot(*e) / film.geometry.clearance),
        attitude_angle=_attitude(e, -force, film.omega_journal + film.omega_bearing),
        friction_torque_journal=t_j,
        friction_torque_bearing=t_b,
        drag_power=-(t_j * film.omega_journal + t_b * film.omega_bearing),
        power_loss=float((fields[2] * area).sum()),
        dissipation=fields[2],
        shear_rate=fields[3],
        converged=run.converged,
        iterations=steps,
        residual=run.residual,
        K=run.K.copy() if coefficients else None,
        C=run.C.copy() if coefficients else None,
        state=u.copy(),
        factorisation=factorisation_of(work),
    )


def _pair(name: str, value) -> np.ndarray:
    arr = np.asarray(value, dtype=float)
    if arr.shape != (2,) or not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be a finite (x, y) pair, got {value!r}")
    return arr


def _initial_eccentricity(film: _Film, load: np.ndarray) -> np.ndarray:
    """Equilibrium estimate: capacity ``1 / (1/W_short + 1/W_long)``, short-bearing attitude.

    Each closed form neglects one leakage path and so overestimates the capacity
    of a finite bearing; their harmonic combination is a serviceable start for any
    L/D (it only has to land in Newton's basin).
    """
    w = float(np.hypot(*load))
    omega = film.omega_journal + film.omega_bearing
    geo = film.geometry
    if w == 0.0:
        return np.zeros(2)
    if omega == 0.0:
        eps = 0.1
    else:
        mu = float(np.mean(film.viscosity))
        r, length, c = geo.radius, geo.length, geo.clearance
        eps_grid = np.linspace(0.01, 0.95, 95)
        w_short = mu * abs(omega) * r * length**3 / c**2 * short_bearing_load(eps_grid)
        w_long = np.array([np.hypot(*long_bearing_force(x, half=True)) for x in eps_grid])
        w_long *= mu * abs(omega) * r**3 / c**2 * length
        capacity = 1.0 / (1.0 / w_short + 1.0 / w_long)
        eps = float(np.interp(w, capacity, eps_grid))
    phi = float(short_bearing_attitude(eps)) * (1.0 if omega >= 0 else -1.0)
    direction = math.atan2(load[1], load[0]) + phi
    radius = eps * min(geo.clearance, geo.min_clearance(film.grid))
    return radius * np.array([math.cos(direction), math.sin(direction)])


def _limited(e: np.ndarray, step: np.ndarray, c_min: float) -> np.ndarray:
    """Scale a step so that it goes at most halfway from |e| to the wall."""
    target = e + step
    reach = 0.5 * (float(np.hypot(*e)) + c_min)
    size = float(np.hypot(*target))
    if size <= reach:
        return step
    # largest alpha with |e + alpha step| = reach (e lies inside the circle)
    a = float(step @ step)
    b = 2.0 * float(e @ step)
    cc = float(e @ e) - reach**2
    alpha = (-b + math.sqrt(b * b - 4 * a * cc)) / (2 * a)
    return alpha * step


def _solve_at(
    film: _Film,
    e,
    v,
    u: np.ndarray | None,
    *,
    min_iter: int = 0,
    jacobian: bool = False,
    reuse: bool = False,
) -> tuple[np.ndarray, _Run, int]:
    """Solve the film at one state, warm (from a copy of ``u``) or cold.

    A warm solve whose line search shortens more than :data:`WARM_PATIENCE` Newton
    steps (its cavitation boundary far from this solution's) is solved cold
    instead, and goes on from where it stopped if the cold solve fails too.
    ``reuse`` as for :meth:`_Film.run`. Returns ``(u, run, Newton steps on the fine
    grid)``.
    """
    if u is not None:
        u = u.copy()
        run = film.run(
            e, v, u, min_iter=min_iter, jacobian=jacobian, reuse=reuse, patience=WARM_PATIENCE
        )
        if run.converged:
            return u, run, run.iterations
    u_cold, steps = film.cold_solve(e, v)
    run_cold = film.run(e, v, u_cold, jacobian=jacobian, reuse=reuse)
    if u is None or run_cold.converged:
        return u_cold, run_cold, steps + run_cold.iterations
    more = film.run(e, v, u, jacobian=jacobian, reuse=reuse)
    return u, more, run.iterations + steps + more.iterations


#: damped Newton steps of a warm solve before it is solved cold instead (a damped
#: step moves the cavitation boundary a few cells; a cold solve on nested grids
#: costs about four full steps of the finest grid)
WARM_PATIENCE = 2


def _exact_coefficients(film: _Film, e, v, u: np.ndarray, run: _Run) -> _Run:
    """``run`` with K and C of the Jacobian at the solved state ``u`` (no Newton step).

    Chord steps leave a stale factorisation behind; the coefficients a caller
    receives are always those of the present state.
    """
    exact = film.run(e, v, u, jacobian=True)
    exact.iterations = run.iterations
    return exact


def solve_state(
    film: _Film, e, v, u0, coefficients: bool, search_stiffness: bool
) -> tuple[np.ndarray, FilmSolution]:
    """The film solved at the journal state ``(e, v)``, warm from ``u0`` (None: cold).

    Returns the state and the solution (``coefficients`` and ``search_stiffness``
    as for :func:`solve_film`); the factorisation of the solution is the film's own
    work arrays, not a copy.
    """
    if search_stiffness:
        u, run, steps = _solve_at(film, e, v, u0, jacobian=True, reuse=True)
        return u, dataclasses.replace(_assemble(film, e, v, u, run, steps, True), C=None)
    u, run, steps = _solve_at(film, e, v, u0, reuse=True)
    if coefficients:
        run = _exact_coefficients(film, e, v, u, run)
    return u, _assemble(film, e, v, u, run, steps, coefficients)


def force_scale(geometry: FilmGeometry, load, p_scale: float) -> float:
    r"""The force an equilibrium search measures its imbalance against, N.

    .. math:: F_s = \max\left(|W|,\; (p_g - p_a)\,2 R L,\; 10^{-6} P_s R L\right),

    :math:`p_g - p_a` the largest groove pressure above ambient and :math:`P_s` the
    film's pressure scale. The film force is a difference of pressure integrals:
    grooves at supply pressure push on the journal with forces of order
    :math:`(p_g - p_a) 2 R L` (Case A: 5-23 N against loads of 0.05-1 N), and a
    balance to ``load_tol`` of a load far below that would ask for a precision of
    the force beyond the film solver's residual; a zero load without grooves is
    met to a millionth of :math:`P_s R L`.
    """
    supply = max((g.pressure - geometry.ambient_pressure for g in geometry.grooves), default=0.0)
    area = 2.0 * geometry.radius * geometry.length
    return max(
        float(np.hypot(*load)), supply * area, 1e-6 * p_scale * geometry.radius * geometry.length
    )


def _equilibrium(film: _Film, load, v, e0, u, load_tol: float, max_steps: int):
    r"""Newton search for the eccentricity where the film force balances ``load``.

    ``F(e + d) ~ F(e) - K d = -W`` gives the step ``d = K^{-1} (F + W)``, limited to
    half the remaining clearance and halved until the imbalance falls; where the
    Newton direction does not reduce it (K nearly singular, over a groove) the
    steepest-descent direction of ``|F + W|^2``, ``K^T (F + W)``, is tried.

    The search stiffness K is the approximation of the first solve (from the
    factorisation in hand, which chord steps may leave stale,
    :func:`~.reynolds.newton`), then Broyden's secant update with each accepted
    step ``d`` and the force change ``y`` it brought,

    .. math:: K \leftarrow K + \frac{(-y - K d)\, d^T}{d^T d},

    so that the steps need no linearisation; where the full step of such a K does
    not reduce the imbalance, the exact K of the present state is computed and the
    step searched again with it. ``run.K`` and ``run.C`` are not the coefficients
    (:func:`_exact_coefficients` gives them). Returns ``(e, u, run, steps,
    message)``; ``message`` is empty on success.
    """
    c_min = film.geometry.min_clearance(film.grid)
    scale = force_scale(film.geometry, load, film.problem.p_scale)
    e = e0.copy()
    u, run, steps = _solve_at(film, e, v, u, jacobian=True, reuse=True)
    stiffness, exact = run.K.copy(), False  # exact: the stiffness of the present state
    for _ in range(max_steps):
        miss = float(np.hypot(*(run.force + load)))
        if miss <= load_tol * scale and run.converged:
            return e, u, run, steps, ""
        directions = _directions(stiffness, run.force + load, c_min)
        if not directions:
            return e, u, run, steps, "the film stiffness is singular (no load capacity here)"
        accepted = None
        for direction in directions:
            step = _limited(e, direction, c_min)
            # an approximate stiffness gets one trial: if its full step fails, the
            # exact stiffness is computed and the step searched again
            for _ in range(20 if exact else 1):
                u_new, run_new, n = _solve_at(film, e + step, v, u, min_iter=1, reuse=True)
                steps += n
                if run_new.converged and np.hypot(*(run_new.force + load)) < miss:
                    accepted = step
                    break
                step *= 0.5
            if accepted is not None or not exact:
                break
        if accepted is None and not exact:
            run = _exact_coefficients(film, e, v, u, run)
            stiffness, exact = run.K.copy(), True
            continue
        if accepted is None:
            run = film.run(e, v, u.copy())  # back to the last accepted state
            return e, u, run, steps, "no step reduced the force imbalance"
        length = float(accepted @ accepted)
        if length > 0.0:  # a step of zero length (the same e solved again) tells nothing
            secant = -(run_new.force - run.force) - stiffness @ accepted
            stiffness += np.outer(secant, accepted) / length
        e, u, run, exact = e + accepted, u_new, run_new, False
    return e, u, run, steps, f"no equilibrium within {max_steps} steps"


def _directions(stiffness: np.ndarray, residual: np.ndarray, c_min: float) -> list[np.ndarray]:
    """Newton step (if the stiffness is regular), then steepest descent scaled to 0.1 c."""
    out = []
    with contextlib.suppress(np.linalg.LinAlgError):
        out.append(np.linalg.solve(stiffness, residual))
    descent = stiffness.T @ residual
    size = float(np.hypot(*descent))
    if size > 0:
        out.append(0.1 * c_min * descent / size)
    return out


def _start(film: _Film, load: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray, int]:
    """Starting eccentricity and state of the equilibrium search.

    Grooves at supply pressure push on the journal even when it is centred (the
    hydrostatic part ``F(0)``); the wedge has to carry ``W + F(0)``, and the closed
    forms estimate where it does. Returns ``(e0, u at e = 0, steps)``.
    """
    u, run, steps = _solve_at(film, np.zeros(2), v, None)
    return _initial_eccentricity(film, load + run.force), u, steps


def _warm_state(film: _Film, initial: FilmSolution | None) -> np.ndarray | None:
    """The state to start from: a previous solution's (with its factorisation on the
    same grid, interpolated from another), or None for a cold start."""
    if initial is None or initial.state is None:
        return None
    if initial.state.shape == film.grid.shape:
        u0 = np.array(initial.state)
        if initial.factorisation is not None:
            adopt_factorisation(film.work, initial.factorisation)
        return u0
    # a solution on other grids (a coarser one's, say): its state interpolated
    return regrid(np.asarray(initial.state), initial.grid, film.grid)


def solve_film(
    geometry: FilmGeometry,
    *,
    viscosity: float | np.ndarray,
    omega_journal: float,
    omega_bearing: float = 0.0,
    eccentricity: tuple[float, float] | np.ndarray | None = None,
    load: tuple[float, float] | np.ndarray | None = None,
    squeeze_velocity: tuple[float, float] | np.ndarray = (0.0, 0.0),
    cavitation: Cavitation = Cavitation.JFO,
    grid: FilmGrid = FilmGrid(72, 16),  # noqa: B008 - frozen, so a shared default is safe
    coefficients: bool = False,
    initial: FilmSolution | None = None,
    tol: float = 1e-10,
    max_iter: int = 200,
    load_tol: float = 1e-8,
    max_load_steps: int = 50,
    search_stiffness: bool = False,
) -> FilmSolution:
    r"""Solve one fluid film at a given eccentricity, or find the eccentricity for a load.

    Solves, on the finite-volume grid, the mass balance of spec page 02,

    .. math::

        \frac{1}{R^2}\frac{\partial}{\partial\theta}
        \left(\frac{h^3}{12\mu}\frac{\partial p}{\partial\theta}\right)
        + \frac{\partial}{\partial z}\left(\frac{h^3}{12\mu}\frac{\partial p}{\partial z}\right)
        = \frac{\omega_j + \omega_b}{2}\frac{\partial (\vartheta h)}{\partial\theta}
        + \vartheta \frac{\partial h}{\partial t},

    ``h = c - e_x cos theta - e_y sin theta``, with the cavitation model's
    complementarity between ``p - p_cav`` and ``1 - vartheta`` (:mod:`turborotor.model.cavitation`).
    The squeeze term is quasi-static: the content has no memory of earlier states.

    Parameters
    ----------
    geometry : FilmGeometry
    viscosity : float or ndarray of shape (n_theta, n_z)
        Pa s, > 0.
    omega_journal, omega_bearing : float
        Rotation speeds of the journal and the bearing surface, rad/s.
    eccentricity : (float, float), optional
        Journal centre relative to the bearing centre, m, ``|e| < c``.
    load : (float, float), optional
        External static load on the journal, N; the solver finds the eccentricity
        where the film force balances it (Newton with the linearised stiffness,
        steps limited to half the remaining clearance, backtracking). Give exactly
        one of ``eccentricity`` and ``load``.
    squeeze_velocity : (float, float)
        Journal centre velocity, m/s.
    cavitation : Cavitation
    grid : FilmGrid
    coefficients : bool
        Also compute the linearised stiffness and damping at the solution.
    initial : FilmSolution, optional
        A previous solution to warm-start from (its state, interpolated linearly if
        it is on another grid, and for a load its eccentricity). A warm solve that
        stalls is solved from scratch instead.
    tol : float
        Largest scaled mass-balance residual (relative to the pressure scale).
    max_iter : int
        Newton steps of the film equations per solve.
    load_tol : float
        Force imbalance at which the equilibrium search stops, relative to the
        larger of the load and the supply grooves' push :math:`(p_g - p_a) 2 R L`
        (:func:`force_scale`).
    max_load_steps : int
        Newton steps of the equilibrium search.
    search_stiffness : bool
        At an ``eccentricity``, return the stiffness an equilibrium search steps
        with instead of the coefficients: ``K`` solved with the factorisation in
        hand (which chord steps may leave stale, so ``K`` is then approximate),
        ``C`` None; it saves a factorisation per solve. Overrides ``coefficients``.

    Returns
    -------
    FilmSolution

    Raises
    ------
    ValueError
        For invalid input (the message names the field).
    FilmConvergenceError
        If the equilibrium search for a ``load`` fails (the last state is attached).
        A film solve at a given eccentricity that does not converge returns with
        ``converged=False`` instead.
    """
    if not isinstance(geometry, FilmGeometry):
        raise ValueError(f"geometry must be a FilmGeometry, got {geometry!r}")
    if (eccentricity is None) == (load is None):
        raise ValueError("give exactly one of eccentricity and load")
    v = _pair("squeeze_velocity", squeeze_velocity)
    mu = check_viscosity(viscosity, grid)
    film = _Film(
        geometry=geometry,
        grid=grid,
        viscosity=mu,
        omega_journal=float(omega_journal),
        omega_bearing=float(omega_bearing),
        cavitation=cavitation,
        squeeze_speed=float(np.hypot(*v)),
        tol=tol,
        max_iter=max_iter,
    )
    u0 = _warm_state(film, initial)
    if eccentricity is not None:
        e = _pair("eccentricity", eccentricity)
        if np.hypot(*e) >= geometry.clearance:
            raise ValueError(
                f"eccentricity |e| = {np.hypot(*e):.4g} m must be less than the clearance "
                f"{geometry.clearance:.4g} m"
            )
        return solve_state(film, e, v, u0, coefficients, search_stiffness)[1]
    w = _pair("load", load)
    if u0 is not None and initial is not None:
        e0, start_steps = np.array(initial.eccentricity, dtype=float), 0
    else:
        e0, u0, start_steps = _start(film, w, v)
    e, u, run, steps, message = _equilibrium(film, w, v, e0, u0, load_tol, max_load_steps)
    steps += start_steps
    if coefficients and not message:
        run = _exact_coefficients(film, e, v, u, run)
    solution = _assemble(film, e, v, u, run, steps, coefficients and not message)
    if message:
        solution = dataclasses.replace(solution, converged=False)
        raise FilmConvergenceError(f"solve_film: {message} (load {w} N)", solution)
    return solution
