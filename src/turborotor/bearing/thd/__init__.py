"""Coupled thermohydrodynamic (THD) solution of the (semi) floating ring bearing system.

===================  ===========================================================
module               contents
===================  ===========================================================
``settings``         :class:`THDSettings`, :class:`ThermalModel`, :class:`RingGrowth`
``reference``        :func:`case_a` (spec page 05 inputs), :data:`CASE_A_SPEEDS_RPM`
``layout``           films, grooves, ring grid and the film <-> ring maps
``grooves``          land share of the cells a groove edge crosses, their shear
``state``            :class:`THDState`: the typed iteration state
``films``            viscosity, Reynolds equilibrium, ring position and speed,
                     film energy
``equilibrium``      load equilibrium near the wall with a varying clearance
``thrust_faces``     thrust land film for the load and thrust film energy
``ring``             ring conduction with transmission conditions
``acceleration``     Anderson acceleration of the temperature fixed point
``heat_flows``       every heat path, balance and share (:class:`HeatAccount`)
``results``          the results Dataset of one operating point
``operating_point``  :func:`solve_thd`, :func:`solve_operating_point`
``sweep``            :func:`thd_sweep` (written per speed, resumable)
``coefficients``     :func:`coefficient_tables` for the rotor model
===================  ===========================================================

The design, the results contract and the measured accuracy and cost are in
``docs/design/thd.md``.
"""

from turborotor.bearing.thd.coefficients import coefficient_tables
from turborotor.bearing.thd.heat_flows import PATHS, HeatAccount, SectionHeat
from turborotor.bearing.thd.operating_point import THDError, solve_operating_point, solve_thd
from turborotor.bearing.thd.reference import CASE_A_SPEEDS_RPM, case_a, rpm_to_rad_s
from turborotor.bearing.thd.state import THDState
from turborotor.bearing.thd.sweep import thd_sweep
from turborotor.model.thd_settings import RingGrowth, THDSettings, ThermalModel, ThrustInlet

__all__ = [
    "CASE_A_SPEEDS_RPM",
    "PATHS",
    "HeatAccount",
    "RingGrowth",
    "SectionHeat",
    "THDError",
    "THDSettings",
    "THDState",
    "ThermalModel",
    "ThrustInlet",
    "case_a",
    "coefficient_tables",
    "rpm_to_rad_s",
    "solve_operating_point",
    "solve_thd",
    "thd_sweep",
]
