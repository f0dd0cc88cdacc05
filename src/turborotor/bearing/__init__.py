"""Bearing thermohydrodynamics: films, thrust pads, film energy, ring heat, the coupled THD.

=============  ===============================================================
package        contents
=============  ===============================================================
``film``       finite-length Reynolds films with cavitation: :func:`solve_film`,
               :class:`FilmSolution`, forces and their linearisation, the
               compiled viscosity law :func:`cross_viscosity`
``thrust``     tapered-land thrust pads: :func:`solve_thrust_pad`,
               :func:`find_c_min`, :func:`thrust_energy`
``energy``     energy transport in a film: :func:`solve_film_energy`
               (:class:`FilmFlow`, :class:`FilmThermalConditions`,
               :class:`FilmEnergySolution`, :func:`dissipation_function`)
``thermal``    the solid parts: 3-D ring conduction
               (:func:`solve_ring_conduction`), thermal growth of the
               clearances (:func:`operating_clearances`)
``thd``        the coupled THD solution of the bearing system:
               :func:`solve_thd`, :func:`thd_sweep`, :func:`coefficient_tables`
=============  ===============================================================

The inputs (:class:`Lubricant` and its presets, :class:`THDSettings`,
:class:`FilmGrid`, :class:`ThrustGrid`, :class:`Cavitation`,
:class:`CavitationExchange`, :class:`ConvectionModel`) are defined in
:mod:`turborotor.model` and re-exported here.
"""

from turborotor.bearing.energy import (
    EnergyStatus,
    FilmEnergySolution,
    FilmFlow,
    FilmThermalConditions,
    OilStream,
    dissipation_function,
    solve_film_energy,
)
from turborotor.bearing.film import (
    FilmConvergenceError,
    FilmGeometry,
    FilmKernel,
    FilmSolution,
    Groove,
    film_force,
    long_bearing_force,
    short_bearing_attitude,
    short_bearing_force,
    short_bearing_load,
    solve_film,
    with_speeds,
)
from turborotor.bearing.film.viscosity import cross_viscosity
from turborotor.bearing.thd import THDError, THDState, coefficient_tables, solve_thd, thd_sweep
from turborotor.bearing.thermal import (
    ClearanceClosedError,
    Convection,
    OperatingClearances,
    RingConductionOperator,
    RingGrid,
    RingTemperature,
    factorize_ring_conduction,
    grown_radius,
    inner_clearance,
    operating_clearances,
    outer_clearance,
    radial_clearance,
    solve_ring_conduction,
)
from turborotor.bearing.thrust import (
    EdgeCondition,
    OilThermalProperties,
    ThrustEnergyBalance,
    ThrustPadFlows,
    ThrustPadGeometry,
    ThrustPadSolution,
    ThrustSolveError,
    find_c_min,
    solve_thrust_pad,
    thrust_energy,
    thrust_load,
)
from turborotor.model.cavitation import Cavitation, CavitationExchange
from turborotor.model.convection import (
    ConvectionModel,
    LaminarWallCondition,
    TurbulentCorrelation,
    nusselt_dittus_boelter,
    nusselt_gnielinski,
    prandtl_number,
    reynolds_number,
)
from turborotor.model.grids import FilmGrid, ThrustGrid
from turborotor.model.lubricant import (
    DEFAULT_INFINITE_SHEAR_RATIO,
    LUBRICANT_DIMENSIONS,
    LUBRICANTS,
    InfiniteShearLaw,
    Lubricant,
    lubricant,
)
from turborotor.model.thd_settings import THDSettings

__all__ = [
    "DEFAULT_INFINITE_SHEAR_RATIO",
    "LUBRICANTS",
    "LUBRICANT_DIMENSIONS",
    "Cavitation",
    "CavitationExchange",
    "ClearanceClosedError",
    "Convection",
    "ConvectionModel",
    "EdgeCondition",
    "EnergyStatus",
    "FilmConvergenceError",
    "FilmEnergySolution",
    "FilmFlow",
    "FilmGeometry",
    "FilmGrid",
    "FilmKernel",
    "FilmSolution",
    "FilmThermalConditions",
    "Groove",
    "InfiniteShearLaw",
    "LaminarWallCondition",
    "Lubricant",
    "OilStream",
    "OilThermalProperties",
    "OperatingClearances",
    "RingConductionOperator",
    "RingGrid",
    "RingTemperature",
    "THDError",
    "THDSettings",
    "THDState",
    "ThrustEnergyBalance",
    "ThrustGrid",
    "ThrustPadFlows",
    "ThrustPadGeometry",
    "ThrustPadSolution",
    "ThrustSolveError",
    "TurbulentCorrelation",
    "coefficient_tables",
    "cross_viscosity",
    "dissipation_function",
    "factorize_ring_conduction",
    "film_force",
    "find_c_min",
    "grown_radius",
    "inner_clearance",
    "long_bearing_force",
    "lubricant",
    "nusselt_dittus_boelter",
    "nusselt_gnielinski",
    "operating_clearances",
    "outer_clearance",
    "prandtl_number",
    "radial_clearance",
    "reynolds_number",
    "short_bearing_attitude",
    "short_bearing_force",
    "short_bearing_load",
    "solve_film",
    "solve_film_energy",
    "solve_ring_conduction",
    "solve_thd",
    "solve_thrust_pad",
    "thd_sweep",
    "thrust_energy",
    "thrust_load",
    "with_speeds",
]
