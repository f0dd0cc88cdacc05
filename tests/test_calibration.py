"""Tests of turborotor.calibration: fitting group factors to free-free frequencies.

Two kinds of frequency function are used: the closed-form free-free frequencies of
a uniform Euler-Bernoulli beam (exact, so a recovered factor can be compared to
the one that made the targets), and turborotor's own finite element free-free
analysis on a stepped rotor (the targets computed by the model itself).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from turborotor.calibration import (
    CalibrationParameter,
    CalibrationQuantity,
    apply_parameters,
    calibrate,
)
from turborotor.model import Body, Disk, Material, ShaftElement

STEEL = Material(name="steel", density=7833.0, young_modulus=205e9, poisson_ratio=0.3)
#: lambda_n L of the free-free uniform beam, roots of cos(x) cosh(x) = 1
#: (Blevins, Formulas for Natural Frequency and Mode Shape, Table 8-1)
FREE_FREE_ROOTS = np.array([4.730040745, 7.853204624, 10.995607838, 14.137165491])

DS = CalibrationQuantity.DIAMETER_SCALE
SF = CalibrationQuantity.STIFFNESS_FACTOR


def uniform_beam(n_elements: int = 10, length: float = 0.1, diameter: float = 6e-3) -> Body:
    """A uniform solid steel shaft, all elements in group ``"shaft"``."""
    element = ShaftElement(
        length=length / n_elements, outer_diameter=diameter, material=STEEL, group="shaft"
    )
    return Body(name="beam", elements=(element,) * n_elements)


def euler_bernoulli_frequencies(body: Body, n_modes: int) -> np.ndarray:
    """Closed-form free-free frequencies of a uniform beam, Hz.

    .. math:: f_n = \\frac{(\\lambda_n L)^2}{2 \\pi L^2} \\sqrt{\\frac{E I}{\\rho A}}
    """
    e = body.elements[0]
    assert all(x == e for x in body.elements), "closed form needs a uniform body"
    stiffness = e.E * e.second_moment / (e.rho * e.area)
    return FREE_FREE_ROOTS[:n_modes] ** 2 / (2 * math.pi * body.length**2) * math.sqrt(stiffness)


@pytest.mark.parametrize("factor", [0.35, 0.8, 2.5])
def test_recovers_stiffness_factor_of_a_uniform_beam(factor: float) -> None:
    beam = uniform_beam()
    made = apply_parameters(
        beam, [CalibrationParameter(group="shaft", quantity=SF, lower=0.1, upper=10)], [factor]
    )
    targets = euler_bernoulli_frequencies(made, 2)
    result = calibrate(
        beam,
        targets,
        [CalibrationParameter(group="shaft", quantity=SF, lower=0.1, upper=10)],
        frequencies=euler_bernoulli_frequencies,
    )
    assert result.converged, result.message
    # f ~ sqrt(k) exactly, and the fit drives the residual to ~1e-12 (ftol 1e-14):
    # the factor is then right to ~1e-10; 1e-8 leaves room for the solver's stop
    assert result.values[0] == pytest.approx(factor, rel=1e-8)
    assert all(e.stiffness_factor == pytest.approx(factor, rel=1e-8) for e in result.body.elements)
    np.testing.assert_allclose(result.dataset["relative_error"], 0.0, atol=1e-9)


@pytest.mark.parametrize("scale", [0.7, 1.3])
def test_recovers_diameter_scale_of_a_uniform_beam(scale: float) -> None:
    beam = uniform_beam()
    parameter = CalibrationParameter(group="shaft", quantity=DS, lower=0.5, upper=2.0)
    targets = euler_bernoulli_frequencies(apply_parameters(beam, [parameter], [scale]), 3)
    result = calibrate(beam, targets, [parameter], frequencies=euler_bernoulli_frequencies)
    assert result.converged, result.message
    # f ~ sqrt(I / A) = D / 4: linear in the scale, recovered to the solver's precision
    assert result.values[0] == pytest.approx(scale, rel=1e-8)
    assert result.body.elements[0].outer_diameter == pytest.approx(6e-3 * scale, rel=1e-8)
    # a diameter scale changes the mass as s^2 (the section area)
    assert result.body.mass == pytest.approx(beam.mass * scale**2, rel=1e-8)


def test_stiffness_factor_keeps_mass_and_center_of_mass() -> None:
    beam = uniform_beam()
    parameter = CalibrationParameter(group="shaft", quantity=SF, lower=0.1, upper=10)
    tuned = apply_parameters(beam, [parameter], [0.3])
    assert tuned.mass == beam.mass
    assert tuned.center_of_mass == beam.center_of_mass


def test_reports_targets_out_of_reach_of_the_bounds() -> None:
    beam = uniform_beam()
    reference = euler_bernoulli_frequencies(beam, 2)
    # f ~ sqrt(k): targets 5x the frequencies need k = 25, beyond the upper bound 4
    parameter = CalibrationParameter(group="shaft", quantity=SF, lower=0.25, upper=4.0)
    result = calibrate(beam, 5 * reference, [parameter], frequencies=euler_bernoulli_frequencies)
    assert not result.converged
    assert result.dataset.attrs["converged"] == 0
    assert "upper bound" in result.message
    assert "shaft:stiffness_factor" in result.message
    assert result.values[0] == pytest.approx(4.0, rel=1e-6)


def test_reports_a_frequency_ratio_no_factor_can_reach() -> None:
    beam = uniform_beam()
    # a uniform beam has f2 / f1 = (7.853 / 4.730)^2 = 2.757 whatever its stiffness;
    # the measured rotor's 4328 / 996 = 4.35 is out of reach of one factor
    parameter = CalibrationParameter(group="shaft", quantity=SF, lower=0.01, upper=100.0)
    result = calibrate(beam, [996.0, 4328.0], [parameter], frequencies=euler_bernoulli_frequencies)
    assert not result.converged
    assert "did not reach the targets" in result.message
    assert result.dataset.attrs["max_relative_error"] > 0.1


def test_dataset_layout_and_netcdf_round_trip(tmp_path) -> None:
    import xarray as xr

    beam = uniform_beam()
    parameter = CalibrationParameter(group="shaft", quantity=SF, lower=0.1, upper=10)
    targets = euler_bernoulli_frequencies(apply_parameters(beam, [parameter], [0.5]), 2)
    result = calibrate(
        beam, targets, [parameter], n_modes=3, frequencies=euler_bernoulli_frequencies
    )
    ds = result.dataset
    assert ds.sizes == {"parameter": 1, "mode": 3}
    assert list(ds["parameter"].values) == ["shaft:stiffness_factor"]
    assert ds["computed_frequency"].attrs["units"] == "Hz"
    # the third mode is computed and reported but not fitted
    assert np.isnan(ds["target_frequency"].values[2])
    assert ds["computed_frequency"].values[2] > ds["computed_frequency"].values[1]
    assert ds.attrs["converged"] == 1
    path = tmp_path / "calibration.nc"
    ds.to_netcdf(path, engine="h5netcdf")
    back = xr.open_dataset(path, engine="h5netcdf")
    xr.testing.assert_identical(back.load(), ds)


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        (
            {"group": "shaft", "quantity": SF, "lower": 0.0, "upper": 2.0},
            "lower must be a positive",
        ),
        (
            {"group": "shaft", "quantity": SF, "lower": 2.0, "upper": 1.0},
            "must be smaller than upper",
        ),
        ({"group": "", "quantity": SF, "lower": 0.5, "upper": 2.0}, "non-empty string"),
        (
            {"group": "shaft", "quantity": "stiffness", "lower": 0.5, "upper": 2.0},
            "CalibrationQuantity",
        ),
    ],
)
def test_parameter_validation(kwargs: dict, match: str) -> None:
    with pytest.raises(ValueError, match=match):
        CalibrationParameter(**kwargs)


def test_calibrate_refuses_bad_requests() -> None:
    beam = uniform_beam()
    good = CalibrationParameter(group="shaft", quantity=SF, lower=0.5, upper=2.0)
    f = euler_bernoulli_frequencies
    with pytest.raises(ValueError, match="no element in group 'hub'"):
        calibrate(
            beam,
            [1000.0],
            [CalibrationParameter(group="hub", quantity=SF, lower=0.5, upper=2)],
            frequencies=f,
        )
    with pytest.raises(ValueError, match="given twice"):
        calibrate(beam, [1000.0], [good, good], frequencies=f)
    with pytest.raises(ValueError, match="ascending"):
        calibrate(beam, [4000.0, 1000.0], [good], frequencies=f)
    with pytest.raises(ValueError, match="n_modes"):
        calibrate(beam, [1000.0, 4000.0], [good], n_modes=1, frequencies=f)
    with pytest.raises(ValueError, match="at least one parameter"):
        calibrate(beam, [1000.0], [], frequencies=f)


# --- with turborotor's own finite element free-free analysis -------------------------


def stepped_rotor() -> Body:
    """A small two-wheel rotor with a hub group and a shaft group."""
    hub = ShaftElement(length=4e-3, outer_diameter=9e-3, material=STEEL, density=500.0, group="hub")
    shaft = ShaftElement(length=5e-3, outer_diameter=6e-3, material=STEEL, group="shaft")
    elements = (hub,) * 4 + (shaft,) * 12 + (hub,) * 4
    disks = (
        Disk(station=2, mass=0.02, polar_inertia=2.8e-6, transverse_inertia=1.9e-6),
        Disk(station=18, mass=0.05, polar_inertia=4.8e-6, transverse_inertia=4.0e-6),
    )
    return Body(name="rotor", elements=elements, disks=disks)


def test_recovers_two_factors_with_the_finite_element_model() -> None:
    linear = pytest.importorskip("turborotor.linear")
    if not hasattr(linear, "free_free_modes"):
        pytest.skip("turborotor.linear.free_free_modes is not available")
    rotor = stepped_rotor()
    parameters = [
        CalibrationParameter(group="hub", quantity=SF, lower=0.05, upper=5.0),
        CalibrationParameter(group="shaft", quantity=DS, lower=0.7, upper=1.3),
    ]
    truth = [0.4, 0.9]
    targets = linear.free_free_modes(apply_parameters(rotor, parameters, truth), 2)
    result = calibrate(rotor, targets["freefree_frequency"].values, parameters)
    assert result.converged, result.message
    # two targets, two factors with independent sensitivities: the fit is exact up to
    # the finite-difference Jacobian and eigen-solve noise (~1e-10); 1e-6 is loose
    np.testing.assert_allclose(result.values, truth, rtol=1e-6)


# --- the calibrated Case B model file (examples/tc_sfrb.toml) ----------------------

CASE_B = Path(__file__).resolve().parents[1] / "examples" / "tc_sfrb.toml"
G_ACC = 9.80665


@pytest.fixture(scope="module")
def case_b():
    from turborotor.io import load_model

    return load_model(CASE_B)


def test_case_b_mass_length_and_centre_of_mass(case_b) -> None:
    rotor = case_b.system.rotor
    assert len(rotor.elements) == 60
    assert len(case_b.system.ring.elements) == 20
    # Table 2: 105.7 mm; the segment lengths are differences of positions rounded to
    # 0.1 um, so they add up to the length to round-off
    assert rotor.length == pytest.approx(105.7e-3, rel=1e-12)
    # Table 2: 100 g and 66.1 mm. The reconstruction solves both exactly; writing the
    # solved diameters to 0.1 um moves the mass by < 0.1 mg and the centre by < 0.1 um
    assert rotor.mass == pytest.approx(0.100, rel=1e-5)
    assert rotor.center_of_mass == pytest.approx(66.1e-3, abs=1e-6)


def test_case_b_spans_and_ring_placement(case_b) -> None:
    rotor, ring = case_b.system.rotor, case_b.system.ring
    z = rotor.positions
    disks = {d.name: d.station for d in rotor.disks}
    assert disks == {"compressor wheel": 10, "turbine wheel": 54}
    # Case B: wheel span 65.89 mm, bearing span 21.48 mm (published to 0.01 mm)
    assert z[54] - z[10] == pytest.approx(65.89e-3, abs=1e-7)
    films = {f.name: f for f in case_b.system.connections}
    for bearing in ("CB", "TB"):
        inner = films[f"{bearing} inner"]
        # the ring station of each inner film lies under the rotor station
        assert ring.positions[inner.b.station] == pytest.approx(z[inner.a.station], abs=1e-9)
        assert films[f"{bearing} outer"].a == inner.b
    z_cb, z_tb = z[films["CB inner"].a.station], z[films["TB inner"].a.station]
    assert z_tb - z_cb == pytest.approx(21.48e-3, abs=1e-7)


def test_case_b_static_load_shares_match_case_a_specific_loads(case_b) -> None:
    rotor = case_b.system.rotor
    films = {f.name: f for f in case_b.system.connections}
    z_cb = rotor.positions[films["CB inner"].a.station]
    z_tb = rotor.positions[films["TB inner"].a.station]
    weight = rotor.mass * G_ACC
    # statics of a rigid rotor on two supports
    r_tb = weight * (rotor.center_of_mass - z_cb) / (z_tb - z_cb)
    r_cb = weight - r_tb
    # Case A: W / (L_i D) = 36 kPa (TB, L_i = 4.3 mm) and 2 kPa (CB, L_i = 4.4 mm);
    # these add up to 1.00095 x the Table 2 weight, so each share matches to ~0.1 %
    # of the weight at best: 0.2 % of the weight is the tolerance
    assert r_tb == pytest.approx(36e3 * 4.3e-3 * 6e-3, abs=2e-3 * weight)
    assert r_cb == pytest.approx(2e3 * 4.4e-3 * 6e-3, abs=2e-3 * weight)


def test_case_b_free_free_frequencies_match_the_impact_test(case_b) -> None:
    linear = pytest.importorskip("turborotor.linear")
    modes = linear.free_free_modes(case_b.system.rotor, 2)
    f = modes["freefree_frequency"].values
    # spec 03 / 05: impact test 996 Hz and 4,328 Hz; a calibrated model is asked to
    # reproduce them within 0.5 %
    assert f[0] == pytest.approx(996.0, rel=5e-3)
    assert f[1] == pytest.approx(4328.0, rel=5e-3)
    # both modes have their largest deflection at the lighter compressor end
    shapes = np.abs(modes["mode_shape"].values)
    assert np.all(np.argmax(shapes, axis=1) == 0)
    # spec 03: the ring's free-free modes lie above 28 kHz
    ring = linear.free_free_modes(case_b.system.ring, 1)["freefree_frequency"].values
    assert ring[0] > 28e3


def test_case_b_calibration_settings_leave_the_file_values_in_place(case_b) -> None:
    pytest.importorskip("turborotor.linear")
    settings = case_b.analysis.calibration
    result = calibrate(case_b.system.rotor, settings.targets, settings.parameters)
    assert result.converged, result.message
    # the file holds the calibrated values: re-calibrating moves them by no more than
    # the rounding of the written diameters (0.1 um of 3.857 mm: 3e-5) allows
    assert result.value_of("neck", DS) == pytest.approx(1.0, abs=1e-4)
    hub = {e.stiffness_factor for e in case_b.system.rotor.elements if e.group == "compressor hub"}
    assert result.value_of("compressor hub", SF) == pytest.approx(hub.pop(), rel=1e-3)


def test_case_b_imbalances_and_balance_grade(case_b) -> None:
    imbalances = {i.station: i for i in case_b.system.imbalances}
    # Table 2, g*mm at 90 deg
    expected = {5: 0.015, 13: 0.027, 49: 0.026, 58: 0.016}
    assert sorted(imbalances) == sorted(expected)
    for station, amount in expected.items():
        assert imbalances[station].amount == pytest.approx(amount * 1e-6, rel=1e-12)
        assert imbalances[station].phase == pytest.approx(math.pi / 2, rel=1e-12)
    # spec 03: G100 at 280 krpm, m = 112 g gives U_lim = 0.382 g*mm and 0.125 g*mm
    # adjusted by 21.48 / 65.89; both are published to 0.001 g*mm, so they hold to
    # half that digit (0.124 52 rounds to 0.125)
    b = case_b.analysis.balance
    u_lim = b.rotor_mass * b.grade / b.speed
    assert u_lim == pytest.approx(0.382e-6, abs=0.0005e-6)
    assert u_lim * b.bearing_span / b.wheel_span == pytest.approx(0.125e-6, abs=0.0005e-6)
