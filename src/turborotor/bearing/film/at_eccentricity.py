r"""A film at a given eccentricity ratio: the load it carries, its attitude and its table numbers.

Design charts run the other way round from a rotor analysis: they give the
eccentricity ratio and ask for the load, the attitude angle and the dimensionless
numbers (:mod:`.dimensionless`). :func:`film_at_eccentricity` solves the film at
``|e| = eps c``, either with the line of centres at a given angle, or turned until
the load it carries points in a given direction (fixed-point iteration on the angle
of ``e``; for a plain bearing without grooves one turn settles it, grooves make the
attitude depend weakly on where the journal lies, and a few turns do).

The attitude angle is measured from the load line to the line of centres,
positive in the direction of rotation; for the short bearing [1]_

.. math:: \tan\phi = \frac{\pi \sqrt{1 - \varepsilon^2}}{4 \varepsilon}.

References
----------
.. [1] F. W. Ocvirk, "Short-bearing approximation for full journal bearings",
   NACA TN 2808, 1952.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from turborotor.bearing.film.closed_form import short_bearing_attitude
from turborotor.bearing.film.dimensionless import (
    dimensionless_damping,
    dimensionless_stiffness,
    load_frame,
    sommerfeld_number,
)
from turborotor.bearing.film.geometry import FilmGeometry
from turborotor.bearing.film.solution import FilmConvergenceError, FilmSolution
from turborotor.bearing.film.solve import solve_film
from turborotor.model.cavitation import Cavitation
from turborotor.model.grids import FilmGrid

__all__ = ["FilmAtEccentricity", "film_at_eccentricity"]


@dataclass(frozen=True, slots=True, kw_only=True)
class FilmAtEccentricity:
    """A film solved at a given eccentricity ratio, with its table numbers.

    Attributes
    ----------
    eccentricity_ratio : float
    load : ndarray, shape (2,)
        The load the film carries (minus the film force), N.
    load_magnitude : float
        N.
    attitude_angle : float
        From the load line to the line of centres, positive with rotation, rad.
    sommerfeld : float
        ``mu N L D (R / c)^2 / W`` with the mean viscosity.
    stiffness, damping : ndarray, shape (2, 2)
        ``K c / W`` and ``B c omega / W`` in the frame of the load (x along the
        load, y ahead of it in the direction of rotation).
    solution : FilmSolution
        The film (with K and C in the film's own frame).
    """

    eccentricity_ratio: float
    load: np.ndarray
    load_magnitude: float
    attitude_angle: float
    sommerfeld: float
    stiffness: np.ndarray
    damping: np.ndarray
    solution: FilmSolution


def _wrap(angle: float) -> float:
    return (angle + math.pi) % (2.0 * math.pi) - math.pi


def film_at_eccentricity(
    geometry: FilmGeometry,
    eccentricity_ratio: float,
    *,
    viscosity: float,
    omega_journal: float,
    omega_bearing: float = 0.0,
    load_direction: float | None = None,
    line_of_centres: float | None = None,
    cavitation: Cavitation = Cavitation.JFO,
    grid: FilmGrid = FilmGrid(72, 16),  # noqa: B008 - frozen, so a shared default is safe
    angle_tol: float = 1e-8,
    max_turns: int = 30,
) -> FilmAtEccentricity:
    """The load, attitude angle, Sommerfeld number and K c/W, B c omega/W at ``eps``.

    Parameters
    ----------
    geometry : FilmGeometry
        Its (uniform) ``clearance`` sets ``|e| = eps c``.
    eccentricity_ratio : float
        In [0, 1) (0 only with ``line_of_centres``; a centred film carries no load in
        a direction of its own).
    viscosity : float
        Pa s (uniform).
    omega_journal, omega_bearing : float
        rad/s.
    load_direction : float, optional
        Angle of the load from +x, rad: the journal is placed so that the film's
        load points there. The default, when ``line_of_centres`` is not given
        either, is ``-pi / 2`` (gravity along -y).
    line_of_centres : float, optional
        Angle of the journal's displacement from +x, rad (give this or
        ``load_direction``).
    cavitation, grid
        As for :func:`~turborotor.bearing.film.solve.solve_film`.
    angle_tol : float
        Largest angle between the load and ``load_direction`` accepted, rad.
    max_turns : int
        Turns of the journal's angle towards ``load_direction``.

    Raises
    ------
    FilmConvergenceError
        If the load cannot be turned into ``load_direction`` within ``max_turns``.
    """
    if load_direction is not None and line_of_centres is not None:
        raise ValueError("give load_direction or line_of_centres, not both")
    if not (math.isfinite(eccentricity_ratio) and 0.0 <= eccentricity_ratio < 1.0):
        raise ValueError(f"eccentricity_ratio must lie in [0, 1), got {eccentricity_ratio!r}")
    omega = omega_journal + omega_bearing
    sign = 1.0 if omega >= 0 else -1.0
    radius = eccentricity_ratio * geometry.clearance

    def solve(angle: float, initial: FilmSolution | None, coefficients: bool) -> FilmSolution:
        return solve_film(
            geometry,
            viscosity=viscosity,
            omega_journal=omega_journal,
            omega_bearing=omega_bearing,
            eccentricity=radius * np.array([math.cos(angle), math.sin(angle)]),
            cavitation=cavitation,
            grid=grid,
            coefficients=coefficients,
            initial=initial,
        )

    if line_of_centres is not None:
        solution = solve(line_of_centres, None, True)
    else:
        target = -0.5 * math.pi if load_direction is None else load_direction
        if eccentricity_ratio == 0.0:
            raise ValueError("a centred film (eps = 0) has no load direction: give line_of_centres")
        # start from the short-bearing attitude, then turn by the load's miss
        angle = target + sign * float(short_bearing_attitude(eccentricity_ratio))
        solution = None
        for _ in range(max_turns):
            solution = solve(angle, solution, False)
            miss = _wrap(target - math.atan2(solution.load[1], solution.load[0]))
            if abs(miss) <= angle_tol:
                break
            angle += miss
        else:
            raise FilmConvergenceError(
                f"the load did not turn into {target:.4g} rad within {max_turns} turns "
                f"(last miss {miss:.3g} rad)"
            )
        solution = solve(angle, solution, True)
    return _result(geometry, solution, eccentricity_ratio, float(np.mean(viscosity)), omega)


def _result(
    geometry: FilmGeometry, solution: FilmSolution, eps: float, mu: float, omega: float
) -> FilmAtEccentricity:
    load = np.asarray(solution.load, dtype=float)
    w = float(np.hypot(*load))
    c = geometry.clearance
    return FilmAtEccentricity(
        eccentricity_ratio=eps,
        load=load,
        load_magnitude=w,
        attitude_angle=float(solution.attitude_angle),
        sommerfeld=sommerfeld_number(
            viscosity=mu,
            omega=omega,
            radius=geometry.radius,
            length=geometry.length,
            clearance=c,
            load=w,
        ),
        stiffness=load_frame(dimensionless_stiffness(solution.K, c, w), load, omega),
        damping=load_frame(dimensionless_damping(solution.C, c, omega, w), load, omega),
        solution=solution,
    )
