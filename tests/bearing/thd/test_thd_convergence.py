"""Convergence of the coupled iteration and the ring's static position (spec page 02)."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from turborotor.bearing.film import FilmGeometry, solve_film
from turborotor.bearing.film.solve import force_scale
from turborotor.bearing.thd import (
    CASE_A_SPEEDS_RPM,
    THDSettings,
    rpm_to_rad_s,
    solve_operating_point,
    solve_thd,
)
from turborotor.bearing.thd.layout import build_layout
from turborotor.model.bearing import RingSupport


def test_case_a_converges_at_every_speed(case_a_sweep):
    """The issue's check: converged on Case A from 30 to 240 krpm in steps of 15 krpm."""
    np.testing.assert_array_equal(case_a_sweep["speed"].values, CASE_A_SPEEDS_RPM)
    assert case_a_sweep.attrs["converged"] is True
    assert np.all(case_a_sweep["converged"].values == 1)
    settings = THDSettings()
    assert np.all(case_a_sweep["residual_temperature"].values <= settings.temperature_tol)
    assert np.all(case_a_sweep["residual_position"].values <= settings.position_tol)
    assert np.all(case_a_sweep["residual_heat"].values <= settings.heat_tol)


def test_non_convergence_is_reported_not_raised(case_a_inputs):
    """One iteration cannot converge (no change is measured yet): flag and message, no number
    passed off as converged."""
    system, oil, conditions = case_a_inputs
    ds = solve_thd(
        system, oil, conditions, rpm_to_rad_s(120e3), settings=THDSettings(max_iterations=1)
    )
    assert ds.attrs["converged"] is False
    assert "not converged within 1 iterations" in ds.attrs["status"]
    assert int(ds["converged"].values[0]) == 0
    assert int(ds["iterations"].values[0]) == 1
    assert not np.isfinite(ds["residual_position"].values[0]) or ds["residual_position"] > 0


def test_the_fixed_point_does_not_depend_on_the_start(case_a_inputs):
    """A cold start and a start from another speed reach the same solution.

    Tolerances: the iteration stops when a further iterate would change temperatures
    by less than 0.02 K and positions by 1e-4 of the clearance; with a contraction
    of about 0.5 per iterate the distance to the fixed point is of the same order,
    so two starts agree to a few times that: 0.1 K and 1e-3 relative.
    """
    system, oil, conditions = case_a_inputs
    cold = solve_thd(system, oil, conditions, rpm_to_rad_s(180e3)).isel(speed=0)
    _, state = solve_operating_point(system, oil, conditions, rpm_to_rad_s(120e3))
    warm = solve_thd(system, oil, conditions, rpm_to_rad_s(180e3), initial=state).isel(speed=0)
    assert warm.attrs["converged"]
    assert cold.attrs["converged"]
    for name in ("inner_temperature_mean", "ring_bore_temperature_max", "thrust_temperature_mean"):
        np.testing.assert_allclose(warm[name], cold[name], atol=0.1, err_msg=name)
    for name in ("drag_power_inner", "thrust_c_min", "inner_clearance"):
        np.testing.assert_allclose(warm[name], cold[name], rtol=1e-3, err_msg=name)


def test_imposed_ring_position_is_kept_and_the_support_carries_the_rest(case_a_inputs):
    """RingSupport.ECCENTRICITY: the ring sits where told; its pin takes what the film does not.

    The support force is -(F_film + W) with W = (0, -W_o), so the film force plus
    the load plus the support force vanish (round-off).
    """
    system, oil, conditions = case_a_inputs
    pinned = dataclasses.replace(
        system,
        ring_support=RingSupport.ECCENTRICITY,
        ring_eccentricity_ratio=0.4,
        ring_attitude=math.radians(-60.0),
    )
    one = solve_thd(pinned, oil, conditions, rpm_to_rad_s(150e3)).isel(speed=0)
    assert one.attrs["converged"], one.attrs["status"]
    np.testing.assert_allclose(one["ring_eccentricity_ratio"].values, 0.4, rtol=1e-12)
    e = one["ring_eccentricity"].values
    np.testing.assert_allclose(np.degrees(np.arctan2(e[:, 1], e[:, 0])), -60.0, atol=1e-9)
    for support in one["ring_support_force"].values:
        assert np.hypot(*support) > 1.0  # the supply groove pushes the ring: the pin holds it


def test_equivalent_spin_locates_the_ring(case_a_inputs, case_a_sweep):
    """RingSupport.EQUIVALENT_SPIN (default, ratio 0.01): at the reported ring position the
    outer film spun at 0.01 Omega_S carries the journal load plus the ring's weight share.

    The film is solved again from the reported operating clearance and viscosity
    maps; its force balances the load to ten times the equilibrium search's
    tolerance, ``load_tol`` (1e-6) of its force scale: the larger of the load and
    the casing groove's push (p_g - p_a) 2 R L (``force_scale``), 22.9 N against a
    load of 1.01 N (TB) and 16.4 N against 0.124 N (CB).
    """
    system, _, conditions = case_a_inputs
    rpm = 150e3
    one = case_a_sweep.sel(speed=rpm)
    layout = build_layout(system, conditions, THDSettings())
    for b in layout.bearings:
        sel = one.sel(bearing=b.name)
        geometry = b.outer.geometry(np.asarray(sel["outer_clearance_map"].values))
        assert isinstance(geometry, FilmGeometry)
        film = solve_film(
            geometry,
            viscosity=np.asarray(sel["outer_viscosity_map"].values),
            omega_journal=system.ring_spin_ratio * rpm_to_rad_s(rpm),
            eccentricity=np.asarray(sel["ring_eccentricity"].values),
            grid=b.outer.grid,
        )
        imbalance = np.hypot(*(film.force + np.array([0.0, -b.ring_load])))
        scale = force_scale(geometry, (0.0, -b.ring_load), 0.0)
        assert imbalance < 10 * THDSettings().load_tol * scale, b.name
        # the ring at rest carries no such load: the pin does (the groove pushes it)
        assert np.hypot(*sel["ring_support_force"].values) > 0.1 * b.ring_load


@pytest.mark.parametrize("memory", [0, 5])
def test_plain_and_accelerated_iterations_agree(case_a_inputs, memory):
    """Anderson acceleration changes the path, not the answer (tolerances as above)."""
    system, oil, conditions = case_a_inputs
    ds = solve_thd(
        system, oil, conditions, rpm_to_rad_s(90e3), settings=THDSettings(anderson_memory=memory)
    )
    assert ds.attrs["converged"], ds.attrs["status"]
    reference = solve_thd(system, oil, conditions, rpm_to_rad_s(90e3)).isel(speed=0)
    np.testing.assert_allclose(
        ds["inner_temperature_max"].isel(speed=0), reference["inner_temperature_max"], atol=0.1
    )
