r"""The floating ring's speed (issue "Bearing THD model", check "FRB").

Closed form (Petroff). A concentric plain film of radius R, length L and clearance
c, between surfaces sliding at :math:`\Delta\Omega R`, drags each surface with the
Couette torque

.. math::

    T = \int_0^{2\pi}\!\!\int_0^L \frac{\mu\,\Delta\Omega R}{h}\,R\,R\,d\theta\,dz
      = \frac{2\pi \mu\,\Delta\Omega R^3 L}{c\,\sqrt{1 - \varepsilon^2}},
    \qquad h = c\,(1 - \varepsilon\cos\theta),

the square root being the eccentricity factor of :math:`\int d\theta / h`; the
pressure-driven part of the shear adds :math:`e \times F / 2`, of relative size
:math:`e W / T` (below 1e-5 here). The ring (speed :math:`\Omega_R`) is driven by
its inner film (:math:`\Delta\Omega = \Omega_S - \Omega_R`, radius R_i) and braked by
its outer film (:math:`\Delta\Omega = \Omega_R`, radius R_o); with no thrust load
the torques balance when

.. math::

    \frac{\mu_i (\Omega_S - \Omega_R) R_i^3 L_i}{c_i \sqrt{1-\varepsilon_i^2}}
    = \frac{\mu_o \Omega_R R_o^3 L_o}{c_o \sqrt{1-\varepsilon_o^2}}
    \quad\Rightarrow\quad
    \frac{\Omega_R}{\Omega_S} = \frac{1}{1 + k}, \qquad
    k = \frac{\mu_o R_o^3 L_o c_i \sqrt{1-\varepsilon_i^2}}
             {\mu_i R_i^3 L_i c_o \sqrt{1-\varepsilon_o^2}},

which is 1 / (1 + mu_o R_o^3 L_o c_i / (mu_i R_i^3 L_i c_o)) in the concentric limit.
Both bearings are alike, so the sum over them gives the same ratio. R is the journal
radius of each film (shaft, ring outside), as in the film solver's thin-film model.

The films have no grooves (supply through the end planes at ambient pressure, a
cavitation pressure of -1 bar so that the light load ruptures nothing), the oil is
isothermal and the load light.
"""

from __future__ import annotations

import dataclasses
import math

import pytest

from turborotor.bearing.thd import THDSettings, ThermalModel, case_a, rpm_to_rad_s, solve_thd
from turborotor.model.bearing import (
    BearingGeometry,
    BearingSystem,
    OperatingConditions,
    RingKind,
)
from turborotor.model.lubricant import lubricant

ISOTHERMAL = THDSettings(thermal_model=ThermalModel.ISOTHERMAL, cavitation_pressure=-1e5)


def _floating(ring_od: float, c_i: float, c_o: float, l_i: float, l_o: float) -> BearingSystem:
    system, _, _ = case_a()
    bearings = tuple(
        BearingGeometry(
            name=name,
            inner_length=l_i,
            outer_length=l_o,
            specific_load=2e3,
            shaft_theta=0.1,
            inner_grooves=0,
            outer_groove_extent=0.0,
        )
        for name in ("TB", "CB")
    )
    return dataclasses.replace(
        system,
        shaft_diameter=6e-3,
        ring_bore=6e-3 + 2 * c_i,
        ring_outer_diameter=ring_od,
        casing_bore=ring_od + 2 * c_o,
        ring_length=20e-3,
        bearings=bearings,
        ring_kind=RingKind.FLOATING,
    )


@pytest.mark.parametrize(
    ("ring_od", "c_i", "c_o", "l_i", "l_o"),
    [
        (10e-3, 15e-6, 15e-6, 4e-3, 4e-3),  # equal films, radius-scaled
        (10e-3, 10e-6, 30e-6, 4e-3, 6e-3),
        (9e-3, 20e-6, 40e-6, 5e-3, 3e-3),
    ],
)
def test_ring_speed_ratio_matches_the_torque_balance(ring_od, c_i, c_o, l_i, l_o):
    """Omega_R / Omega_S against the closed form of the module docstring.

    Tolerance 1e-4 (relative): the neglected pressure torque is below 1e-5 of the
    Couette torque at these loads, the grid sum of 1/h is exact to round-off for
    the cosine film, and the ring speed is solved to 1e-5 (0.01 x position_tol).
    """
    system = _floating(ring_od, c_i, c_o, l_i, l_o)
    conditions = OperatingConditions(
        supply_pressure=0.0, supply_temperature=120.0, casing_temperature=120.0
    )
    ds = solve_thd(
        system, lubricant("10W30 THD"), conditions, rpm_to_rad_s(100e3), settings=ISOTHERMAL
    )
    assert ds.attrs["converged"], ds.attrs["status"]
    one = ds.isel(speed=0).sel(bearing="TB")
    assert int(one["inner_cavitated_map"].sum() + one["outer_cavitated_map"].sum()) == 0
    eps_i, eps_o = float(one["journal_eccentricity_ratio"]), float(one["ring_eccentricity_ratio"])
    k = (
        float(one["outer_viscosity"])
        * (ring_od / 2) ** 3
        * l_o
        * float(one["inner_clearance"])
        * math.sqrt(1 - eps_i**2)
        / (
            float(one["inner_viscosity"])
            * (3e-3) ** 3
            * l_i
            * float(one["outer_clearance"])
            * math.sqrt(1 - eps_o**2)
        )
    )
    ratio = float(ds["ring_speed_ratio"].values[0])
    assert ratio == pytest.approx(1.0 / (1.0 + k), rel=1e-4)
    # and the concentric limit of the formula, to the eccentricity factor (< 1e-3)
    concentric = 1.0 / (1.0 + (ring_od / 2 / 3e-3) ** 3 * (l_o * c_i) / (l_i * c_o))
    assert ratio == pytest.approx(concentric, rel=1e-3)


def test_floating_ring_case_a_converges_with_closed_balances(case_a_inputs):
    """Case A with a free ring: thermal coupling, hydrodynamic outer film, spinning ring."""
    system, oil, conditions = case_a_inputs
    floating = dataclasses.replace(system, ring_kind=RingKind.FLOATING)
    ds = solve_thd(floating, oil, conditions, rpm_to_rad_s(150e3))
    assert ds.attrs["converged"], ds.attrs["status"]
    one = ds.isel(speed=0)
    ratio = float(one["ring_speed_ratio"])
    assert 0.0 < ratio < 0.5
    total = float(one["total_energy_flow"].sum())
    # the 0.5 % of the total energy flow (see test_thd_energy)
    assert abs(float(one["balance_residual"].sel(balance="total"))) < 5e-3 * total
    # the spinning ring shears its outer film: drag beyond the pumping of a pinned ring
    assert float(one["drag_power_outer"].sum()) > 0.0
