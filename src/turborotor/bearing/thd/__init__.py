"""Coupled thermohydrodynamic (THD) solution of the (semi) floating ring bearing system."""

from turborotor.bearing.thd.operating_point import THDError, solve_operating_point, solve_thd
from turborotor.bearing.thd.reference import CASE_A_SPEEDS_RPM, case_a, rpm_to_rad_s
from turborotor.bearing.thd.settings import RingGrowth, THDSettings, ThermalModel
from turborotor.bearing.thd.state import THDState

__all__ = [
    "CASE_A_SPEEDS_RPM",
    "RingGrowth",
    "THDError",
    "THDSettings",
    "THDState",
    "ThermalModel",
    "case_a",
    "rpm_to_rad_s",
    "solve_operating_point",
    "solve_thd",
]
