"""Bearing thermohydrodynamics: films, thrust pads, ring conduction, heat paths.

=====================  ==========================================================
module                 contents
=====================  ==========================================================
``lubricant``          :class:`Lubricant` (exponential viscosity law, Cross shear
                       thinning), :class:`InfiniteShearLaw`, presets
                       :data:`LUBRICANTS` / :func:`lubricant`, the compiled
                       :func:`cross_viscosity`
``convection``         :class:`ConvectionModel`: film-wall coefficients from
                       plane-channel Nusselt correlations (laminar, Gnielinski,
                       Dittus-Boelter) or a fixed value
``film_energy``        :func:`solve_film_energy`: temperature field, wall heat,
                       drag power, exit temperatures and energy balance of a film
                       (:class:`FilmFlow`, :class:`FilmThermalConditions`,
                       :class:`FilmEnergySolution`, :func:`dissipation_function`)
``film``               finite-length Reynolds films with cavitation:
                       :func:`solve_film`, :class:`FilmSolution`, forces and
                       coefficients
``thrust``             tapered-land thrust pads: :func:`solve_thrust_pad`,
                       :func:`find_c_min`, :func:`thrust_energy`
``ring_conduction``    3-D conduction in the ring: :func:`solve_ring_conduction`
``thermal_growth``     operating clearances from part temperatures:
                       :func:`operating_clearances`
``thd``                the coupled THD solution of the bearing system:
                       :func:`solve_thd`, :func:`thd_sweep`,
                       :func:`coefficient_tables`, :class:`THDSettings`
=====================  ==========================================================

The modules of the film solver, thrust pads, ring conduction and thermal growth
are re-exported when present, so that this package imports while a tree lacks
one of them.
"""

from turborotor.bearing.film.viscosity import cross_viscosity
from turborotor.bearing.film_energy import (
    EnergyStatus,
    FilmEnergySolution,
    FilmFlow,
    FilmThermalConditions,
    OilStream,
    dissipation_function,
    solve_film_energy,
)
from turborotor.model.cavitation import CavitationExchange
from turborotor.model.convection import (
    ConvectionModel,
    LaminarWallCondition,
    TurbulentCorrelation,
    nusselt_dittus_boelter,
    nusselt_gnielinski,
    prandtl_number,
    reynolds_number,
)
from turborotor.model.lubricant import (
    DEFAULT_INFINITE_SHEAR_RATIO,
    LUBRICANT_DIMENSIONS,
    LUBRICANTS,
    InfiniteShearLaw,
    Lubricant,
    lubricant,
)

__all__ = [
    "DEFAULT_INFINITE_SHEAR_RATIO",
    "LUBRICANTS",
    "LUBRICANT_DIMENSIONS",
    "CavitationExchange",
    "ConvectionModel",
    "EnergyStatus",
    "FilmEnergySolution",
    "FilmFlow",
    "FilmThermalConditions",
    "InfiniteShearLaw",
    "LaminarWallCondition",
    "Lubricant",
    "OilStream",
    "TurbulentCorrelation",
    "cross_viscosity",
    "dissipation_function",
    "lubricant",
    "nusselt_dittus_boelter",
    "nusselt_gnielinski",
    "prandtl_number",
    "reynolds_number",
    "solve_film_energy",
]

try:
    from turborotor.bearing.film import (
        Cavitation,
        FilmConvergenceError,
        FilmGeometry,
        FilmGrid,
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
except ImportError:  # the film solver is not in this tree
    pass
else:
    __all__ += [
        "Cavitation",
        "FilmConvergenceError",
        "FilmGeometry",
        "FilmGrid",
        "FilmKernel",
        "FilmSolution",
        "Groove",
        "film_force",
        "long_bearing_force",
        "short_bearing_attitude",
        "short_bearing_force",
        "short_bearing_load",
        "solve_film",
        "with_speeds",
    ]

try:
    from turborotor.bearing.thrust import (
        EdgeCondition,
        OilThermalProperties,
        ThrustEnergyBalance,
        ThrustGrid,
        ThrustPadFlows,
        ThrustPadGeometry,
        ThrustPadSolution,
        ThrustSolveError,
        find_c_min,
        solve_thrust_pad,
        thrust_energy,
        thrust_load,
    )
except ImportError:  # the thrust pads is not in this tree
    pass
else:
    __all__ += [
        "EdgeCondition",
        "OilThermalProperties",
        "ThrustEnergyBalance",
        "ThrustGrid",
        "ThrustPadFlows",
        "ThrustPadGeometry",
        "ThrustPadSolution",
        "ThrustSolveError",
        "find_c_min",
        "solve_thrust_pad",
        "thrust_energy",
        "thrust_load",
    ]

try:
    from turborotor.bearing.ring_conduction import (
        Convection,
        RingConductionOperator,
        RingGrid,
        RingTemperature,
        factorize_ring_conduction,
        solve_ring_conduction,
    )
except ImportError:  # the ring conduction is not in this tree
    pass
else:
    __all__ += [
        "Convection",
        "RingConductionOperator",
        "RingGrid",
        "RingTemperature",
        "factorize_ring_conduction",
        "solve_ring_conduction",
    ]

try:
    from turborotor.bearing.thermal_growth import (
        ClearanceClosedError,
        OperatingClearances,
        grown_radius,
        inner_clearance,
        operating_clearances,
        outer_clearance,
        radial_clearance,
    )
except ImportError:  # the thermal growth is not in this tree
    pass
else:
    __all__ += [
        "ClearanceClosedError",
        "OperatingClearances",
        "grown_radius",
        "inner_clearance",
        "operating_clearances",
        "outer_clearance",
        "radial_clearance",
    ]

try:
    from turborotor.bearing.thd import (
        THDError,
        THDSettings,
        THDState,
        coefficient_tables,
        solve_thd,
        thd_sweep,
    )
except ImportError:  # the THD solution is not in this tree
    pass
else:
    __all__ += [
        "THDError",
        "THDSettings",
        "THDState",
        "coefficient_tables",
        "solve_thd",
        "thd_sweep",
    ]
