"""Coupled thermohydrodynamic (THD) solution of the (semi) floating ring bearing system.

=======================  ========================================================
module                   contents
=======================  ========================================================
``case_a``               :func:`case_a` (spec page 05 inputs),
                         :data:`CASE_A_SPEEDS_RPM`
``layout``               films, thrust faces, bath surfaces on the ring
                         (:func:`~.layout.build_layout`)
``ring_mesh``            the ring grid's axial edges (sections, film ends)
``transfer_maps``        the maps between the film grids and the ring grid
``groove_templates``     the films' geometry templates and grooves
``grooves``              land share of the cells a groove edge crosses, their shear
``state``                :class:`THDState`: the typed iteration state
``films``                viscosity, Reynolds equilibrium, ring position and speed,
                         film energy
``equilibrium``          load equilibrium near the wall with a varying clearance
``thrust_faces``         thrust land film for the load and thrust film energy
``ring_coupling``        the kept ring operator and its face conductances
``ring``                 ring conduction with transmission conditions
``film_inputs``          :class:`~.film_inputs.FilmInputs`: a bearing's film
                         geometries, viscosities and clearances at one iterate
``iterate``              one coupled iterate: the step from one state to the next
``acceleration``         Anderson acceleration of the temperature fixed point
``predictor``            the half-grid start of a cold solve
``heat_flows``           every heat path, balance and share (:class:`HeatAccount`)
``results``              the results Dataset of one operating point
``operating_point``      :func:`solve_thd`, :func:`solve_operating_point`
``continuation``         :class:`Continuation`: what a sweep hands to its next speed
``sweep``                :func:`thd_sweep` (kept per speed in a store, resumable)
``coefficient_tables``   :func:`coefficient_tables` for the rotor model
``bridge``               :func:`operating_films`: the films of a result at a speed,
                         as the transient evaluates them (:class:`OperatingFilm`)
``precompile``           film-energy and thrust kernels compiled ahead of the THD
=======================  ========================================================

The settings (:class:`THDSettings`, :class:`ThermalModel`, :class:`RingGrowth`,
:class:`ThrustInlet`) are inputs, defined in :mod:`turborotor.model.thd_settings` and
re-exported here; :func:`rpm_to_rad_s` is :func:`turborotor.units.rpm_to_rad_s`.

The design, the results contract and the measured accuracy and cost are in
``docs/design/thd.md``.
"""

from turborotor.bearing.thd.bridge import OperatingFilm, operating_films, result_settings
from turborotor.bearing.thd.case_a import CASE_A_SPEEDS_RPM, case_a, rpm_to_rad_s
from turborotor.bearing.thd.coefficient_tables import coefficient_tables
from turborotor.bearing.thd.heat_flows import PATHS, HeatAccount, SectionHeat
from turborotor.bearing.thd.operating_point import THDError, solve_operating_point, solve_thd
from turborotor.bearing.thd.state import THDState
from turborotor.bearing.thd.sweep import thd_sweep
from turborotor.model.thd_settings import RingGrowth, THDSettings, ThermalModel, ThrustInlet

__all__ = [
    "CASE_A_SPEEDS_RPM",
    "PATHS",
    "HeatAccount",
    "OperatingFilm",
    "RingGrowth",
    "SectionHeat",
    "THDError",
    "THDSettings",
    "THDState",
    "ThermalModel",
    "ThrustInlet",
    "case_a",
    "coefficient_tables",
    "operating_films",
    "result_settings",
    "rpm_to_rad_s",
    "solve_operating_point",
    "solve_thd",
    "thd_sweep",
]
