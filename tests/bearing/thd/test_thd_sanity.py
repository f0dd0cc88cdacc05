"""Plausibility of Case A against what the source states (spec page 05). Not validation:
the source's model differs in details it does not publish (groove extents, bath, thrust
inlet), so these are orders of magnitude and trends, each stated with its source."""

from __future__ import annotations

import math

import numpy as np

from turborotor.bearing.thd import THDSettings
from turborotor.bearing.thd.layout import build_layout


def test_inner_film_between_supply_and_shaft(case_a_sweep, case_a_inputs):
    """Heated by its shaft and by dissipation, cooled by its ring and its supply: the
    inner film lies between T_SUP and about T_S (a film can exceed its shaft only by its
    own dissipation, a few kelvin at these loads)."""
    system, _, conditions = case_a_inputs
    for b in system.bearings:
        t_s = conditions.shaft_temperature(b)
        one = case_a_sweep.sel(bearing=b.name)
        assert np.all(one["inner_temperature_map"].min(("theta", "z_inner")) > 120.0)
        assert np.all(one["inner_temperature_max"] < t_s + 5.0), b.name
        # heat flows from the hot shaft into the film, and from the film into the ring
        assert np.all(one["heat_shaft_to_inner"] > 0)
        assert np.all(one["heat_inner_to_ring"] > 0)


def test_drag_power_at_240_krpm(case_a_sweep):
    """Source: drag powers of order tens to a few hundred W at 240 krpm."""
    one = case_a_sweep.sel(speed=240e3)
    inner = one["drag_power_inner"].values
    total = (one["drag_power_inner"] + one["drag_power_outer"] + one["drag_power_thrust"]).values
    assert np.all((inner > 10.0) & (inner < 300.0))
    assert np.all((total > 10.0) & (total < 500.0))
    # drag grows with speed (Petroff: ~ Omega^2 at a given viscosity)
    assert np.all(np.diff(case_a_sweep["drag_power_inner"].sel(bearing="TB").values) > 0)


def test_surface_speed(case_a_inputs):
    """Omega R_S at 240 krpm with D_S = 6 mm is 75.4 m/s. The source states 99.5 m/s,
    which is Omega R for R = 3.96 mm, none of Case A's radii (ring bore 3.0075 mm, ring
    outside 5.46 mm): an inconsistency of the source, reported, not reproduced."""
    system, _, conditions = case_a_inputs
    layout = build_layout(system, conditions, THDSettings())
    omega = 240e3 * 2 * math.pi / 60
    speed = omega * layout.bearings[0].inner.template.radius
    assert math.isclose(speed, 75.398, rel_tol=1e-4)


def test_thrust_film_and_pressure_peak(case_a_sweep):
    """Source: C_MIN = 10 um at 240 krpm, peak pad pressure near the end of the taper at
    mid-radius; C_MIN falls as the load (~ Omega^2) rises.

    The land film depends on the thrust film temperature, which depends on where the
    pads' fresh oil comes from (ThrustInlet; the source does not say): within a factor 2
    of 10 um is what is asserted. The peak lies within 5 deg of the taper end (54.6 deg)
    and in the middle third of the pad's radial span.
    """
    one = case_a_sweep.sel(speed=240e3)
    c_min = one["thrust_c_min"].values
    assert np.all((c_min > 5e-6) & (c_min < 20e-6))
    assert np.all(np.abs(np.degrees(one["thrust_peak_angle"].values) - 54.6) < 5.0)
    r_i, r_o = 6.015e-3 / 2, 10.92e-3 / 2
    share = (one["thrust_peak_radius"].values - r_i) / (r_o - r_i)
    assert np.all((share > 1 / 3) & (share < 2 / 3))
    assert np.all(np.diff(case_a_sweep["thrust_c_min"].values, axis=0) < 0)
    np.testing.assert_allclose(one["thrust_load"].values, 0.5e6 * 4 * 12.7e-6, rtol=0.01)
