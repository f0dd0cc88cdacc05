"""Finite-length fluid films: Reynolds equation with cavitation, forces, flows, coefficients.

===================  ==============================================================
module               contents
===================  ==============================================================
``geometry``         :class:`FilmGeometry`, :class:`Groove`: radius, length,
                     clearance (field), pressure-held regions, end pressures
``problem``          typed inputs to the constant arrays of the compiled kernels
``reynolds``         compiled mass balance, Jacobian and semismooth Newton solve
``blocksolve``       compiled periodic block-tridiagonal factorisation
``surface``          compiled force, friction torques, dissipation, shear rate
``linearise``        compiled stiffness and damping by perturbation of the
                     discrete equations; the line-of-centres stiffness
``solve``            :func:`solve_film`: one film at an eccentricity or a load
``solution``         :class:`FilmSolution` (and its ``to_dataset``),
                     :class:`FilmConvergenceError`
``force``            :func:`film_force`, the one compiled entry point of an
                     evaluation (kinematics, Newton, coefficients, loads)
``kernel``           :class:`FilmKernel`: warm-started forces and Jacobians for
                     time integration
``force_table``      :class:`ForceTable`, :class:`TableAxes`, compiled
                     :func:`table_force`: the film's force, torques and Jacobian
                     interpolated from a precomputed table (tensor cubic B-splines)
``force_table_build``  :func:`build_force_table` and :class:`ForceTableCache`:
                     node solves, spline coefficients, tables cached on disk
``numpy_reference``  readable NumPy/SciPy version of the scheme, for the tests
``closed_form``      short-bearing (Ocvirk) and long-bearing (Sommerfeld) formulas,
                     the short bearing's Sommerfeld number and K c/W, B c omega/W
``groove_builders``  :func:`axial_grooves`, :func:`feed_line`, :func:`cell_feed_line`,
                     :func:`circumferential_groove`: the usual film boundaries
``dimensionless``    :func:`sommerfeld_number`, :func:`dimensionless_stiffness`,
                     :func:`dimensionless_damping`, :func:`load_frame`
``at_eccentricity``  :func:`film_at_eccentricity`: load, attitude and table numbers
                     of a film at a given eccentricity ratio
``viscosity``        :func:`cross_viscosity`, the compiled viscosity law of the kernels
``short_bearing``    compiled transient short-bearing (pi-film) force with squeeze,
                     its analytic Jacobian and the friction torques
===================  ==============================================================

The grid (:class:`FilmGrid`) and the cavitation models (:class:`Cavitation`, with
their complementarity form) are inputs, defined in :mod:`turborotor.model` and
re-exported here.

The design and its validation are in ``docs/design/film-solver.md``.
"""

from turborotor.bearing.film.at_eccentricity import FilmAtEccentricity, film_at_eccentricity
from turborotor.bearing.film.closed_form import (
    long_bearing_force,
    short_bearing_attitude,
    short_bearing_coefficients,
    short_bearing_force,
    short_bearing_load,
    short_bearing_sommerfeld,
)
from turborotor.bearing.film.dimensionless import (
    dimensionless_damping,
    dimensionless_stiffness,
    load_frame,
    sommerfeld_number,
)
from turborotor.bearing.film.force import film_force, with_speeds
from turborotor.bearing.film.force_table import (
    ForceTable,
    TableAxes,
    TableData,
    load_force_table,
    table_force,
    table_forces,
)
from turborotor.bearing.film.force_table_build import ForceTableCache, build_force_table
from turborotor.bearing.film.geometry import FilmGeometry, Groove
from turborotor.bearing.film.groove_builders import (
    axial_grooves,
    cell_feed_line,
    circumferential_groove,
    feed_line,
)
from turborotor.bearing.film.kernel import FilmKernel
from turborotor.bearing.film.linearise import line_of_centres_stiffness
from turborotor.bearing.film.short_bearing import short_bearing_batch, short_bearing_loads
from turborotor.bearing.film.solution import FilmConvergenceError, FilmSolution
from turborotor.bearing.film.solve import solve_film
from turborotor.model.cavitation import Cavitation
from turborotor.model.grids import FilmGrid

__all__ = [
    "Cavitation",
    "FilmAtEccentricity",
    "FilmConvergenceError",
    "FilmGeometry",
    "FilmGrid",
    "FilmKernel",
    "FilmSolution",
    "ForceTable",
    "ForceTableCache",
    "Groove",
    "TableAxes",
    "TableData",
    "axial_grooves",
    "build_force_table",
    "cell_feed_line",
    "circumferential_groove",
    "dimensionless_damping",
    "dimensionless_stiffness",
    "feed_line",
    "film_at_eccentricity",
    "film_force",
    "line_of_centres_stiffness",
    "load_force_table",
    "load_frame",
    "long_bearing_force",
    "short_bearing_attitude",
    "short_bearing_batch",
    "short_bearing_coefficients",
    "short_bearing_force",
    "short_bearing_load",
    "short_bearing_loads",
    "short_bearing_sommerfeld",
    "solve_film",
    "sommerfeld_number",
    "table_force",
    "table_forces",
    "with_speeds",
]
