"""Case A of spec page 05: the SFRB of a passenger-car turbocharger, as THD inputs.

Published values are used as given. What the case leaves out is assumed here and
said so (each is an input of the returned objects, not a constant of the model):

- ring length 27.48 mm: the ring spans the two outer lands, with the bearing
  centres 21.48 mm apart (Case B's bearing span, the derivation is in
  ``examples/tc_sfrb.toml``);
- axial extent of the grooves: bore grooves over the central 75 % of each inner
  film, casing groove over the central 50 % of each outer film; bore grooves
  20 deg wide, the first centred at 45 deg (the BearingGeometry defaults);
- main body convection coefficient H_MB = 2000 W/(m^2 K) to the supply oil;
- thrust taper depth from the published angle, delta = alpha R_m beta_T = 40.1 um
  (the published 0.40 mm is a factor ten off, spec page 05 note);
- the shaft temperatures follow the empirical relation with theta_S = 0.16 (TB) and
  0.13 (CB) for T_turbine = 700 degC: 212.8 and 195.4 degC.
"""

from __future__ import annotations

import math

import numpy as np

from turborotor.model.bearing import (
    BearingGeometry,
    BearingSystem,
    OperatingConditions,
    ThrustGeometry,
)
from turborotor.model.lubricant import Lubricant, lubricant
from turborotor.model.materials import Material
from turborotor.units import rpm_to_rad_s

__all__ = ["CASE_A_SPEEDS_RPM", "case_a", "rpm_to_rad_s"]

#: The speeds of the source's sweep, 30 to 240 krpm in steps of 15 krpm, rpm.
CASE_A_SPEEDS_RPM = np.arange(30e3, 240e3 + 1.0, 15e3)


def _materials() -> tuple[Material, Material, Material]:
    steel = Material(
        name="steel",
        density=7833.0,
        conductivity=43.2,
        expansion=1.24e-5,
        specific_heat=519.0,
    )
    brass = Material(
        name="brass",
        density=8500.0,
        conductivity=58.1,
        expansion=1.80e-5,
        specific_heat=377.0,
    )
    cast_iron = Material(
        name="cast iron",
        density=7170.0,
        conductivity=53.6,
        expansion=1.25e-5,
        specific_heat=550.0,
    )
    return steel, brass, cast_iron


def _thrust() -> ThrustGeometry:
    pad_arc = math.radians(70.0)
    taper_fraction = 0.78
    mean_radius = 0.25 * (6.015e-3 + 10.920e-3)
    return ThrustGeometry(
        n_pads=4,
        pad_arc=pad_arc,
        taper_fraction=taper_fraction,
        taper_height=math.radians(0.57) * mean_radius * taper_fraction * pad_arc,
        carry_over=0.8,
    )


def case_a(*, ring: Material | None = None) -> tuple[BearingSystem, Lubricant, OperatingConditions]:
    """The Case A bearing system, its oil (SAE 10W30, a = 0.03 1/degC) and operating point.

    Parameters
    ----------
    ring : Material, optional
        Ring material; brass by default (the ring-material study uses steel).

    Returns
    -------
    system, oil, conditions
        Speeds are not part of the conditions: pass them to ``solve_thd`` or
        ``thd_sweep`` (:data:`CASE_A_SPEEDS_RPM`, converted with :func:`rpm_to_rad_s`).
    """
    steel, brass, cast_iron = _materials()
    bearings = (
        BearingGeometry(
            name="TB",
            inner_length=4.3e-3,
            outer_length=7.0e-3,
            specific_load=36e3,
            shaft_theta=0.16,
        ),
        BearingGeometry(
            name="CB",
            inner_length=4.4e-3,
            outer_length=5.0e-3,
            specific_load=2e3,
            shaft_theta=0.13,
        ),
    )
    system = BearingSystem(
        shaft_diameter=6.0e-3,
        ring_bore=6.015e-3,
        ring_outer_diameter=10.920e-3,
        casing_bore=11.0e-3,
        ring_length=27.48e-3,
        bearings=bearings,
        shaft=steel,
        ring=brass if ring is None else ring,
        casing=cast_iron,
        thrust=_thrust(),
        main_body_htc=2000.0,
        reference_temperature=20.0,
    )
    conditions = OperatingConditions(
        supply_pressure=3.0e5,
        supply_temperature=120.0,
        casing_temperature=120.0,
        turbine_temperature=700.0,
        thrust_specific_load=0.5e6,
        thrust_reference_speed=rpm_to_rad_s(240e3),
        thrust_exponent=2.0,
    )
    return system, lubricant("10W30 THD"), conditions
